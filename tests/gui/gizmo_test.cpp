// The viewport's move/rotate handle without widgets: the pinhole view against itself
// (ray <-> projection) and against the field of view, drags checked by where the cursor
// points on the axis or the ring (the points the drag starts and ends at are projections of
// known world points, so the expected distance and angle are known without the gizmo).

#include "app/gizmo.h"

#include <cmath>

#include <gtest/gtest.h>

namespace fc::studio {
namespace {

PixelView View(double azimuth, double elevation, const Vector3& lookat = Vector3(0.4, 0.1, 0.05)) {
  PixelView v;
  v.camera.lookat = lookat;
  v.camera.distance = 1.2;
  v.camera.azimuth_deg = azimuth;
  v.camera.elevation_deg = elevation;
  v.fovy_deg = 45.0;
  v.width = 1280;
  v.height = 720;
  return v;
}

Vector2 Pixel(const PixelView& v, const Vector3& p) {
  const std::optional<Vector2> q = v.Project(p);
  EXPECT_TRUE(q.has_value());
  return q.value_or(Vector2::Zero());
}

TEST(PixelViewTest, ProjectionInvertsTheRayAndLookatIsTheImageCentre) {
  const PixelView v = View(145.0, -28.0);
  const Vector2 c = Pixel(v, v.camera.lookat);
  EXPECT_NEAR(c.x(), 640.0, 1e-9);
  EXPECT_NEAR(c.y(), 360.0, 1e-9);
  for (const Vector2& px : {Vector2(0.5, 0.5), Vector2(1279.5, 719.5), Vector2(200.25, 611.0), Vector2(640, 360)}) {
    Vector3 e, d;
    v.Ray(px.x(), px.y(), &e, &d);
    EXPECT_NEAR(d.norm(), 1.0, 1e-12);
    const Vector2 back = Pixel(v, e + 0.9 * d);
    EXPECT_NEAR(back.x(), px.x(), 1e-9);
    EXPECT_NEAR(back.y(), px.y(), 1e-9);
  }
  // the image's top and bottom rows at the lookat depth are fovy apart: h = 2 d tan(fovy / 2)
  const double h = 2.0 * v.camera.distance * std::tan(22.5 * M_PI / 180.0);
  EXPECT_NEAR(v.MetresPerPixel(v.camera.lookat), h / 720.0, 1e-12);
  const Vector2 top = Pixel(v, v.camera.lookat + 0.5 * h * v.camera.Up());
  EXPECT_NEAR(top.y(), 0.0, 1e-9);
  EXPECT_FALSE(v.Project(v.camera.Eye() - 0.1 * v.camera.Forward()).has_value());   // behind
}

TEST(GizmoTest, MovingAlongAnAxisFollowsTheCursorOnTheAxis) {
  for (const PixelView& v : {View(145.0, -28.0), View(180.0, -89.99), View(90.0, -12.0)}) {
    Gizmo g;
    g.X_WO.translation() = Vector3(0.45, 0.05, 0.02);   // off the image centre
    for (int axis = 0; axis < 3; ++axis) {
      const Vector3 a = Vector3::Unit(axis);
      const Vector3 o = g.X_WO.translation();
      const Vector2 from = Pixel(v, o + 0.02 * a), to = Pixel(v, o + 0.07 * a);
      if ((to - from).norm() < 20.0) continue;   // the axis points at the camera
      const std::optional<GizmoDrag> d = DragHandle(g, axis, v, from, to);
      ASSERT_TRUE(d.has_value()) << axis;
      EXPECT_NEAR(d->amount, 0.05, 1e-9) << axis;
      EXPECT_LT((d->X_WO.translation() - (o + 0.05 * a)).norm(), 1e-9);
      EXPECT_TRUE(d->X_WO.linear().isApprox(g.X_WO.linear()));
      // rounded to 5 mm
      const Vector2 to2 = Pixel(v, o + (0.02 + 0.0123) * a);
      EXPECT_NEAR(DragHandle(g, axis, v, from, to2, 0.005)->amount, 0.010, 1e-12);
    }
  }
  // seen from the top, z points at the camera: no answer rather than a jump
  Gizmo g;
  g.X_WO.translation() = Vector3(0.4, 0.1, 0.05);
  const PixelView top = View(180.0, -89.99);
  EXPECT_FALSE(DragHandle(g, 2, top, Vector2(640, 360), Vector2(700, 300)).has_value());
  // a drag across the x arrow's screen direction moves (almost) nothing along x
  const Vector2 o = Pixel(top, g.X_WO.translation()), ox = Pixel(top, g.X_WO.translation() + 0.05 * Vector3::UnitX());
  const Vector2 across(-(ox - o).y(), (ox - o).x());
  EXPECT_NEAR(DragHandle(g, 0, top, o, o + across)->amount, 0.0, 1e-4);
}

TEST(GizmoTest, LocalAxesAreTheObjectsAxes) {
  const PixelView v = View(145.0, -28.0);
  Gizmo g;
  g.space = GizmoSpace::kLocal;
  g.X_WO = Isometry3(Eigen::AngleAxisd(M_PI / 2, Vector3::UnitZ()));   // its x is the world's y
  g.X_WO.translation() = Vector3(0.3, 0.2, 0.0);
  EXPECT_TRUE(g.Axes().col(0).isApprox(Vector3::UnitY()));
  const Vector3 o = g.X_WO.translation();
  const std::optional<GizmoDrag> d =
      DragHandle(g, 0, v, Pixel(v, o), Pixel(v, o + 0.04 * Vector3::UnitY()));
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->amount, 0.04, 1e-9);
  EXPECT_LT((d->X_WO.translation() - (o + 0.04 * Vector3::UnitY())).norm(), 1e-9);
}

TEST(GizmoTest, TurningARingTurnsByTheAngleBetweenTheCursorsOnItsPlane) {
  struct Case {
    PixelView view;
    int axis;
  };
  for (const Case& c : {Case{View(180.0, -89.99), 2}, Case{View(145.0, -28.0), 0}, Case{View(145.0, -28.0), 2},
                        Case{View(120.0, -40.0), 1}}) {
    Gizmo g;
    g.mode = GizmoMode::kRotate;
    g.X_WO = Isometry3(Eigen::AngleAxisd(0.3, Vector3(1, 2, 3).normalized()));
    g.X_WO.translation() = Vector3(0.42, 0.08, 0.03);
    const Vector3 o = g.X_WO.translation();
    const Vector3 a = Vector3::Unit(c.axis), e1 = Vector3::Unit((c.axis + 1) % 3), e2 = Vector3::Unit((c.axis + 2) % 3);
    const double r = g.Length(c.view);
    // from e1 to (e1 + e2) / sqrt 2: +45 degrees about a (right hand)
    const Vector2 from = Pixel(c.view, o + r * e1), to = Pixel(c.view, o + r * (e1 + e2).normalized());
    const std::optional<GizmoDrag> d = DragHandle(g, c.axis, c.view, from, to);
    ASSERT_TRUE(d.has_value()) << c.axis;
    EXPECT_NEAR(d->amount, M_PI / 4, 1e-9) << c.axis;
    EXPECT_LT((d->X_WO.translation() - o).norm(), 1e-12);   // about the origin
    const Matrix3 want = Eigen::AngleAxisd(M_PI / 4, a).toRotationMatrix() * g.X_WO.linear();
    EXPECT_TRUE(d->X_WO.linear().isApprox(want, 1e-9));
    // the way back, rounded to 15 degrees
    EXPECT_NEAR(DragHandle(g, c.axis, c.view, to, from, M_PI / 12)->amount, -M_PI / 4, 1e-12);
  }
}

TEST(GizmoTest, RingsSeenEdgeOnTurnWithTheCursorAboutTheOrigin) {
  // looking level along -x: the z ring's plane holds the rays through the origin's row
  const PixelView v = View(180.0, 0.0, Vector3(0.4, 0.0, 0.1));
  Gizmo g;
  g.mode = GizmoMode::kRotate;
  g.X_WO.translation() = Vector3(0.4, 0.0, 0.1);
  const Vector2 c = Pixel(v, g.X_WO.translation());
  // the x axis faces the viewer: a counter-clockwise turn on screen is positive about x
  const std::optional<GizmoDrag> d = DragHandle(g, 0, v, c + Vector2(60, 0), c + Vector2(0, -60));
  ASSERT_TRUE(d.has_value());
  EXPECT_NEAR(d->amount, M_PI / 2, 1e-6);
  // z, edge-on: turned by the screen angle, no jump to infinity
  const std::optional<GizmoDrag> z = DragHandle(g, 2, v, c + Vector2(60, 1), c + Vector2(60, -20));
  ASSERT_TRUE(z.has_value());
  EXPECT_LT(std::abs(z->amount), M_PI / 2);
}

TEST(GizmoTest, HandlesAreHitNearTheirDrawnLines) {
  const PixelView v = View(145.0, -28.0);
  Gizmo g;
  g.X_WO.translation() = Vector3(0.4, 0.1, 0.05);
  const double L = g.Length(v);
  EXPECT_NEAR(L / v.MetresPerPixel(g.X_WO.translation()), g.size_px, 1e-9);
  for (int axis = 0; axis < 3; ++axis) {
    const Vector2 mid = Pixel(v, g.X_WO.translation() + 0.6 * L * Vector3::Unit(axis));
    EXPECT_EQ(HitHandle(g, v, mid.x() + 2, mid.y() - 2), axis);
  }
  EXPECT_EQ(HitHandle(g, v, 5, 5), -1);
  g.mode = GizmoMode::kRotate;
  for (int axis = 0; axis < 3; ++axis) {
    const Vector3 e1 = Vector3::Unit((axis + 1) % 3), e2 = Vector3::Unit((axis + 2) % 3);
    const Vector2 on = Pixel(v, g.X_WO.translation() + L * (std::cos(2.0) * e1 + std::sin(2.0) * e2));
    EXPECT_EQ(HitHandle(g, v, on.x(), on.y()), axis);
    EXPECT_GE(g.Handle(v, axis).size(), 60u);
  }
  // seen from the top, the x and y rings are lines through the origin crossing the z ring:
  // where they cross it, the z ring is hit
  const PixelView top = View(180.0, -89.99, g.X_WO.translation());
  const double Lt = g.Length(top);
  const Vector2 cross = Pixel(top, g.X_WO.translation() + Lt * Vector3::UnitX());
  EXPECT_EQ(HitHandle(g, top, cross.x(), cross.y()), 2);
  const Vector2 on_y_ring = Pixel(top, g.X_WO.translation() + 0.5 * Lt * Vector3::UnitX());
  EXPECT_EQ(HitHandle(g, top, on_y_ring.x(), on_y_ring.y()), 1);
}

TEST(GizmoTest, MovedLocalPoseKeepsTheParentAndPlacesTheObjectWhereTheDragPutIt) {
  const Isometry3 X_WA = Isometry3(Eigen::AngleAxisd(0.7, Vector3(0, 1, 1).normalized())) *
                         Eigen::Translation3d(0.2, -0.1, 0.3);
  Isometry3 X_AF = Isometry3(Eigen::AngleAxisd(-0.4, Vector3::UnitX()));
  X_AF.translation() = Vector3(0.01, 0.02, 0.03);
  const Isometry3 X_WF = X_WA * X_AF;
  Isometry3 X_WF_new = Isometry3(Eigen::AngleAxisd(0.25, Vector3::UnitZ())) * X_WF;
  X_WF_new.translation() += Vector3(0.05, 0, -0.01);
  const Isometry3 X_AF_new = MovedLocalPose(X_AF, X_WF, X_WF_new);
  EXPECT_TRUE((X_WA * X_AF_new).isApprox(X_WF_new, 1e-12));
}

TEST(GizmoTest, MovedWorldPoseKeepsTheSettlingOffset) {
  // a part whose nominal pose X_WP settled 1 mm lower and a little turned: after a turn by 90
  // degrees about z through the settled origin and a shift, the nominal pose keeps the same
  // offset from the settled one, in the part's axes
  Isometry3 X_WP = Isometry3::Identity();
  X_WP.translation() = Vector3(0.3, 0.1, 0.021);
  Isometry3 X_settle(Eigen::AngleAxisd(0.01, Vector3::UnitX()));
  X_settle.translation() = Vector3(0, 0, -0.001);
  const Isometry3 before = X_WP * X_settle;
  Isometry3 after = Isometry3(Eigen::AngleAxisd(M_PI / 2, Vector3::UnitZ())) * before;
  after.translation() = before.translation() + Vector3(0.05, 0, 0);
  const Isometry3 X_WP_new = MovedWorldPose(X_WP, before, after);
  EXPECT_TRUE((X_WP_new * X_settle).isApprox(after, 1e-12));
  // a pure shift is a shift of the nominal pose
  Isometry3 shifted = before;
  shifted.translation() += Vector3(0.01, -0.02, 0.0);
  EXPECT_TRUE(MovedWorldPose(X_WP, before, shifted).translation().isApprox(X_WP.translation() + Vector3(0.01, -0.02, 0.0)));
}

}  // namespace
}  // namespace fc::studio
