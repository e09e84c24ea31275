#include "backend/control/multi_chain.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "station/errors.h"

namespace fc {
namespace {

constexpr double kH = 0.004;  // research interface sample time [s]

// A measured number for the test report.
std::string Sci(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", x);
  return b;
}

// ---------------------------------------------------------------------------------------
// The weighted damped least-squares solve against dense textbook formulas.

Eigen::MatrixXd Random(int rows, int cols, std::mt19937* rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd A(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) A(i, j) = n(*rng);
  return A;
}

Eigen::VectorXd RandomWeights(int n, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(0.2, 5.0);
  Eigen::VectorXd w(n);
  for (int i = 0; i < n; ++i) w[i] = u(*rng);
  return w;
}

MultiVector Solve(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& w,
                  const Eigen::VectorXd& wy, double lambda, bool refine) {
  MultiVector x;
  WeightedDampedSolve(MultiMatrix(A), OutputVector(b), MultiVector(w), OutputVector(wy), lambda,
                      refine, &x);
  return x;
}

TEST(WeightedDampedSolve, RedundantIsTheWeightedPseudoinverse) {
  // (3.20): x = M^-1 A^T (A M^-1 A^T)^-1 b, the exact solution of least |x|_M.
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const int m = 6 + trial % 7, n = 14;
    const Eigen::MatrixXd A = Random(m, n, &rng);
    const Eigen::VectorXd b = Random(m, 1, &rng);
    const Eigen::VectorXd w = RandomWeights(n, &rng);
    const Eigen::MatrixXd Minv = w.cwiseInverse().asDiagonal();
    const Eigen::VectorXd x_ref = Minv * A.transpose() * (A * Minv * A.transpose()).lu().solve(b);
    const Eigen::VectorXd x = Solve(A, b, w, Eigen::VectorXd::Ones(m), 1e-12, false);
    EXPECT_LT((x - x_ref).norm(), 1e-9 * x_ref.norm()) << trial;
    EXPECT_LT((A * x - b).norm(), 1e-9 * b.norm()) << trial;
    // Minimal in M among the solutions: x + z with A z = 0 costs more.
    const Eigen::MatrixXd N = Eigen::MatrixXd::Identity(n, n) -
                              Minv * A.transpose() * (A * Minv * A.transpose()).inverse() * A;
    for (int k = 0; k < 5; ++k) {
      const Eigen::VectorXd z = N * Random(n, 1, &rng);
      ASSERT_LT((A * z).norm(), 1e-9 * z.norm());
      EXPECT_GT((x + z).dot(w.asDiagonal() * (x + z)), x.dot(w.asDiagonal() * x));
    }
    // The damped solution with one refinement step is as close as the undamped one.
    const Eigen::VectorXd x_r = Solve(A, b, w, Eigen::VectorXd::Ones(m), 1e-6, true);
    EXPECT_LT((x_r - x_ref).norm(), 1e-8 * x_ref.norm()) << trial;
  }
}

TEST(WeightedDampedSolve, OverConstrainedIsTheWeightedLeastSquaresSolution) {
  std::mt19937 rng(6);
  for (int trial = 0; trial < 20; ++trial) {
    const int m = 18, n = 8 + trial % 7;
    const Eigen::MatrixXd A = Random(m, n, &rng);
    const Eigen::VectorXd b = Random(m, 1, &rng);
    const Eigen::VectorXd w = RandomWeights(n, &rng);
    const Eigen::VectorXd wy = RandomWeights(m, &rng);
    // QR of Wy^1/2 A: min |Wy^1/2 (A x - b)| (full column rank: M plays no part).
    const Eigen::VectorXd r = wy.cwiseSqrt();
    const Eigen::VectorXd x_ref =
        (r.asDiagonal() * A).colPivHouseholderQr().solve(r.cwiseProduct(b));
    const Eigen::VectorXd x = Solve(A, b, w, wy, 1e-12, false);
    EXPECT_LT((x - x_ref).norm(), 1e-8 * x_ref.norm()) << trial;
  }
}

TEST(WeightedDampedSolve, RankDeficientIsTheDampedAndInTheLimitTheMinimumNormSolution) {
  // 18 outputs of rank 10 on 14 joints: over-constrained and redundant at once. The damped
  // solution is the least-squares solution of the stacked system [As; sqrt(lambda) I] z =
  // [bs; 0] (here by QR), and for lambda -> 0 it tends to M^-1/2 pinv(As) bs.
  std::mt19937 rng(7);
  for (int trial = 0; trial < 10; ++trial) {
    const int m = 18, n = 14;
    const Eigen::MatrixXd A = Random(m, 10, &rng) * Random(10, n, &rng);
    const Eigen::VectorXd b = Random(m, 1, &rng);
    const Eigen::VectorXd w = RandomWeights(n, &rng);
    const Eigen::VectorXd wy = RandomWeights(m, &rng);
    const Eigen::VectorXd s = w.cwiseInverse().cwiseSqrt(), r = wy.cwiseSqrt();
    const Eigen::MatrixXd As = r.asDiagonal() * A * s.asDiagonal();
    for (double lambda : {1e-2, 1e-6}) {
      Eigen::MatrixXd Aug(m + n, n);
      Aug << As, std::sqrt(lambda) * Eigen::MatrixXd::Identity(n, n);
      Eigen::VectorXd bug = Eigen::VectorXd::Zero(m + n);
      bug.head(m) = r.cwiseProduct(b);
      const Eigen::VectorXd x_ref = s.asDiagonal() * Aug.colPivHouseholderQr().solve(bug);
      const Eigen::VectorXd x = Solve(A, b, w, wy, lambda, false);
      // the normal equations lose about cond = |As|^2 / lambda digits (1e-16 1e8 at 1e-6)
      EXPECT_LT((x - x_ref).norm(), (lambda < 1e-3 ? 1e-6 : 1e-10) * x_ref.norm()) << trial;
    }
    const Eigen::VectorXd x_pinv =
        s.asDiagonal() * (As.completeOrthogonalDecomposition().pseudoInverse() * r.cwiseProduct(b));
    EXPECT_LT((Solve(A, b, w, wy, 1e-8, false) - x_pinv).norm(), 1e-4 * x_pinv.norm()) << trial;
  }
}

TEST(WeightedDampedSolve, DampedSolutionIsTheStationaryPointOfTheObjective) {
  // d/dx [|A x - b|^2_Wy + lambda |x|^2_M] = 2 A^T Wy (A x - b) + 2 lambda M x = 0.
  std::mt19937 rng(8);
  for (int m : {6, 12, 18}) {
    const int n = 14;
    const Eigen::MatrixXd A = Random(m, n, &rng);
    const Eigen::VectorXd b = Random(m, 1, &rng);
    const Eigen::VectorXd w = RandomWeights(n, &rng), wy = RandomWeights(m, &rng);
    const double lambda = 0.3;
    const Eigen::VectorXd x = Solve(A, b, w, wy, lambda, false);
    const Eigen::VectorXd g =
        A.transpose() * wy.asDiagonal() * (A * x - b) + lambda * w.asDiagonal() * x;
    EXPECT_LT(g.norm(), 1e-12 * (A.norm() * b.norm())) << m;
  }
}

// ---------------------------------------------------------------------------------------
// YuMi, both arms: the screwing skill's chains a and b.

class MultiChainYumiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    robot_ = LoadRobotModel(std::string(FC_SOURCE_DIR) + "/resources/robots/yumi/yumi.urdf");
    left_ = MakeArmChain(robot_, robot_.Arm("left"));
    right_ = MakeArmChain(robot_, robot_.Arm("right"));
    q0_.resize(left_.ndof + right_.ndof);
    const ArmModel& l = robot_.Arm("left");
    const ArmModel& r = robot_.Arm("right");
    for (int d = 0; d < left_.ndof; ++d) q0_[d] = l.home[d];
    for (int d = 0; d < right_.ndof; ++d) q0_[left_.ndof + d] = r.home[d];
    X_WEl0_ = Left(q0_);
    X_WEr0_ = Right(q0_);
  }

  Isometry3 Left(const MultiVector& q) const {
    return ArmForward(robot_, left_, ArmVector(q.head(left_.ndof)));
  }
  Isometry3 Right(const MultiVector& q) const {
    return ArmForward(robot_, right_, ArmVector(q.tail(right_.ndof)));
  }

  MultiChainItasc Make() const {
    return MultiChainItasc(
        {{&robot_, &left_, Isometry3::Identity()}, {&robot_, &right_, Isometry3::Identity()}});
  }
  // chain a: the left flange held in the world (F1 = its start pose)
  ChainSpec ChainA() const {
    ChainSpec a;
    a.X_WO1 = X_WEl0_;
    a.tip_arm = 0;
    return a;
  }
  // chain b: the right flange relative to the left one, F1 on the left flange where the
  // right flange starts
  ChainSpec ChainB() const {
    ChainSpec b;
    b.base_arm = 0;
    b.X_O1F1 = X_WEl0_.inverse() * X_WEr0_;
    b.tip_arm = 1;
    return b;
  }
  // chain c: the right flange in the world (F1 = its start pose)
  ChainSpec ChainC() const {
    ChainSpec c;
    c.X_WO1 = X_WEr0_;
    c.tip_arm = 1;
    return c;
  }

  static void IdealTick(MultiChainItasc* c) {
    const MultiVector q = c->q_ref();
    const MultiVector qd = c->qd_ref();
    c->Tick(q, qd, kH);
  }

  RobotModel robot_;
  ArmChain left_, right_;
  MultiVector q0_;
  Isometry3 X_WEl0_, X_WEr0_;
};

