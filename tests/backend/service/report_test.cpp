// Report tables, failure grouping and state plots on hand-built runs (no simulation).

#include "backend/service/report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>

#include "station/errors.h"

namespace fc {
namespace {

namespace fs = std::filesystem;

constexpr uint32_t kLeft = 0xff1f77b4u;   // first arm's bar colour
constexpr uint32_t kRight = 0xffff7f0eu;  // second arm's

std::string TempDir(const std::string& name) {
  const fs::path dir = fs::path(::testing::TempDir()) /
                       ("fc_report_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

StepRecord Native(const std::string& name, const std::string& arm, double t0, double t1,
                  const std::string& why = "done") {
  StepRecord s;
  s.name = name;
  s.kind = "native";
  s.arm = arm;
  s.t_start = t0;
  s.t_end = t1;
  s.fired_by = why;
  s.signal = NAN;
  return s;
}

StepRecord State(const std::string& name, const std::string& arm, double t0, double t1, int output,
                 double threshold, double signal, const std::string& why = "") {
  StepRecord s;
  s.name = name;
  s.kind = "skill";
  s.skill = "box_in_fixture";
  s.arm = arm;
  s.t_start = t0;
  s.t_end = t1;
  s.search_output = output;
  s.threshold = threshold;
  s.signal = signal;
  const char* axis[3] = {"x", "y", "z"};
  s.fired_by = why.empty() ? std::string("F_") + axis[output] + (threshold > 0 ? " >= " : " <= ") +
                                 std::to_string(threshold) + " N (f1)"
                           : why;
  return s;
}

// Left arm: two moves, the three-state skill, release, retract; the right arm moves once in
// parallel with the left arm's first moves.
RunResult TwoArmRun() {
  RunResult r;
  r.seed = 7;
  r.success = true;
  r.outcome = "succeeded";
  r.cycle_time_s = 3.1;
  r.peak_contact_force = 8.5;
  r.logged_arm = "yumi/left";
  r.logged_sensor = "table_ft";
  r.steps = {Native("movej box_above", "yumi/left", 0.0, 0.5),
             Native("movej right_home", "yumi/right", 0.3, 1.0),
             Native("movel fixture_approach", "yumi/left", 0.5, 1.2),
             State("z-search", "yumi/left", 1.2, 1.6, 2, 3.0, 4.1),
             State("y-search", "yumi/left", 1.6, 1.9, 1, 3.0, 3.4),
             State("x-search", "yumi/left", 1.9, 2.5, 0, -6.0, -6.3),
             Native("release", "yumi/left", 2.5, 2.7),
             Native("movel fixture_retract", "yumi/left", 2.7, 3.1)};
  CriterionResult c;
  c.part_frame = "box_corner";
  c.target_frame = "fixture_corner";
  c.position_error = 0.0002;
  c.tolerance = 0.0005;
  c.ok = true;
  r.criteria = {c};
  // signals every 4 ms: forces inside the skill only
  for (int k = 0; k <= 775; ++k) {
    RunSample s;
    s.t = 0.004 * k;
    s.step = 0;
    for (size_t i = 0; i < r.steps.size(); ++i)
      if (s.t >= r.steps[i].t_start) s.step = static_cast<int>(i);
    const bool in_skill = r.steps[s.step].kind == "skill";
    for (int i = 0; i < 6; ++i) {
      s.y[i] = in_skill ? 0.01 * std::sin(s.t + i) : NAN;
      s.yd[i] = s.F_y[i] = s.yd_d0[i] = s.ref[i] = in_skill ? std::cos(3.0 * s.t + i) : NAN;
    }
    s.F_S_S = Vector6::Constant(in_skill ? 2.0 * std::sin(5.0 * s.t) : 0.0);
    s.f_W = s.F_S_S.head<3>();
    s.ctrl.fill(in_skill ? 'F' : '-');
    r.samples.push_back(s);
  }
  return r;
}

// ---- signals.csv -----------------------------------------------------------------------------

TEST(SignalsCsv, LastColumnIsTheSimulatorsTrueContactForce) {
  RunResult r = TwoArmRun();
  for (size_t k = 0; k < r.samples.size(); ++k) r.samples[k].true_contact_force = 0.5 * k;
  std::istringstream csv(SignalsCsv(r));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.substr(line.rfind(',') + 1), "F_contact_true_N");
  const size_t columns = std::count(line.begin(), line.end(), ',');
  size_t k = 0;
  while (std::getline(csv, line)) {
    ASSERT_EQ(static_cast<size_t>(std::count(line.begin(), line.end(), ',')), columns) << k;
    EXPECT_DOUBLE_EQ(std::stod(line.substr(line.rfind(',') + 1)), 0.5 * k) << k;
    ++k;
  }
  EXPECT_EQ(k, r.samples.size());
}

// ---- timing table ----------------------------------------------------------------------------

TEST(SkillTimings, GroupSkillStatesAndKeepNativeStepsApart) {
  const RunResult r = TwoArmRun();
  const std::vector<SkillTiming> t = SkillTimings(r);
  ASSERT_EQ(t.size(), 6u);
  // expected rows, with their times written out from the steps above
  struct Row {
    const char* name;
    const char* kind;
    const char* arm;
    double t0, t1;
    int states, first;
  };
  const Row expected[] = {{"movej box_above", "native", "yumi/left", 0.0, 0.5, 1, 0},
                          {"movej right_home", "native", "yumi/right", 0.3, 1.0, 1, 1},
                          {"movel fixture_approach", "native", "yumi/left", 0.5, 1.2, 1, 2},
                          {"box_in_fixture", "skill", "yumi/left", 1.2, 2.5, 3, 3},
                          {"release", "native", "yumi/left", 2.5, 2.7, 1, 6},
                          {"movel fixture_retract", "native", "yumi/left", 2.7, 3.1, 1, 7}};
  for (size_t i = 0; i < t.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(t[i].name, expected[i].name);
    EXPECT_EQ(t[i].kind, expected[i].kind);
    EXPECT_EQ(t[i].arm, expected[i].arm);
    EXPECT_DOUBLE_EQ(t[i].t_start, expected[i].t0);
    EXPECT_DOUBLE_EQ(t[i].t_end, expected[i].t1);
    EXPECT_DOUBLE_EQ(t[i].duration, expected[i].t1 - expected[i].t0);
    EXPECT_EQ(t[i].states, expected[i].states);
    EXPECT_EQ(t[i].first_step, expected[i].first);
    EXPECT_TRUE(t[i].ok);
    EXPECT_EQ(t[i].outcome, "done");
  }
}

TEST(SkillTimings, SkillSpansOtherArmsStepsAndRevisitedStates) {
  RunResult r = TwoArmRun();
  // the right arm moves while the left arm's skill runs, and the skill revisits y-search
  r.steps.insert(r.steps.begin() + 4, Native("movel right_wait", "yumi/right", 1.3, 1.8));
  r.steps.insert(r.steps.begin() + 6, State("y-search", "yumi/left", 1.9, 2.0, 1, 3.0, 3.2));
  r.steps[7].t_start = 2.0;  // x-search after the second y-search
  const std::vector<SkillTiming> t = SkillTimings(r);
  ASSERT_EQ(t.size(), 7u);
  EXPECT_EQ(t[3].name, "box_in_fixture");
  EXPECT_EQ(t[3].states, 4);
  EXPECT_DOUBLE_EQ(t[3].t_start, 1.2);
  EXPECT_DOUBLE_EQ(t[3].t_end, 2.5);
  EXPECT_EQ(t[4].name, "movel right_wait");
  EXPECT_EQ(t[4].arm, "yumi/right");
}

TEST(TaskTimings, StepsOfATaskNameAreOneRowWithEveryArmThatRanThem) {
  RunResult r = TwoArmRun();
  auto tag = [&](size_t i, const char* task) { r.steps[i].task = task; };
  tag(0, "Pick box");               // left 0.0-0.5
  tag(2, "Pick box");               // left 0.5-1.2
  tag(1, "Home right");             // right 0.3-1.0
  for (size_t i = 3; i < 6; ++i) tag(i, "Box in fixture");  // the skill, 1.2-2.5
  tag(7, "Box in fixture");  // a second <task> of the same name: same row
  r.steps[4].arm = "yumi/left+yumi/right";  // a two-arm skill's step names both arms
  const std::vector<TaskTiming> t = TaskTimings(r);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0].name, "Pick box");
  EXPECT_DOUBLE_EQ(t[0].t_start, 0.0);
  EXPECT_DOUBLE_EQ(t[0].t_end, 1.2);
  EXPECT_EQ(t[0].steps, 2);
  EXPECT_EQ(t[0].arms, std::vector<std::string>{"yumi/left"});
  EXPECT_EQ(t[1].name, "Home right");
  EXPECT_DOUBLE_EQ(t[1].duration, 0.7);
  EXPECT_EQ(t[2].name, "Box in fixture");
  EXPECT_EQ(t[2].steps, 4);
  EXPECT_DOUBLE_EQ(t[2].t_start, 1.2);
  EXPECT_DOUBLE_EQ(t[2].t_end, 3.1);
  EXPECT_EQ(t[2].arms, (std::vector<std::string>{"yumi/left", "yumi/right"}));
  // steps outside every task (the release) are in no row
  for (const TaskTiming& row : t) EXPECT_TRUE(row.ok);
}

TEST(SkillTimings, ArmTotals) {
  const RunResult r = TwoArmRun();
  const std::vector<ArmTiming> a = ArmTimings(r);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].arm, "yumi/left");
  EXPECT_EQ(a[0].steps, 7);
  EXPECT_DOUBLE_EQ(a[0].t_start, 0.0);
  EXPECT_DOUBLE_EQ(a[0].t_end, 3.1);
  double busy = 0.0;
  for (const StepRecord& s : r.steps)
    if (s.arm == "yumi/left") busy += s.t_end - s.t_start;
  EXPECT_DOUBLE_EQ(a[0].busy, busy);
  EXPECT_NEAR(a[0].busy, 3.1 - 0.0, 1e-12);  // the left arm is never idle here
  EXPECT_EQ(a[1].arm, "yumi/right");
  EXPECT_EQ(a[1].steps, 1);
  EXPECT_DOUBLE_EQ(a[1].busy, 0.7);
}

