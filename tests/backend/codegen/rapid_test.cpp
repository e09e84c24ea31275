// RAPID modules: a robtarget against the frame's pose computed by hand from station.xml,
// work objects, tools, speeds, grips, skill calls and the multitasking sync points.

#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "backend/codegen/format.h"
#include "backend/codegen/rapid.h"
#include "backend/codegen/skill_instances.h"
#include "tests/backend/codegen/test_util.h"

namespace fc::codegen {
namespace {

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// The numbers of the first "[[x,y,z],[q1,q2,q3,q4]" right after the regex `prefix`.
std::vector<double> PoseNumbers(const std::string& text, const std::string& prefix) {
  const std::regex re(prefix + "\\[\\[([-0-9.,]+)\\],\\[([-0-9.,]+)\\]");
  std::smatch m;
  if (!std::regex_search(text, m, re)) return {};
  std::vector<double> v;
  for (const std::string& part : {m[1].str(), m[2].str()}) {
    std::stringstream s(part);
    for (std::string x; std::getline(s, x, ',');) v.push_back(std::stod(x));
  }
  return v;
}

TEST(CodegenRapid, RobtargetIsTheFramePoseInMillimetresAndItsQuaternion) {
  const Project p = LoadProject(test::StockProject("snapfit-yumi"));
  const std::vector<RapidModule> modules = WriteRapidModules(p, CollectSkills(p));
  ASSERT_EQ(modules.size(), 1u);
  EXPECT_EQ(modules[0].task, "T_ROB_L");
  EXPECT_EQ(modules[0].file, "rapid/T_ROB_L/snapfit-yumi.mod");
  const std::string& mod = modules[0].text;

  // switch_above: on the switch (xyz 0.34 0.22 0.0101) at xyz 0 0 0.0775 rpy 180 0 0; YuMi's
  // base is the world. So 340, 220, 87.6 mm; Rx(180 deg) = [cos 90, sin 90, 0, 0] = [0,1,0,0].
  const std::vector<double> a = PoseNumbers(mod, "CONST robtarget p_switch_above := ");
  const std::vector<double> want_a = {340, 220, 87.6, 0, 1, 0, 0};
  ASSERT_EQ(a.size(), want_a.size()) << mod;
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], want_a[i], 1e-6) << i;

  // retract hangs on the bottom box fixture: slot_seat (0, 0.5, 24 mm) + (0, 0, 90 mm) turned
  // 180 deg about x, in wobj_bottom_box, whose uframe is the fixture on top of the table
  // sensor: sensor at (380, 50, 0) mm plus its 30 mm height.
  const std::vector<double> r = PoseNumbers(mod, "CONST robtarget p_retract := ");
  const std::vector<double> want_r = {0, 0.5, 114, 0, 1, 0, 0};
  ASSERT_EQ(r.size(), want_r.size()) << mod;
  for (size_t i = 0; i < r.size(); ++i) EXPECT_NEAR(r[i], want_r[i], 1e-6) << i;
  const std::vector<double> w = PoseNumbers(mod, "PERS wobjdata wobj_bottom_box := \\[FALSE,TRUE,\"\",");
  const std::vector<double> want_w = {380, 50, 30, 1, 0, 0, 0};
  ASSERT_EQ(w.size(), want_w.size()) << mod;
  for (size_t i = 0; i < w.size(); ++i) EXPECT_NEAR(w[i], want_w[i], 1e-6) << i;
  EXPECT_NE(mod.find("MoveL p_retract, v100_r60, fine, t_gripper_left\\WObj:=wobj_bottom_box;"),
            std::string::npos) << mod;

  // robconf and the arm angle of YuMi's left arm at its initial configuration
  const int robot = p.station.FindRobot("yumi");
  const ArmModel& left = p.station.robots[robot].Arm("left");
  const double arm_angle = p.station.InitialQ(robot)[p.station.robots[robot].joints[left.joints[2]].q_index];
  EXPECT_NE(mod.find("[0,0,0,4],[" + Num(arm_angle * 180.0 / M_PI, 3) + ",9E+09"), std::string::npos);
}

