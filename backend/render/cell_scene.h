#pragma once
// The simulated cell as a render scene: station frames where they are now (on the parts
// and fixtures as the simulation moved them), body look-up by station name, and the
// snapshot `forcecell render` writes.

#include <string>
#include <vector>

#include "backend/render/renderer.h"
#include "backend/sim/sim_cell.h"

namespace fc::render {

// World pose X_WF of a station frame in the present state of `data`: frames on parts and
// fixtures follow their bodies, frames on robot links follow the links; sensor frames are
// nominal. Throws InputError for an unknown frame.
Isometry3 FramePoseNow(const SimCellData& data, const std::string& frame);

// Markers for the named frames ("world" is the world frame), labelled with their names.
std::vector<FrameMarker> FrameMarkers(const SimCellData& data, const std::vector<std::string>& frames,
                                      double length = 0.05);

// The MuJoCo body of a station part, fixture or robot link ("yumi/gripper_l_base") by
// name; -1 when there is none.
int FindBody(const SimCell& cell, const std::string& name);

struct SnapshotOptions {
  int width = 1280;
  int height = 720;
  NamedView view = NamedView::kIso;
  std::vector<std::string> frames;   // station frames drawn as RGB axes
  std::string highlight;             // a part, fixture or robot link drawn highlighted
  std::string focus;                 // a part, fixture or robot link the view is fitted to
  double focus_margin = 0.06;        // [m] around the focused body's shapes
};

// Renders the cell in the present state of `data`.
Image RenderSnapshot(Renderer* renderer, SimCellData* data, const SnapshotOptions& options);

}  // namespace fc::render