ConstraintSpec6 Velocity(double yd_ref) {
  ConstraintSpec6 s;
  s.type = ConstraintType::kVelocity;
  s.yd_ref = yd_ref;
  return s;
}

TEST_F(MultiChainYumiTest, OutputsAreTheSelectedFeatureCoordinates) {
  MultiChainItasc c = Make();
  ChainSpec a = ChainA();
  a.outputs = {true, false, true, false, false, true};
  EXPECT_EQ(c.AddChain(a), 0);
  EXPECT_EQ(c.AddChain(ChainB()), 1);
  EXPECT_EQ(c.num_outputs(), 9);
  EXPECT_EQ(c.ndof(), 14);
  EXPECT_EQ(c.joint_offset(1), 7);
  EXPECT_EQ(c.output_index(0, 0), 0);
  EXPECT_EQ(c.output_index(0, 1), -1);
  EXPECT_EQ(c.output_index(0, 5), 2);
  EXPECT_EQ(c.output_index(1, 0), 3);
  EXPECT_EQ(c.output_index(1, 5), 8);
  ChainSpec bad = ChainB();
  bad.base_arm = 1;  // o1 and o2 on the same flange
  EXPECT_THROW(c.AddChain(bad), InternalError);
  c.Reset(q0_, q0_);
  EXPECT_LT(c.y().norm(), 1e-12);  // both chains start at chi_f = 0
  EXPECT_LT(c.loop_closure_error(1), 1e-12);
}

