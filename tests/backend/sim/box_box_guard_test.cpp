// Tests of the guard around MuJoCo 2.2's box-box collider (backend/sim/box_box_guard.h): the
// overlap bound against hand-computed projections, and the guard on a pose captured from the
// estop cell (seed 10 with learned searches) where the 2.2 collider returned a contact 6.6 mm
// deep between a robot link and the yellow case's floor touching at 0.015 mm.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <Eigen/Geometry>

#include "backend/sim/box_box_guard.h"
#include "backend/sim/mujoco_model.h"
#include "station/transforms.h"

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
  const Matrix3 R1 = (Eigen::AngleAxisd(M_PI / 6, Vector3::UnitZ()) *
                      Eigen::AngleAxisd(2 * M_PI / 9, Vector3::UnitX()))
                         .toRotationMatrix();
  const Vector3 n = Vector3(0.3, -0.5, 0.8).normalized();
  const Vector3 p1(0.01, 0.02, 0.03), h1(0.03, 0.01, 0.02);
  const Vector3 p2(0.02, 0.0, 0.05), h2(0.005, 0.015, 0.01);
  auto interval = [&](const Vector3& p, const Matrix3& R, const Vector3& h) {
    double lo = 1e9, hi = -1e9;
    for (int c = 0; c < 8; ++c) {
      const Vector3 corner((c & 1 ? 1 : -1) * h.x(), (c & 2 ? 1 : -1) * h.y(), (c & 4 ? 1 : -1) * h.z());
      const double s = n.dot(p + R * corner);
      lo = std::min(lo, s), hi = std::max(hi, s);
    }
    return std::make_pair(lo, hi);
  };
  const auto [lo1, hi1] = interval(p1, R1, h1);
  const auto [lo2, hi2] = interval(p2, Matrix3::Identity(), h2);
  ASSERT_GT(hi1, lo2);  // partly overlapping, neither inside the other
  ASSERT_LT(lo1, lo2);
  ASSERT_LT(hi1, hi2);
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R1_rows = R1;  // MuJoCo's xmat layout
  EXPECT_NEAR(BoxOverlapAlong(n.data(), p1.data(), R1_rows.data(), h1.data(), p2.data(),
                              kIdentity, h2.data()),
              hi1 - lo2, 1e-12);
}

// Two free boxes of the given half sizes, geoms 0 and 1; a test writes their poses straight
// into mjData (xpos, row-major xmat) and calls the collider on them.
struct TwoBoxes {
  TwoBoxes(const char* size0, const char* size1)
      : m(LoadMjcfFromString(std::string("<mujoco><worldbody>") +
                             "<body><freejoint/><geom type=\"box\" size=\"" + size0 + "\"/></body>" +
                             "<body><freejoint/><geom type=\"box\" size=\"" + size1 + "\"/></body>" +
                             "</worldbody></mujoco>")),
        d(mj_makeData(m.get())) {
    mj_kinematics(m.get(), d.get());
  }
  void SetPose(int g, const mjtNum p[3], const mjtNum R[9]) {
    for (int k = 0; k < 3; ++k) d->geom_xpos[3 * g + k] = p[k];
    for (int k = 0; k < 9; ++k) d->geom_xmat[9 * g + k] = R[k];
  }
  // The (guarded) box-box collider on the pair; *dropped: the phantoms it dropped.
  int Collide(mjContact* con, double margin, long* dropped) {
    const long before = PhantomBoxContactsDropped();
    const int n = mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_BOX](m.get(), d.get(), con, 0, 1, margin);
    *dropped = PhantomBoxContactsDropped() - before;
    return n;
  }
  MjModelPtr m;
  MjDataPtr d;
};

// The captured pair: a robot link's box and the case's floor, as xpos/xmat to the last bit.
class CapturedPose : public ::testing::Test {
 protected:
  void SetUp() override {
    const mjtNum pos[2][3] = {{0.34238157379538431, 0.031483544808423407, 0.30388063184825798},
                              {0.40576280742439852, 0.013657178790335156, 0.26587926108087989}};
    const mjtNum mat[2][9] = {
        {0.61621011463585307, 0.78753124920706363, -0.0089233481850298085,
         0.78757940465760523, -0.61614073190559215, 0.0094488013003657875,
         0.001943188009813693, -0.012850292183588095, -0.99991554343912237},
        {-0.99815889698890825, 0.060486783904162941, -0.0044905829039511239,
         0.060399880682074053, 0.99802145085661398, 0.017465338349163067,
         0.005538120211532124, 0.017161952190547076, -0.99983738508896158}};
    for (int g = 0; g < 2; ++g) boxes_.SetPose(g, pos[g], mat[g]);
  }
  TwoBoxes boxes_{"0.0425 0.025 0.04", "0.02 0.0415 0.0025"};
};

TEST_F(CapturedPose, ThePhantomContactIsDroppedAndTheTouchingOneKept) {
  mjContact con[mjMAXCONPAIR];
  long dropped = 0;
  const int n = boxes_.Collide(con, 0, &dropped);
  // MuJoCo 2.2 returned two contacts here: 0.0149 mm deep (right) and 6.59 mm (phantom).
  EXPECT_EQ(dropped, 1);
  ASSERT_EQ(n, 1);
  EXPECT_NEAR(con[0].dist, -1.48817704e-05, 1e-10);
  const mjData* d = boxes_.d.get();
  const mjtNum* size = boxes_.m->geom_size;
  const double bound = BoxOverlapAlong(con[0].frame, d->geom_xpos, d->geom_xmat, size,
                                       d->geom_xpos + 3, d->geom_xmat + 9, size + 3);
  EXPECT_LE(-con[0].dist, bound + 1e-7);
}

TEST_F(CapturedPose, BoxesMovedApartGiveNoContactAndDropNothing) {
  boxes_.d->geom_xpos[3 * 1 + 0] += 0.01;  // the case 10 mm further along the normal (about +x)
  mjContact con[mjMAXCONPAIR];
  long dropped = 0;
  EXPECT_EQ(boxes_.Collide(con, 0, &dropped), 0);
  EXPECT_EQ(dropped, 0);
}

// A box resting flat on a bigger one: MuJoCo's face contacts lie at the overlap bound itself
// and must all be kept, also with a margin that reports them before they touch.
TEST(BoxBoxGuard, KeepsEveryContactOfABoxRestingFlatOnAnother) {
  TwoBoxes boxes("0.05 0.05 0.01", "0.02 0.03 0.01");
  for (const double gap : {-1e-5, 5e-4}) {  // 0.01 mm into it; 0.5 mm over it
    SCOPED_TRACE(gap);
    const mjtNum p0[3] = {0, 0, 0}, p1[3] = {0.004, -0.003, 0.02 + gap};
    boxes.SetPose(0, p0, kIdentity);
    boxes.SetPose(1, p1, kIdentity);
    mjContact con[mjMAXCONPAIR];
    long dropped = 0;
    const int n = boxes.Collide(con, 0.001, &dropped);
    EXPECT_EQ(dropped, 0);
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
