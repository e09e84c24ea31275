#pragma once
// One `forcecell run` job: a single seeded run of a project or N seeded trials, with their
// reports. The CLI (in process) and the service's workers (server.h) call the same code, so
// a run gives the same files either way.

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "backend/skills/executor.h"
#include "backend/skills/program.h"

namespace fc {

struct RunJobOptions {
  uint64_t seed = 1;           // the run's seed; with trials the first trial's
  int trials = 0;              // 0: one run; N: seeds seed .. seed + N - 1
  int jobs = 1;                // trials run in parallel (1 when learning)
  std::string learn_path;      // learned search speeds (thesis 4.3); "" : none
  // Simulated time of the current run of trial `trial` (0 for a single run), every
  // simulated second. Returning false cancels: the run ends "cancelled", no trial starts
  // after it and no report is written. Called from the threads that run the trials.
  std::function<bool(int trial, double sim_time)> progress;
  // Trials finished so far: once with 0 before the first, then after each trial.
  std::function<void(int done, int total)> trial_done;
  std::ostream* log = nullptr;  // the CLI's summary lines; nullptr: silent
  // The job's runs once they are all done (seed order; not for a cancelled job), in the
  // calling thread: the skill library records its skills' provenance from them.
  std::function<void(const std::vector<RunResult>& runs)> runs_done;
};

struct RunJobResult {
  bool success = false;        // the run succeeded; with trials: every trial did
  bool cancelled = false;      // a progress callback returned false
  std::string outcome;         // the run's outcome; with trials "K/N trials succeeded"
  double cycle_time_s = 0.0;   // the run's cycle time; with trials the mean of the successes
  double peak_contact_force = 0.0;  // single run only [N]
  int successes = 0;           // trials only
  std::vector<std::string> files;  // report files written into the output folder (names)
};

// Runs the job and writes its report into `out` (trials: the summary there and full
// reports of the first trial and every failure under trials/seed-N/). Errors (bad project,
// simulation) are thrown as InputError / std::runtime_error.
RunJobResult RunJob(const Project& project, const std::string& out, const RunJobOptions& options);

}  // namespace fc
