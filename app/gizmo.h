#pragma once
// The viewport's move/rotate handle ("gizmo") without widgets (STYLE.md 5): where its handles
// lie on screen for an object at X_WO, which handle a pixel hits, and the pose a drag gives.
// The view is MuJoCo's free camera, a pinhole with vertical field of view fovy — the camera
// fc::render::Renderer draws with — so the handles lie on the rendered scene.
//
// Move: three arrows along the handle's axes, a fixed length on screen; dragging one moves
// the object along that axis by the distance between the points of the axis line nearest
// to the press ray and to the current ray (so the object stays under the cursor along the
// axis, whatever the depth). Rotate: three rings about the axes through the origin; dragging
// one turns the object about that axis by the angle between the points where the two rays
// meet the ring's plane (seen edge-on: by the turn of the cursor about the origin on screen).

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "backend/render/renderer.h"

namespace fc::studio {

using Vector2 = Eigen::Vector2d;

// A pinhole view: the orbit camera, the vertical field of view [deg] and the image [px].
struct PixelView {
  render::OrbitCamera camera;
  double fovy_deg = 45.0;
  int width = 1;
  int height = 1;

  // The ray through pixel (x, y) (top-left origin; pixel centres at +0.5), unit direction.
  void Ray(double x, double y, Vector3* origin, Vector3* dir) const;
  // The pixel of a world point; nullopt behind the camera.
  std::optional<Vector2> Project(const Vector3& p_W) const;
  // Metres one pixel spans at the depth of p_W.
  double MetresPerPixel(const Vector3& p_W) const;
};

enum class GizmoMode { kMove, kRotate };
enum class GizmoSpace { kWorld, kLocal };   // the handle's axes: the world's, or the object's

struct Gizmo {
  GizmoMode mode = GizmoMode::kMove;
  GizmoSpace space = GizmoSpace::kWorld;
  Isometry3 X_WO = Isometry3::Identity();   // the object: the handle's origin (and axes, local)
  double size_px = 90.0;                    // arrow length / ring radius on screen [px]

  // Column i: axis i of the handle, world.
  Matrix3 Axes() const;
  // The arrow length / ring radius [m] that spans size_px at the origin's depth.
  double Length(const PixelView& v) const;
  // The screen polyline of axis i's handle: the arrow's shaft (origin, tip) or the ring
  // (`ring_points` points, closed); points behind the camera are left out.
  std::vector<Vector2> Handle(const PixelView& v, int axis, int ring_points = 64) const;
};

// The axis (0 x, 1 y, 2 z) whose handle passes nearest to pixel (x, y), within
// `tolerance_px`; -1 when none does.
int HitHandle(const Gizmo& g, const PixelView& v, double x, double y, double tolerance_px = 7.0);

// What a drag of a handle does: the world pose of the object after it, and the distance [m]
// moved or the angle [rad] turned along/about the axis.
struct GizmoDrag {
  Isometry3 X_WO = Isometry3::Identity();
  double amount = 0.0;
};

// Dragging handle `axis` from pixel `from` to `to`. `step` > 0 rounds the amount to multiples
// of it ([m] or [rad]). nullopt when the view gives no answer: a move along an axis that
// points at the camera, or a ray missing the ring's plane.
std::optional<GizmoDrag> DragHandle(const Gizmo& g, int axis, const PixelView& v, const Vector2& from,
                                    const Vector2& to, double step = 0.0);

// A pose stored relative to something (a frame's X_AF, a fixture's X_MF, a part's X_WP) after
// the object it places moved from X_WO_before to X_WO_after in the world: the same rigid
// motion applied on the object side, X_local * X_WO_before^-1 * X_WO_after.
Isometry3 MovedLocalPose(const Isometry3& X_local, const Isometry3& X_WO_before, const Isometry3& X_WO_after);
// A world pose the scene shows the object a little off at (a part's nominal X_WP, settled on
// the table to X_WO_before) after the object was moved to X_WO_after: the world motion
// applied on the world side, X_WO_after * X_WO_before^-1 * X_W (the settling offset kept).
Isometry3 MovedWorldPose(const Isometry3& X_W, const Isometry3& X_WO_before, const Isometry3& X_WO_after);

}  // namespace fc::studio