TEST(CodegenRapid, ToolsGripsSpeedsAndTheSkillCall) {
  const Project p = LoadProject(test::StockProject("snapfit-yumi"));
  const std::string mod = WriteRapidModules(p, CollectSkills(p)).at(0).text;
  // gripper_left: 113.2 mm TCP; load = YuMi's gripper base 0.21 kg at 47 mm and two 0.01 kg
  // fingers at 113.2 mm (7 + 83.7 + 22.5) beyond the flange: 0.23 kg at
  // (0.21 * 47 + 0.02 * 113.2) / 0.23 = 52.757 mm
  EXPECT_NE(mod.find("PERS tooldata t_gripper_left := [TRUE,[[0,0,113.2],[1,0,0,0]],[0.23,[0,0,52.757],"
                     "[1,0,0,0],0,0,0]];"),
            std::string::npos) << mod;
  EXPECT_EQ(Count(mod, "g_GripIn;"), 1);
  EXPECT_EQ(Count(mod, "g_GripOut;"), 1);
  EXPECT_NE(mod.find("VelSet 50, 5000;\n    MoveJ p_switch_above, vmax, fine, t_gripper_left\\WObj:=wobj0;"),
            std::string::npos) << mod;
  EXPECT_NE(mod.find("CONST speeddata v150_r60 := [150,60,5000,1000];"), std::string::npos);
  EXPECT_NE(mod.find("! --- sensor skill: snapfit (external controller, see skills/snapfit.scxml) ---\n"
                     "    Skill_snapfit;"),
            std::string::npos) << mod;
  EXPECT_EQ(Count(mod, "PROC Skill_snapfit()"), 1);
  EXPECT_EQ(Count(mod, "WaitSyncTask"), 0) << "one task: no sync points";
}

TEST(CodegenRapid, ParallelBlocksAndTwoArmSkillsSyncBothTasks) {
  const Project p = LoadProject(test::StockProject("dual-arm-lift-yumi"));
  const std::vector<RapidModule> m = WriteRapidModules(p, CollectSkills(p));
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].task, "T_ROB_L");
  EXPECT_EQ(m[1].task, "T_ROB_R");
  for (const RapidModule& x : m) {
    SCOPED_TRACE(x.task);
    // before the first parallel block, before the skill, before the second block, at the end
    EXPECT_EQ(Count(x.text, "WaitSyncTask sync"), 4) << x.text;
    for (int k = 1; k <= 4; ++k) EXPECT_EQ(Count(x.text, "VAR syncident sync" + std::to_string(k) + ";"), 1);
    EXPECT_NE(x.text.find("PERS tasks task_list{2} := [[\"T_ROB_L\"],[\"T_ROB_R\"]];"), std::string::npos);
    EXPECT_EQ(Count(x.text, "    Skill_lift_and_turn;"), 1);
    EXPECT_EQ(Count(x.text, "g_GripIn;"), 1);
  }
  EXPECT_NE(m[1].text.find("WaitTime 0.2;"), std::string::npos);
  EXPECT_EQ(m[0].text.find("WaitTime"), std::string::npos);
  // the sync points come in the same order as the moves around them
  const std::string& l = m[0].text;
  EXPECT_LT(l.find("WaitSyncTask sync1"), l.find("MoveJ p_above_left"));
  EXPECT_LT(l.find("g_GripIn;"), l.find("WaitSyncTask sync2"));
  EXPECT_LT(l.find("WaitSyncTask sync2"), l.find("    Skill_lift_and_turn;"));
  EXPECT_LT(l.find("    Skill_lift_and_turn;"), l.find("WaitSyncTask sync3"));
  EXPECT_LT(l.find("g_GripOut;"), l.find("WaitSyncTask sync4"));
}

TEST(CodegenRapid, IdentifiersAreRapidNames) {
  EXPECT_EQ(RapidName("p_", "slot-f1.top"), "p_slot_f1_top");
  EXPECT_EQ(RapidName("", "3d"), "x3d");
  EXPECT_EQ(RapidName("p_", std::string(40, 'a')).size(), 32u);
}


