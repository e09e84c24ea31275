#include "backend/service/run_job.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "backend/estimation/search_learning.h"
#include "backend/service/report.h"
#include "backend/skills/executor.h"

namespace fc {
namespace {

namespace fs = std::filesystem;

// Learned search speeds persisted in a file (thesis 4.3): loaded when it exists.
SearchLearning LoadLearning(const std::string& path) {
  if (path.empty() || !fs::exists(path)) return SearchLearning();
  return SearchLearning::Load(path);
}

// Writes the learned searches, creating the file's folder when needed.
void SaveLearning(const SearchLearning& learning, const std::string& path) {
  const fs::path dir = fs::path(path).parent_path();
  if (!dir.empty()) fs::create_directories(dir);
  learning.Save(path);
}

std::string FileName(const std::string& path) { return fs::path(path).filename().string(); }

// Trials one after the other with learning: the first run searches at the nominal speeds,
// later runs fast where no contact is expected. Writes learning.png (thesis Fig. 4.3).
bool ReportLearning(const Project& project, const std::shared_ptr<const SimCell>& cell,
                    const std::vector<RunResult>& runs, SearchLearning* learning,
                    const std::string& out, std::ostream& log) {
  int first_fast = -1;
  for (size_t i = 0; i < runs.size() && first_fast < 0; ++i)
    for (const auto& l : runs[i].learned_searches)
      if (l.fast) first_fast = static_cast<int>(i);
  if (first_fast < 0) {
    log << "learning: no run searched fast yet (each search needs "
        << SearchScheduleParams().min_executions << " recorded contacts)\n";
    return false;
  }
  // The first trial again, now with what was learned: the same seed, so the same part poses.
  const RunResult& before = runs.front();
  RunOptions o;
  o.seed = before.seed;
  o.learning = learning;
  const RunResult after = RunProject(project, cell, o);
  log << "learning: seed " << before.seed << " again with the learned searches: "
      << after.outcome << ", cycle time " << after.cycle_time_s << " s (was "
      << before.cycle_time_s << " s)\n";
  // The skills' own times (thesis 4.4's 8.6 s -> 3.6 s is the snapfit's), by row of
  // thesis Table 3.1; a skill that runs twice in a program has two rows.
  const std::vector<SkillTiming> skills_before = SkillTimings(before);
  const std::vector<SkillTiming> skills_after = SkillTimings(after);
  for (size_t i = 0; i < skills_before.size() && i < skills_after.size(); ++i)
    if (skills_before[i].kind == "skill" && skills_after[i].name == skills_before[i].name)
      log << "learning: skill " << skills_before[i].name << " " << skills_before[i].duration
          << " s -> " << skills_after[i].duration << " s\n";
  WriteStateComparisonPng(
      {before, after},
      {"without learning (seed " + std::to_string(before.seed) + ")",
       "with learning (seed " + std::to_string(after.seed) + ", after " +
           std::to_string(runs.size()) + " runs)"},
      (fs::path(out) / "learning.png").string(), project.name + ": state sequence with and without learning");
  double sum = 0.0;
  int n = 0;
  for (size_t i = first_fast; i < runs.size(); ++i)
    if (runs[i].success) {
      sum += runs[i].cycle_time_s;
      ++n;
    }
  log << "learning: cycle time " << before.cycle_time_s << " s in the first trial, "
      << (n ? sum / n : 0.0) << " s mean over the " << n
      << " successful runs with learned searches (from trial " << first_fast + 1 << ")\n"
      << "learning plot: " << (fs::path(out) / "learning.png").string() << "\n";
  return true;
}

}  // namespace

RunJobResult RunJob(const Project& project, const std::string& out, const RunJobOptions& opt) {
  std::ostream null_log(nullptr);  // writes are dropped (badbit)
  std::ostream& log = opt.log ? *opt.log : null_log;
  const auto cell = SimCell::Create(project.station);
  SearchLearning learning = LoadLearning(opt.learn_path);
  const bool learn = !opt.learn_path.empty();
  RunJobResult result;
  if (opt.trials <= 0) {
    RunOptions o;
    o.seed = opt.seed;
    if (learn) o.learning = &learning;
    ProgressFn progress;
    if (opt.progress) progress = [&](double t) { return opt.progress(0, t); };
    const RunResult r = RunProject(project, cell, o, progress);
    if (!r.success && r.outcome == "cancelled") {
      result.cancelled = true;
      result.outcome = r.outcome;
      return result;
    }
    const ReportFiles f = WriteRunReport(project, r, out);
    if (learn) SaveLearning(learning, opt.learn_path);
    if (opt.runs_done) opt.runs_done({r});
    log << project.name << " seed " << opt.seed << ": " << r.outcome << ", cycle time "
        << r.cycle_time_s << " s, peak F/T force " << r.peak_contact_force << " N\n";
    for (const CriterionResult& c : r.criteria)
      log << "  " << c.part_frame << " -> " << c.target_frame << ": "
          << c.position_error * 1000.0 << " mm (tolerance " << c.tolerance * 1000.0
          << " mm) " << (c.ok ? "ok" : "NOT OK") << "\n";
    log << "report: " << f.html << "\n";
    result.success = r.success;
    result.outcome = r.outcome;
    result.cycle_time_s = r.cycle_time_s;
    result.peak_contact_force = r.peak_contact_force;
    for (const std::string& p : {f.json, f.csv, f.png, f.states_png, f.html, f.grasp_png})
      if (!p.empty()) result.files.push_back(FileName(p));
    return result;
  }
  const int trials = opt.trials;
  std::vector<RunResult> runs(trials);
  std::atomic<int> next{0}, done{0};
  std::atomic<bool> cancelled{false};
  if (opt.trial_done) opt.trial_done(0, trials);
  std::mutex error_mutex;
  std::string error;
  // Learning makes each trial depend on the ones before: they run in order.
  const int jobs = learn ? 1 : std::max(1, opt.jobs);
  auto worker = [&] {
    for (int i = next++; i < trials && !cancelled; i = next++) {
      RunOptions o;
      o.seed = opt.seed + i;
      if (learn) o.learning = &learning;
      ProgressFn progress;
      if (opt.progress)
        progress = [&, i](double t) {
          if (!opt.progress(i, t)) cancelled = true;
          return !cancelled;
        };
      try {
        runs[i] = RunProject(project, cell, o, progress);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(error_mutex);
        error = e.what();
      }
      if (opt.trial_done) opt.trial_done(++done, trials);
    }
  };
  std::vector<std::thread> pool;
  for (int k = 0; k < jobs; ++k) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  if (!error.empty()) throw std::runtime_error(error);
  if (cancelled) {
    result.cancelled = true;
    result.outcome = "cancelled";
    return result;
  }
  if (opt.runs_done) opt.runs_done(runs);
  const TrialsSummary s = SummarizeTrials(runs);
  std::vector<HtmlImage> extra;
  if (learn) {
    fs::create_directories(out);
    if (ReportLearning(project, cell, runs, &learning, out, log)) {
      extra.push_back({"State sequence without and with the learned box location (thesis "
                       "Fig. 4.3): the first trial's seed again after the trials.",
                       (fs::path(out) / "learning.png").string()});
      result.files.push_back("learning.png");
    }
    SaveLearning(learning, opt.learn_path);
  }
  const TrialsReportFiles files = WriteTrialsReport(project, runs, s, out, extra);
  // Full reports for the first trial and for every failure; the summary has the rest.
  for (const RunResult& r : runs)
    if (!r.success || r.seed == opt.seed)
      WriteRunReport(project, r, (fs::path(out) / "trials" / ("seed-" + std::to_string(r.seed))).string());
  log << project.name << ": " << s.successes << "/" << s.trials << " trials succeeded ("
      << s.success_rate * 100.0 << " %), cycle time mean " << s.cycle_mean << " s (min "
      << s.cycle_min << ", max " << s.cycle_max << ")\n";
  for (const FailureGroupStats& g : s.failure_reasons)
    log << "  " << g.count << " x " << g.reason << "\n";
  log << "report: " << files.html << "\n";
  result.success = s.successes == s.trials;
  result.successes = s.successes;
  result.outcome = std::to_string(s.successes) + "/" + std::to_string(s.trials) + " trials succeeded";
  result.cycle_time_s = s.cycle_mean;
  for (const std::string& p : {files.json, files.png, files.html})
    if (!p.empty()) result.files.push_back(FileName(p));
  return result;
}

}  // namespace fc
