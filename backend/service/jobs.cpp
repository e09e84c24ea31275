#include "backend/service/jobs.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "backend/library/skill_library.h"
#include "station/errors.h"

namespace fc {

namespace fs = std::filesystem;

namespace {

constexpr const char* kStatusNames[] = {"queued", "running", "succeeded", "failed", "cancelled"};

int IdNumber(const std::string& id) {
  if (id.size() < 2 || id[0] != 'r') return 0;
  for (size_t i = 1; i < id.size(); ++i)
    if (id[i] < '0' || id[i] > '9') return 0;
  return id.size() > 9 ? 0 : std::stoi(id.substr(1));
}

template <typename T>
T Member(const nlohmann::json& j, const char* key, const std::string& file, T fallback) {
  if (!j.contains(key)) return fallback;
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(file, 0, key, "has the wrong type");
  }
}

}  // namespace

const char* ToString(JobStatus s) { return kStatusNames[static_cast<int>(s)]; }

bool ParseJobStatus(const std::string& s, JobStatus* out) {
  for (int i = 0; i < 5; ++i)
    if (s == kStatusNames[i]) {
      *out = static_cast<JobStatus>(i);
      return true;
    }
  return false;
}

double JobRecord::progress() const {
  if (done()) return 1.0;
  if (expected_time_s <= 0.0) return 0.0;
  // A run can take longer than expected: stay below 1 until it has finished.
  return std::min(0.99, sim_time_s / expected_time_s);
}

nlohmann::json JobRecord::ToJson() const {
  return {{"id", id},
          {"kind", "run"},
          {"project", project_id},
          {"project_path", project_path},
          {"project_name", project_name},
          {"seed", seed},
          {"trials", trials},
          {"status", ToString(status)},
          {"progress", progress()},
          {"sim_time_s", sim_time_s},
          {"expected_time_s", expected_time_s},
          {"success", success},
          {"outcome", outcome},
          {"error_field", error_field},
          {"cycle_time_s", cycle_time_s},
          {"files", files},
          {"created", created},
          {"started", started},
          {"finished", finished}};
}

JobRecord JobRecord::FromJson(const nlohmann::json& j, const std::string& file) {
  if (!j.is_object()) throw InputError(file, 0, "", "not a JSON object");
  JobRecord r;
  r.id = Member<std::string>(j, "id", file, "");
  if (IdNumber(r.id) <= 0) throw InputError(file, 0, "id", "\"" + r.id + "\" is not a job id (r<N>)");
  r.project_id = Member<std::string>(j, "project", file, "");
  r.project_path = Member<std::string>(j, "project_path", file, "");
  r.project_name = Member<std::string>(j, "project_name", file, "");
  r.seed = Member<uint64_t>(j, "seed", file, 1);
  r.trials = Member<int>(j, "trials", file, 0);
  const std::string status = Member<std::string>(j, "status", file, "");
  if (!ParseJobStatus(status, &r.status))
    throw InputError(file, 0, "status", "\"" + status + "\" is not a job status");
  r.sim_time_s = Member<double>(j, "sim_time_s", file, 0.0);
  r.expected_time_s = Member<double>(j, "expected_time_s", file, 0.0);
  r.success = Member<bool>(j, "success", file, false);
  r.outcome = Member<std::string>(j, "outcome", file, "");
  r.error_field = Member<std::string>(j, "error_field", file, "");
  r.cycle_time_s = Member<double>(j, "cycle_time_s", file, 0.0);
  r.files = Member<std::vector<std::string>>(j, "files", file, {});
  r.created = Member<std::string>(j, "created", file, "");
  r.started = Member<std::string>(j, "started", file, "");
  r.finished = Member<std::string>(j, "finished", file, "");
  return r;
}

void WriteFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write '" + tmp + "'");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error("cannot rename '" + tmp + "' to '" + path + "'");
  }
}

JobQueue::JobQueue(JobQueueOptions options) : options_(std::move(options)) {
  FC_DEMAND(options_.runner != nullptr);
  FC_DEMAND(!options_.data_dir.empty());
  const fs::path root = fs::path(options_.data_dir) / "jobs";
  fs::create_directories(root);
  for (const fs::directory_entry& d : fs::directory_iterator(root)) {
    const fs::path file = d.path() / "job.json";
    if (!d.is_directory() || !fs::exists(file)) continue;
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    JobRecord r;
    try {
      r = JobRecord::FromJson(nlohmann::json::parse(text.str()), file.string());
    } catch (const std::exception&) {
      continue;  // a foreign or broken folder is not a job; leave it alone
    }
    if (r.id != d.path().filename().string()) continue;
    if (!r.done()) {
      // The process that ran it died (or was killed) before the job finished.
      r.status = JobStatus::kFailed;
      r.success = false;
      r.outcome = "interrupted";
      r.finished = UtcNow();
      Save(r);
    }
    next_id_ = std::max(next_id_, IdNumber(r.id) + 1);
    jobs_[r.id].record = r;
  }
  for (int i = 0; i < std::max(1, options_.workers); ++i) workers_.emplace_back([this] { Worker(); });
}

