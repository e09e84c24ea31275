// End-to-end: the stock project runs headless and succeeds; bad input through the CLI gives
// exit code 2 and a message with file:line; the same seed gives an identical log.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "backend/service/report.h"
#include "backend/skills/executor.h"

namespace fc {
namespace {

namespace fs = std::filesystem;
const std::string kProject = std::string(FC_SOURCE_DIR) + "/projects/box-in-fixture";

const RunResult& SeedOneRun() {
  static const RunResult r = [] {
    const Project p = LoadProject(kProject);
    RunOptions o;
    o.seed = 1;
    return RunProject(p, SimCell::Create(p.station), o);
  }();
  return r;
}

TEST(BoxInFixtureTest, SucceedsWithTheThesisStateSequence) {
  const RunResult& r = SeedOneRun();
  EXPECT_TRUE(r.success) << r.outcome;
  std::vector<std::string> names;
  for (const StepRecord& s : r.steps) names.push_back(s.name);
  const std::vector<std::string> expected = {
      "movej box_above",  "movel box_grasp",        "grip gray_box", "movel box_above",
      "movel fixture_above", "movel fixture_approach", "z-search",     "y-search",
      "x-search",         "release",                "movel fixture_retract"};
  EXPECT_EQ(names, expected);
  // Each guarded motion ended by crossing its threshold in the right direction.
  for (const StepRecord& s : r.steps) {
    if (s.kind != "skill") continue;
    if (s.threshold > 0)
      EXPECT_GE(s.signal, s.threshold) << s.name;
    else
      EXPECT_LE(s.signal, s.threshold) << s.name;
    EXPECT_GT(s.t_end, s.t_start + 0.04) << s.name;
  }
}

TEST(BoxInFixtureTest, ContactForcesStayWithinTheSafetyLimit) {
  const RunResult& r = SeedOneRun();
  EXPECT_LT(r.peak_contact_force, 40.0);
  EXPECT_GT(r.peak_contact_force, 3.0);  // there was contact
}

TEST(BoxInFixtureTest, BoxIsSeatedInTheCornerBySimulatorTruth) {
  const RunResult& r = SeedOneRun();
  ASSERT_EQ(r.criteria.size(), 1u);
  EXPECT_LT(r.criteria[0].position_error, 0.0005);
  EXPECT_LT(r.criteria[0].rotation_error, 2.0 * M_PI / 180.0);
}

TEST(BoxInFixtureTest, PositionControlAloneWouldNotSeatTheBox) {
  // Without the skill (the part's pose uncertainty unresolved) the box ends up off target:
  // the drawn initial offset of seed 1 is several millimetres.
  const RunResult& r = SeedOneRun();
  ASSERT_FALSE(r.initial_part_poses.empty());
  const Project p = LoadProject(kProject);
  const Vector3 d = r.initial_part_poses[0].second.translation() - p.station.FindPart("gray_box")->X_WP.translation();
  EXPECT_GT(d.head<2>().norm(), 0.0005);
}

TEST(BoxInFixtureTest, SameSeedGivesIdenticalSignals) {
  const Project p = LoadProject(kProject);
  const auto cell = SimCell::Create(p.station);
  RunOptions o;
  o.seed = 3;
  const std::string a = SignalsCsv(RunProject(p, cell, o));
  const std::string b = SignalsCsv(RunProject(p, cell, o));
  EXPECT_EQ(a, b);
  o.seed = 4;
  EXPECT_NE(a, SignalsCsv(RunProject(p, cell, o)));
}

// ---- CLI ---------------------------------------------------------------------------------

struct CliResult {
  int code = -1;
  std::string output;
};

CliResult RunCli(const std::string& args) {
  const std::string cmd = std::string(FC_CLI_PATH) + " " + args + " 2>&1";
  CliResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf{};
  while (fgets(buf.data(), buf.size(), pipe)) r.output += buf.data();
  const int status = pclose(pipe);
  r.code = WEXITSTATUS(status);
  return r;
}

// A copy of the stock project with one file edited; *line is the edited line (1-based).
std::string BrokenProject(const std::string& name, const std::string& file,
                          const std::string& from, const std::string& to, int* line = nullptr) {
  const fs::path dir = fs::temp_directory_path() / ("fc_broken_" + name);
  fs::remove_all(dir);
  fs::copy(kProject, dir, fs::copy_options::recursive);
  std::ifstream in(dir / file);
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (line) *line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  text.replace(at, from.size(), to);
  std::ofstream(dir / file) << text;
  return dir.string();
}

TEST(CliTest, RunWritesReportAndExitsZero) {
  const fs::path out = fs::temp_directory_path() / "fc_cli_run";
  fs::remove_all(out);
  const CliResult r = RunCli("run " + kProject + " --out " + out.string() + " --seed 1");
  EXPECT_EQ(r.code, 0) << r.output;
  for (const char* f : {"report.json", "signals.csv", "forces.png"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  std::ifstream in(out / "report.json");
  std::stringstream s;
  s << in.rdbuf();
  for (const char* key : {"\"success\": true", "\"outcome\"", "\"cycle_time_s\"", "\"states\"",
                          "\"peak_contact_force_N\"", "\"seed\": 1", "\"version\""})
    EXPECT_NE(s.str().find(key), std::string::npos) << key;
}

TEST(CliTest, AGraphOnlyFolderIsPlannedRunGeneratedAndItsSkillsRunsRecorded) {
  // projects/snapfit-graph-yumi has a station.xml with an <assembly> and no project.xml.
  const fs::path dir = fs::temp_directory_path() / "fc_cli_graph";
  fs::remove_all(dir);
  const std::string project = std::string(FC_SOURCE_DIR) + "/projects/snapfit-graph-yumi";
  const std::string lib = (dir / "lib.db").string();
  CliResult r = RunCli("run " + project + " --out " + (dir / "run").string() + " --library " + lib);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("planned from the assembly graph: " + (dir / "run" / "planned").string()), std::string::npos)
      << r.output;
  EXPECT_TRUE(fs::exists(dir / "run" / "planned" / "project.xml"));
  // the run is recorded for both library skills it ran
  EXPECT_NE(r.output.find("library " + lib + ": box_in_fixture v1: 1 run, 100 % succeeded"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("library " + lib + ": snapfit v1: 1 run, 100 % succeeded"), std::string::npos) << r.output;
  r = RunCli("library show snapfit --library " + lib);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("1 runs"), std::string::npos) << r.output;
  // generate plans it the same way
  r = RunCli("generate " + project + " --out " + (dir / "gen").string() + " --library " + lib);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "gen" / "planned" / "project.xml"));
  EXPECT_TRUE(fs::exists(dir / "gen" / "program.xml"));
  fs::remove_all(dir);
}

TEST(CliTest, LearnFileIsCreatedWithItsFolderAndReadBack) {
  // --learn on single runs: the first creates the file (and its folder) after the report, the
  // second reads it and adds its contacts.
  const fs::path dir = fs::temp_directory_path() / "fc_cli_learn";
  fs::remove_all(dir);
  const std::string project = std::string(FC_SOURCE_DIR) + "/projects/snapfit-yumi";
  const fs::path learn = dir / "nested" / "searches.txt";
  for (int run = 1; run <= 2; ++run) {
    const CliResult r = RunCli("run " + project + " --out " + (dir / "out").string() + " --seed " +
                               std::to_string(run) + " --learn " + learn.string());
    EXPECT_EQ(r.code, 0) << r.output;
    EXPECT_TRUE(fs::exists(dir / "out" / "report.json"));
  }
  std::ifstream in(learn);
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_NE(s.str().find("\"snapfit/y-search\" n=2 "), std::string::npos) << s.str();
}

TEST(CliTest, EverySubcommandHasHelp) {
  for (const char* c : {"--help", "run --help", "skill --help", "skill validate --help"}) {
    const CliResult r = RunCli(c);
    EXPECT_EQ(r.code, 0) << c;
    EXPECT_NE(r.output.find("Usage"), std::string::npos) << c;
  }
}

TEST(CliTest, UsageErrorsExitTwo) {
  EXPECT_EQ(RunCli("run").code, 2);
  EXPECT_EQ(RunCli("frobnicate").code, 2);
  EXPECT_EQ(RunCli("run " + kProject + " --out /tmp/x --trials 0").code, 2);
}

struct BadCase {
  const char* name;
  const char* file;
  const char* from;
  const char* to;
  const char* expect;  // regex the message must match; {LINE} is the edited line
};

class CliBadInputTest : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliBadInputTest, ExitsTwoWithFileAndLine) {
  const BadCase& c = GetParam();
  int line = 0;
  const std::string dir = BrokenProject(c.name, c.file, c.from, c.to, &line);
  const CliResult r = RunCli("run " + dir + " --out " + dir + "/out");
  EXPECT_EQ(r.code, 2) << r.output;
  const std::string expect =
      std::regex_replace(std::string(c.expect), std::regex(R"(\{LINE\})"), std::to_string(line));
  EXPECT_TRUE(std::regex_search(r.output, std::regex(expect))) << r.output << "\nexpected: " << expect;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadInputTest,
    ::testing::Values(
        BadCase{"station_malformed", "station.xml", "</station>", "</statio>",
                R"(station\.xml:\d+: .*malformed XML)"},
        BadCase{"station_unknown_element", "station.xml", "<robot name", "<robto name",
                R"(station\.xml:{LINE}: station/robto: unknown element)"},
        BadCase{"station_bad_number", "station.xml", "mass=\"0.06\"", "mass=\"sixty\"",
                R"(station\.xml:{LINE}: .*@mass: not a number)"},
        BadCase{"urdf_missing", "station.xml", "resource:robots/yumi/yumi.urdf", "nowhere.urdf",
                R"(nowhere\.urdf)"},
        BadCase{"skill_missing_unit", "skills/box_in_fixture.xml",
                "<searchVelocity unit=\"mm/s\">-30", "<searchVelocity>-30",
                R"(box_in_fixture\.xml:{LINE}: .*unit)"},
        BadCase{"skill_unknown_motiondir", "skills/box_in_fixture.xml", "<motiondir>z</motiondir>",
                "<motiondir>w</motiondir>", R"(box_in_fixture\.xml:{LINE}: .*motiondir)"},
        BadCase{"skill_unknown_controller", "skills/box_in_fixture.xml",
                "<controllerId>z-controller</controllerId>", "<controllerId>q-controller</controllerId>",
                R"(box_in_fixture\.xml:{LINE}: .*controllerId)"},
        BadCase{"skill_non_numeric", "skills/box_in_fixture.xml", "<threshold unit=\"N\">3<",
                "<threshold unit=\"N\">three<", R"(box_in_fixture\.xml:{LINE}: .*threshold)"},
        BadCase{"project_unknown_frame", "project.xml", "target=\"box_grasp\"",
                "target=\"box_grsap\"", R"(project\.xml:{LINE}: .*unknown station frame 'box_grsap')"}));

