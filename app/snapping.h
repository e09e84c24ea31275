#pragma once
// Snapping a frame to its object's geometry (no widgets, STYLE.md 5): the vertices or face
// centres of a part's or fixture's shapes (box corners and face centres; a cylinder's or
// capsule's end centres; a mesh's vertices, and for its faces the centres of its planes: the
// area-weighted centroid of the triangles with one normal and offset), in the object's frame.

#include <string>
#include <vector>

#include "station/station.h"

namespace fc::studio {

enum class SnapKind { kVertex, kFaceCentre };

// The snap points of part or fixture `object`, in its frame [m]. InputError when there is no
// such object (or a mesh file does not load).
std::vector<Vector3> SnapPoints(const StationSpec& station, const std::string& object, SnapKind kind);

// The object a frame is fixed to (through frames attached to frames) and the frame's pose in
// it; "" when it hangs on the world, a sensor or a robot.
std::string FrameObject(const StationModel& station, const std::string& frame, Isometry3* X_OF);

}  // namespace fc::studio
