#include "app/run_controller.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include <mujoco/mujoco.h>

namespace fc::studio {

const char* RunPhaseName(RunPhase p) {
  switch (p) {
    case RunPhase::kIdle: return "idle";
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
  result_ = RunResult();
  has_result_ = false;
  error_.clear();
  stop_ = false;
  update_pending_ = false;
  sample_ = 0;
  pose_template_ = RunPose();
  latest_pose_ = RunPose();
  last_publish_ = last_pose_ = last_steps_ = std::chrono::steady_clock::time_point();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    done_ = false;
    phase_ = RunPhase::kRunning;
    paused_ = false;
    pause_requested_ = request.pause_at_start;
    step_target_ = -1;
    sim_time_ = 0.0;
    expected_time_ = std::max(0.0, request.expected_time_s);
    begun_ = 0;
    steps_.clear();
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

std::vector<StepRecord> RunController::steps() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return steps_;
}

std::string RunController::logged_sensor() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return logged_sensor_;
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

bool RunController::Progress(double) { return !stop_; }

void RunController::CopySteps(const RunResult& sofar) {
  steps_.resize(sofar.steps.size());
  for (size_t i = 0; i < sofar.steps.size(); ++i) {
    steps_[i] = sofar.steps[i];
    if (steps_[i].fired_by.empty()) steps_[i].t_end = std::numeric_limits<double>::infinity();
  }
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

void RunController::Observe(SimCellData* data, const RunResult& sofar) {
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
  // the logged sensor as the run logs it (an estimated one included)
  const Vector3 f_S = sofar.samples.back().F_S_S.head<3>();
  const bool plot = sample_ % kForceDecimation == 0;
  ++sample_;
  const int begun = static_cast<int>(sofar.steps.size());
  const auto now = std::chrono::steady_clock::now();

  bool pause_now = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    sim_time_ = t;
    if (sample_ == 1) logged_sensor_ = sofar.logged_sensor;
    const bool new_step = begun != begun_;
    begun_ = begun;
    if (plot) new_forces_.push_back({t, f_S});
    if (step_target_ >= 0 && begun >= step_target_) {
      step_target_ = -1;
      paused_ = true;
    }
    if (pause_requested_) {
      pause_requested_ = false;
      paused_ = true;
    }
    pause_now = paused_ && !stop_;
    if (new_step || pause_now || now - last_steps_ >= kPublishPeriod) {
      last_steps_ = now;
      CopySteps(sofar);
    }
  }
  CopyPose(*data, &latest_pose_);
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
    o.observer = [this](SimCellData* d, const RunResult& sofar) { Observe(d, sofar); };
    result_ = RunProject(project_, cell, o, progress);
    has_result_ = true;
    std::lock_guard<std::mutex> lock(mutex_);
    CopySteps(result_);
    begun_ = static_cast<int>(result_.steps.size());
    if (sample_ > 0) new_pose_ = latest_pose_;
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