// Travel of one velocity-controlled output over n samples from rest, from the scalar output
// dynamics alone: at the velocity level the a_max-limited ramp (3.28); at the acceleration
// level (3.29) with K_v = 40/s integrated by Tustin (3.19), the ideal robot measuring the
// previous sample's reference.
double ScalarOutputTravel(ControlLevel level, double v, int n) {
  const ConstraintSpec6 d;
  double p = 0.0, c = 0.0, a_prev = 0.0;
  for (int k = 0; k < n; ++k) {
    if (level == ControlLevel::kVelocity) {
      c = std::min(c + d.a_max * kH, v);
      p += c * kH;
    } else {
      const double a = std::clamp(d.K_v * (v - c), -d.a_max, d.a_max);
      const double c_next = c + 0.5 * kH * (a + a_prev);
      p += 0.5 * kH * (c_next + c);
      c = c_next;
      a_prev = a;
    }
  }
  return p;
}

struct DualArmResult {
  double left_moved = 0.0;              // largest motion of the left flange's origin [m]
  double left_turned = 0.0;             // largest rotation of the left flange [rad]
  Vector3 rel_moved = Vector3::Zero();  // motion of the right flange relative to the left,
                                        // in the right flange's start frame [m]
  double rel_turned = 0.0;              // largest relative rotation [rad]
  double max_speed_err = 0.0;           // relative speed along z after the ramp [m/s]
};

