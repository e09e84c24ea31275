// From the assembly graph to a running program (thesis 6.2-6.4): the stock stations' graphs
// are planned with the default library, written as project folders, loaded and run; the
// generated program must do what the hand-written project.xml beside it does, with the
// skills' frames and tools bound to the same poses, and bad graphs are InputErrors.

#include "backend/library/assembly_planner.h"

#include <gtest/gtest.h>

#include <fstream>

#include "backend/library/default_library.h"
#include "backend/skills/executor.h"
#include "station/errors.h"
#include "tests/backend/library/library_test_util.h"

namespace fc {
namespace {

const std::string kProjects = std::string(FC_SOURCE_DIR) + "/projects/";

std::vector<const Instruction*> Skills(const Project& p) {
  std::vector<const Instruction*> out;
  for (const Instruction& in : p.program)
    if (in.kind == Instruction::Kind::kSkill) out.push_back(&in);
  return out;
}

// Plans `project`'s station, runs the generated project and compares it with the
// hand-written one.
void PlanRunAndCompare(const std::string& project, const std::string& skill) {
  testing::TempDir dir;
  SkillLibrary lib = OpenLibrary(dir / "library.db");  // seeded from the default bundle
  const Project hand = LoadProject(kProjects + project);
  const AssemblyPlan plan = PlanAssembly(hand.station, lib, project + "-planned");
  ASSERT_EQ(plan.skills.size(), 1u);
  EXPECT_EQ(plan.skills[0].first, skill);
  const Project gen = LoadProject(WriteAssemblyPlan(plan, dir / "planned"));
  // the same sequence of instruction kinds: pick by position, start, skill, release, retract
  ASSERT_EQ(gen.program.size(), hand.program.size());
  for (size_t i = 0; i < gen.program.size(); ++i)
    EXPECT_EQ(static_cast<int>(gen.program[i].kind), static_cast<int>(hand.program[i].kind))
        << "instruction " << i << ": " << gen.program[i].label << " vs " << hand.program[i].label;
  // the skill bound to the same frame and tool as by hand (the generated tool computed from
  // the grasp, the hand-written one typed in: independent)
  const StateMachine& g = *Skills(gen).at(0)->skill;
  const StateMachine& h = *Skills(hand).at(0)->skill;
  ASSERT_EQ(g.states.size(), h.states.size());
  for (size_t s = 0; s < g.states.size(); ++s) {
    EXPECT_TRUE(g.states[s].X_RF1.isApprox(h.states[s].X_RF1, 1e-9)) << g.states[s].name;
    EXPECT_TRUE(g.states[s].X_ET.isApprox(h.states[s].X_ET, 1e-9)) << g.states[s].name;
  }
  // the relations became the success criteria
  ASSERT_EQ(gen.success.size(), 1u);
  EXPECT_EQ(gen.success[0].part_frame, hand.success[0].part_frame);
  EXPECT_EQ(gen.success[0].target_frame, hand.success[0].target_frame);
  RunOptions o;
  o.seed = 1;
  const RunResult r = RunProject(gen, SimCell::Create(gen.station), o);
  EXPECT_TRUE(r.success) << r.outcome;
  EXPECT_NE(plan.steps.at(0).find(skill), std::string::npos) << plan.steps[0];
}

TEST(AssemblyPlannerTest, TheBoxInFixtureGraphBecomesTheHandWrittenProgramAndRuns) {
  PlanRunAndCompare("box-in-fixture", "box_in_fixture");
}

TEST(AssemblyPlannerTest, TheSnapfitGraphBindsTheSkillsToolFromTheGraspAndRuns) {
  PlanRunAndCompare("snapfit-yumi", "snapfit");
}

// The snapfit station's text with `from` replaced by `to` in its assembly, compiled.
StationModel EditedSnapfitStation(const std::string& from, const std::string& to) {
  const std::string path = kProjects + "snapfit-yumi/station.xml";
  std::ifstream f(path);
  std::string xml((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const size_t at = xml.find(from, xml.find("<assembly"));
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) xml.replace(at, from.size(), to);
  return CompileStation(ParseStationSpec(xml, path, kProjects + "snapfit-yumi"));
}

std::string PlanError(const StationModel& station, SkillLibrary& lib) {
  try {
    PlanAssembly(station, lib, "x");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(AssemblyPlannerTest, FramesOnAPartAnEarlierOperationMovedAreTakenFromWhereItWasPut) {
  // A second operation onto the box after the first put it into the fixture: its target, a
  // frame on the box, must be planned where the box then is (fixture corner * box corner^-1
  // * the frame), not where the box lay in its tray.
  const std::string path = kProjects + "box-in-fixture/station.xml";
  std::ifstream f(path);
  std::string xml((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const std::string extra = R"(
  <part name="lid" mass="0.01" material="abs" xyz="0.3 0.3 0.005"><box size="0.03 0.03 0.01"/></part>
  <frame name="lid_bottom" attached_to="lid" xyz="0 0 -0.005" rpy_deg="0 0 0"/>
  <frame name="lid_grasp" attached_to="lid" xyz="0 0 0.0125" rpy_deg="180 0 0"/>
  <frame name="box_top" attached_to="gray_box" xyz="0 0 0.02" rpy_deg="0 0 0"/>)";
  xml.replace(xml.find("  <assembly"), 0, extra + "\n");
  const std::string op = R"(
    <grasp part="lid" frame="lid_grasp" tool="gripper_left"/>
    <operation id="lid_on_box" moved="lid" base="box_into_fixture">
      <relation frame="lid_bottom" target="box_top"/>
      <skill name="guarded_motion" sensor="table_ft"/>
    </operation>)";
  xml.replace(xml.find("  </assembly>"), 0, op + "\n");
  const StationModel st = CompileStation(ParseStationSpec(xml, path, kProjects + "box-in-fixture"));
  testing::TempDir dir;
  SkillLibrary lib = OpenLibrary(dir / "library.db");
  const AssemblyPlan plan = PlanAssembly(st, lib, "two-ops");
  ASSERT_EQ(plan.order, (std::vector<std::string>{"box_into_fixture", "lid_on_box"}));
  const FrameSpec* moved = nullptr;
  for (const FrameSpec& fr : plan.station.frames)
    if (fr.name == "gen_lid_on_box_box_top") moved = &fr;
  ASSERT_NE(moved, nullptr);
  EXPECT_EQ(moved->attached_to, "fixture_corner");
  const Isometry3 expected =
      st.FindFrame("box_corner")->X_AF.inverse() * st.FindFrame("box_top")->X_AF;
  EXPECT_TRUE(moved->X_AF.isApprox(expected, 1e-12));
  // the lid's start is planned from there; the success criterion keeps the real frames
  EXPECT_NE(plan.project_xml.find("target_frame=\"box_top\""), std::string::npos);
  EXPECT_NE(plan.project_xml.find("<bind frame=\"f1\" to=\"gen_lid_on_box_box_top\"/>"),
            std::string::npos)
      << plan.project_xml;
}

TEST(AssemblyPlannerTest, TheThesisSnapfitExampleIsPlannedFromItsGraphAndRuns) {
  // Thesis 6.2's example: pick the box, put it into the fixture (box_in_fixture), pick the
  // switch, snapfit, retract: two operations, the second onto the result of the first, both
  // skills from the library, the snapfit's frames on the box taken from where the first put it.
  testing::TempDir dir;
  SkillLibrary lib = OpenLibrary(dir / "library.db");
  const StationModel st =
      CompileStation(LoadStationSpec(kProjects + "snapfit-graph-yumi/station.xml"));
  const AssemblyPlan plan = PlanAssembly(st, lib, "snapfit-graph");
  ASSERT_EQ(plan.order, (std::vector<std::string>{"box_in_pocket", "snapfit"}));
  ASSERT_EQ(plan.skills.size(), 2u);
  EXPECT_EQ(plan.skills[0].first, "box_in_fixture");
  EXPECT_EQ(plan.skills[1].first, "snapfit");
  EXPECT_NE(plan.project_xml.find("<bind frame=\"f1\" to=\"gen_snapfit_slot_f1\"/>"),
            std::string::npos);
  const Project p = LoadProject(WriteAssemblyPlan(plan, dir / "planned"));
  const auto cell = SimCell::Create(p.station);
  for (uint64_t seed = 1; seed <= 2; ++seed) {
    RunOptions o;
    o.seed = seed;
    const RunResult r = RunProject(p, cell, o);
    EXPECT_TRUE(r.success) << "seed " << seed << ": " << r.outcome;
    int skills = 0;
    for (const StepRecord& s : r.steps) skills += s.name == "snap";
    EXPECT_EQ(skills, 1);  // the snapfit ran through its snap
  }
}

TEST(AssemblyPlannerTest, BadGraphsNameTheOperationAndWhatIsWrong) {
  testing::TempDir dir;
  SkillLibrary lib = OpenLibrary(dir / "library.db");
  // no skill chosen: the skills this station can run are listed
  const std::string none =
      PlanError(EditedSnapfitStation("<skill name=\"snapfit\"", "<skill name=\"\""), lib);
  EXPECT_NE(none.find("assembly/operation[snapfit]/skill"), std::string::npos) << none;
  EXPECT_NE(none.find("snapfit"), std::string::npos) << none;
  EXPECT_NE(none.find("box_in_fixture"), std::string::npos) << none;
  // a skill the library does not have
  const std::string unknown =
      PlanError(EditedSnapfitStation("<skill name=\"snapfit\"", "<skill name=\"nosuch\""), lib);
  EXPECT_NE(unknown.find("no skill 'nosuch'"), std::string::npos) << unknown;
  // a skill the station cannot run (the screwing needs two arms and estimated forces... and
  // is a two-arm skill: either way it is refused with the reason)
  const std::string screw =
      PlanError(EditedSnapfitStation("<skill name=\"snapfit\"", "<skill name=\"screw_nut\""), lib);
  EXPECT_NE(screw.find("screw_nut"), std::string::npos) << screw;
  // a binding to a frame the skill does not have
  const std::string bind = PlanError(
      EditedSnapfitStation("<bind frame=\"f1\" to=\"slot_f1\"/>", "<bind frame=\"f9\" to=\"slot_f1\"/>"),
      lib);
  EXPECT_NE(bind.find("has no frame 'f9'"), std::string::npos) << bind;
  // references checked when the station compiles: file, line and field
  try {
    EditedSnapfitStation("moved=\"switch\"", "moved=\"lever\"");
    FAIL() << "unknown moved part accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("station.xml:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("operation[snapfit]/@moved"), std::string::npos) << e.what();
  }
  // an operation ordered after itself through `after`
  const std::string cycle = PlanError(
      EditedSnapfitStation("<operation id=\"snapfit\"", "<operation id=\"snapfit\" after=\"snapfit\""),
      lib);
  EXPECT_NE(cycle.find("cycle"), std::string::npos) << cycle;
}

}  // namespace
}  // namespace fc
