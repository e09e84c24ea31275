#pragma once
// A guard around MuJoCo 2.2's box-box collider. For two boxes touching at almost no
// penetration, that collider can return, next to the right contacts, a phantom one far deeper
// than the boxes overlap (MuJoCo issue #3476: a whole box width for boxes resting face to
// face; fixed upstream in 3.x by bounding the depth with the separating-axis overlap). The
// solver then pushes the boxes apart at metres per second within one step. In the estop, a
// 19.6 mm contact (the button peg's width) appeared between the peg and the case's wall 0.3 mm
// from it; the case was thrown at 17 m/s and the nut knocked off its seat (about 1 run in 40).
// The test's captured pose is another: 6.6 mm deep between a robot link and the case's floor
// touching at 0.015 mm.
//
// The guard bounds every box-box contact the same way: along the contact's normal n, two
// boxes cannot overlap by more than r1(n) + r2(n) - |(p2 - p1) . n|, r_i(n) being box i's
// half extent seen along n. Deeper contacts are geometrically impossible and are dropped;
// the collider's right contacts are kept unchanged.

#include <mujoco/mujoco.h>

namespace fc {

// Installs the guard in mjCOLLISIONFUNC (process-wide; once, however often it is called).
void InstallBoxBoxGuard();

// The overlap of two boxes' projections onto the unit axis n [m]; negative when the axis
// separates them. Box: centre p (3), rotation R (9, row-major: its columns are the box's
// axes in world), half sizes h (3).
double BoxOverlapAlong(const mjtNum n[3], const mjtNum p1[3], const mjtNum R1[9],
                       const mjtNum h1[3], const mjtNum p2[3], const mjtNum R2[9],
                       const mjtNum h2[3]);

// Phantom contacts the guard dropped on this thread since it started (one per collision pass
// that returned one: a phantom lasting n physics steps counts n).
long PhantomBoxContactsDropped();

}  // namespace fc
