// Tests of the guard around MuJoCo 2.2's box-box collider (backend/sim/box_box_guard.h): the
// overlap bound against hand-computed projections, and the guard on a pose captured from the
// estop cell (seed 10 with learned searches) where the 2.2 collider returned a contact 6.6 mm
// deep between a robot link and the yellow case's floor touching at 0.015 mm.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "backend/sim/box_box_guard.h"
#include "backend/sim/mujoco_model.h"

namespace fc {
namespace {

const mjtNum kIdentity[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};

TEST(BoxOverlapAlong, AxisAlignedBoxesOverlapByTheirHalfSizesLessTheCentreDistance) {
  const mjtNum n[3] = {1, 0, 0};
  const mjtNum p1[3] = {0, 0, 0}, h1[3] = {0.02, 0.5, 0.5};
  const mjtNum p2[3] = {0.05, 0.3, -0.2}, h2[3] = {0.04, 0.01, 0.01};
  EXPECT_NEAR(BoxOverlapAlong(n, p1, kIdentity, h1, p2, kIdentity, h2), 0.02 + 0.04 - 0.05, 1e-15);
  // Apart along the axis: negative, the gap.
  const mjtNum p3[3] = {-0.1, 0, 0};
  EXPECT_NEAR(BoxOverlapAlong(n, p1, kIdentity, h1, p3, kIdentity, h2), -0.04, 1e-15);
}

TEST(BoxOverlapAlong, ABoxTurnedAboutZShowsItsHalfDiagonalProjection) {
  // A box turned 30 degrees about z seen along x: a cos 30 + b sin 30.
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  const mjtNum R[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
  const mjtNum n[3] = {1, 0, 0};
  const mjtNum p[3] = {0, 0, 0}, h[3] = {0.03, 0.01, 0.02};
  const mjtNum point[3] = {0.02, 0, 0}, zero[3] = {0, 0, 0};
  EXPECT_NEAR(BoxOverlapAlong(n, p, R, h, point, kIdentity, zero), 0.03 * c + 0.01 * s - 0.02,
              1e-15);
}

TEST(BoxOverlapAlong, AGenerallyTurnedBoxMatchesItsProjectedCorners) {
  // Box 1 turned Rz(30 deg) Rx(40 deg), seen along an oblique axis; the independent answer
  // projects its eight corners (and box 2's) and intersects the two intervals.
  const double a = M_PI / 6, b = 2 * M_PI / 9;
  const double Rz[3][3] = {{std::cos(a), -std::sin(a), 0}, {std::sin(a), std::cos(a), 0}, {0, 0, 1}};
  const double Rx[3][3] = {{1, 0, 0}, {0, std::cos(b), -std::sin(b)}, {0, std::sin(b), std::cos(b)}};
  mjtNum R[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      R[3 * i + j] = 0;
      for (int k = 0; k < 3; ++k) R[3 * i + j] += Rz[i][k] * Rx[k][j];
    }
  const double len = std::sqrt(0.3 * 0.3 + 0.5 * 0.5 + 0.8 * 0.8);
  const mjtNum n[3] = {0.3 / len, -0.5 / len, 0.8 / len};
  const mjtNum p1[3] = {0.01, 0.02, 0.03}, h1[3] = {0.03, 0.01, 0.02};
  const mjtNum p2[3] = {0.02, 0.0, 0.05}, h2[3] = {0.005, 0.015, 0.01};
  auto interval = [&](const mjtNum* p, const mjtNum* Rm, const mjtNum* h, double* lo, double* hi) {
    *lo = 1e9, *hi = -1e9;
    for (int c = 0; c < 8; ++c) {
      double x[3];
      for (int i = 0; i < 3; ++i) {
        x[i] = p[i];
        for (int k = 0; k < 3; ++k) x[i] += Rm[3 * i + k] * ((c >> k) & 1 ? h[k] : -h[k]);
      }
      const double s = x[0] * n[0] + x[1] * n[1] + x[2] * n[2];
      *lo = std::min(*lo, s), *hi = std::max(*hi, s);
    }
  };
  double lo1, hi1, lo2, hi2;
  interval(p1, R, h1, &lo1, &hi1);
  interval(p2, kIdentity, h2, &lo2, &hi2);
  ASSERT_GT(hi1, lo2);  // partly overlapping, neither inside the other
  ASSERT_LT(lo1, lo2);
  ASSERT_LT(hi1, hi2);
  EXPECT_NEAR(BoxOverlapAlong(n, p1, R, h1, p2, kIdentity, h2), hi1 - lo2, 1e-12);
}

// Two free boxes with the sizes of the captured pair; their poses are written straight into
// mjData (as the captured xpos/xmat, to the last bit) and the collider is called on them.
class CapturedPose : public ::testing::Test {
 protected:
  void SetUp() override {
    m_ = LoadMjcfFromString(
        "<mujoco><worldbody>"
        "<body name=\"link\"><freejoint/><geom type=\"box\" size=\"0.0425 0.025 0.04\"/></body>"
        "<body name=\"case\"><freejoint/><geom type=\"box\" size=\"0.02 0.0415 0.0025\"/></body>"
        "</worldbody></mujoco>");
    d_.reset(mj_makeData(m_.get()));
    mj_kinematics(m_.get(), d_.get());
    const mjtNum pos[2][3] = {{0.34238157379538431, 0.031483544808423407, 0.30388063184825798},
                              {0.40576280742439852, 0.013657178790335156, 0.26587926108087989}};
    const mjtNum mat[2][9] = {
        {0.61621011463585307, 0.78753124920706363, -0.0089233481850298085,
         0.78757940465760523, -0.61614073190559215, 0.0094488013003657875,
         0.001943188009813693, -0.012850292183588095, -0.99991554343912237},
        {-0.99815889698890825, 0.060486783904162941, -0.0044905829039511239,
         0.060399880682074053, 0.99802145085661398, 0.017465338349163067,
         0.005538120211532124, 0.017161952190547076, -0.99983738508896158}};
    for (int g = 0; g < 2; ++g) {
      for (int k = 0; k < 3; ++k) d_->geom_xpos[3 * g + k] = pos[g][k];
      for (int k = 0; k < 9; ++k) d_->geom_xmat[9 * g + k] = mat[g][k];
    }
  }
  MjModelPtr m_;
  MjDataPtr d_;
};

TEST_F(CapturedPose, ThePhantomContactIsDroppedAndTheTouchingOneKept) {
  const long before = PhantomBoxContactsDropped();
  mjContact con[mjMAXCONPAIR];
  const int n = mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_BOX](m_.get(), d_.get(), con, 0, 1, 0);
  // MuJoCo 2.2 returned two contacts here: 0.0149 mm deep (right) and 6.59 mm (phantom).
  EXPECT_EQ(PhantomBoxContactsDropped() - before, 1);
  ASSERT_EQ(n, 1);
  EXPECT_NEAR(con[0].dist, -1.48817704e-05, 1e-10);
  const double bound = BoxOverlapAlong(con[0].frame, d_->geom_xpos, d_->geom_xmat, m_->geom_size,
                                       d_->geom_xpos + 3, d_->geom_xmat + 9, m_->geom_size + 3);
  EXPECT_LE(-con[0].dist, bound + 1e-7);
}

TEST_F(CapturedPose, BoxesMovedApartGiveNoContactAndDropNothing) {
  d_->geom_xpos[3 * 1 + 0] += 0.01;  // the case 10 mm further along the normal (about +x)
  const long before = PhantomBoxContactsDropped();
  mjContact con[mjMAXCONPAIR];
  EXPECT_EQ(mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_BOX](m_.get(), d_.get(), con, 0, 1, 0), 0);
  EXPECT_EQ(PhantomBoxContactsDropped() - before, 0);
}

// A box resting flat on a bigger one: MuJoCo's face contacts lie at the overlap bound itself
// and must all be kept, also with a margin that reports them before they touch.
TEST(BoxBoxGuard, KeepsEveryContactOfABoxRestingFlatOnAnother) {
  const MjModelPtr m = LoadMjcfFromString(
      "<mujoco><worldbody>"
      "<body><freejoint/><geom type=\"box\" size=\"0.05 0.05 0.01\"/></body>"
      "<body><freejoint/><geom type=\"box\" size=\"0.02 0.03 0.01\"/></body>"
      "</worldbody></mujoco>");
  MjDataPtr d(mj_makeData(m.get()));
  mj_kinematics(m.get(), d.get());
  for (const double gap : {-1e-5, 5e-4}) {  // 0.01 mm into it; 0.5 mm over it
    SCOPED_TRACE(gap);
    const mjtNum p1[3] = {0, 0, 0}, p2[3] = {0.004, -0.003, 0.02 + gap};
    for (int k = 0; k < 3; ++k) {
      d->geom_xpos[k] = p1[k];
      d->geom_xpos[3 + k] = p2[k];
    }
    for (int k = 0; k < 9; ++k) d->geom_xmat[k] = d->geom_xmat[9 + k] = kIdentity[k];
    const long before = PhantomBoxContactsDropped();
    mjContact con[mjMAXCONPAIR];
    const int n = mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_BOX](m.get(), d.get(), con, 0, 1, 0.001);
    EXPECT_EQ(PhantomBoxContactsDropped() - before, 0);
    ASSERT_EQ(n, 4);  // the small box's four bottom corners
    // Never deeper than the boxes overlap (MuJoCo 2.2 reports half the depth of this face
    // contact, -0.005 mm; over the face, the gap itself).
    for (int i = 0; i < n; ++i) {
      EXPECT_GE(con[i].dist, gap - 1e-9);
      EXPECT_LE(con[i].dist, std::max(gap, 0.0) + 1e-9);
    }
  }
}

}  // namespace
}  // namespace fc