TEST(SkillTimings, FailedStateIsTheSkillsOutcome) {
  RunResult r = TwoArmRun();
  const std::string why = "timeout: state y-search ran 10.0 s without F_y >= 3.00 N (last 0.52)";
  r.steps.resize(5);
  r.steps[4].t_end = 11.6;
  r.steps[4].fired_by = why;
  r.success = false;
  r.outcome = "skill box_in_fixture: " + why;
  r.cycle_time_s = 11.6;
  for (size_t i = 0; i < r.steps.size(); ++i) EXPECT_EQ(StepFailed(r, i), i == 4) << i;
  const std::vector<SkillTiming> t = SkillTimings(r);
  ASSERT_EQ(t.size(), 4u);
  EXPECT_FALSE(t[3].ok);
  EXPECT_EQ(t[3].outcome, "y-search: " + why);
  EXPECT_EQ(t[3].states, 2);
  EXPECT_DOUBLE_EQ(t[3].duration, 11.6 - 1.2);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(t[i].ok);
}

TEST(SkillTimings, AbortedAndUnfinishedNativeStepsFail) {
  RunResult r = TwoArmRun();
  r.success = false;
  r.outcome = "safety force limit during a native move: |F| = 41.000000 N";
  r.steps[2].fired_by = "aborted";
  r.steps.resize(3);
  EXPECT_TRUE(StepFailed(r, 2));
  EXPECT_FALSE(StepFailed(r, 0));
  EXPECT_EQ(SkillTimings(r)[2].outcome, "aborted");
  r.steps[2].fired_by = "gripper closed on nothing";
  EXPECT_TRUE(StepFailed(r, 2));
  // a run that completed every step but missed its criterion has no failed step
  RunResult missed = TwoArmRun();
  missed.success = false;
  missed.outcome = "failed: box_corner is 0.8 mm from fixture_corner (tolerance 0.5 mm)";
  for (size_t i = 0; i < missed.steps.size(); ++i) EXPECT_FALSE(StepFailed(missed, i)) << i;
}

