// Golden files of the generated program.xml and RAPID modules (tests/data/codegen/<project>/).
// FC_UPDATE_GOLDEN=1 rewrites them from the current generator; review the diff.

#include <gtest/gtest.h>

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

void CheckGolden(const std::string& project_name) {
  const Project p = LoadProject(test::StockProject(project_name));
  const std::vector<GeneratedFile> files = GenerateCode(p);
  const fs::path dir = fs::path(FC_TEST_DATA_DIR) / "codegen" / project_name;
  const bool update = std::getenv("FC_UPDATE_GOLDEN") && std::string(std::getenv("FC_UPDATE_GOLDEN")) == "1";
  int compared = 0;
  for (const GeneratedFile& f : files) {
    if (f.path != "program.xml" && f.path.rfind("rapid/", 0) != 0) continue;
    const fs::path golden = dir / f.path;
    ++compared;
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
  EXPECT_GE(compared, 2) << "program.xml and at least one RAPID module";
  // no stale golden files: every checked-in one is still generated
  if (!update && fs::exists(dir))
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      if (!e.is_regular_file()) continue;
      const std::string rel = fs::relative(e.path(), dir).generic_string();
      EXPECT_NE(test::FindFile(files, rel), nullptr) << rel << " is no longer generated";
    }
}

TEST(CodegenGolden, SnapfitYumi) { CheckGolden("snapfit-yumi"); }

TEST(CodegenGolden, DualArmLiftYumi) { CheckGolden("dual-arm-lift-yumi"); }

TEST(CodegenGolden, GeneratingTwiceGivesTheSameText) {
  const Project p = LoadProject(test::StockProject("dual-arm-lift-yumi"));
  const std::vector<GeneratedFile> a = GenerateCode(p), b = GenerateCode(p);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].path, b[i].path);
    EXPECT_EQ(a[i].content, b[i].content) << a[i].path;
  }
}

}  // namespace
}  // namespace fc::codegen
