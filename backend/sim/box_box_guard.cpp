#include "backend/sim/box_box_guard.h"

#include <cmath>
#include <mutex>

namespace fc {
namespace {

// A contact's depth may exceed the overlap bound by rounding only [m].
constexpr double kDepthTolerance = 1e-7;

mjfCollision g_box_box = nullptr;  // MuJoCo's own collider
thread_local long t_dropped = 0;

double HalfExtentAlong(const mjtNum n[3], const mjtNum R[9], const mjtNum h[3]) {
  double r = 0.0;
  for (int k = 0; k < 3; ++k)
    r += h[k] * std::abs(n[0] * R[k] + n[1] * R[3 + k] + n[2] * R[6 + k]);
  return r;
}

int GuardedBoxBox(const mjModel* m, const mjData* d, mjContact* con, int g1, int g2,
                  mjtNum margin) {
  const int n = g_box_box(m, d, con, g1, g2, margin);
  const mjtNum* p1 = d->geom_xpos + 3 * g1;
  const mjtNum* p2 = d->geom_xpos + 3 * g2;
  const mjtNum* R1 = d->geom_xmat + 9 * g1;
  const mjtNum* R2 = d->geom_xmat + 9 * g2;
  const mjtNum* h1 = m->geom_size + 3 * g1;
  const mjtNum* h2 = m->geom_size + 3 * g2;
  int kept = 0;
  for (int i = 0; i < n; ++i) {
    const double bound = BoxOverlapAlong(con[i].frame, p1, R1, h1, p2, R2, h2);
    if (-con[i].dist > bound + margin + kDepthTolerance) {
      ++t_dropped;
      continue;
    }
    if (kept != i) con[kept] = con[i];
    ++kept;
  }
  return kept;
}

}  // namespace

double BoxOverlapAlong(const mjtNum n[3], const mjtNum p1[3], const mjtNum R1[9],
                       const mjtNum h1[3], const mjtNum p2[3], const mjtNum R2[9],
                       const mjtNum h2[3]) {
  const double centres = std::abs((p2[0] - p1[0]) * n[0] + (p2[1] - p1[1]) * n[1] +
                                  (p2[2] - p1[2]) * n[2]);
  return HalfExtentAlong(n, R1, h1) + HalfExtentAlong(n, R2, h2) - centres;
}

void InstallBoxBoxGuard() {
  static std::once_flag once;
  std::call_once(once, [] {
    g_box_box = mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_BOX];
    mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_BOX] = GuardedBoxBox;
  });
}

long PhantomBoxContactsDropped() { return t_dropped; }

}  // namespace fc
