#include "app/run_controller.h"

#include <stdexcept>

#include <mujoco/mujoco.h>

namespace fc::studio {

const char* RunPhaseName(RunPhase p) {
  switch (p) {
    case RunPhase::kIdle: return "idle";
    case RunPhase::kTimeline: return "timeline";
    case RunPhase::kRunning: return "running";
    case RunPhase::kPaused: return "paused";
    case RunPhase::kFinished: return "finished";
  }
  return "?";
}

RunController::RunController(QObject* parent) : QObject(parent) {}

RunController::~RunController() {
  Stop();
  if (worker_.joinable()) worker_.join();
}

bool RunController::Start(Project project, const RunRequest& request) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!done_) return false;   // error_ is the worker's while it runs
  }
  if (worker_.joinable()) worker_.join();
  project_ = std::move(project);
  request_ = request;
  timeline_ = RunResult();
  result_ = RunResult();
  has_result_ = false;
  matched_ = false;
  error_.clear();
  stop_ = false;
  update_pending_ = false;
  step_starts_.clear();
  timeline_forces_.clear();
  live_sensor_ = -1;
  sample_ = 0;
  begun_seen_ = 0;
  pose_template_ = RunPose();
  latest_pose_ = RunPose();
  last_publish_ = last_pose_ = std::chrono::steady_clock::time_point();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = false;
    phase_ = RunPhase::kTimeline;
    paused_ = false;
    pause_requested_ = request.pause_at_start;
    step_target_ = -1;
    sim_time_ = expected_time_ = 0.0;
    begun_ = 0;
    new_forces_.clear();
    new_pose_.reset();
  }
  worker_ = std::thread([this] { Work(); });
  return true;
}

void RunController::Stop() {
  std::lock_guard<std::mutex> lock(mutex_);
  stop_ = true;
  paused_ = false;
  pause_requested_ = false;
  step_target_ = -1;
  wake_.notify_all();
}

void RunController::Pause() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!done_ && !paused_) pause_requested_ = true;
}

void RunController::Resume() {
  std::lock_guard<std::mutex> lock(mutex_);
  paused_ = false;
  pause_requested_ = false;
  step_target_ = -1;
  wake_.notify_all();
}

void RunController::StepOneState() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (done_) return;
  step_target_ = begun_ + 1;
  pause_requested_ = false;
  paused_ = false;
  wake_.notify_all();
}

bool RunController::Wait(std::chrono::milliseconds timeout) {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (!wake_.wait_for(lock, timeout, [this] { return done_; })) return false;
  }
  if (worker_.joinable()) worker_.join();
  return true;
}

bool RunController::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return !done_;
}

RunPhase RunController::phase() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return phase_;
}

int RunController::begun() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return begun_;
}

double RunController::sim_time() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return sim_time_;
}

RunUpdate RunController::TakeUpdate() {
  std::lock_guard<std::mutex> lock(mutex_);
  update_pending_ = false;
  RunUpdate u;
  u.phase = phase_;
  u.sim_time_s = sim_time_;
  u.expected_time_s = expected_time_;
  u.begun = begun_;
  u.forces.swap(new_forces_);
  u.pose.swap(new_pose_);
  return u;
}

ReportFiles RunController::WriteReport(const std::string& dir) const {
  if (!has_result_ || busy()) throw std::runtime_error("no finished run to report");
  return WriteRunReport(project_, result_, dir);
}

void RunController::SetPhase(RunPhase p) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    phase_ = p;
  }
  emit phaseChanged();
  Publish(true);
}

void RunController::Publish(bool force) {
  const auto now = std::chrono::steady_clock::now();
  if (!force && now - last_publish_ < kPublishPeriod) return;
  // one queued notification at a time: a busy GUI thread is not flooded
  if (update_pending_.exchange(true) && !force) return;
  last_publish_ = now;
  emit updated();
}

bool RunController::Progress(double sim_time) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (phase_ == RunPhase::kTimeline) sim_time_ = sim_time;
  }
  Publish(false);
  return !stop_;
}