// ---- failure grouping ----------------------------------------------------------------------

TEST(FailureGroup, NumbersCollapseNamesStay) {
  const std::string a =
      "skill box_in_fixture: timeout: state y-search ran 10.0 s without F_y >= 3.00 N (last 0.52)";
  const std::string b =
      "skill box_in_fixture: timeout: state y-search ran 12.5 s without F_y >= 2 N (last -0.13)";
  EXPECT_EQ(FailureGroup(a),
            "skill box_in_fixture: timeout: state y-search ran # s without F_y >= # N (last #)");
  EXPECT_EQ(FailureGroup(a), FailureGroup(b));
  // another state, another group
  EXPECT_NE(FailureGroup(a), FailureGroup("skill box_in_fixture: timeout: state x-search ran "
                                          "10.0 s without F_x <= -6.00 N (last 0.52)"));
  // digits inside names are part of the name
  EXPECT_EQ(FailureGroup("grip box2: in (f1) of y-search2, v1.2"),
            "grip box2: in (f1) of y-search2, v1.2");
  EXPECT_NE(FailureGroup("grip box2: the part is not between the fingers"),
            FailureGroup("grip box3: the part is not between the fingers"));
  EXPECT_EQ(FailureGroup("|F| = 41.250000 N, x=3, 1e-05 m, +.5 s, 10s"),
            "|F| = # N, x=#, # m, # s, #s");
  EXPECT_EQ(FailureGroup(""), "");
  EXPECT_EQ(FailureGroup("a - b . c"), "a - b . c");
}

