// State machines generated from the thesis listing (thesis 6.4) and their transition
// monitor: threshold sign, debounce, arming delay, timeout and the safety force limit.

#include <gtest/gtest.h>

#include "backend/skills/state_machine.h"

namespace fc {
namespace {

StateMachine ThesisMachine() {
  return GenerateStateMachine(LoadSkillSpec(std::string(FC_TEST_DATA_DIR) + "/skills/thesis_box_in_fixture.xml"));
}

TEST(StateMachineTest, OneGuardedMotionPerAction) {
  const StateMachine sm = ThesisMachine();
  ASSERT_EQ(sm.states.size(), 3u);
  EXPECT_EQ(sm.states[0].name, "z-search");
  EXPECT_EQ(sm.states[0].search_output, 2);
  EXPECT_DOUBLE_EQ(sm.states[0].search_velocity, -0.030);
  EXPECT_EQ(sm.states[1].search_output, 1);
  EXPECT_EQ(sm.states[2].search_output, 0);
  EXPECT_DOUBLE_EQ(sm.states[2].threshold, -6.0);
  ASSERT_EQ(sm.states[2].force_constraints.size(), 2u);  // in output order: y, z
  EXPECT_EQ(sm.states[2].force_constraints[0].output, 1);
  EXPECT_DOUBLE_EQ(sm.states[2].force_constraints[0].F_ref, 3.0);
  EXPECT_DOUBLE_EQ(sm.states[2].force_constraints[0].M, 20.0);   // 0.02 N s^2/mm
  EXPECT_DOUBLE_EQ(sm.states[2].force_constraints[0].D, 600.0);  // 0.6 N s/mm
  // transitions: each threshold leads to the next state, the last one ends the skill
  EXPECT_EQ(sm.states[0].transitions.at(0).target, "y-search");
  EXPECT_EQ(sm.states[2].transitions.at(0).target, "done");
  EXPECT_NEAR(sm.states[0].X_RF1.translation().x(), 0.490, 1e-12);
  EXPECT_NEAR(sm.states[0].X_ET.translation().z(), 0.087, 1e-12);
}

TEST(StateMachineTest, ConstraintSetsVelocityForcePosition) {
  const StateMachine sm = ThesisMachine();
  // y-search: velocity on y, force on z, position hold on x and the rotations.
  EXPECT_EQ(sm.Constraint(1, 1, 0.0).type, ConstraintType::kVelocity);
  EXPECT_DOUBLE_EQ(sm.Constraint(1, 1, 0.0).yd_ref, -0.040);
  const ConstraintSpec6 z = sm.Constraint(1, 2, 0.0);
  EXPECT_EQ(z.type, ConstraintType::kForce);
  EXPECT_DOUBLE_EQ(z.F_ref, 3.0);
  EXPECT_DOUBLE_EQ(z.M, 10.0);
  EXPECT_DOUBLE_EQ(z.D, 200.0);
  for (int i : {0, 3, 4, 5}) {
    const ConstraintSpec6 p = sm.Constraint(1, i, 0.25 * i);
    EXPECT_EQ(p.type, ConstraintType::kPosition) << i;
    EXPECT_DOUBLE_EQ(p.y_ref, 0.25 * i);
  }
}

TransitionCheck Feed(StateMonitor* m, const StateMachine& sm, int state, double t, int output,
                     double F, double f_norm = 1.0) {
  double F_y[6] = {0, 0, 0, 0, 0, 0};
  F_y[output] = F;
  return m->Check(sm, state, t, F_y, f_norm);
}

TEST(StateMachineTest, PositiveThresholdFiresAtOrAboveAfterDebounce) {
  const StateMachine sm = ThesisMachine();
  StateMonitor m;
  m.Enter(0.0);
  EXPECT_EQ(Feed(&m, sm, 0, 0.1, 2, 2.9).result, TransitionCheck::Result::kStay);
  EXPECT_EQ(Feed(&m, sm, 0, 0.104, 2, 3.1).result, TransitionCheck::Result::kStay);  // 1 sample
  const TransitionCheck c = Feed(&m, sm, 0, 0.108, 2, 3.2);
  EXPECT_EQ(c.result, TransitionCheck::Result::kNext);
  EXPECT_DOUBLE_EQ(c.signal, 3.2);
  EXPECT_EQ(c.next_state, 1);
  EXPECT_NE(c.reason.find("F_z >= 3.00 N"), std::string::npos) << c.reason;
  EXPECT_NE(c.reason.find("value 3.20 N"), std::string::npos) << c.reason;
}

TEST(StateMachineTest, NegativeThresholdFiresOnlyBelow) {
  const StateMachine sm = ThesisMachine();
  StateMonitor m;
  m.Enter(0.0);
  // +10 N along x is far from the -6 N threshold: the sign matters.
  for (int k = 0; k < 5; ++k)
    EXPECT_EQ(Feed(&m, sm, 2, 0.1 + 0.004 * k, 0, 10.0).result, TransitionCheck::Result::kStay);
  Feed(&m, sm, 2, 0.2, 0, -6.5);
  // the last state's threshold ends the skill
  EXPECT_EQ(Feed(&m, sm, 2, 0.204, 0, -6.5).result, TransitionCheck::Result::kDone);
}

TEST(StateMachineTest, ThresholdIsArmedOnlyAfterTheArmingDelay) {
  const StateMachine sm = ThesisMachine();
  StateMonitor m;
  m.Enter(1.0);
  for (double t = 1.004; t < 1.0 + sm.arm_delay_s - 1e-9; t += 0.004)
    EXPECT_EQ(Feed(&m, sm, 0, t, 2, 50.0, 5.0).result, TransitionCheck::Result::kStay) << t;
  Feed(&m, sm, 0, 1.0 + sm.arm_delay_s, 2, 5.0, 5.0);
  EXPECT_EQ(Feed(&m, sm, 0, 1.0 + sm.arm_delay_s + 0.004, 2, 5.0, 5.0).result,
            TransitionCheck::Result::kNext);
}

TEST(StateMachineTest, TimeoutFailsWithTheReason) {
  const StateMachine sm = ThesisMachine();
  StateMonitor m;
  m.Enter(2.0);
  EXPECT_EQ(Feed(&m, sm, 1, 2.0 + sm.states[1].timeout_s - 0.01, 1, 0.5).result,
            TransitionCheck::Result::kStay);
  const TransitionCheck c = Feed(&m, sm, 1, 2.0 + sm.states[1].timeout_s + 0.01, 1, 0.5);
  EXPECT_EQ(c.result, TransitionCheck::Result::kTimeout);
  EXPECT_NE(c.reason.find("timeout: state y-search"), std::string::npos) << c.reason;
}

TEST(StateMachineTest, SafetyForceLimitWinsOverEverything) {
  const StateMachine sm = ThesisMachine();
  StateMonitor m;
  m.Enter(0.0);
  const TransitionCheck c = Feed(&m, sm, 0, 0.001, 2, 3.5, sm.force_limit + 1.0);
  EXPECT_EQ(c.result, TransitionCheck::Result::kForceLimit);
  EXPECT_NE(c.reason.find("safety force limit"), std::string::npos);
}

}  // namespace
}  // namespace fc
