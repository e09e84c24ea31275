// SkillSpecification export: the box-in-fixture skill (the thesis 6.4 listing) goes out with
// its bound frames and back in through the existing parser unchanged; machines that are not
// guarded-motion sequences are not exported, with the reason.

#include <gtest/gtest.h>

#include <algorithm>

#include "backend/codegen/generate.h"
#include "backend/codegen/skill_instances.h"
#include "backend/codegen/skill_spec_export.h"
#include "backend/skills/skill_spec.h"
#include "tests/backend/codegen/test_util.h"

namespace fc::codegen {
namespace {

constexpr double kTol = 1e-9;

void ExpectPose(const Isometry3& want, const Isometry3& got, const std::string& what) {
  EXPECT_LT((want.translation() - got.translation()).norm(), kTol) << what;
  EXPECT_LT((want.linear() - got.linear()).cwiseAbs().maxCoeff(), kTol) << what;
}

TEST(CodegenSkillSpec, BoxInFixtureRoundTripsThroughTheParser) {
  const Project p = LoadProject(test::StockProject("box-in-fixture"));
  const std::vector<SkillInstance> skills = CollectSkills(p);
  ASSERT_EQ(skills.size(), 1u);
  const SkillSpecExport e = ToSkillSpec(*skills[0].instruction->skill);
  ASSERT_TRUE(e.spec) << e.why_not;
  // the file `forcecell generate` writes
  const std::vector<GeneratedFile> files = GenerateCode(p);
  const GeneratedFile* file = test::FindFile(files, "skills/box_in_fixture.skill.xml");
  ASSERT_NE(file, nullptr);
  const std::string xml = file->content;
  EXPECT_NE(xml.find("<trans>[0, 0, 113.2]</trans>"), std::string::npos) << xml;
  const SkillParseResult back = ParseSkillSpecString(xml, "box_in_fixture.skill.xml");
  ASSERT_TRUE(back.diagnostics.empty()) << back.diagnostics.front().ToString() << "\n" << xml;
  const SkillSpec& got = *back.spec;
  const SkillSpec want = LoadSkillSpec(test::StockProject("box-in-fixture") + "/skills/box_in_fixture.xml");

  EXPECT_DOUBLE_EQ(got.force_limit, want.force_limit);
  ASSERT_EQ(got.actions.size(), want.actions.size());
  for (size_t k = 0; k < want.actions.size(); ++k) {
    const ActionSpec& a = want.actions[k];
    const ActionSpec& b = got.actions[k];
    SCOPED_TRACE(a.id);
    EXPECT_EQ(b.id, a.id);
    EXPECT_EQ(b.tool, a.tool);
    EXPECT_NEAR(b.timeout_s, a.timeout_s, kTol);
    EXPECT_NEAR(b.direction.search_velocity, a.direction.search_velocity, kTol);
    EXPECT_EQ(b.direction.motionframe, a.direction.motionframe);
    EXPECT_EQ(b.direction.motiondir, a.direction.motiondir);
    EXPECT_NEAR(b.direction.threshold, a.direction.threshold, kTol);
    // constraints by output (their order in an Action means nothing; the machine keeps one
    // per output)
    auto by_dir = [](std::vector<ConstraintSpec> v) {
      std::sort(v.begin(), v.end(), [](const ConstraintSpec& x, const ConstraintSpec& y) {
        return x.motiondir < y.motiondir;
      });
      return v;
    };
    const std::vector<ConstraintSpec> ac = by_dir(a.constraints), bc = by_dir(b.constraints);
    ASSERT_EQ(bc.size(), ac.size());
    for (size_t c = 0; c < ac.size(); ++c) {
      EXPECT_EQ(bc[c].type, ac[c].type);
      EXPECT_EQ(bc[c].controller_id, ac[c].controller_id);
      EXPECT_EQ(bc[c].motionframe, ac[c].motionframe);
      EXPECT_EQ(bc[c].motiondir, ac[c].motiondir);
      EXPECT_NEAR(bc[c].value, ac[c].value, kTol);
    }
  }
  // controllers: the thesis' names come back ("<dir>-controller" after their first output)
  ASSERT_EQ(got.controllers.size(), want.controllers.size());
  for (const ImpedanceParamsSpec& c : want.controllers) {
    const ImpedanceParamsSpec* g = got.FindController(c.id);
    ASSERT_NE(g, nullptr) << c.id;
    EXPECT_NEAR(g->M, c.M, kTol) << c.id;
    EXPECT_NEAR(g->D, c.D, kTol) << c.id;
  }
  // frames and tools: the station's, as the project binds them (f1 -> fixture_corner in the
  // robot base, tool1 -> gripper_left on the flange)
  ASSERT_EQ(got.frames.size(), 1u);
  EXPECT_EQ(got.frames[0].id, "f1");
  const Isometry3 X_WB = p.station.RobotPlacement("yumi").X_WB;
  ExpectPose(X_WB.inverse() * p.station.NominalFramePose("fixture_corner"), got.frames[0].X_RF, "f1");
  ASSERT_EQ(got.tools.size(), 1u);
  EXPECT_EQ(got.tools[0].id, "tool1");
  ExpectPose(p.station.FindTool("gripper_left")->X_ET, got.tools[0].X_ET, "tool1");

  // and the machine generated from it is the one the project runs
  const StateMachine again = GenerateStateMachine(got);
  const StateMachine& runs = *skills[0].instruction->skill;
  ASSERT_EQ(again.states.size(), runs.states.size());
  for (size_t s = 0; s < runs.states.size(); ++s) {
    for (int i = 0; i < 6; ++i) {
      EXPECT_EQ(again.states[s].outputs[i].kind, runs.states[s].outputs[i].kind) << s << " " << i;
      EXPECT_NEAR(again.states[s].outputs[i].value, runs.states[s].outputs[i].value, kTol);
      EXPECT_NEAR(again.states[s].outputs[i].M, runs.states[s].outputs[i].M, kTol);
      EXPECT_NEAR(again.states[s].outputs[i].D, runs.states[s].outputs[i].D, kTol);
    }
    ASSERT_EQ(again.states[s].transitions.size(), 1u);
    EXPECT_EQ(again.states[s].transitions[0].target, runs.states[s].transitions[0].target);
    EXPECT_EQ(again.states[s].transitions[0].when.Describe(), runs.states[s].transitions[0].when.Describe());
  }
}

TEST(CodegenSkillSpec, SnapfitIsNotAGuardedMotionSequence) {
  const Project p = LoadProject(test::StockProject("snapfit-yumi"));
  const SkillSpecExport e = ToSkillSpec(*CollectSkills(p).at(0).instruction->skill);
  EXPECT_FALSE(e.spec);
  EXPECT_EQ(e.why_not, "state approach: the transition waits for travel z <= -3.00 mm, not a force threshold");
  const std::vector<GeneratedFile> files = GenerateCode(p);
  EXPECT_EQ(test::FindFile(files, "skills/snapfit.skill.xml"), nullptr);
  ASSERT_NE(test::FindFile(files, "skills/snapfit.scxml"), nullptr);
  const GeneratedFile* readme = test::FindFile(files, "README.txt");
  ASSERT_NE(readme, nullptr);
  EXPECT_NE(readme->content.find("skills/snapfit.skill.xml\n  not generated"), std::string::npos)
      << readme->content;
}

TEST(CodegenSkillSpec, TwoArmSkillsAreNotExported) {
  const Project p = LoadProject(test::StockProject("dual-arm-lift-yumi"));
  const SkillSpecExport e = ToSkillSpec(*CollectSkills(p).at(0).instruction->skill);
  EXPECT_FALSE(e.spec);
  EXPECT_NE(e.why_not.find("two-arm"), std::string::npos) << e.why_not;
}

}  // namespace
}  // namespace fc::codegen