RunResult Outcome(uint64_t seed, bool ok, const std::string& outcome, double cycle) {
  RunResult r;
  r.seed = seed;
  r.success = ok;
  r.outcome = ok ? "succeeded" : outcome;
  r.cycle_time_s = cycle;
  return r;
}

TEST(SummarizeTrials, GroupsFailuresWithSeedsAndCountsSuccessesOnly) {
  const std::string t = "skill s: timeout: state y-search ran 10.0 s without F_y >= 3.00 N (last ";
  const std::vector<RunResult> runs = {
      Outcome(1, true, "", 4.8),
      Outcome(2, false, t + "0.52)", 11.6),
      Outcome(3, true, "", 5.0),
      Outcome(4, false, "safety force limit during a native move: |F| = 41.2 N", 2.0),
      Outcome(5, false, t + "-0.10)", 11.7),
      Outcome(6, true, "", 4.9),
      Outcome(7, false, t + "1.00)", 11.5),
      Outcome(8, true, "", 5.3)};
  const TrialsSummary s = SummarizeTrials(runs);
  EXPECT_EQ(s.trials, 8);
  EXPECT_EQ(s.successes, 4);
  EXPECT_DOUBLE_EQ(s.success_rate, 0.5);
  ASSERT_EQ(s.failure_reasons.size(), 2u);
  EXPECT_EQ(s.failure_reasons[0].count, 3);
  EXPECT_EQ(s.failure_reasons[0].reason,
            "skill s: timeout: state y-search ran # s without F_y >= # N (last #)");
  EXPECT_EQ(s.failure_reasons[0].seeds, (std::vector<uint64_t>{2, 5, 7}));
  EXPECT_EQ(s.failure_reasons[0].example, t + "0.52)");
  EXPECT_EQ(s.failure_reasons[1].count, 1);
  EXPECT_EQ(s.failure_reasons[1].seeds, (std::vector<uint64_t>{4}));
  // statistics of the successes only: 4.8, 5.0, 4.9, 5.3
  EXPECT_EQ(s.cycle_times.size(), 4u);
  EXPECT_NEAR(s.cycle_mean, (4.8 + 5.0 + 4.9 + 5.3) / 4.0, 1e-12);
  EXPECT_NEAR(s.cycle_median, (4.9 + 5.0) / 2.0, 1e-12);
  EXPECT_DOUBLE_EQ(s.cycle_min, 4.8);
  EXPECT_DOUBLE_EQ(s.cycle_max, 5.3);
  double v = 0.0;
  for (double c : {4.8, 5.0, 4.9, 5.3}) v += (c - s.cycle_mean) * (c - s.cycle_mean);
  EXPECT_NEAR(s.cycle_std, std::sqrt(v / 3.0), 1e-12);
}