// A skill that cannot reach its threshold ends the task: exit code 1, the reason in the
// report, the arm handed back and the program stopped.
TEST(CliTest, SkillTimeoutFailsTheTaskWithTheReason) {
  const std::string dir = BrokenProject("skill_timeout", "skills/box_in_fixture.xml",
                                        "<Action id=\"z-search\" tool=\"tool1\">",
                                        "<Action id=\"z-search\" tool=\"tool1\">\n"
                                        "    <timeout unit=\"s\">0.5</timeout>");
  // Search upwards, away from the fixture: no contact, so the timeout fires.
  std::ifstream in(dir + "/skills/box_in_fixture.xml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const std::string down = "<searchVelocity unit=\"mm/s\">-30<";
  text.replace(text.find(down), down.size(), "<searchVelocity unit=\"mm/s\">30<");
  std::ofstream(dir + "/skills/box_in_fixture.xml") << text;
  const CliResult r = RunCli("run " + dir + " --out " + dir + "/out");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("skill box_in_fixture: timeout: state z-search ran 0.5 s"),
            std::string::npos) << r.output;
  std::ifstream rep(dir + "/out/report.json");
  std::stringstream j;
  j << rep.rdbuf();
  EXPECT_NE(j.str().find("\"success\": false"), std::string::npos);
  EXPECT_EQ(j.str().find("\"release\""), std::string::npos);  // the program stopped
}

