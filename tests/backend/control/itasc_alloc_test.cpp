// The iTaSC tick allocates nothing (DESIGN.md: allocation-free tick). malloc is wrapped for
// this test executable (glibc: __libc_malloc is the real allocator); operator new and Eigen's
// heap storage both go through it.

#include <gtest/gtest.h>

#include "backend/control/itasc.h"
#include "backend/control/multi_chain.h"
#include "station/robot_model.h"

#include "tests/support/malloc_counter.h"

using fc::test::g_allocations;
using fc::test::g_counting;

namespace fc {
namespace {

TEST(ItascAllocationTest, TickDoesNotAllocate) {
  const RobotModel robot = LoadRobotModel(std::string(FC_SOURCE_DIR) + "/resources/robots/yumi/yumi.urdf");
  const ArmModel& arm = robot.Arm("left");
  const ArmChain chain = MakeArmChain(robot, arm);
  ItascController ctrl(&robot, &chain, Isometry3::Identity());
  KinematicChain kc;
  kc.X_WO1.translation() = Vector3(0.42, 0.01, 0.038);
  kc.X_EF2.translation() = Vector3(0, 0, 0.1132);
  ctrl.SetChain(kc);
  ArmVector q = Eigen::Map<const Eigen::VectorXd>(arm.home.data(), arm.home.size());
  ctrl.Reset(q, q);
  ConstraintSpec6 v;
  v.type = ConstraintType::kVelocity;
  v.yd_ref = -0.03;
  ctrl.SetConstraint(2, v);
  ConstraintSpec6 f;
  f.type = ConstraintType::kForce;
  f.F_ref = 3.0;
  ctrl.SetConstraint(1, f);
  Vector6 F = Vector6::Zero();
  F[1] = 1.0;
  const ArmVector qd = ArmVector::Zero(q.size());

  // The wrapper itself must see allocations, or the test could not fail.
  ASSERT_TRUE(fc::test::WrapperSeesAllocations());

  g_allocations = 0;
  g_counting = true;
  for (int i = 0; i < 100; ++i) {
    ctrl.Tick(q, qd, F, Isometry3::Identity(), 0.004);
    q = ctrl.q_ref();
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
}

// Every per-sample call of the new features at both levels: the acceleration level with its
// finite differences and Tustin integration, position (reference generator and LQ), velocity
// and force constraints, the orientation target, chi_k and chi_u.
TEST(ItascAllocationTest, AccelerationLevelAndFeedForwardTicksDoNotAllocate) {
  const RobotModel robot =
      LoadRobotModel(std::string(FC_SOURCE_DIR) + "/resources/robots/yumi/yumi.urdf");
  const ArmModel& arm = robot.Arm("left");
  const ArmChain chain = MakeArmChain(robot, arm);
  for (ControlLevel level : {ControlLevel::kVelocity, ControlLevel::kAcceleration}) {
    ItascController ctrl(&robot, &chain, Isometry3::Identity());
    KinematicChain kc;
    kc.X_WO1.translation() = Vector3(0.42, 0.01, 0.038);
    kc.X_EF2.translation() = Vector3(0, 0, 0.1132);
    ctrl.SetChain(kc);
    ctrl.SetLevel(level);
    ArmVector q = Eigen::Map<const Eigen::VectorXd>(arm.home.data(), arm.home.size());
    ctrl.Reset(q, q);
    ConstraintSpec6 p;
    p.type = ConstraintType::kPosition;
    p.y_ref = ctrl.y()[0] + 0.01;
    ConstraintSpec6 v;
    v.type = ConstraintType::kVelocity;
    v.yd_ref = -0.03;
    ConstraintSpec6 f;
    f.type = ConstraintType::kForce;
    f.F_ref = 3.0;
    OrientationConstraint o;
    o.q_F1F2 = Quaternion(Eigen::AngleAxisd(0.1, Vector3::UnitX()) *
                          Eigen::AngleAxisd(ctrl.y()[5], Vector3::UnitZ()));
    Vector6 F = Vector6::Zero();
    F[1] = 1.0;
    UncertaintyEstimate u;
    Vector6 V = Vector6::Zero();
    V[0] = 0.05;

    g_allocations = 0;
    g_counting = true;
    ctrl.SetConstraint(0, p);
    ctrl.SetConstraint(1, f);
    ctrl.SetConstraint(2, v);
    ctrl.SetOrientationTarget(o);
    for (int i = 0; i < 100; ++i) {
      Isometry3 X_WO1 = kc.X_WO1;
      X_WO1.translation().x() += 0.05 * i * 0.004;
      ctrl.SetObjectMotion(X_WO1, V, Vector6::Zero());
      u.chi_u[7] = 1e-5 * i;
      u.chi_u_dot[7] = 2.5e-3;
      ctrl.SetUncertainty(u);
      if (i == 50) ctrl.SetConstraint(4, p);  // ends the orientation target
      ctrl.Tick(q, ctrl.qd_ref(), F, Isometry3::Identity(), 0.004);
      q = ctrl.q_ref();
    }
    ctrl.SetLevel(level == ControlLevel::kVelocity ? ControlLevel::kAcceleration
                                                   : ControlLevel::kVelocity);
    for (int i = 0; i < 10; ++i) {
      ctrl.Tick(q, ctrl.qd_ref(), F, Isometry3::Identity(), 0.004);
      q = ctrl.q_ref();
    }
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << "level " << static_cast<int>(level);
    EXPECT_TRUE(ctrl.q_ref().allFinite());
  }
}

TEST(ItascAllocationTest, MultiChainTickDoesNotAllocate) {
  const RobotModel robot =
      LoadRobotModel(std::string(FC_SOURCE_DIR) + "/resources/robots/yumi/yumi.urdf");
  const ArmChain left = MakeArmChain(robot, robot.Arm("left"));
  const ArmChain right = MakeArmChain(robot, robot.Arm("right"));
  MultiVector q(14);
  for (int d = 0; d < 7; ++d) {
    q[d] = robot.Arm("left").home[d];
    q[7 + d] = robot.Arm("right").home[d];
  }
  for (ControlLevel level : {ControlLevel::kVelocity, ControlLevel::kAcceleration}) {
    MultiChainItasc ctrl(
        {{&robot, &left, Isometry3::Identity()}, {&robot, &right, Isometry3::Identity()}});
    ChainSpec a;
    a.X_WO1 = ArmForward(robot, left, ArmVector(q.head(7)));
    a.tip_arm = 0;
    ChainSpec b;
    b.base_arm = 0;
    b.tip_arm = 1;
    ChainSpec c;  // a third, over-constraining chain
    c.X_WO1 = ArmForward(robot, right, ArmVector(q.tail(7)));
    c.tip_arm = 1;
    ctrl.AddChain(a);
    ctrl.AddChain(b);
    ctrl.AddChain(c);
    ctrl.SetLevel(level);
    ctrl.Reset(q, q);
    ConstraintSpec6 v;
    v.type = ConstraintType::kVelocity;
    v.yd_ref = 0.02;
    ConstraintSpec6 f;
    f.type = ConstraintType::kForce;
    Vector6 F = Vector6::Zero();
    F[2] = 2.0;
    Vector6 V = Vector6::Zero();
    V[1] = 0.05;

    g_allocations = 0;
    g_counting = true;
    ctrl.SetConstraint(ctrl.output_index(1, 2), v);
    ctrl.SetConstraint(ctrl.output_index(1, 0), f);
    for (int i = 0; i < 100; ++i) {
      ctrl.SetObjectMotion(0, a.X_WO1, V);
      ctrl.SetWrench(1, F, Isometry3::Identity());
      ctrl.Tick(q, ctrl.qd_ref(), 0.004);
      q = ctrl.q_ref();
    }
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << "level " << static_cast<int>(level);
    EXPECT_TRUE(ctrl.q_ref().allFinite());
  }
}
}  // namespace
}  // namespace fc
