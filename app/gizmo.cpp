#include "app/gizmo.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace fc::studio {
namespace {

// Distance from point p to the segment [a, b] (2D).
double SegmentDistance(const Vector2& p, const Vector2& a, const Vector2& b) {
  const Vector2 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double RoundTo(double v, double step) { return step > 0.0 ? step * std::round(v / step) : v; }

}  // namespace

void PixelView::Ray(double x, double y, Vector3* origin, Vector3* dir) const {
  const Vector3 f = camera.Forward(), u = camera.Up(), r = f.cross(u);
  const double t = std::tan(0.5 * fovy_deg * M_PI / 180.0);
  const double aspect = static_cast<double>(width) / height;
  *origin = camera.Eye();
  *dir = (f + (2.0 * x / width - 1.0) * t * aspect * r + (1.0 - 2.0 * y / height) * t * u).normalized();
}

std::optional<Vector2> PixelView::Project(const Vector3& p_W) const {
  const Vector3 f = camera.Forward(), u = camera.Up(), r = f.cross(u);
  const Vector3 v = p_W - camera.Eye();
  const double depth = v.dot(f);
  if (depth <= 1e-9) return std::nullopt;
  const double t = std::tan(0.5 * fovy_deg * M_PI / 180.0);
  const double aspect = static_cast<double>(width) / height;
  // inverse of Ray: (2x/w - 1) t aspect = v.r / depth, (1 - 2y/h) t = v.u / depth
  const double x = 0.5 * width * (1.0 + v.dot(r) / (depth * t * aspect));
  const double y = 0.5 * height * (1.0 - v.dot(u) / (depth * t));
  return Vector2(x, y);
}

double PixelView::MetresPerPixel(const Vector3& p_W) const {
  const double depth = std::max(1e-6, (p_W - camera.Eye()).dot(camera.Forward()));
  return 2.0 * depth * std::tan(0.5 * fovy_deg * M_PI / 180.0) / height;
}

Matrix3 Gizmo::Axes() const { return space == GizmoSpace::kLocal ? Matrix3(X_WO.linear()) : Matrix3::Identity(); }

double Gizmo::Length(const PixelView& v) const { return size_px * v.MetresPerPixel(X_WO.translation()); }

std::vector<Vector2> Gizmo::Handle(const PixelView& v, int axis, int ring_points) const {
  std::vector<Vector2> out;
  const Vector3 o = X_WO.translation();
  const Matrix3 A = Axes();
  const double L = Length(v);
  auto add = [&](const Vector3& p) {
    if (std::optional<Vector2> q = v.Project(p)) out.push_back(*q);
  };
  if (mode == GizmoMode::kMove) {
    add(o);
    add(o + L * A.col(axis));
    return out;
  }
  const Vector3 e1 = A.col((axis + 1) % 3), e2 = A.col((axis + 2) % 3);
  for (int i = 0; i <= ring_points; ++i) {
    const double a = 2.0 * M_PI * i / ring_points;
    add(o + L * (std::cos(a) * e1 + std::sin(a) * e2));
  }
  return out;
}

int HitHandle(const Gizmo& g, const PixelView& v, double x, double y, double tolerance_px) {
  const Vector2 p(x, y);
  int best = -1;
  double best_score = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    const std::vector<Vector2> line = g.Handle(v, axis);
    double d = std::numeric_limits<double>::infinity();
    for (size_t i = 1; i < line.size(); ++i) d = std::min(d, SegmentDistance(p, line[i - 1], line[i]));
    if (d > tolerance_px) continue;
    // a ring seen edge-on is a line through the origin that crosses the face-on rings: where
    // they meet, the face-on ring is meant
    const double facing = std::abs(g.Axes().col(axis).dot(v.camera.Forward()));
    const double score = g.mode == GizmoMode::kRotate ? d - 3.0 * facing : d;
    if (score < best_score) {
      best_score = score;
      best = axis;
    }
  }
  return best;
}

std::optional<GizmoDrag> DragHandle(const Gizmo& g, int axis, const PixelView& v, const Vector2& from,
                                    const Vector2& to, double step) {
  if (axis < 0 || axis > 2) return std::nullopt;
  const Vector3 o = g.X_WO.translation();
  const Vector3 a = g.Axes().col(axis).normalized();
  Vector3 e0, d0, e1, d1;
  v.Ray(from.x(), from.y(), &e0, &d0);
  v.Ray(to.x(), to.y(), &e1, &d1);
  GizmoDrag out;
  if (g.mode == GizmoMode::kMove) {
    // the point o + t a of the axis nearest to the ray e + s d
    auto along = [&](const Vector3& e, const Vector3& d) -> std::optional<double> {
      const double b = a.dot(d), den = 1.0 - b * b;
      if (den < 1e-3) return std::nullopt;   // the axis points at the camera
      const Vector3 w = o - e;
      return (b * d.dot(w) - a.dot(w)) / den;
    };
    const std::optional<double> t0 = along(e0, d0), t1 = along(e1, d1);
    if (!t0 || !t1) return std::nullopt;
    out.amount = RoundTo(*t1 - *t0, step);
    out.X_WO = g.X_WO;
    out.X_WO.translation() += out.amount * a;
    return out;
  }
  // rotate: the rays meet the plane through o normal to a
  auto on_plane = [&](const Vector3& e, const Vector3& d) -> std::optional<Vector3> {
    const double den = a.dot(d);
    if (std::abs(den) < 0.2) return std::nullopt;   // seen (nearly) edge-on
    const double s = a.dot(o - e) / den;
    if (s <= 0.0) return std::nullopt;
    return e + s * d - o;
  };
  const std::optional<Vector3> r0 = on_plane(e0, d0), r1 = on_plane(e1, d1);
  double angle = 0.0;
  if (r0 && r1 && r0->norm() > 1e-9 && r1->norm() > 1e-9) {
    angle = std::atan2(a.dot(r0->cross(*r1)), r0->dot(*r1));
  } else {
    // edge-on: the turn of the cursor about the origin's pixel, counter-clockwise as the
    // viewer sees it (screen y points down), positive about an axis facing the viewer
    const std::optional<Vector2> c = v.Project(o);
    if (!c) return std::nullopt;
    const Vector2 p0 = from - *c, p1 = to - *c;
    if (p0.norm() < 1.0 || p1.norm() < 1.0) return std::nullopt;
    const double turn = std::atan2(-(p0.x() * p1.y() - p0.y() * p1.x()), p0.dot(p1));   // counter-clockwise, y up
    const bool facing = a.dot(v.camera.Eye() - o) > 0.0;
    angle = facing ? turn : -turn;
  }
  out.amount = RoundTo(angle, step);
  out.X_WO = g.X_WO;
  out.X_WO.linear() = Eigen::AngleAxisd(out.amount, a).toRotationMatrix() * g.X_WO.linear();
  return out;
}

Isometry3 MovedLocalPose(const Isometry3& X_local, const Isometry3& X_WO_before, const Isometry3& X_WO_after) {
  Isometry3 X = X_local * X_WO_before.inverse() * X_WO_after;
  // keep the rotation orthonormal after many drags
  X.linear() = Quaternion(X.rotation()).normalized().toRotationMatrix();
  return X;
}

Isometry3 MovedWorldPose(const Isometry3& X_W, const Isometry3& X_WO_before, const Isometry3& X_WO_after) {
  Isometry3 X = X_WO_after * X_WO_before.inverse() * X_W;
  X.linear() = Quaternion(X.rotation()).normalized().toRotationMatrix();
  return X;
}

}  // namespace fc::studio
