#pragma once
// Skills as state machines (thesis 3.2 "Skill specification", 6.3-6.4).
//
// Each state holds one kinematic chain (motion frame f1, tool f2) and a constraint per
// output of the chain: position (hold where the state started, or go to a value), velocity,
// or force (impedance (3.30)). Each state has ordered transitions; a transition carries a
// condition (force/torque threshold on any output, position reached, distance travelled,
// time in state, a counter, an estimator converged, and compound all/any) and may
// increment counters. Always on: a safety force limit and a per-state timeout, both ending
// the skill with outcome "failed" and the reason. Every fired transition reports why.
//
// Two sources generate machines: the thesis' SkillSpecification (one guarded motion per
// Action, each state's force threshold leads to the next) and forcecell's <skill> format
// (projects/FORMAT.md), which writes states and transitions out.

#include <array>
#include <map>
#include <string>
#include <vector>

#include "backend/control/task_controllers.h"
#include "backend/skills/skill_spec.h"

namespace fc {

// A scalar condition on the measurements of one state, or a compound of conditions.
struct Condition {
  enum class Kind { kForce, kPosition, kTravel, kTime, kCounter, kConverged, kGripped, kAll, kAny };
  Kind kind = Kind::kForce;
  int chain = 0;               // kForce, kPosition, kTravel: the kinematic chain
  int output = 2;              // kForce, kPosition, kTravel: 0..5 = x y z rx ry rz
  bool greater = true;         // true: fires when value >= threshold; false: <=
  double threshold = 0.0;      // [N], [Nm], [m], [rad], [s] or a count
  std::string name;            // kCounter: counter; kConverged: estimator; kGripped: arm id
  int arm = 0;                 // kGripped: 0 = the skill's arm, 1 = arm2; greater: holding
  std::string chain_name;      // two-arm skills: the chain's id (for messages)
  std::vector<Condition> children;  // kAll, kAny

  // "F_z <= -3.00 N", "travel y >= 12.0 mm", "all(F_z <= -3.00 N, t >= 0.50 s)"
  std::string Describe() const;
  // Force conditions are debounced and armed (StateMachine::debounce_samples, arm_delay_s).
  bool HasForce() const;
  std::string ChainTag() const;  // "[a]" in two-arm skills
};

struct Transition {
  std::string target;          // a state id, "done" (skill succeeded) or "fail"
  Condition when;
  std::vector<std::string> increments;  // counters incremented when it fires
  std::string fail_reason;     // target "fail": why
  int line = 0;
};

// The constraint of one output in a state.
struct OutputSpec {
  enum class Kind { kHold, kPosition, kVelocity, kForce };
  Kind kind = Kind::kHold;     // kHold: position held where the state (skill) started
  double value = 0.0;          // kPosition [m|rad], kVelocity [m/s|rad/s], kForce [N|Nm]
  double M = 10.0, D = 200.0;  // kForce: impedance (3.30) [kg or kg m^2], [N s/m or N m s]
  double v_max = 0.0;          // 0: safe default of the output kind
  double a_max = 0.0;          // kVelocity, kPosition: 0 = safe default of the output kind
  bool learn = false;          // kVelocity: learned search speed (thesis 4.3)
};

// Legacy view of a force-controlled output (thesis listing <Constraint>).
struct ForceConstraintState {
  int output = 2;
  double F_ref = 0.0;
  double M = 10.0, D = 200.0;
};

// A kinematic chain of a two-arm skill (thesis 3.3, the screwing skill's chains a and b):
// o1 in the world (base_arm = -1, f1 = the named frame) or on arm base_arm's flange (f1 = where
// the tip's tool is relative to that flange when the skill starts: held relative motion);
// o2 the flange of arm tip_arm, f2 the tool. Arms: 0 = the skill's arm, 1 = its arm2.
struct ChainDecl {
  std::string id;
  int base_arm = -1;
  int tip_arm = 0;
  std::string frame;                     // base_arm < 0
  Isometry3 X_RF1 = Isometry3::Identity();
  std::string tool;
  Isometry3 X_ET = Isometry3::Identity();
  int line = 0;
};

// A gripper command a state gives when it is entered (thesis Fig. 3.14: release the nut,
// grip it again). Close on `part`, or on nothing when it is empty.
struct GripperAction {
  int arm = 0;                           // 0 = the skill's arm, 1 = its arm2
  bool close = false;
  std::string part;
  int line = 0;
};

struct SkillState {
  std::string name;                      // state id
  std::vector<GripperAction> grippers;   // given on entry
  bool tare = false;                     // bias the skill's sensors on entry (an estimated
                                         // wrench is right near the pose it was tared at)
  std::string motionframe;               // f1 id
  std::string tool;                      // f2 id
  Isometry3 X_RF1 = Isometry3::Identity();  // motion frame in the robot base frame (at t = 0)
  Vector3 v_W_F1 = Vector3::Zero();      // its known velocity in the world (a conveyor: chi_k)
  Isometry3 X_ET = Isometry3::Identity();   // tool on the flange
  std::array<OutputSpec, 6> outputs;     // one-chain skills
  std::vector<std::array<OutputSpec, 6>> chain_outputs;  // two-arm skills: per ChainDecl
  std::vector<Transition> transitions;
  double timeout_s = 10.0;
  bool estimate_grasp = false;           // run the grasp-offset Kalman filter (thesis 4.3)
  // <orientation>: the three rotations turn together toward this orientation of f2 in f1
  // along the shortest rotation (instead of one controller per Euler angle).
  bool has_orientation = false;
  Quaternion q_F1F2 = Quaternion::Identity();
  double orientation_w_max = 0.5;        // [rad/s]
  int line = 0;

