// The Kalman sample (Predict + Update) and the motor-torque wrench estimate allocate nothing. malloc is wrapped for this test
// executable (glibc: __libc_malloc is the real allocator), as in the iTaSC allocation test.

#include <gtest/gtest.h>

#include "backend/estimation/grasp_offset_kalman.h"
#include "backend/estimation/motor_torque_wrench.h"
#include "backend/estimation/search_learning.h"

#include "tests/support/malloc_counter.h"

using fc::test::g_allocations;
using fc::test::g_counting;

namespace fc {
namespace {

TEST(EstimationAllocationTest, KalmanSampleAndSearchScheduleDoNotAllocate) {
  GraspOffsetKalman kf;
  SearchLearning learning;
  for (int i = 0; i < 6; ++i) learning.Record("skill/search", 0.05 + 1e-4 * i);
  const SearchSchedule schedule = learning.Schedule("skill/search", 0.01);

  // The wrapper itself must see allocations, or the test could not fail.
  ASSERT_TRUE(fc::test::WrapperSeesAllocations());

  g_allocations = 0;
  g_counting = true;
  double v = 0.0;
  for (int i = 0; i < 1000; ++i) {
    const double psi_dot = 0.3;
    kf.Predict();
    kf.Update(psi_dot, GraspOffsetKalman::O2Velocity(psi_dot, Eigen::Vector2d(0.02, -0.01)));
    v += schedule.SearchSpeedAt(1e-4 * i);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_TRUE(kf.converged());
  EXPECT_GT(v, 0.0);
}

TEST(EstimationAllocationTest, MotorTorqueWrenchUpdateDoesNotAllocate) {
  const RobotModel robot =
      LoadRobotModel(std::string(FC_SOURCE_DIR) + "/resources/robots/yumi/yumi.urdf");
  MotorTorqueWrench est(robot, 0, Isometry3::Identity(), Vector3(0, 0, -9.81));
  const int n = est.ndof();
  ArmVector q = ArmVector::Constant(n, 0.3), tau = ArmVector::Constant(n, 0.5);
  est.Update(q, tau);
  est.Tare();
  ASSERT_TRUE(fc::test::WrapperSeesAllocations());
  g_allocations = 0;
  g_counting = true;
  double f = 0.0;
  for (int i = 0; i < 1000; ++i) {
    q[0] = 0.3 + 1e-4 * i;
    tau[1] = 0.5 + 1e-3 * i;
    est.Update(q, tau);
    f += est.F_T_T()[2];
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_NE(f, 0.0);
}

}  // namespace
}  // namespace fc
