#pragma once
// The executor runs a project's program on the simulated cell: native instructions on the
// robot controller, sensor skills on the external iTaSC controller at 250 Hz with hand-over
// in and out (thesis 3.2 "Software implementation", 6.4). It records a RunLog.

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "backend/estimation/search_learning.h"
#include "backend/skills/program.h"
#include "backend/sim/sim_cell.h"

namespace fc {

struct RunResult;

struct RunOptions {
  uint64_t seed = 1;
  double max_time = 120.0;            // [s] of simulated time
  bool randomize_parts = true;        // draw part poses from their uncertainty
  SimOptions sim;
  // Learned search speeds (thesis 4.3): when set, states with <velocity learn="true"> search
  // fast where no contact is expected and record where the contact came. Runs that share
  // it must run one after the other.
  SearchLearning* learning = nullptr;
  // Called after every sample with the cell as it is then and the run so far (its samples up
  // to this one, the steps begun; a step still running has an empty fired_by): snapshots of a
  // run at chosen times, a viewport animating it, a state list. It must change neither.
  std::function<void(SimCellData*, const RunResult&)> observer;
};

// One sample of the grasp-offset Kalman filter (thesis 4.3, Fig. 4.4), in a state with
// estimate_grasp="true". s = [y_u, z_u]: the flange origin o2 seen from f2, in f2 [m].
struct GraspEstimateSample {
  double t = 0.0;
  Eigen::Vector2d s_hat = Eigen::Vector2d::Zero();      // filter estimate
  Eigen::Vector2d s_control = Eigen::Vector2d::Zero();  // used for control
  Eigen::Vector2d sigma = Eigen::Vector2d::Zero();      // sqrt(diag P)
  Eigen::Vector2d s_true = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  bool converged = false;
};

// One executed step: a native instruction or one state of a skill.
struct StepRecord {
  std::string name;                   // "movel grasp_box" or the skill state's id
  std::string kind;                   // "native" or "skill"
  std::string skill;                  // skill name for skill states
  std::string arm;                    // "<robot>/<arm>" that executed the step
  double t_start = 0.0, t_end = 0.0;  // [s]
  std::string fired_by;               // why the step ended ("" while it runs)
  double signal = 0.0;                // the value that fired the transition (skill states)
  double threshold = 0.0;             // skill states: threshold [N]
  int search_output = -1;             // skill states: 0..5
  std::string task;                   // the program's <task> it belongs to, or ""
};

// Signals every 4 ms. Skill quantities are NaN outside skills.
struct RunSample {
  double t = 0.0;
  int step = -1;                      // index into RunResult::steps
  ArmVector q, qd, tau_ref;           // measured (interface) values of the logged arm
  Vector6 F_S_S = Vector6::Zero();    // measured F/T of the logged sensor (robot side, in S)
  Vector3 f_W = Vector3::Zero();      // its force in world axes (sensor pose as measured)
  Vector6 y, yd, F_y, yd_d0, ref;     // iTaSC outputs, velocities, forces, commands, refs
  Vector6 ydd_d0 = Vector6::Zero();   // commanded output accelerations (acceleration level)
  std::array<char, 6> ctrl{};         // 'P', 'V', 'F' per output, '-' outside skills
  double true_contact_force = 0.0;    // simulator truth, for reports only
};

struct CriterionResult {
  std::string part_frame, target_frame;
  double position_error = 0.0;        // [m]
  double rotation_error = 0.0;        // [rad]
  double tolerance = 0.0;
  bool ok = false;
};

struct RunResult {
  bool success = false;
  std::string outcome;                // "succeeded" or the failure reason
  double cycle_time_s = 0.0;
  double peak_contact_force = 0.0;    // largest measured |f| at the F/T sensor [N]
  double peak_true_contact_force = 0.0;
  long phantom_contacts_dropped = 0;  // simulator diagnostics (SimCellData), reports only
  uint64_t seed = 0;
  std::string logged_arm, logged_sensor;
  std::vector<std::string> joint_names;
  std::vector<StepRecord> steps;
  std::vector<CriterionResult> criteria;
  std::vector<RunSample> samples;
  std::vector<std::pair<std::string, Isometry3>> initial_part_poses;  // drawn truth
  std::vector<std::pair<std::string, Isometry3>> final_part_poses;    // truth at the end
  std::vector<std::pair<std::string, ThreadTruth>> final_threads;     // truth at the end
  std::vector<GraspEstimateSample> grasp_estimates;   // states with estimate_grasp
  // Learned searches used in this run: key "skill/state", the distance to the contact [m]
  // (rad for a guarded turn), and whether the fast schedule was active.
  struct LearnedSearch {
    std::string key;
    double distance = 0.0;
    bool fast = false;
  };
  std::vector<LearnedSearch> learned_searches;
};

// Called with the simulated time every simulated second; returning false cancels the run:
// it ends as a failure with outcome "cancelled".
using ProgressFn = std::function<bool(double sim_time)>;

RunResult RunProject(const Project& project, const std::shared_ptr<const SimCell>& cell,
                     const RunOptions& options, const ProgressFn& progress = {});

}  // namespace fc
