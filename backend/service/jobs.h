#pragma once
// The service's jobs (DESIGN.md "Service"): a bounded queue of run jobs executed by a pool of
// worker threads, off the HTTP thread. Each job lives in DATA/jobs/<id>/: job.json (its
// record, written to job.json.tmp and renamed at every change of status) and the report
// files of the run. A queue opened on a folder lists every job found there; jobs that were
// queued or running when the last process died are failed with outcome "interrupted".

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace fc {

enum class JobStatus { kQueued, kRunning, kSucceeded, kFailed, kCancelled };
const char* ToString(JobStatus s);
bool ParseJobStatus(const std::string& s, JobStatus* out);  // false when unknown

// A run job: what to run, where it is, what came out. Times are ISO 8601 UTC.
struct JobRecord {
  std::string id;                    // "r1", "r2", ...
  std::string project_id;            // the service's project id
  std::string project_path;          // folder the run loads (LoadProject)
  std::string project_name;
  uint64_t seed = 1;
  int trials = 0;                    // 0: one run
  JobStatus status = JobStatus::kQueued;
  double sim_time_s = 0.0;           // simulated time done (all trials) [s]
  double expected_time_s = 0.0;      // simulated time expected (all trials) [s]
  bool success = false;
  std::string outcome;               // run outcome, "cancelled", "interrupted", or the error
  std::string error_field;           // an input error's field, "" otherwise
  double cycle_time_s = 0.0;         // the run's (trials: mean of the successes) [s]
  std::vector<std::string> files;    // report files in the job folder (names)
  std::string created, started, finished;

  bool done() const {
    return status == JobStatus::kSucceeded || status == JobStatus::kFailed ||
           status == JobStatus::kCancelled;
  }
  double progress() const;           // 0..1: sim time / expected time, 1 when done
  nlohmann::json ToJson() const;
  // InputError naming `file` and the field when a member is missing or has the wrong type.
  static JobRecord FromJson(const nlohmann::json& j, const std::string& file);
};

// What a worker does with a job: run it, reporting simulated time through `progress`
// (false from it: the job was cancelled, stop). Fills outcome, success, cycle time, files.
// The job folder is `dir`. Throws on errors (InputError keeps its field).
struct JobContext {
  std::string dir;
  std::function<bool(double sim_time_s)> progress;
};
using JobRunner = std::function<void(JobRecord* job, const JobContext& ctx)>;

struct JobQueueOptions {
  std::string data_dir;               // jobs live in data_dir/jobs/<id>/
  int workers = 1;                    // worker threads (simulation is CPU-bound)
  size_t queue_limit = 16;            // queued (not yet running) jobs at most
  JobRunner runner;                   // required
  // Called on the worker thread after a job is marked running, before `runner` (tests
  // hold a job there to see it running).
  std::function<void(const std::string& id)> before_run;
  // Called on the worker thread when a job has finished (any final status).
  std::function<void(const JobRecord& job)> after_run;
};

class JobQueue {
 public:
  // Loads every job under data_dir/jobs (failing interrupted ones) and starts the workers.
  explicit JobQueue(JobQueueOptions options);
  // Stop(): running jobs are told to stop at their next progress report; queued and
  // running jobs end failed with outcome "interrupted: the service stopped".
  ~JobQueue();
  JobQueue(const JobQueue&) = delete;
  JobQueue& operator=(const JobQueue&) = delete;

  // Queues a job (id, status and times are filled here); nullopt when the queue is full.
  std::optional<JobRecord> Submit(JobRecord job);
  std::optional<JobRecord> Get(const std::string& id) const;
  std::vector<JobRecord> List() const;  // by id number
  // Queued: cancelled at once. Running: cancelled at its next progress report (the
  // returned record still says running). Finished: unchanged. nullopt: unknown id.
  std::optional<JobRecord> Cancel(const std::string& id);
  std::string JobDir(const std::string& id) const;
  void Stop();

 private:
  struct Entry {
    JobRecord record;
    bool cancel = false;
  };
  void Worker();
  void Run(const std::string& id);
  void Save(const JobRecord& r) const;  // job.json, atomically

  JobQueueOptions options_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::map<std::string, Entry> jobs_;
  std::deque<std::string> queue_;
  int next_id_ = 1;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

// Writes `text` to path + ".tmp" and renames it over `path` (std::runtime_error on failure).
void WriteFileAtomically(const std::string& path, const std::string& text);

}  // namespace fc