// ---- report.json -------------------------------------------------------------------------

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(RunReport, JsonHasTimingAndStepTablesAndNoTempFilesRemain) {
  Project p;
  p.name = "two-arm test";
  const RunResult r = TwoArmRun();
  const std::string dir = TempDir("json");
  const ReportFiles f = WriteRunReport(p, r, dir);
  for (const std::string& file : {f.json, f.csv, f.png, f.states_png, f.html})
    EXPECT_TRUE(fs::exists(file)) << file;
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
  const nlohmann::json j = ReadJson(f.json);
  const std::vector<SkillTiming> t = SkillTimings(r);
  ASSERT_EQ(j["skills"].size(), t.size());
  const nlohmann::json& skill = j["skills"][3];
  EXPECT_EQ(skill["name"], "box_in_fixture");
  EXPECT_EQ(skill["arm"], "yumi/left");
  EXPECT_EQ(skill["states"], 3);
  EXPECT_DOUBLE_EQ(skill["start_s"].get<double>(), 1.2);
  EXPECT_DOUBLE_EQ(skill["end_s"].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(skill["duration_s"].get<double>(), 2.5 - 1.2);
  EXPECT_EQ(skill["outcome"], "done");
  ASSERT_EQ(j["arms"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["arms"][1]["busy_s"].get<double>(), 0.7);
  ASSERT_EQ(j["states"].size(), r.steps.size());
  const nlohmann::json& x = j["states"][5];
  EXPECT_EQ(x["name"], "x-search");
  EXPECT_EQ(x["arm"], "yumi/left");
  EXPECT_EQ(x["signal"], "F_x");
  EXPECT_DOUBLE_EQ(x["signal_value"].get<double>(), -6.3);
  EXPECT_DOUBLE_EQ(x["threshold"].get<double>(), -6.0);
  EXPECT_EQ(x["fired_by"], r.steps[5].fired_by);
  EXPECT_TRUE(j["states"][0]["ok"].get<bool>());
}

TEST(RunReport, SkillStateWithoutSearchOutputDoesNotBreakTheReport) {
  Project p;
  p.name = "no search output";
  RunResult r = TwoArmRun();
  r.steps[3].search_output = -1;
  const ReportFiles f = WriteRunReport(p, r, TempDir("nosearch"));
  EXPECT_EQ(ReadJson(f.json)["states"][3]["signal"], "");
}

TEST(TrialsReport, JsonListsGroupsWithSeedsAndExamples) {
  Project p;
  p.name = "trials";
  std::vector<RunResult> runs = {
      Outcome(3, true, "", 4.8),
      Outcome(4, false, "grip box: the part is not between the fingers", 1.1),
      Outcome(5, false, "grip box: the part is not between the fingers", 1.2)};
  runs[2].peak_true_contact_force = 7.5e4;  // the simulator's truth and its guard, per trial
  runs[2].phantom_contacts_dropped = 2;
  const TrialsSummary s = SummarizeTrials(runs);
  const TrialsReportFiles f = WriteTrialsReport(p, runs, s, TempDir("trials"));
  EXPECT_TRUE(fs::exists(f.png));
  EXPECT_TRUE(fs::exists(f.html));
  const nlohmann::json j = ReadJson(f.json);
  ASSERT_EQ(j["failure_reasons"].size(), 1u);
  EXPECT_EQ(j["failure_reasons"][0]["count"], 2);
  EXPECT_EQ(j["failure_reasons"][0]["seeds"], nlohmann::json({4, 5}));
  EXPECT_EQ(j["failure_reasons"][0]["example"], "grip box: the part is not between the fingers");
  EXPECT_EQ(j["runs"][1]["failure_group"], "grip box: the part is not between the fingers");
  EXPECT_EQ(j["runs"][2]["peak_true_contact_force_N"], 7.5e4);
  EXPECT_EQ(j["runs"][2]["phantom_box_contacts_dropped"], 2);
  EXPECT_EQ(j["runs"][1]["phantom_box_contacts_dropped"], 0);
  EXPECT_NEAR(j["success_rate"].get<double>(), 1.0 / 3.0, 1e-12);
}

// ---- state plots -----------------------------------------------------------------------

bool IsArmColour(uint32_t c) { return c == kLeft || c == kRight; }

TEST(StatesPng, EachStepsBarSitsOnItsRowInItsArmsColour) {
  const RunResult r = TwoArmRun();
  const std::string path = (fs::path(TempDir("states")) / "states.png").string();
  const StatePlotLayout L = WriteStatesPng(r, path, "two arms");
  const PngPixels img = LoadPngPixels(path);
  EXPECT_EQ(img.width, L.width);
  EXPECT_EQ(img.height, L.height);
  EXPECT_GT(img.DistinctColors(), 100);  // text, shading, bars: not blank
  // rows: 3 native steps, the skill's heading and its 3 states, 2 native steps
  ASSERT_EQ(L.row_y.size(), 9u);
  const int step_row[8] = {0, 1, 2, 4, 5, 6, 7, 8};
  std::set<uint32_t> bar_colours;
  for (size_t i = 0; i < r.steps.size(); ++i) {
    const StepRecord& s = r.steps[i];
    const int x = static_cast<int>(L.XOf(0.5 * (s.t_start + s.t_end)));
    const int y = static_cast<int>(L.row_y[step_row[i]]);
    const uint32_t c = img.At(x, y);
    EXPECT_EQ(c, s.arm == "yumi/left" ? kLeft : kRight) << s.name;
    bar_colours.insert(c);
    // nothing of an arm's colour on the row outside the step's time (notes are grey text)
    for (double t : {s.t_start - 0.15, s.t_end + 0.15}) {
      if (t <= L.t_lo || t >= L.t_hi) continue;
      EXPECT_FALSE(IsArmColour(img.At(static_cast<int>(L.XOf(t)), y))) << s.name << " t=" << t;
    }
  }
  EXPECT_EQ(bar_colours.size(), 2u);  // two arms, two colours
  // the heading row shows the skill's span in a lighter tone of its arm's colour
  const uint32_t span = img.At(static_cast<int>(L.XOf(1.85)), static_cast<int>(L.row_y[3]));
  EXPECT_FALSE(IsArmColour(span));
  EXPECT_NE(span, 0xffffffffu);
  EXPECT_GT(span & 0xff, (span >> 16) & 0xff) << "a blue tone";
}

TEST(StatesPng, RevisitedStateGetsASecondBarOnItsRow) {
  RunResult r = TwoArmRun();
  r.steps.insert(r.steps.begin() + 5, State("y-search", "yumi/left", 1.9, 2.1, 1, 3.0, 3.2));
  r.steps[6].t_start = 2.1;
  const std::string path = (fs::path(TempDir("revisit")) / "states.png").string();
  const StatePlotLayout L = WriteStatesPng(r, path);
  ASSERT_EQ(L.row_y.size(), 9u);  // still one row per state
  const PngPixels img = LoadPngPixels(path);
  const int y = static_cast<int>(L.row_y[5]);  // y-search
  EXPECT_EQ(img.At(static_cast<int>(L.XOf(1.75)), y), kLeft);
  EXPECT_EQ(img.At(static_cast<int>(L.XOf(2.0)), y), kLeft);
  EXPECT_EQ(img.At(static_cast<int>(L.XOf(2.3)), static_cast<int>(L.row_y[6])), kLeft);  // x-search
}

TEST(StateComparisonPng, TwoRunsAsStepLinesInTheirColours) {
  const RunResult slow = TwoArmRun();
  RunResult fast = TwoArmRun();
  // the same program 20 % faster
  for (StepRecord& s : fast.steps) s.t_start *= 0.8, s.t_end *= 0.8;
  fast.cycle_time_s *= 0.8;
  const std::string path = (fs::path(TempDir("compare")) / "compare.png").string();
  const StatePlotLayout L = WriteStateComparisonPng(
      {slow, fast}, {"without learning", "with learning"}, path, "learning");
  ASSERT_EQ(L.row_y.size(), slow.steps.size());  // no heading rows
  const PngPixels img = LoadPngPixels(path);
  EXPECT_GT(img.DistinctColors(), 100);
  const uint32_t blue = 0xff1f77b4u, red = 0xffd62728u;
  auto at = [&](double t, int row) {
    return img.At(static_cast<int>(L.XOf(t)), static_cast<int>(L.row_y[row]));
  };
  // at 2.1 s the slow run is in x-search (row 5), the fast one in release (2.0..2.16, row 6)
  EXPECT_EQ(at(2.1, 5), blue);
  EXPECT_EQ(at(2.1, 6), red);
  // at 1.1 s: slow in movel fixture_approach (row 2), fast in z-search (0.96..1.28, row 3)
  EXPECT_EQ(at(1.1, 2), blue);
  EXPECT_EQ(at(1.1, 3), red);
  // both in the first step: the later run is drawn on top, narrower
  EXPECT_EQ(at(0.2, 0), red);
  // every step of both runs shows as a level of its run's line in the middle of its time,
  // unless the other run, drawn on top, is on the same row then
  for (int k = 0; k < 2; ++k) {
    const RunResult& run = k == 0 ? slow : fast;
    for (size_t i = 0; i < run.steps.size(); ++i) {
      const double t = 0.5 * (run.steps[i].t_start + run.steps[i].t_end);
      const StepRecord& other = fast.steps[i];
      if (k == 0 && other.t_start <= t && t <= other.t_end) continue;
      EXPECT_EQ(at(t, static_cast<int>(i)), k == 0 ? blue : red) << k << " " << run.steps[i].name;
    }
  }
  // the runs' ends are dashed lines in their colours through the plot
  for (const auto& [t, c] :
       {std::pair{slow.cycle_time_s, blue}, std::pair{fast.cycle_time_s, red}}) {
    const int x = static_cast<int>(L.XOf(t));
    int hits = 0;
    for (int y = static_cast<int>(L.plot_top); y < static_cast<int>(L.plot_bottom); ++y)
      for (int dx = -1; dx <= 1; ++dx) hits += img.At(x + dx, y) == c;
    EXPECT_GT(hits, (L.plot_bottom - L.plot_top) / 4) << std::hex << c;
  }
}

TEST(StateComparisonPng, LabelsMustMatchRuns) {
  EXPECT_THROW(WriteStateComparisonPng({TwoArmRun()}, {}, "/tmp/unused.png"), InternalError);
}

}  // namespace
}  // namespace fc