class MultiChainDualArmTest : public MultiChainYumiTest,
                              public ::testing::WithParamInterface<ControlLevel> {
 protected:
  // Chains a (and optionally c) hold, chain b moves the right flange along its start z at
  // 20 mm/s relative to the left flange, for 1 s with an ideal robot.
  DualArmResult Run(bool with_chain_c, const MultiVector* w = nullptr) {
    MultiChainItasc c = Make();
    const bool hold_left = w == nullptr;
    if (hold_left) c.AddChain(ChainA());
    const int b = c.AddChain(ChainB());
    if (with_chain_c) c.AddChain(ChainC());
    c.SetLevel(GetParam());
    if (w != nullptr) c.SetJointWeights(*w);
    c.Reset(q0_, q0_);
    const double v = 0.02;
    c.SetConstraint(c.output_index(b, 2), Velocity(v));
    if (with_chain_c) c.SetConstraint(c.output_index(2, 2), Velocity(v));
    const Isometry3 X_ElEr0 = X_WEl0_.inverse() * X_WEr0_;
    DualArmResult r;
    double z_prev = 0.0;
    for (int k = 0; k < 250; ++k) {
      IdealTick(&c);
      const Isometry3 X_WEl = Left(c.q_ref());
      const Isometry3 X_ElEr = X_WEl.inverse() * Right(c.q_ref());
      r.left_moved = std::max(r.left_moved, (X_WEl.translation() - X_WEl0_.translation()).norm());
      r.left_turned = std::max(
          r.left_turned, Eigen::AngleAxisd(X_WEl0_.linear().transpose() * X_WEl.linear()).angle());
      r.rel_moved = X_ElEr0.inverse() * X_ElEr.translation();
      r.rel_turned = std::max(
          r.rel_turned, Eigen::AngleAxisd(X_ElEr0.linear().transpose() * X_ElEr.linear()).angle());
      if (k > 125)
        r.max_speed_err = std::max(r.max_speed_err, std::abs((r.rel_moved.z() - z_prev) / kH - v));
      z_prev = r.rel_moved.z();
    }
    return r;
  }
};

TEST_P(MultiChainDualArmTest, LeftHeldRightMovesRelativeToIt) {
  const DualArmResult r = Run(false);
  // Checked with the forward kinematics, independent of the controller. The relative motion
  // along z is the velocity controller's own travel (ScalarOutputTravel: 19.84 mm at the
  // velocity level, 19.54 mm at the acceleration level); the rest is the joint-space
  // integration's chord error. Measured (velocity / acceleration level): left flange
  // 2.3e-7 / 4.7e-12 m and 9.0e-8 / 1.3e-12 rad; relative motion off the z axis 1.1e-6 /
  // 4.1e-9 m, relative rotation 3.7e-6 / 1.1e-6 rad.
  EXPECT_LT(r.left_moved, 0.1e-3);
  EXPECT_LT(r.left_moved, 1e-6);
  EXPECT_LT(r.left_turned, 1e-6);
  EXPECT_NEAR(r.rel_moved.z(), ScalarOutputTravel(GetParam(), 0.02, 250), 3e-6);
  EXPECT_LT(r.rel_moved.head<2>().norm(), 5e-6);
  EXPECT_LT(r.rel_turned, 1e-5);
  EXPECT_LT(r.max_speed_err, 5e-6);
  RecordProperty("left_flange_moved_m", Sci(r.left_moved));
  RecordProperty("left_flange_turned_rad", Sci(r.left_turned));
  RecordProperty("relative_z_m", Sci(r.rel_moved.z()));
  RecordProperty("relative_z_expected_m", Sci(ScalarOutputTravel(GetParam(), 0.02, 250)));
  RecordProperty("relative_off_axis_m", Sci(r.rel_moved.head<2>().norm()));
  RecordProperty("relative_turned_rad", Sci(r.rel_turned));
}

TEST_P(MultiChainDualArmTest, ConsistentOverConstrainedChainsGiveTheSameMotion) {
  // Chain c asks the right flange for the motion in the world that a and b imply: 18
  // outputs on 14 joints (rank 12), solved by damped least squares.
  const DualArmResult r12 = Run(false);
  const DualArmResult r18 = Run(true);
  // (measured: the two differ by 6.3e-7 m at the velocity level, the least-squares compromise
  // between the three chains' chord errors, and by 3.5e-12 m at the acceleration level)
  EXPECT_LT(r18.left_moved, 1e-6);
  EXPECT_LT(r18.left_turned, 1e-6);
  EXPECT_LT((r18.rel_moved - r12.rel_moved).norm(), 5e-6);
  EXPECT_LT(r18.rel_turned, 1e-5);
  EXPECT_LT(r18.max_speed_err, 5e-6);
  RecordProperty("difference_18_12_m", Sci((r18.rel_moved - r12.rel_moved).norm()));
  RecordProperty("left_moved_18_m", Sci(r18.left_moved));
}