JobQueue::~JobQueue() { Stop(); }

void JobQueue::Stop() {
  std::vector<JobRecord> dropped;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_ && workers_.empty()) return;
    stopping_ = true;
    for (auto& [id, e] : jobs_) {
      if (e.record.status == JobStatus::kRunning) e.cancel = true;
      if (e.record.status == JobStatus::kQueued) {
        e.record.status = JobStatus::kFailed;
        e.record.outcome = "interrupted: the service stopped";
        e.record.finished = UtcNow();
        dropped.push_back(e.record);
      }
    }
    queue_.clear();
  }
  wake_.notify_all();
  for (const JobRecord& r : dropped) Save(r);
  for (std::thread& t : workers_) t.join();
  workers_.clear();
}

std::string JobQueue::JobDir(const std::string& id) const {
  return (fs::path(options_.data_dir) / "jobs" / id).string();
}

void JobQueue::Save(const JobRecord& r) const {
  const std::string dir = JobDir(r.id);
  fs::create_directories(dir);
  WriteFileAtomically((fs::path(dir) / "job.json").string(), r.ToJson().dump(2) + "\n");
}

std::optional<JobRecord> JobQueue::Submit(JobRecord job) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_ || queue_.size() >= options_.queue_limit) return std::nullopt;
    job.id = "r" + std::to_string(next_id_++);
    job.status = JobStatus::kQueued;
    job.created = UtcNow();
    job.started.clear();
    job.finished.clear();
    jobs_[job.id].record = job;
    queue_.push_back(job.id);
    // Saved under the lock: a worker must not write "running" before "queued" is on disk.
    Save(job);
  }
  wake_.notify_one();
  return job;
}

std::optional<JobRecord> JobQueue::Get(const std::string& id) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = jobs_.find(id);
  if (it == jobs_.end()) return std::nullopt;
  return it->second.record;
}

std::vector<JobRecord> JobQueue::List() const {
  std::vector<JobRecord> out;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& [id, e] : jobs_) out.push_back(e.record);
  }
  std::sort(out.begin(), out.end(),
            [](const JobRecord& a, const JobRecord& b) { return IdNumber(a.id) < IdNumber(b.id); });
  return out;
}

std::optional<JobRecord> JobQueue::Cancel(const std::string& id) {
  JobRecord r;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = jobs_.find(id);
    if (it == jobs_.end()) return std::nullopt;
    Entry& e = it->second;
    if (e.record.status == JobStatus::kRunning) e.cancel = true;
    if (e.record.status != JobStatus::kQueued) return e.record;
    std::erase(queue_, id);
    e.record.status = JobStatus::kCancelled;
    e.record.outcome = "cancelled";
    e.record.finished = UtcNow();
    r = e.record;
    Save(r);
  }
  if (options_.after_run) options_.after_run(r);
  return r;
}

void JobQueue::Worker() {
  for (;;) {
    std::string id;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      id = queue_.front();
      queue_.pop_front();
    }
    Run(id);
  }
}

void JobQueue::Run(const std::string& id) {
  JobRecord job;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Entry& e = jobs_.at(id);
    e.record.status = JobStatus::kRunning;
    e.record.started = UtcNow();
    job = e.record;
    Save(job);
  }
  if (options_.before_run) options_.before_run(id);
  JobContext ctx;
  ctx.dir = JobDir(id);
  ctx.progress = [this, id](double sim_time_s) {
    std::lock_guard<std::mutex> lock(mutex_);
    Entry& e = jobs_.at(id);
    e.record.sim_time_s = sim_time_s;
    return !e.cancel;
  };
  try {
    options_.runner(&job, ctx);
  } catch (const InputError& e) {
    job.status = JobStatus::kFailed;
    job.success = false;
    job.outcome = e.what();
    job.error_field = e.field();
  } catch (const std::exception& e) {
    job.status = JobStatus::kFailed;
    job.success = false;
    job.outcome = std::string("error: ") + e.what();
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    Entry& e = jobs_.at(id);
    if (job.status == JobStatus::kRunning)
      job.status = job.success ? JobStatus::kSucceeded : JobStatus::kFailed;
    if (job.status == JobStatus::kCancelled && stopping_) {
      job.status = JobStatus::kFailed;
      job.outcome = "interrupted: the service stopped";
    }
    job.sim_time_s = e.record.sim_time_s;
    job.finished = UtcNow();
    e.record = job;
    Save(job);
  }
  if (options_.after_run) options_.after_run(job);
}

}  // namespace fc
