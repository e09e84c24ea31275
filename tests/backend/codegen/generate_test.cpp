// `forcecell generate`: the files it writes and its errors (InputError, exit code 2).

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "backend/codegen/generate.h"
#include "backend/codegen/skill_instances.h"
#include "station/errors.h"
#include "station/xml_util.h"
#include "tests/backend/codegen/test_util.h"

namespace fc::codegen {
namespace {

namespace fs = std::filesystem;

// Runs the CLI; returns its exit code and puts stdout+stderr into *output.
int RunCli(const std::string& args, std::string* output) {
  const std::string cmd = std::string(FC_CLI_PATH) + " " + args + " 2>&1";
  FILE* f = popen(cmd.c_str(), "r");
  if (f == nullptr) return -1;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, f)) > 0) output->append(buf, n);
  const int status = pclose(f);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

bool HaveCli() { return std::string(FC_CLI_PATH).size() > 0 && fs::exists(FC_CLI_PATH); }

TEST(CodegenGenerate, FilesForEveryPart) {
  const Project p = LoadProject(test::StockProject("box-in-fixture"));
  const std::vector<GeneratedFile> files = GenerateCode(p);
  for (const char* path : {"program.xml", "skills/box_in_fixture.scxml", "skills/box_in_fixture.skill.xml",
                           "rapid/T_ROB_L/box-in-fixture.mod", "README.txt"})
    EXPECT_NE(test::FindFile(files, path), nullptr) << path;
  const std::string& readme = test::FindFile(files, "README.txt")->content;
  EXPECT_EQ(readme.find("Not generated"), std::string::npos) << readme;
}

TEST(CodegenGenerate, CliWritesTheFiles) {
  if (!HaveCli()) GTEST_SKIP() << "forcecell not built";
  const fs::path out = fs::path(::testing::TempDir()) / "fc_codegen_cli";
  fs::remove_all(out);
  std::string output;
  ASSERT_EQ(RunCli("generate " + test::StockProject("snapfit-yumi") + " --out " + out.string(), &output), 0)
      << output;
  EXPECT_TRUE(fs::exists(out / "program.xml"));
  EXPECT_TRUE(fs::exists(out / "skills" / "snapfit.scxml"));
  EXPECT_FALSE(fs::exists(out / "skills" / "snapfit.skill.xml"));
  EXPECT_TRUE(fs::exists(out / "rapid" / "T_ROB_L" / "snapfit-yumi.mod"));
  EXPECT_NE(xmlio::ReadFile((out / "README.txt").string()).find("not generated"), std::string::npos);
}

TEST(CodegenGenerate, UnknownProjectIsAnInputErrorAndExitCode2) {
  const std::string missing = (fs::path(::testing::TempDir()) / "no-such-project").string();
  EXPECT_THROW(LoadProject(missing), InputError);
  if (!HaveCli()) GTEST_SKIP() << "forcecell not built";
  std::string output;
  EXPECT_EQ(RunCli("generate " + missing + " --out " + ::testing::TempDir() + "/x", &output), 2);
  EXPECT_NE(output.find("error: "), std::string::npos) << output;
  EXPECT_NE(output.find("no-such-project: cannot read file"), std::string::npos) << output;
}

TEST(CodegenGenerate, UnwritableOutputIsAnInputError) {
  const Project p = LoadProject(test::StockProject("box-in-fixture"));
  EXPECT_THROW(WriteGeneratedFiles(GenerateCode(p), "/proc/forcecell-cannot-write-here"), InputError);
}


// Skills inside a <task> or a <parallel>'s sequence are generated like top-level ones, with
// their bindings (the estop has all of its skills there).
TEST(CodegenGenerate, SkillsInTasksAndParallelSequencesAreGeneratedWithTheirBindings) {
  const Project p = LoadProject(test::StockProject("estop"));
  const std::vector<SkillInstance> skills = CollectSkills(p);
  std::vector<std::string> names;
  for (const SkillInstance& s : skills) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"check_orientation", "align", "peg_in_hole", "lift_turn", "screw_nut",
                                             "box_in_fixture", "snapfit"}));
  const SkillInstance& snapfit = skills.back();
  ASSERT_EQ(snapfit.bindings().size(), 2u);
  EXPECT_FALSE(snapfit.bindings()[0].is_tool);
  EXPECT_EQ(snapfit.bindings()[0].id, "f1");
  EXPECT_EQ(snapfit.bindings()[0].to, "slot_f1");
  EXPECT_TRUE(snapfit.bindings()[1].is_tool);
  EXPECT_EQ(snapfit.bindings()[1].to, "switch_tip_long");
  for (const SkillInstance& s : skills) EXPECT_FALSE(s.bindings().empty()) << s.name;
  const std::vector<GeneratedFile> files = GenerateCode(p);
  for (const std::string& n : names)
    EXPECT_NE(test::FindFile(files, "skills/" + n + ".scxml"), nullptr) << n;
  // program.xml binds the snapfit in the left arm's sequence to the long tool's switch tip
  const std::string& program = test::FindFile(files, "program.xml")->content;
  EXPECT_NE(program.find("bound_to=\"switch_tip_long\""), std::string::npos);
}

// program.xml: the skill an <if> names carries its id, and each instruction inside the <if>
// carries if="<id>=<state>"; those outside carry none.
TEST(CodegenGenerate, ProgramXmlMarksTheInstructionsOfAnIf) {
  const Project p = LoadProject(test::StockProject("check-orientation-yumi"));
  const std::vector<GeneratedFile> files = GenerateCode(p);
  const std::string& x = test::FindFile(files, "program.xml")->content;
  EXPECT_NE(x.find("name=\"check_orientation\" id=\"orientation\""), std::string::npos) << x;
  auto count = [&](const std::string& what) {
    int n = 0;
    for (size_t at = x.find(what); at != std::string::npos; at = x.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("if=\"orientation=peg-at-max\""), 2);  // lift, set back
  EXPECT_EQ(count("if=\"orientation=peg-at-min\""), 3);  // lift, turn, set down
  EXPECT_NE(x.find("target=\"case_turned_on_plate\""), std::string::npos);
  EXPECT_EQ(x.find("if=\"orientation=peg-at-min\" target=\"retract_left\""), std::string::npos);
  EXPECT_EQ(x.find("line=\"33\" arm=\"yumi/left\" if="), std::string::npos);  // the retract after both
}

}  // namespace
}  // namespace fc::codegen
