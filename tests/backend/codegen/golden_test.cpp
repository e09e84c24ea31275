// Golden files of the generated program.xml and RAPID modules, and of the SCXML and
// SkillSpecification exports (tests/data/codegen/<project>/). FC_UPDATE_GOLDEN=1 rewrites
// them from the current generator; review the diff. And the thesis 6.2 snapfit planned from
// its assembly graph, generated.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "backend/codegen/generate.h"
#include "station/xml_util.h"
#include "tests/backend/codegen/test_util.h"

namespace fc::codegen {
namespace {

namespace fs = std::filesystem;

// "line N: expected ... got ..." for the first line that differs.
std::string FirstDifference(const std::string& want, const std::string& got) {
  std::istringstream a(want), b(got);
  std::string la, lb;
  for (int n = 1;; ++n) {
    const bool ha = static_cast<bool>(std::getline(a, la));
    const bool hb = static_cast<bool>(std::getline(b, lb));
    if (!ha && !hb) return "";
    if (!ha || !hb || la != lb)
      return "line " + std::to_string(n) + ":\n  golden:    " + (ha ? la : "<end>") +
             "\n  generated: " + (hb ? lb : "<end>");
  }
}

// "program.xml", "rapid/*", "skills/*.scxml": the path itself, or the part before '*' at the
// start of the path and the part after it at its end.
bool Matches(const std::string& pattern, const std::string& path) {
  const size_t star = pattern.find('*');
  if (star == std::string::npos) return path == pattern;
  const std::string head = pattern.substr(0, star), tail = pattern.substr(star + 1);
  return path.size() >= head.size() + tail.size() && path.compare(0, head.size(), head) == 0 &&
         path.compare(path.size() - tail.size(), tail.size(), tail) == 0;
}

// Compares the generated files that match one of `patterns` (each at least one) with the
// golden files.
void CheckGolden(const std::string& project_name, const std::vector<std::string>& patterns) {
  const Project p = LoadProject(test::StockProject(project_name));
  const std::vector<GeneratedFile> files = GenerateCode(p);
  const fs::path dir = fs::path(FC_TEST_DATA_DIR) / "codegen" / project_name;
  const bool update = std::getenv("FC_UPDATE_GOLDEN") && std::string(std::getenv("FC_UPDATE_GOLDEN")) == "1";
  std::vector<int> compared(patterns.size(), 0);
  for (const GeneratedFile& f : files) {
    bool selected = false;
    for (size_t i = 0; i < patterns.size(); ++i)
      if (Matches(patterns[i], f.path)) {
        ++compared[i];
        selected = true;
      }
    if (!selected) continue;
    const fs::path golden = dir / f.path;
    if (update) {
      fs::create_directories(golden.parent_path());
      std::ofstream(golden, std::ios::binary) << f.content;
      continue;
    }
    ASSERT_TRUE(fs::exists(golden)) << golden << " is missing (FC_UPDATE_GOLDEN=1 writes it)";
    const std::string want = xmlio::ReadFile(golden.string());
    EXPECT_TRUE(want == f.content) << f.path << " differs from " << golden << " at "
                               << FirstDifference(want, f.content)
                               << "\n(FC_UPDATE_GOLDEN=1 regenerates the golden files)";
  }
  for (size_t i = 0; i < patterns.size(); ++i)
    EXPECT_GE(compared[i], 1) << project_name << " generates no " << patterns[i];
  // no stale golden files: every checked-in one is still generated
  if (!update && fs::exists(dir))
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      if (!e.is_regular_file()) continue;
      const std::string rel = fs::relative(e.path(), dir).generic_string();
      EXPECT_NE(test::FindFile(files, rel), nullptr) << rel << " is no longer generated";
    }
}

TEST(CodegenGolden, SnapfitYumi) { CheckGolden("snapfit-yumi", {"program.xml", "rapid/*"}); }

TEST(CodegenGolden, DualArmLiftYumi) { CheckGolden("dual-arm-lift-yumi", {"program.xml", "rapid/*"}); }

// The three guarded motions of thesis 3.3 as SCXML and as the thesis' SkillSpecification.
TEST(CodegenGolden, BoxInFixtureScxmlAndSkillSpecification) {
  CheckGolden("box-in-fixture", {"skills/*.scxml", "skills/*.skill.xml"});
}

TEST(CodegenGolden, GeneratingTwiceGivesTheSameText) {
  const Project p = LoadProject(test::StockProject("dual-arm-lift-yumi"));
  const std::vector<GeneratedFile> a = GenerateCode(p), b = GenerateCode(p);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].path, b[i].path);
    EXPECT_EQ(a[i].content, b[i].content) << a[i].path;
  }
}

