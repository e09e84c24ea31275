// forcecell's <skill> state-machine format: parsing with units, every kind of condition,
// counters and recovery loops, and errors that name file:line:field.

#include <gtest/gtest.h>

#include <cmath>

#include "backend/skills/state_machine.h"
#include "station/errors.h"

namespace fc {
namespace {

// A screwing-like skill (thesis Fig. 3.14): turn, count the screws, back off and retry on a
// side force, done after three.
constexpr const char* kScrewing = R"(<?xml version="1.0"?>
<skill version="1" name="screw" force_limit="30">
  <description>nut screwing with a recovery loop</description>
  <frame id="f1" xyz="0.4 0 0.1" rpy_deg="0 0 90"/>
  <tool id="t" xyz="0 0 0.1" rpy_deg="0 0 0"/>
  <impedance id="soft" M="10" D="200"/>
  <state id="approach" frame="f1" tool="t" timeout="3">
    <velocity dir="z" value="-20" unit="mm/s"/>
    <transition to="turn"><force dir="z" le="-3" unit="N"/></transition>
  </state>
  <state id="turn" frame="f1" tool="t">
    <force dir="z" value="-3" unit="N" impedance="soft"/>
    <velocity dir="rz" value="90" unit="deg/s"/>
    <transition to="fail" reason="side force"><force dir="x" ge="8"/></transition>
    <transition to="backoff"><any><force dir="y" ge="4"/><force dir="y" le="-4"/></any></transition>
    <transition to="next"><travel dir="rz" ge="180" unit="deg"/><increment counter="screws"/></transition>
  </state>
  <state id="backoff" frame="f1" tool="t">
    <velocity dir="z" value="5" unit="mm/s"/>
    <transition to="approach"><travel dir="z" ge="2" unit="mm"/></transition>
  </state>
  <state id="next" frame="f1" tool="t">
    <position dir="rz" value="0" unit="deg"/>
    <transition to="done"><counter name="screws" ge="3"/></transition>
    <transition to="approach"><all><counter name="screws" le="2"/><time ge="100" unit="ms"/></all></transition>
  </state>
</skill>
)";

StateMachine Screwing() { return ParseStateMachineSkill(kScrewing, "screw.xml"); }

struct Feeder {
  StateMonitor m;
  double F[6] = {0, 0, 0, 0, 0, 0};
  double y[6] = {0, 0, 0, 0, 0, 0};
  TransitionCheck Check(const StateMachine& sm, int state, double t) {
    MonitorInput in;
    in.t = t;
    in.F_y = F;
    in.y = y;
    in.f_norm = 1.0;
    return m.Check(sm, state, in);
  }
};

TEST(SkillMachineTest, ParsesStatesOutputsAndUnitsToSi) {
  const StateMachine sm = Screwing();
  EXPECT_EQ(sm.name, "screw");
  EXPECT_DOUBLE_EQ(sm.force_limit, 30.0);
  ASSERT_EQ(sm.states.size(), 4u);
  EXPECT_DOUBLE_EQ(sm.states[0].timeout_s, 3.0);
  EXPECT_DOUBLE_EQ(sm.states[0].outputs[2].value, -0.020);
  EXPECT_NEAR(sm.states[1].outputs[5].value, M_PI / 2, 1e-12);
  EXPECT_EQ(sm.states[1].outputs[2].kind, OutputSpec::Kind::kForce);
  EXPECT_DOUBLE_EQ(sm.states[1].outputs[2].D, 200.0);
  EXPECT_EQ(sm.states[1].outputs[0].kind, OutputSpec::Kind::kHold);
  EXPECT_NEAR(sm.states[0].X_RF1.translation().x(), 0.4, 1e-12);
  EXPECT_NEAR(sm.states[0].X_ET.translation().z(), 0.1, 1e-12);
  ASSERT_EQ(sm.states[1].transitions.size(), 3u);
  EXPECT_EQ(sm.states[1].transitions[1].when.kind, Condition::Kind::kAny);
  EXPECT_NEAR(sm.states[1].transitions[2].when.threshold, M_PI, 1e-12);
  // Constraint(): the position output goes to its value, not the held one.
  const ConstraintSpec6 c = sm.Constraint(3, 5, 0.3);
  EXPECT_EQ(c.type, ConstraintType::kPosition);
  EXPECT_DOUBLE_EQ(c.y_ref, 0.0);
  EXPECT_DOUBLE_EQ(sm.Constraint(3, 0, 0.3).y_ref, 0.3);
}

TEST(SkillMachineTest, TravelIsMeasuredFromTheStateEntryAndCountsDriveTheLoop) {
  const StateMachine sm = Screwing();
  Feeder f;
  f.m.Start();
  int screws_done = 0;
  double t = 0.0;
  for (int round = 0; round < 3; ++round) {
    f.y[5] = 1.0 + round;  // the turn starts wherever the previous one ended
    f.m.Enter(t, f.y);
    f.y[5] += M_PI - 0.01;
    EXPECT_EQ(f.Check(sm, 1, t += 0.004).result, TransitionCheck::Result::kStay);
    f.y[5] += 0.02;
    const TransitionCheck c = f.Check(sm, 1, t += 0.004);
    ASSERT_EQ(c.result, TransitionCheck::Result::kNext);
    EXPECT_EQ(sm.states[c.next_state].name, "next");
    EXPECT_NE(c.reason.find("travel rz >= 180.00 deg"), std::string::npos) << c.reason;
    screws_done = f.m.counter("screws");
    f.m.Enter(t, f.y);
    const TransitionCheck n = f.Check(sm, 3, t += 0.2);
    if (screws_done < 3) {
      ASSERT_EQ(n.result, TransitionCheck::Result::kNext) << n.reason;
      EXPECT_EQ(sm.states[n.next_state].name, "approach");
    } else {
      EXPECT_EQ(n.result, TransitionCheck::Result::kDone) << n.reason;
    }
  }
  EXPECT_EQ(screws_done, 3);
}

TEST(SkillMachineTest, TransitionsAreTriedInOrderAndFailureCarriesItsReason) {
  const StateMachine sm = Screwing();
  Feeder f;
  f.m.Start();
  f.m.Enter(0.0, f.y);
  f.F[0] = 9.0;  // side force and a y force at once: the first transition wins
  f.F[1] = 5.0;
  f.Check(sm, 1, 0.1);
  const TransitionCheck c = f.Check(sm, 1, 0.104);
  EXPECT_EQ(c.result, TransitionCheck::Result::kFail);
  EXPECT_EQ(c.transition, 0);
  EXPECT_EQ(c.reason.rfind("side force: F_x >= 8.00 N", 0), 0u) << c.reason;
  // a negative y force fires the any() recovery
  f.m.Enter(1.0, f.y);
  f.F[0] = 0.0;
  f.F[1] = -4.5;
  f.Check(sm, 1, 1.1);
  const TransitionCheck b = f.Check(sm, 1, 1.104);
  ASSERT_EQ(b.result, TransitionCheck::Result::kNext);
  EXPECT_EQ(sm.states[b.next_state].name, "backoff");
}

TEST(SkillMachineTest, ForceConditionsAreDebouncedPositionConditionsAreNot) {
  const StateMachine sm = Screwing();
  Feeder f;
  f.m.Enter(0.0, f.y);
  f.y[2] = 0.0021;  // backoff travelled 2.1 mm: fires on the first sample after arming
  const TransitionCheck c = f.Check(sm, 2, 0.004);
  EXPECT_EQ(c.result, TransitionCheck::Result::kNext);
  f.m.Enter(0.0, f.y);
  f.F[2] = -5.0;
  EXPECT_EQ(f.Check(sm, 0, 0.1).result, TransitionCheck::Result::kStay);
  EXPECT_EQ(f.Check(sm, 0, 0.104).result, TransitionCheck::Result::kNext);
}

TEST(SkillMachineTest, TimeoutNamesWhatTheStateWaitedFor) {
  const StateMachine sm = Screwing();
  Feeder f;
  f.m.Enter(0.0, f.y);
  const TransitionCheck c = f.Check(sm, 0, 3.01);
  EXPECT_EQ(c.result, TransitionCheck::Result::kTimeout);
  EXPECT_NE(c.reason.find("approach ran 3.0 s without F_z <= -3.00 N"), std::string::npos) << c.reason;
}

std::string ErrorOf(const std::string& xml) {
  try {
    ParseStateMachineSkill(xml, "bad.xml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const size_t p = s.find(from);
  EXPECT_NE(p, std::string::npos) << from;
  return s.replace(p, from.size(), to);
}

TEST(SkillMachineTest, BadInputNamesFileLineAndField) {
  const std::string good = kScrewing;
  struct Case {
    std::string from, to, expect;
  };
  const Case cases[] = {
      {"unit=\"mm/s\"", "unit=\"N\"", "bad.xml:8: skill/state/velocity/@unit"},
      {"<transition to=\"turn\">", "<transition to=\"turnn\">", "bad.xml:9: skill/state/transition/@to"},
      {"dir=\"rz\" value=\"90\"", "dir=\"q\" value=\"90\"", "bad.xml:13: skill/state/velocity/@dir"},
      {"impedance=\"soft\"", "impedance=\"hard\"", "@impedance"},
      {"<force dir=\"x\" ge=\"8\"/>", "<force dir=\"x\" ge=\"8\" le=\"2\"/>", "exactly one of ge= or le="},
      {"<state id=\"next\"", "<state id=\"turn\"", "duplicate state id"},
      {"M=\"10\"", "M=\"-1\"", "@M"},
  };
  for (const Case& c : cases) {
    const std::string e = ErrorOf(Replace(good, c.from, c.to));
    EXPECT_NE(e.find(c.expect), std::string::npos) << c.from << " -> " << e;
  }
}

TEST(SkillMachineTest, TwoArmChainsIndexTheStackedOutputs) {
  const std::string xml = R"(<skill version="1" name="lift">
  <frame id="w" xyz="0.4 0 0" rpy_deg="0 0 0"/>
  <tool id="l" xyz="0 0 0.1" rpy_deg="0 0 0"/>
  <tool id="r" xyz="0 0 0.1" rpy_deg="0 0 0"/>
  <chain id="a" frame="w" tool="l" tip="arm"/>
  <chain id="b" base="arm" tool="r" tip="arm2"/>
  <state id="up">
    <velocity chain="a" dir="z" value="10" unit="mm/s"/>
    <force chain="b" dir="y" value="-2" impedance="soft"/>
    <transition to="done"><force chain="b" dir="y" le="-5"/></transition>
  </state>
  <impedance id="soft" M="10" D="200"/>
</skill>)";
  const StateMachine sm = ParseStateMachineSkill(xml, "lift.xml");
  ASSERT_TRUE(sm.two_arm());
  ASSERT_EQ(sm.chains.size(), 2u);
  EXPECT_EQ(sm.chains[1].base_arm, 0);
  EXPECT_EQ(sm.chains[1].tip_arm, 1);
  EXPECT_EQ(sm.ChainConstraint(0, 0, 2, 0.0).type, ConstraintType::kVelocity);
  EXPECT_EQ(sm.ChainConstraint(0, 1, 1, 0.0).type, ConstraintType::kForce);
  EXPECT_EQ(sm.ChainConstraint(0, 1, 2, 0.7).y_ref, 0.7);  // held
  // the condition reads chain b's y force: stacked output 6 + 1
  StateMonitor m;
  double F[12] = {}, y[12] = {};
  m.Enter(0.0, y, 12);
  F[7] = -6.0;
  MonitorInput in;
  in.F_y = F;
  in.y = y;
  in.t = 0.1;
  EXPECT_EQ(m.Check(sm, 0, in).result, TransitionCheck::Result::kStay);  // debounce
  in.t = 0.104;
  const TransitionCheck c = m.Check(sm, 0, in);
  EXPECT_EQ(c.result, TransitionCheck::Result::kDone);
  EXPECT_NE(c.reason.find("F_y[b] <= -5.00 N"), std::string::npos) << c.reason;
  EXPECT_NE(ErrorOf(Replace(xml, "<force chain=\"b\" dir=\"y\" value", "<force chain=\"c\" dir=\"y\" value")).find("unknown chain 'c'"), std::string::npos);
  EXPECT_NE(ErrorOf(Replace(xml, "base=\"arm\" tool=\"r\" tip=\"arm2\"", "base=\"arm2\" tool=\"r\" tip=\"arm2\"")).find("bad.xml:6: skill/chain/@base"), std::string::npos);
  EXPECT_NE(ErrorOf(Replace(xml, "<state id=\"up\">", "<state id=\"up\" frame=\"w\">")).find("@frame"), std::string::npos);
}

TEST(SkillMachineTest, GripperActionsTaresAndGrippedConditions) {
  // Fig. 3.14's release and re-grip as states: a gripper command on entry, a condition on the
  // fingers having settled (holding or not), a re-bias of the sensors, acceleration limits.
  const std::string xml = R"(<skill version="1" name="regrip">
  <frame id="w" xyz="0 0 0" rpy_deg="0 0 0"/>
  <tool id="l" xyz="0 0 0.1" rpy_deg="0 0 0"/>
  <tool id="r" xyz="0 0 0.1" rpy_deg="0 0 0"/>
  <chain id="a" base="arm2" tool="l" tip="arm"/>
  <chain id="b" frame="w" tool="r" tip="arm2"/>
  <state id="release">
    <gripper arm="arm" action="open"/>
    <transition to="turn"><gripped arm="arm" holding="false"/></transition>
  </state>
  <state id="turn" tare="true">
    <velocity chain="a" dir="rz" value="90" unit="deg/s" a_max="8"/>
    <position chain="a" dir="z" value="2" unit="mm" v_max="0.01" a_max="0.2"/>
    <transition to="grip"><travel chain="a" dir="rz" le="-180" unit="deg"/></transition>
  </state>
  <state id="grip">
    <gripper arm="arm" action="close" part="nut"/>
    <transition to="done"><gripped arm="arm" holding="true"/></transition>
    <transition to="fail" reason="missed"><gripped arm="arm" holding="false"/></transition>
  </state>
</skill>)";
  const StateMachine sm = ParseStateMachineSkill(xml, "regrip.xml");
  ASSERT_EQ(sm.states.size(), 3u);
  ASSERT_EQ(sm.states[0].grippers.size(), 1u);
  EXPECT_FALSE(sm.states[0].grippers[0].close);
  EXPECT_EQ(sm.states[0].grippers[0].arm, 0);
  EXPECT_TRUE(sm.states[2].grippers[0].close);
  EXPECT_EQ(sm.states[2].grippers[0].part, "nut");
  EXPECT_FALSE(sm.states[0].tare);
  EXPECT_TRUE(sm.states[1].tare);
  EXPECT_DOUBLE_EQ(sm.ChainConstraint(1, 0, 5, 0.0).a_max, 8.0);
  EXPECT_DOUBLE_EQ(sm.ChainConstraint(1, 0, 2, 0.0).a_max, 0.2);
  EXPECT_DOUBLE_EQ(sm.ChainConstraint(1, 0, 2, 0.0).v_max, 0.01);
  EXPECT_DOUBLE_EQ(sm.ChainConstraint(1, 0, 2, 0.0).y_ref, 0.002);
  EXPECT_DOUBLE_EQ(sm.ChainConstraint(2, 0, 5, 0.0).a_max, 3.0);  // the default for holds
  // the gripped condition follows the fingers: moving (-1), settled empty (0), holding (1)
  StateMonitor m;
  double F[12] = {}, y[12] = {};
  m.Enter(0.0, y, 12);
  MonitorInput in;
  in.F_y = F;
  in.y = y;
  in.t = 0.1;
  in.gripper = {-1, -1};
  EXPECT_EQ(m.Check(sm, 0, in).result, TransitionCheck::Result::kStay);
  in.gripper = {1, -1};
  EXPECT_EQ(m.Check(sm, 0, in).result, TransitionCheck::Result::kStay);
  in.gripper = {0, -1};
  const TransitionCheck c = m.Check(sm, 0, in);
  EXPECT_EQ(c.result, TransitionCheck::Result::kNext);
  EXPECT_NE(c.reason.find("gripper arm settled empty"), std::string::npos) << c.reason;
  m.Enter(0.2, y, 12);
  in.gripper = {0, -1};
  const TransitionCheck miss = m.Check(sm, 2, in);
  EXPECT_EQ(miss.result, TransitionCheck::Result::kFail);
  EXPECT_NE(miss.reason.find("missed"), std::string::npos) << miss.reason;
  in.gripper = {1, -1};
  EXPECT_EQ(m.Check(sm, 2, in).result, TransitionCheck::Result::kDone);
  // bad input names the field
  EXPECT_NE(ErrorOf(Replace(xml, "action=\"open\"", "action=\"squeeze\"")).find("@action"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(xml, "<gripper arm=\"arm\" action=\"open\"/>",
                            "<gripper arm=\"arm\" action=\"open\" part=\"nut\"/>"))
                .find("@part"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(xml, "holding=\"true\"", "holding=\"maybe\"")).find("@holding"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(xml, "tare=\"true\"", "tare=\"yes\"")).find("@tare"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(xml, "a_max=\"8\"", "a_max=\"-8\"")).find("@a_max"),
            std::string::npos);
}

TEST(SkillMachineTest, LevelAndOrientationTargets) {
  const std::string xml = R"(<skill version="1" name="tilt" level="acceleration">
  <frame id="f1" xyz="0 0 0" rpy_deg="0 0 0"/>
  <tool id="t" xyz="0 0 0.1" rpy_deg="0 0 0"/>
  <state id="upright" frame="f1" tool="t">
    <orientation rpy_deg="0 90 0" w_max="0.3"/>
    <transition to="done"><time ge="1"/></transition>
  </state>
</skill>)";
  const StateMachine sm = ParseStateMachineSkill(xml, "tilt.xml");
  EXPECT_EQ(sm.level, ControlLevel::kAcceleration);
  ASSERT_TRUE(sm.states[0].has_orientation);
  const Quaternion expected(Eigen::AngleAxisd(M_PI / 2, Vector3::UnitY()));
  EXPECT_LT(sm.states[0].q_F1F2.angularDistance(expected), 1e-9);
  EXPECT_DOUBLE_EQ(sm.states[0].orientation_w_max, 0.3);
  EXPECT_EQ(ParseStateMachineSkill(Replace(xml, "level=\"acceleration\"", ""), "x").level,
            ControlLevel::kVelocity);
  EXPECT_NE(ErrorOf(Replace(xml, "level=\"acceleration\"", "level=\"jerk\"")).find("bad.xml:1: skill/@level"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(xml, "<orientation rpy_deg=\"0 90 0\" w_max=\"0.3\"/>",
                            "<orientation quat_wxyz=\"1 0 0 0\"/><velocity dir=\"rz\" value=\"1\"/>"))
                .find("the rotations are set by <orientation>"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Replace(xml, "rpy_deg=\"0 90 0\" w_max", "quat_wxyz=\"1 1 0 0\" w_max")).find("unit quaternion"),
            std::string::npos);
}

}  // namespace
}  // namespace fc