TEST_P(MultiChainDualArmTest, JointWeightingChoosesWhichArmMoves) {
  // Chain b alone leaves 8 redundant joints: with equal weights both arms share the relative
  // motion; with the left arm's joints 1000 times heavier in M, the right arm does it.
  MultiVector w_equal = MultiVector::Ones(14);
  MultiVector w_left_heavy = w_equal;
  w_left_heavy.head(7).setConstant(1000.0);
  const DualArmResult equal = Run(false, &w_equal);
  const DualArmResult heavy = Run(false, &w_left_heavy);
  for (const DualArmResult* r : {&equal, &heavy}) {
    EXPECT_NEAR(r->rel_moved.z(), ScalarOutputTravel(GetParam(), 0.02, 250), 5e-6);
    EXPECT_LT(r->rel_moved.head<2>().norm(), 5e-6);
  }
  // measured: the left flange moves 7.0 mm with equal weights, 0.27 mm with the heavy left
  // arm (the right arm alone is poorly conditioned for part of the relative twist at home)
  EXPECT_GT(equal.left_moved, 5e-3);
  EXPECT_LT(heavy.left_moved, 0.05 * equal.left_moved);
  RecordProperty("left_moved_equal_m", Sci(equal.left_moved));
  RecordProperty("left_moved_heavy_m", Sci(heavy.left_moved));
}

INSTANTIATE_TEST_SUITE_P(Levels, MultiChainDualArmTest,
                         ::testing::Values(ControlLevel::kVelocity, ControlLevel::kAcceleration));

TEST_F(MultiChainYumiTest, LeftFollowsAConveyorWhileTheRelativePoseIsHeld) {
  // Chain a's o1 moves at 50 mm/s along the world's y (chi_k fed forward); chain b holds the
  // relative pose: both flanges travel with the conveyor.
  MultiChainItasc c = Make();
  c.AddChain(ChainA());
  c.AddChain(ChainB());
  c.Reset(q0_, q0_);
  const Vector3 v(0.0, 0.05, 0.0);
  const Isometry3 X_ElEr0 = X_WEl0_.inverse() * X_WEr0_;
  double max_err = 0.0, max_rel = 0.0;
  for (int k = 0; k < 250; ++k) {
    Isometry3 X_WO1 = X_WEl0_;
    X_WO1.translation() += v * (k * kH);
    Vector6 V = Vector6::Zero();
    V.head<3>() = v;
    c.SetObjectMotion(0, X_WO1, V);
    IdealTick(&c);
    const Isometry3 X_WEl = Left(c.q_ref());
    max_err = std::max(max_err,
                       (X_WEl.translation() - (X_WEl0_.translation() + v * ((k + 1) * kH))).norm());
    const Isometry3 X_ElEr = X_WEl.inverse() * Right(c.q_ref());
    max_rel = std::max(max_rel, (X_ElEr.translation() - X_ElEr0.translation()).norm());
  }
  // measured 3.5e-6 m and 3.0e-6 m (the chord error of the joint integration at 50 mm/s)
  EXPECT_LT(max_err, 1e-5);
  EXPECT_LT(max_rel, 1e-5);
  RecordProperty("left_tracking_m", Sci(max_err));
  RecordProperty("relative_m", Sci(max_rel));
  EXPECT_NEAR((Left(c.q_ref()).translation() - X_WEl0_.translation()).y(), 0.05, 1e-5);
}

TEST_F(MultiChainYumiTest, ForcesAlongTheOutputsOfTheRelativeChain) {
  // A force along F1's z acting at the right flange (F2), seen by a sensor at the flange:
  // F_y of chain b's z output is that force; a 0.1 m lever at the sensor adds no moment
  // at F2 when the force acts at F2.
  MultiChainItasc c = Make();
  ChainSpec b = ChainB();
  b.outputs = {false, false, true, true, true, true};  // an under-specified chain
  c.AddChain(b);
  c.Reset(q0_, q0_);
  const Vector3 f_W = X_WEr0_.linear() * Vector3(0.0, 0.0, 4.0);  // F1 z = right start z
  Isometry3 X_WS = X_WEr0_;
  X_WS.translation() += X_WEr0_.linear() * Vector3(0.0, 0.0, -0.1);
  const Vector3 p_SF2 = X_WEr0_.translation() - X_WS.translation();
  Vector6 F_S_S;
  F_S_S << X_WS.linear().transpose() * f_W, X_WS.linear().transpose() * p_SF2.cross(f_W);
  c.SetWrench(0, F_S_S, X_WS);
  c.Tick(q0_, MultiVector::Zero(14), kH);
  ASSERT_EQ(c.num_outputs(), 4);
  EXPECT_NEAR(c.F_y()[0], 4.0, 1e-12);
  EXPECT_LT(c.F_y().tail(3).norm(), 1e-12);
}

}  // namespace
}  // namespace fc