// The estop's tool changes: the left task sets each coupler's lock output, on to take the
// extensions and off to put them back, and waits the lock time after each; the moves between
// use the long tool's tooldata.
TEST(CodegenRapid, ToolChangesSetTheLockOutputsAndWaitTheLockTime) {
  const Project p = LoadProject(test::StockProject("estop"));
  const std::vector<RapidModule> m = WriteRapidModules(p, CollectSkills(p));
  ASSERT_EQ(m.size(), 2u);
  const std::string& l = m[0].text;
  EXPECT_EQ(m[0].task, "T_ROB_L");
  EXPECT_EQ(Count(l, "SetDO do_lock_a, 1;\n    SetDO do_lock_b, 1;\n    WaitTime 0.3;"), 1) << l;
  EXPECT_EQ(Count(l, "SetDO do_lock_a, 0;\n    SetDO do_lock_b, 0;\n    WaitTime 0.3;"), 1) << l;
  EXPECT_LT(l.find("SetDO do_lock_a, 1;"), l.find("SetDO do_lock_a, 0;"));
  EXPECT_EQ(Count(m[1].text, "do_lock"), 0);  // the right arm changes no tool
  EXPECT_NE(l.find("MoveL p_tool_stand_seat, v50_r60, fine, t_gripper_left_long\\WObj:=wobj_tool_stand;"), std::string::npos) << l;
}

TEST(CodegenRapid, AnIfOnASkillsEndStateIsAnIfOnItsEndVariable) {
  // check-orientation-yumi: the orientation check's end state picks one of two put-downs
  const Project p = LoadProject(test::StockProject("check-orientation-yumi"));
  const std::vector<RapidModule> m = WriteRapidModules(p, CollectSkills(p));
  ASSERT_EQ(m.size(), 1u);
  const std::string& l = m[0].text;
  EXPECT_EQ(Count(l, "PERS string end_orientation := \"\";"), 1) << l;
  EXPECT_EQ(Count(l, "Skill_check_orientation;\n    ! the external controller leaves the state the skill "
                     "ended in in end_orientation"), 1) << l;
  // two IF blocks, the moves inside them indented, each closed before the next
  const size_t max = l.find("IF end_orientation = \"peg-at-max\" THEN\n      ! project.xml:");
  const size_t min = l.find("IF end_orientation = \"peg-at-min\" THEN\n      ! project.xml:");
  ASSERT_NE(max, std::string::npos) << l;
  ASSERT_NE(min, std::string::npos) << l;
  EXPECT_LT(max, min);
  EXPECT_EQ(Count(l, "\n    ENDIF\n"), 2) << l;
  EXPECT_LT(l.find("ENDIF"), min);
  EXPECT_NE(l.find("      MoveL p_case_turned_on_plate, v50_r60, fine, t_gripper_left\\WObj:=wobj_check_plate;"),
            std::string::npos) << l;
  // the release after them runs either way: outside both
  ASSERT_NE(l.rfind("g_GripOut"), std::string::npos);
  EXPECT_LT(l.rfind("ENDIF"), l.rfind("g_GripOut"));
  // a PERS keeps its value between cycles: the skill's task clears it first thing
  EXPECT_NE(l.find("    ConfL\\Off;\n    end_orientation := \"\";\n"), std::string::npos) << l;
  // a VelSet inside an IF may not have run: the first move after one sets the speed again
  EXPECT_EQ(Count(l, "\n    IF "), 2);
  EXPECT_NE(l.find("    ENDIF\n    ! project.xml:32 release\n    g_GripOut;\n    ! project.xml:33 movel retract_left\n"
                   "    VelSet 100, 5000;\n"), std::string::npos) << l;
}

TEST(CodegenRapid, AnIfAtTheEndOfAParallelSequenceClosesBeforeTheSyncPoint) {
  // the estop's left arm: the put-down into the pocket, one way or the other, ends its
  // sequence of the first parallel block; the other task does not clear the left arm's end
  // variable, it only reads it
  const Project p = LoadProject(test::StockProject("estop"));
  const std::vector<RapidModule> m = WriteRapidModules(p, CollectSkills(p));
  ASSERT_EQ(m.size(), 2u);
  const std::string& l = m[0].text;
  EXPECT_NE(l.find("    ENDIF\n    WaitSyncTask sync2, task_list;"), std::string::npos) << l;
  EXPECT_EQ(Count(l, "\n    end_orientation := \"\";\n"), 1) << l;
  EXPECT_EQ(Count(m[1].text, "end_orientation"), 0) << m[1].text;  // the right arm has no <if> on it
}

}  // namespace
}  // namespace fc::codegen
