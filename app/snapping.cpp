#include "app/snapping.h"

#include <algorithm>
#include <cmath>

#include "station/errors.h"
#include "station/mesh.h"

namespace fc::studio {
namespace {

void ShapePoints(const ShapeSpec& s, SnapKind kind, std::vector<Vector3>* out) {
  const auto add = [&](const Vector3& p_G) { out->push_back(s.X_BG * p_G); };
  switch (s.kind) {
    case ShapeSpec::Kind::kBox: {
      const Vector3 h = s.size / 2;
      if (kind == SnapKind::kVertex) {
        for (int i = 0; i < 8; ++i) add(Vector3(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z()));
      } else {
        for (int a = 0; a < 3; ++a)
          for (double sign : {-1.0, 1.0}) {
            Vector3 c = Vector3::Zero();
            c[a] = sign * h[a];
            add(c);
          }
      }
      break;
    }
    case ShapeSpec::Kind::kCylinder:
    case ShapeSpec::Kind::kCapsule: {
      // the centres of the two ends (a cylinder's faces; a capsule's cap tips as vertices)
      const double z = s.size.y() / 2 + (s.kind == ShapeSpec::Kind::kCapsule && kind == SnapKind::kVertex ? s.size.x() : 0.0);
      add(Vector3(0, 0, z));
      add(Vector3(0, 0, -z));
      break;
    }
    case ShapeSpec::Kind::kSphere:
      add(Vector3::Zero());
      break;
    case ShapeSpec::Kind::kMesh: {
      const TriangleMesh m = LoadMesh(s.file);
      if (kind == SnapKind::kVertex) {
        for (const Eigen::Vector3d& v : m.vertices) add(v * s.scale);
      } else {
        // a face: the triangles of one plane (same outward normal and offset), its centre
        // their area-weighted centroid
        struct Face {
          Vector3 n, c_sum = Vector3::Zero();
          double d = 0.0, area = 0.0;
        };
        std::vector<Face> faces;
        for (const Eigen::Vector3i& t : m.triangles) {
          const Vector3 a = m.vertices[t.x()], b = m.vertices[t.y()], c = m.vertices[t.z()];
          const Vector3 cross = (b - a).cross(c - a);
          const double area = 0.5 * cross.norm();
          if (area <= 0.0) continue;
          const Vector3 n = cross.normalized();
          const double d = n.dot(a), tol = 1e-9 * std::max(1.0, a.norm());
          Face* f = nullptr;
          for (Face& g : faces)
            if (g.n.dot(n) > 1.0 - 1e-9 && std::abs(g.d - d) <= tol) f = &g;
          if (f == nullptr) {
            faces.push_back({n, Vector3::Zero(), d, 0.0});
            f = &faces.back();
          }
          f->c_sum += area * (a + b + c) / 3.0;
          f->area += area;
        }
        for (const Face& f : faces) add(f.c_sum / f.area * s.scale);
      }
      break;
    }
  }
}

}  // namespace

std::vector<Vector3> SnapPoints(const StationSpec& st, const std::string& object, SnapKind kind) {
  const std::vector<ShapeSpec>* shapes = nullptr;
  for (const PartSpec& p : st.parts)
    if (p.name == object) shapes = &p.shapes;
  for (const FixtureSpec& f : st.fixtures)
    if (f.name == object) shapes = &f.shapes;
  if (shapes == nullptr) throw InputError(st.source_file, 0, "frame", "'" + object + "' is no part or fixture to snap to");
  std::vector<Vector3> points;
  for (const ShapeSpec& s : *shapes) ShapePoints(s, kind, &points);
  return points;
}

std::string FrameObject(const StationModel& st, const std::string& frame, Isometry3* X_OF) {
  *X_OF = Isometry3::Identity();
  const FrameSpec* f = st.FindFrame(frame);
  while (f != nullptr) {
    *X_OF = f->X_AF * *X_OF;
    if (st.FindPart(f->attached_to) != nullptr || st.FindFixture(f->attached_to) != nullptr) return f->attached_to;
    f = st.FindFrame(f->attached_to);
  }
  return "";
}

}  // namespace fc::studio
