#pragma once
// The studio's simulation run (the Run dock's core; no widgets, STYLE.md 5): one seeded
// fc::RunProject of a project on a worker thread (std::thread), the call `forcecell run` and
// the service's jobs make (RunJob), with Stop, Pause/Resume and "step one state", and what a
// view needs published at a throttled rate (force samples, the cell's pose, the active state).
//
// The executor's observer sees each sample's cell and the run so far; the controller copies
// what the GUI shows from it (the steps begun, the logged sensor's force, the pose) and
// pauses in it. The run is simulated once; what it returns is RunProject's result.
//
// Threads: the worker blocks only in the observer while paused, waiting on a condition that
// Stop, Resume and Step also signal; the GUI thread never waits for the worker except in
// Wait() and the destructor (after Stop). Signals are emitted from the worker without a lock
// held and reach receivers in the GUI thread queued.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <QObject>

#include "backend/service/report.h"
#include "backend/skills/executor.h"
#include "backend/skills/program.h"

namespace fc::studio {

enum class RunPhase {
  kIdle,       // never started
  kRunning,    // the run goes on
  kPaused,     // the run waits in its observer
  kFinished,   // done: succeeded, failed, cancelled or an error (RunController::error())
};
const char* RunPhaseName(RunPhase p);

// The cell as the worker had it at one sample: what the viewport needs to draw it (copied from
// the worker's mjModel/mjData, never shared). body_pos/body_quat carry the fixture offsets a
// run draws into its model.
struct RunPose {
  double t = 0.0;                     // [s] simulated time
  int nq = 0, nmocap = 0, nbody = 0;  // sizes of the model it came from
  std::vector<double> qpos;           // nq
  std::vector<double> mocap_pos;      // 3 nmocap [m]
  std::vector<double> mocap_quat;     // 4 nmocap (w x y z)
  std::vector<double> body_pos;       // 3 nbody, in the parent [m]
  std::vector<double> body_quat;      // 4 nbody (w x y z)
};

// One plotted sample of the logged F/T sensor (RunResult::logged_sensor): its measured (or,
// for an estimated sensor, estimated) force on the robot side, in the sensor frame S [N],
// every kForceDecimation-th sample.
struct RunForceSample {
  double t = 0.0;                     // [s]
  Vector3 f_S = Vector3::Zero();      // [N]
};

// What changed since the last TakeUpdate (GUI thread).
struct RunUpdate {
  RunPhase phase = RunPhase::kIdle;
  double sim_time_s = 0.0;            // simulated time of the run [s]
  double expected_time_s = 0.0;       // RunRequest::expected_time_s [s]; 0: not known
  int begun = 0;                      // steps begun (RunController::steps())
  std::vector<RunForceSample> forces; // new samples, in time order
  std::optional<RunPose> pose;        // the latest pose, when there is a new one
};

struct RunRequest {
  uint64_t seed = 1;
  bool pause_at_start = false;        // pause at the run's first sample
  // The run's expected end, for the progress (the last run of the project) [s]; 0: unknown.
  double expected_time_s = 0.0;
};

class RunController : public QObject {
  Q_OBJECT

 public:
  static constexpr int kForceDecimation = 2;              // every 2nd sample: 8 ms
  static constexpr std::chrono::milliseconds kPublishPeriod{50};  // 20 Hz

  explicit RunController(QObject* parent = nullptr);
  // Stops a run and joins its thread.
  ~RunController() override;

  // Starts a run of `project` on the worker; false (nothing changes) while one runs.
  bool Start(Project project, const RunRequest& request);
  // Cancels: the run ends "cancelled" at its next progress report (every simulated second)
  // and a paused run goes on to it.
  void Stop();
  // Pauses at the next sample.
  void Pause();
  void Resume();
  // Runs on until the next state begins, then pauses (at that state's first sample).
  void StepOneState();

  // Blocks until the run has finished and joins the worker; false on timeout.
  bool Wait(std::chrono::milliseconds timeout);
  bool busy() const;                  // started and not finished
  RunPhase phase() const;

  // GUI thread: the news since the last call.
  RunUpdate TakeUpdate();

  // After finished: the run (its outcome is "cancelled" when stopped), or empty.
  const RunResult& result() const { return result_; }
  bool has_result() const { return has_result_.load(); }
  // The steps begun so far, as of the last sample published (any thread; a copy). A step
  // that still runs has an empty fired_by and t_end = +inf.
  std::vector<StepRecord> steps() const;
  // The sensor the run logs and plots (RunResult::logged_sensor), once the run has begun.
  std::string logged_sensor() const;
  const Project& project() const { return project_; }
  uint64_t seed() const { return request_.seed; }
  // Why the run could not be made (a project or simulation error), "" otherwise.
  const std::string& error() const { return error_; }

  // The steps begun and the simulated time, as of now.
  int begun() const;
  double sim_time() const;

  // Writes the finished run's report (WriteRunReport: report.json, signals.csv, forces.png,
  // states.png, report.html) into `dir`. Throws std::runtime_error without a result.
  ReportFiles WriteReport(const std::string& dir) const;

 signals:
  // From the worker (queued to the GUI thread): news for TakeUpdate, at most every
  // kPublishPeriod and at every change of phase.
  void updated();
  void phaseChanged();
  void finished();   // the worker is done; Wait() joins it at once

 private:
  void Work();
  void Observe(SimCellData* data, const RunResult& sofar);
  void CopySteps(const RunResult& sofar);   // into steps_, under mutex_
  bool Progress(double sim_time);
  void SetPhase(RunPhase p);
  void Publish(bool force);
  void CopyPose(const SimCellData& data, RunPose* pose) const;

  Project project_;
  RunRequest request_;
  std::thread worker_;

  mutable std::mutex mutex_;
  std::condition_variable wake_;      // the paused observer and Wait() wait on it
  RunPhase phase_ = RunPhase::kIdle;
  bool done_ = true;
  bool paused_ = false;
  bool pause_requested_ = false;
  int step_target_ = -1;              // pause when begun_ reaches it; -1: none
  std::atomic<bool> stop_{false};
  std::atomic<bool> update_pending_{false};

  // live state, under mutex_
  double sim_time_ = 0.0, expected_time_ = 0.0;
  int begun_ = 0;
  std::vector<StepRecord> steps_;
  std::string logged_sensor_;
  std::vector<RunForceSample> new_forces_;
  std::optional<RunPose> new_pose_;

  // worker-only during a run
  int sample_ = 0;                    // samples seen
  RunPose pose_template_;             // model arrays, copied once
  RunPose latest_pose_;               // the pose at the last sample seen
  std::chrono::steady_clock::time_point last_publish_, last_pose_, last_steps_;

  RunResult result_;
  std::atomic<bool> has_result_{false};
  std::string error_;
};

}  // namespace fc::studio