void RunController::CopyPose(const SimCellData& data, RunPose* pose) const {
  const mjData* d = data.mj();
  const mjModel* m = data.mj_model();
  *pose = pose_template_;
  pose->t = data.time();
  pose->qpos.assign(d->qpos, d->qpos + m->nq);
  pose->mocap_pos.assign(d->mocap_pos, d->mocap_pos + 3 * m->nmocap);
  pose->mocap_quat.assign(d->mocap_quat, d->mocap_quat + 4 * m->nmocap);
}

void RunController::Observe(SimCellData* data) {
  const double t = data->time();
  if (sample_ == 0) {
    // the model's body poses (fixture offsets drawn before Start) do not change in a run
    const mjModel* m = data->mj_model();
    pose_template_.nq = m->nq;
    pose_template_.nmocap = m->nmocap;
    pose_template_.nbody = m->nbody;
    pose_template_.body_pos.assign(m->body_pos, m->body_pos + 3 * m->nbody);
    pose_template_.body_quat.assign(m->body_quat, m->body_quat + 4 * m->nbody);
  }
  // an estimated sensor has no reading in the cell: the timeline's sample (the same run)
  Vector3 f_S = Vector3::Zero();
  if (live_sensor_ >= 0) f_S = data->ReadFt(live_sensor_).F_S_S.head<3>();
  else if (sample_ < static_cast<int>(timeline_forces_.size())) f_S = timeline_forces_[sample_];
  const bool plot = sample_ % kForceDecimation == 0;
  ++sample_;
  while (begun_seen_ < static_cast<int>(step_starts_.size()) && step_starts_[begun_seen_] < t) ++begun_seen_;

  bool pause_now = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    sim_time_ = t;
    begun_ = begun_seen_;
    if (plot) new_forces_.push_back({t, f_S});
    if (step_target_ >= 0 && begun_seen_ >= step_target_) {
      step_target_ = -1;
      paused_ = true;
    }
    if (pause_requested_) {
      pause_requested_ = false;
      paused_ = true;
    }
    pause_now = paused_ && !stop_;
  }
  CopyPose(*data, &latest_pose_);
  const auto now = std::chrono::steady_clock::now();
  if (pause_now || now - last_pose_ >= kPublishPeriod) {
    last_pose_ = now;
    std::lock_guard<std::mutex> lock(mutex_);
    new_pose_ = latest_pose_;
  }
  if (!pause_now) {
    Publish(false);
    return;
  }
  SetPhase(RunPhase::kPaused);
  {
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait(lock, [this] { return !paused_ || stop_; });
  }
  SetPhase(RunPhase::kRunning);
}

void RunController::Work() {
  try {
    const std::shared_ptr<const SimCell> cell = SimCell::Create(project_.station);
    const ProgressFn progress = [this](double t) { return Progress(t); };
    RunOptions o;
    o.seed = request_.seed;
    timeline_ = RunProject(project_, cell, o, progress);
    if (timeline_.outcome == "cancelled") {
      result_ = timeline_;
      has_result_ = true;
    } else {
      for (const StepRecord& s : timeline_.steps) step_starts_.push_back(s.t_start);
      for (const RunSample& s : timeline_.samples) timeline_forces_.push_back(s.F_S_S.head<3>());
      if (!timeline_.logged_sensor.empty()) live_sensor_ = cell->FindSensor(timeline_.logged_sensor);
      {
        std::lock_guard<std::mutex> lock(mutex_);
        expected_time_ = timeline_.samples.empty() ? timeline_.cycle_time_s : timeline_.samples.back().t;
      }
      SetPhase(RunPhase::kRunning);
      o.observer = [this](SimCellData* d) { Observe(d); };
      result_ = RunProject(project_, cell, o, progress);
      has_result_ = true;
      if (sample_ > 0) {
        std::lock_guard<std::mutex> lock(mutex_);
        new_pose_ = latest_pose_;
      }
      matched_ = result_.outcome == "cancelled" ||
                 (result_.steps.size() == timeline_.steps.size() &&
                  result_.samples.size() == timeline_.samples.size() &&
                  result_.cycle_time_s == timeline_.cycle_time_s);
    }
  } catch (const std::exception& e) {  // the GUI never aborts (STYLE.md 4)
    error_ = e.what();
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = true;
    paused_ = false;
    phase_ = RunPhase::kFinished;
  }
  wake_.notify_all();
  emit phaseChanged();
  Publish(true);
  emit finished();
}

}  // namespace fc::studio