  // The guarded-motion summary used by reports: the first velocity output and the first
  // force threshold of the transitions (-1 / 0 when there is none).
  int search_output = -1;
  double search_velocity = 0.0;
  double threshold = 0.0;
  std::vector<ForceConstraintState> force_constraints;
  void Summarize();
};

struct StateMachine {
  std::string name;
  std::string source_file;
  std::string description;
  std::vector<SkillState> states;        // states[0] is the initial state
  ControlLevel level = ControlLevel::kVelocity;  // iTaSC level of the whole skill (thesis 3.2)
  std::vector<ChainDecl> chains;         // empty: one chain per state on one arm
  double force_limit = 40.0;             // [N] on |f|
  int debounce_samples = 2;              // force conditions must hold this many samples
  double arm_delay_s = 0.04;             // force conditions are armed this long after a
                                         // state starts, so the transient of the previous
                                         // transition's contact cannot fire the next one

  int FindState(const std::string& id) const;  // -1 when unknown
  // The controller of state `state` for output i, given the held position y_hold.
  ConstraintSpec6 Constraint(int state, int output, double y_hold) const;
  // Two-arm skills: the controller of output i of chain c.
  ConstraintSpec6 ChainConstraint(int state, int chain, int output, double y_hold) const;
  bool two_arm() const { return !chains.empty(); }
  // Replaces a frame or tool by id in every state (project bindings, thesis 6.4).
  bool BindFrame(const std::string& id, const Isometry3& X_RF1,
                 const Vector3& v_W_F1 = Vector3::Zero());
  bool BindTool(const std::string& id, const Isometry3& X_ET);
};

// One state per Action; each Action's threshold leads to the next, the last to "done".
StateMachine GenerateStateMachine(const SkillSpec& spec);

// forcecell's <skill> format (projects/FORMAT.md). Every problem is an InputError naming
// file:line:field.
StateMachine LoadStateMachineSkill(const std::string& path);
StateMachine ParseStateMachineSkill(const std::string& xml, const std::string& file_label);
// A skill file of either kind (by its root element).
StateMachine LoadSkillFile(const std::string& path);

// What the monitor sees in one sample: only what the robot interface and the controller
// give (thesis 2.2), never simulator truth.
struct MonitorInput {
  double t = 0.0;
  const double* F_y = nullptr;           // forces along the outputs (6 per chain)
  const double* y = nullptr;             // outputs (nullptr: position conditions are false)
  double f_norm = 0.0;                   // magnitude of the measured contact force
  std::map<std::string, bool> converged; // estimator states
  // Per arm (0 = arm, 1 = arm2): -1 fingers moving, 0 settled and holding nothing, 1 holding.
  std::array<int, 2> gripper = {-1, -1};
};

struct TransitionCheck {
  enum class Result { kStay, kNext, kDone, kFail, kTimeout, kForceLimit } result = Result::kStay;
  int next_state = -1;                   // kNext
  int transition = -1;                   // index of the fired transition
  std::string reason;                    // why it fired, with the values
  double signal = 0.0;                   // the (first) value that fired it
};

class StateMonitor {
 public:
  // Starts a skill: counters cleared.
  void Start() { counters_.clear(); }
  // Enters a state at time t with outputs y (nullptr: unknown; n: 6 per chain).
  void Enter(double t, const double* y = nullptr, int n = 6);
  TransitionCheck Check(const StateMachine& sm, int state, const MonitorInput& in);
  // Legacy form: forces only.
  TransitionCheck Check(const StateMachine& sm, int state, double t, const double* F_y,
                        double f_norm);
  int counter(const std::string& name) const;

 private:
  // signal, leaf: the value and the scalar condition that decided (for the reason).
  bool Eval(const Condition& c, const MonitorInput& in, bool armed, double* signal,
            const Condition** leaf) const;

  double t_enter_ = 0.0;
  std::array<double, 18> y_enter_{};
  bool y_enter_known_ = false;
  std::vector<int> debounce_;            // per transition of the current state
  std::map<std::string, int> counters_;
};

}  // namespace fc