// The statements of PROC `name` in a RAPID module ("" when it has none).
std::string RapidProc(const std::string& module, const std::string& name) {
  const size_t b = module.find("  PROC " + name + "()\n");
  if (b == std::string::npos) return "";
  const size_t e = module.find("  ENDPROC\n", b);
  return module.substr(b, e == std::string::npos ? std::string::npos : e - b);
}

// Thesis 6.2's example from its assembly graph (projects/snapfit-graph-yumi holds only a
// station.xml): planned by `forcecell plan`, i.e. PlanAssembly with the default library as in
// assembly_planner_test.cpp (this suite does not link the library), then generated here.
TEST(CodegenPlanned, TheThesisSnapfitGraphGivesProgramAnScxmlPerSkillAndRapid) {
  const std::string cli = FC_CLI_PATH;
  if (cli.empty() || !fs::exists(cli)) GTEST_SKIP() << "forcecell not built";
  const fs::path dir = fs::path(::testing::TempDir()) / "fc_codegen_planned_snapfit";
  fs::remove_all(dir);
  const std::string cmd = std::string("FORCECELL_RESOURCE_DIR=") + FC_SOURCE_DIR + "/resources " + cli +
                          " plan " + FC_SOURCE_DIR + "/projects/snapfit-graph-yumi/station.xml --out " +
                          (dir / "planned").string() + " --name snapfit-graph --library " +
                          (dir / "library.db").string() + " 2>&1";
  std::string output;
  FILE* f = popen(cmd.c_str(), "r");
  ASSERT_NE(f, nullptr) << cmd;
  char buf[4096];
  for (size_t n; (n = fread(buf, 1, sizeof buf, f)) > 0;) output.append(buf, n);
  const int status = pclose(f);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd << "\n" << output;

  const Project p = LoadProject((dir / "planned").string());
  int skills = 0;
  for (const Instruction& in : p.program) skills += in.kind == Instruction::Kind::kSkill;
  EXPECT_EQ(skills, 2);  // box_in_fixture, then snapfit onto the box it placed
  const std::vector<GeneratedFile> files = GenerateCode(p);
  EXPECT_NE(test::FindFile(files, "program.xml"), nullptr);
  int scxml = 0;
  for (const GeneratedFile& g : files) scxml += Matches("skills/*.scxml", g.path);
  EXPECT_EQ(scxml, skills);
  for (const char* name : {"box_in_fixture", "snapfit"})
    EXPECT_NE(test::FindFile(files, std::string("skills/") + name + ".scxml"), nullptr) << name;

  const GeneratedFile* rapid = test::FindFile(files, "rapid/T_ROB_L/snapfit-graph.mod");
  ASSERT_NE(rapid, nullptr) << "no RAPID module of the left arm";
  // in main the snapfit is a call of its hand-over stub, after the box is in the fixture
  const std::string main = RapidProc(rapid->content, "main");
  const size_t box = main.find("\n    Skill_box_in_fixture;\n");
  const size_t snap = main.find("\n    Skill_snapfit;\n");
  ASSERT_NE(snap, std::string::npos) << rapid->content;
  ASSERT_NE(box, std::string::npos) << rapid->content;
  EXPECT_LT(box, snap);
  EXPECT_NE(main.find("! --- sensor skill: snapfit (external controller, see skills/snapfit.scxml) ---"),
            std::string::npos)
      << main;
  EXPECT_NE(RapidProc(rapid->content, "Skill_snapfit"), "") << rapid->content;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fc::codegen