// A threshold of the wrong sign never fires while pushing down: the always-on safety force
// limit stops the skill.
TEST(CliTest, SafetyForceLimitStopsAPushThatNeverMeetsItsThreshold) {
  const std::string dir = BrokenProject("skill_force_limit", "skills/box_in_fixture.xml",
                                        "<threshold unit=\"N\">3</threshold>",
                                        "<threshold unit=\"N\">-3</threshold>");
  const CliResult r = RunCli("run " + dir + " --out " + dir + "/out");
  EXPECT_EQ(r.code, 1) << r.output;
  EXPECT_NE(r.output.find("safety force limit"), std::string::npos) << r.output;
}

TEST(CliTest, BadUrdfExitsTwoWithLine) {
  const fs::path dir = fs::temp_directory_path() / "fc_bad_urdf";
  fs::remove_all(dir);
  fs::copy(kProject, dir, fs::copy_options::recursive);
  fs::copy_file(std::string(FC_SOURCE_DIR) + "/resources/robots/yumi/yumi.urdf", dir / "yumi.urdf");
  std::ifstream in(dir / "yumi.urdf");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  text.replace(text.find("gear_ratio=\"100\""), 16, "gear_ratio=\"lots\"");
  std::ofstream(dir / "yumi.urdf") << text;
  std::ifstream st(dir / "station.xml");
  std::stringstream ss;
  ss << st.rdbuf();
  std::string station = ss.str();
  station.replace(station.find("resource:robots/yumi/yumi.urdf"), 30, "yumi.urdf");
  std::ofstream(dir / "station.xml") << station;
  const CliResult r = RunCli("run " + dir.string() + " --out " + (dir / "out").string());
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(yumi\.urdf:\d+: .*gear_ratio)"))) << r.output;
}

TEST(CliTest, SkillValidateThesisListingAndBadFile) {
  EXPECT_EQ(RunCli(std::string("skill validate ") + FC_TEST_DATA_DIR + "/skills/thesis_box_in_fixture.xml").code, 0);
  const CliResult r = RunCli(std::string("skill validate ") + FC_TEST_DATA_DIR + "/skills/bad/multiple_problems.xml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("3 problem(s)"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace fc
