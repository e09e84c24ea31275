// Provenance from real runs (backend/library/skill_provenance.h): a project's skills are found
// in the library by their text, a real run of the stock box-in-fixture project is recorded
// with the time its skill's states took (summed here from the run's steps, independently),
// and the success rule is checked on runs built by hand: a failure in the skill's states or
// missed success criteria count against it, a failure in another skill does not.

#include "backend/library/skill_provenance.h"

#include <fstream>

#include <gtest/gtest.h>

#include "backend/library/default_library.h"
#include "tests/backend/library/library_test_util.h"

namespace fc {
namespace {

const std::string kProjects = std::string(FC_SOURCE_DIR) + "/projects/";

StepRecord Step(const std::string& name, const std::string& skill, double t0, double t1) {
  StepRecord s;
  s.name = name;
  s.kind = skill.empty() ? "native" : "skill";
  s.skill = skill;
  s.t_start = t0;
  s.t_end = t1;
  s.fired_by = "done";
  return s;
}

TEST(SkillProvenance, ARealRunIsRecordedForTheLibrarysSkill) {
  testing::TempDir dir;
  SkillLibrary lib = OpenLibrary(dir / "library.db");
  const Project project = LoadProject(kProjects + "box-in-fixture");
  const std::vector<LibrarySkillUse> uses = LibrarySkillsOf(project, lib);
  ASSERT_EQ(uses.size(), 1u);   // its skill file is the library's box_in_fixture, as written
  EXPECT_EQ(uses[0].name, "box_in_fixture");
  EXPECT_EQ(uses[0].version, 1);
  RunOptions o;
  o.seed = 1;
  const RunResult r = RunProject(project, SimCell::Create(project.station), o);
  ASSERT_TRUE(r.success) << r.outcome;
  double in_skill = 0.0;
  for (const StepRecord& s : r.steps)
    if (s.kind == "skill") in_skill += s.t_end - s.t_start;
  ASSERT_GT(in_skill, 0.1);
  RecordSkillRuns(lib, uses, {r, r});
  const SkillRecord rec = lib.Show("box_in_fixture");
  EXPECT_EQ(rec.provenance.runs, 2);
  EXPECT_EQ(rec.provenance.successes, 2);
  EXPECT_NEAR(rec.provenance.mean_cycle_time_s, in_skill, 1e-9);
  EXPECT_FALSE(rec.provenance.last_run.empty());
  EXPECT_EQ(lib.Show("snapfit").provenance.runs, 0);   // not in the project
  // a cancelled run is not counted
  RunResult cancelled = r;
  cancelled.success = false;
  cancelled.outcome = "cancelled";
  RecordSkillRuns(lib, uses, {cancelled});
  EXPECT_EQ(lib.Show("box_in_fixture").provenance.runs, 2);
}

TEST(SkillProvenance, AnEditedCopyIsNotTheLibrarysSkill) {
  testing::TempDir dir;
  SkillLibrary lib = OpenLibrary(dir / "library.db");
  Project project = LoadProject(kProjects + "box-in-fixture");
  Instruction* skill = nullptr;
  for (Instruction& in : project.program)
    if (in.kind == Instruction::Kind::kSkill) skill = &in;
  ASSERT_NE(skill, nullptr);
  std::ifstream f(skill->skill_file);
  std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const std::string copy = dir / "edited.xml";
  std::ofstream(copy) << text << "<!-- tuned by hand -->\n";
  skill->skill_file = copy;
  EXPECT_TRUE(LibrarySkillsOf(project, lib).empty());
}

TEST(SkillProvenance, ASkillFailsOnlyForItsOwnStatesOrMissedCriteria) {
  const std::vector<LibrarySkillUse> uses = {{"box_in_fixture", 1, "box_in_fixture"}, {"snapfit", 1, "snapfit"}};
  RunResult r;
  r.success = false;
  r.outcome = "timeout in state snap";
  r.steps = {Step("movel a", "", 0, 1), Step("z-search", "box_in_fixture", 1, 1.5), Step("x-search", "box_in_fixture", 1.5, 2.25),
             Step("movel b", "", 2.25, 3), Step("contact", "snapfit", 3, 4), Step("snap", "snapfit", 4, 9)};
  std::vector<SkillRun> s = SkillRunsOf(uses, r);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].name, "box_in_fixture");
  EXPECT_TRUE(s[0].success);   // the run failed later, in the snapfit
  EXPECT_DOUBLE_EQ(s[0].time_s, 1.25);
  EXPECT_FALSE(s[1].success);
  EXPECT_DOUBLE_EQ(s[1].time_s, 6.0);
  // a skill that never began is not reported
  r.steps.resize(3);
  s = SkillRunsOf(uses, r);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_FALSE(s[0].success);   // now the run ended in its state
  // every state done, but a part is not where it belongs
  r.steps.push_back(Step("release", "", 2.25, 2.3));
  r.outcome = "success criteria not met";
  CriterionResult c;
  c.ok = false;
  r.criteria = {c};
  s = SkillRunsOf(uses, r);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_FALSE(s[0].success);
  r.criteria[0].ok = true;
  r.success = true;
  EXPECT_TRUE(SkillRunsOf(uses, r)[0].success);
}

}  // namespace
}  // namespace fc
