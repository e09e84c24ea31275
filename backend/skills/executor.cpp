#include "backend/skills/executor.h"

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <random>
#include <sstream>

#include "backend/control/itasc.h"
#include "backend/control/multi_chain.h"
#include "backend/estimation/grasp_offset_kalman.h"
#include "backend/estimation/motor_torque_wrench.h"
#include "station/errors.h"

namespace fc {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kNativeForceLimit = 40.0;  // [N] safety stop during native moves
constexpr int kMaxSkillTransitions = 1000;

class Run {
 public:
  Run(const Project& p, const std::shared_ptr<const SimCell>& cell, const RunOptions& o,
      const ProgressFn& progress)
      : p_(p), cell_(cell), o_(o), progress_(progress), data_(cell, o.seed * 7919 + 17) {}

  RunResult Execute();

 private:
  bool TickAndLog();                          // false when a safety condition fired
  void Fail(const std::string& why) {
    if (failed_) return;
    failed_ = true;
    result_.outcome = why;
  }
  void BeginStep(const std::string& name, const std::string& kind, const std::string& skill,
                 const std::string& arm) {
    StepRecord s;
    s.name = name;
    s.kind = kind;
    s.skill = skill;
    s.arm = arm;
    s.t_start = data_.time();
    s.task = task_ != nullptr ? task_->task : "";
    result_.steps.push_back(s);
    open_step_ = static_cast<int>(result_.steps.size()) - 1;
  }
  // Ends the step BeginStep began (other arms' steps may have been recorded since).
  void EndStep(const std::string& why, double signal = kNaN) {
    StepRecord& s = result_.steps[open_step_];
    s.t_end = data_.time();
    s.fired_by = why;
    s.signal = signal;
  }
  bool Native(const Instruction& in);
  bool Skill(const Instruction& in);
  bool TwoArmSkill(const Instruction& in);
  bool Parallel(const Instruction& in);
  // The transition check of one sample: the monitor sees the outputs, their forces and the
  // magnitude of the measured force at the skill's sensor.
  TransitionCheck CheckState(const StateMachine& sm, StateMonitor* monitor, int state,
                             const double* F_y, const double* y, const std::vector<int>& sensors,
                             const int* arms, int n_arms);
  // A fired transition: true to go on in *state (the next one), false when the skill ended
  // (*ok false when it failed, with the reason).
  bool FollowTransition(const StateMachine& sm, const TransitionCheck& c, int* state,
                        int* transitions, bool* ok);
  // Native instructions split for parallel arms: Start issues the command, Poll (after each
  // tick) says whether it has finished; a failure is reported through Fail.
  void StartNative(const Instruction& in, const std::string& field_prefix);
  enum class Poll { kRunning, kDone, kFailed };
  Poll PollNative(const Instruction& in, double t_start);
  std::map<int, std::string> coupling_error_;  // per arm: why its last <couple> did not lock
  std::map<std::string, std::string> skill_end_;  // skill id -> the state it ended in
  // Whether the <if>s round an instruction hold (a skill skipped or not yet run ended in none).
  bool Holds(const Instruction& in) const {
    for (const RunCondition& c : in.conditions) {
      const auto it = skill_end_.find(c.skill_id);
      if (it == skill_end_.end() || it->second != c.state) return false;
    }
    return true;
  }
  // The step's fired_by when PollNative failed it.
  static const char* FailedNativeReason(const Instruction& in) {
    return in.kind == Instruction::Kind::kCouple ? "tool out of capture" : "gripper closed on nothing";
  }
  // Sensors by index: the station's F/T sensors first, then its force estimators
  // (<sensor type="estimated">, thesis 8.3), which read like wrist sensors.
  int num_ft() const { return static_cast<int>(p_.station.spec.sensors.size()); }
  bool IsEstimated(int sensor) const { return sensor >= num_ft(); }
  int SensorIndex(const std::string& name) const {
    const int ft = cell_->FindSensor(name);
    if (ft >= 0) return ft;
    const auto& list = p_.station.spec.force_estimators;
    for (size_t i = 0; i < list.size(); ++i)
      if (list[i].name == name) return num_ft() + static_cast<int>(i);
    FC_DEMAND(false);  // the project loader checked the name
    return -1;
  }
  std::vector<int> SensorIndices(const std::string& names) const {
    std::vector<int> out;
    std::istringstream is(names);
    std::string n;
    while (is >> n) out.push_back(SensorIndex(n));
    return out;
  }
  const FtMeasurement& ReadWrench(int sensor) const {
    return IsEstimated(sensor) ? estimators_[sensor - num_ft()].reading : data_.ReadFt(sensor);
  }
  void Tare(int sensor) {
    if (IsEstimated(sensor)) {
      Estimator& e = estimators_[sensor - num_ft()];
      e.est.Tare();
      e.reading.F_S_S.setZero();
    } else {
      data_.TareFt(sensor);
    }
  }
  // The cell arm a sensor rides on, -1 for a table sensor.
  int SensorArm(int sensor) const {
    return IsEstimated(sensor) ? estimators_[sensor - num_ft()].arm : sensor_arm_[sensor];
  }
  // The flange pose X_WE the robot controller knows: forward kinematics of the measured joints
  // (never the truth).
  Isometry3 MeasuredFlangePose(int arm) const {
    const CellArm& a = cell_->arm(arm);
    return a.X_WB * ArmForward(p_.station.robots[a.robot], a.chain, data_.ReadArm(arm).q);
  }
  // The controller's idea of a sensor's pose: a table sensor's from the station, a wrist
  // sensor's (or an estimator's frame) from its arm's measured joints (never the truth).
  Isometry3 SensorPose(int sensor) const {
    const int arm = SensorArm(sensor);
    if (arm < 0) return p_.station.SensorPose(p_.station.spec.sensors[sensor]);
    const Isometry3& X_MS = IsEstimated(sensor)
                                ? p_.station.spec.force_estimators[sensor - num_ft()].X_MS
                                : p_.station.spec.sensors[sensor].X_MS;
    return MeasuredFlangePose(arm) * X_MS;
  }
  // Each sample: the estimators see the arms' measured joints and motor torques.
  void UpdateEstimators();
  // The gripper commands of a state, given on entry; the grippers' state for the monitor.
  void EnterGrippers(const SkillState& st, const int* arms, int n_arms);
  std::array<int, 2> GripperStates(const int* arms, int n_arms) const;
  int ArmIndex(const std::string& name) const {
    const int a = cell_->FindArm(name);
    FC_DEMAND(a >= 0);
    return a;
  }

  const Project& p_;
  std::shared_ptr<const SimCell> cell_;
  RunOptions o_;
  ProgressFn progress_;
  SimCellData data_;
  RunResult result_;
  bool failed_ = false;
  int log_arm_ = 0;
  int log_sensor_ = -1;
  std::vector<int> sensor_arm_;  // per sensor: the cell arm a wrist sensor rides on, or -1
  struct Estimator {
    int arm = -1;
    MotorTorqueWrench est;
    FtMeasurement reading;
  };
  std::vector<Estimator> estimators_;
  std::vector<Eigen::VectorXd> robot_q_;  // per robot: the joints the estimators' gravity sees

  const ItascController* active_ctrl_ = nullptr;
  const MultiChainItasc* active_multi_ = nullptr;  // two-arm skills: chain 0 is logged
  int log_step_ = -1;  // in a parallel block: the logged arm's current step
  const Instruction* task_ = nullptr;  // the instruction whose steps BeginStep records
  int open_step_ = -1;                  // the step BeginStep began (EndStep ends it)
  // In a <parallel> with a skill running: advances the other sequences after each tick;
  // false when one of their instructions failed.
  std::function<bool()> background_;
};

void Run::UpdateEstimators() {
  for (Estimator& e : estimators_) {
    const CellArm& ca = cell_->arm(e.arm);
    // The gravity model wants the whole robot: the other arms' measured joints.
    for (int k = 0; k < cell_->num_arms(); ++k) {
      const CellArm& other = cell_->arm(k);
      if (k == e.arm || other.robot != ca.robot) continue;
      const ArmVector& q = data_.ReadArm(k).q;
      for (size_t j = 0; j < other.q_index.size(); ++j) robot_q_[ca.robot][other.q_index[j]] = q[j];
    }
    e.est.SetRobotQ(robot_q_[ca.robot]);
    const ArmMeasurement& m = data_.ReadArm(e.arm);
    e.est.Update(m.q, m.tau_ref);
    e.reading.t = m.t;
    e.reading.F_S_S = e.est.F_T_T();
  }
}

void Run::EnterGrippers(const SkillState& st, const int* arms, int n_arms) {
  for (const GripperAction& g : st.grippers) {
    FC_DEMAND(g.arm < n_arms);
    if (g.close)
      data_.Grip(arms[g.arm], g.part);
    else
      data_.Release(arms[g.arm]);
  }
}

std::array<int, 2> Run::GripperStates(const int* arms, int n_arms) const {
  std::array<int, 2> out = {-1, -1};
  for (int k = 0; k < n_arms; ++k)
    out[k] = !data_.GripperSettled(arms[k]) ? -1 : data_.Holding(arms[k]) ? 1 : 0;
  return out;
}

bool Run::TickAndLog() {
  data_.Tick();
  UpdateEstimators();
  RunSample s;
  s.t = data_.time();
  s.step = log_step_ >= 0 ? log_step_ : open_step_;
  const ArmMeasurement& m = data_.ReadArm(log_arm_);
  s.q = m.q;
  s.qd = m.qd;
  s.tau_ref = m.tau_ref;
  if (log_sensor_ >= 0) {
    s.F_S_S = ReadWrench(log_sensor_).F_S_S;
    s.f_W = SensorPose(log_sensor_).linear() * s.F_S_S.head<3>();
  }
  s.true_contact_force = data_.MaxContactForce();
  if (active_ctrl_ != nullptr) {
    s.y = active_ctrl_->y();
    s.yd = active_ctrl_->yd();
    s.F_y = active_ctrl_->F_y();
    s.yd_d0 = active_ctrl_->yd_desired();
    s.ydd_d0 = active_ctrl_->ydd_desired();
    for (int i = 0; i < 6; ++i) {
      const ConstraintSpec6& c = active_ctrl_->constraint(i);
      switch (c.type) {
        case ConstraintType::kPosition:
          s.ctrl[i] = 'P';
          s.ref[i] = c.y_ref;
          break;
        case ConstraintType::kVelocity:
          s.ctrl[i] = 'V';
          s.ref[i] = c.yd_ref;
          break;
        case ConstraintType::kForce:
          s.ctrl[i] = 'F';
          s.ref[i] = c.F_ref;
          break;
      }
    }
  } else if (active_multi_ != nullptr) {
    const MultiChainItasc& mc = *active_multi_;
    s.y = s.yd = s.F_y = s.yd_d0 = s.ref = Vector6::Constant(kNaN);
    s.ctrl.fill('-');
    for (int i = 0; i < 6; ++i) {
      const int k = mc.output_index(0, i);
      if (k < 0) continue;
      s.y[i] = mc.y()[k];
      s.yd[i] = mc.yd()[k];
      s.F_y[i] = mc.F_y()[k];
      s.yd_d0[i] = mc.yd_desired()[k];
      s.ydd_d0[i] = mc.ydd_desired()[k];
      const ConstraintSpec6& c = mc.constraint(k);
      s.ctrl[i] = c.type == ConstraintType::kPosition ? 'P' : c.type == ConstraintType::kVelocity ? 'V' : 'F';
      s.ref[i] = c.type == ConstraintType::kPosition ? c.y_ref
                 : c.type == ConstraintType::kVelocity ? c.yd_ref
                                                        : c.F_ref;
    }
  } else {
    s.y = s.yd = s.F_y = s.yd_d0 = s.ref = Vector6::Constant(kNaN);
    s.ctrl.fill('-');
  }
  const double f = s.F_S_S.head<3>().norm();
  result_.peak_contact_force = std::max(result_.peak_contact_force, f);
  result_.peak_true_contact_force = std::max(result_.peak_true_contact_force, s.true_contact_force);
  result_.samples.push_back(std::move(s));
  if (o_.observer) o_.observer(&data_, result_);
  // a skill inside a <parallel>: the other arms' native instructions go on after each tick
  if (background_ && !background_()) return false;
  if (progress_ && result_.samples.size() % 250 == 0 && !progress_(data_.time())) {
    Fail("cancelled");
    return false;
  }
  if (data_.time() > o_.max_time) {
    Fail("timeout: the program did not finish within " + std::to_string(o_.max_time) + " s");
    return false;
  }
  // An estimated wrench is not watched during native moves: it is tared for a skill and
  // neglects the arm's dynamics (the robot controller's own collision supervision is there).
  const bool measured = log_sensor_ >= 0 && !IsEstimated(log_sensor_);
  if (measured && active_ctrl_ == nullptr && active_multi_ == nullptr && f > kNativeForceLimit) {
    Fail("safety force limit during a native move: |F| = " + std::to_string(f) + " N");
    return false;
  }
  return true;
}

bool Run::Native(const Instruction& in) {
  task_ = &in;
  BeginStep(in.label, "native", "", in.arm);
  try {
    const double t0 = data_.time();
    StartNative(in, "project/program/");
    while (true) {
      const Poll p = PollNative(in, t0);
      if (p == Poll::kFailed) {
        EndStep(FailedNativeReason(in));
        return false;
      }
      if (p == Poll::kDone) break;
      if (!TickAndLog()) return false;
    }
  } catch (const InputError& e) {
    EndStep("error");
    Fail(std::string("program line ") + std::to_string(in.line) + ": " + e.what());
    return false;
  }
  EndStep("done");
  return true;
}

bool Run::Skill(const Instruction& in) {
  task_ = &in;
  const StateMachine& sm = *in.skill;
  const int a = ArmIndex(in.arm);
  const CellArm& ca = cell_->arm(a);
  const RobotModel& rm = p_.station.robots[ca.robot];
  const int sensor = SensorIndex(in.sensor);
  // Bias the sensor before the guarded motions (held tools and parts weigh on a wrist sensor).
  Tare(sensor);
  ItascController ctrl(&rm, &ca.chain, ca.X_WB);
  ctrl.SetLevel(sm.level);
  // Hand-over from the native controller (thesis 3.2): start from its references.
  data_.SetArmMode(a, ArmMode::kExternal);
  ArmVector q_ref, qd_ref;
  data_.HandoverReference(a, &q_ref, &qd_ref);
  const double h = cell_->sample_time();
  Vector6 y_start = Vector6::Zero();
  KinematicChain chain_prev;
  Isometry3 X_RF1_prev = Isometry3::Identity();
  Vector3 v_prev = Vector3::Zero();
  bool first = true;
  StateMonitor monitor;
  monitor.Start();
  bool ok = true;
  int si = 0;
  int transitions = 0;
  while (ok) {
    const SkillState& st = sm.states[si];
    KinematicChain chain;
    chain.X_WO1 = ca.X_WB * st.X_RF1;
    chain.X_WO1.translation() += st.v_W_F1 * data_.time();  // a conveyor has moved since t = 0
    chain.X_EF2 = st.X_ET;
    ctrl.SetChain(chain);
    // A new chain (another frame or tool) restarts the controller; a moving frame's drift
    // since the last state does not.
    const bool same_frame = st.X_RF1.isApprox(X_RF1_prev) && st.v_W_F1 == v_prev;
    X_RF1_prev = st.X_RF1;
    v_prev = st.v_W_F1;
    if (first || !same_frame || !chain.X_EF2.isApprox(chain_prev.X_EF2)) {
      if (sm.level == ControlLevel::kAcceleration)  // the hand-over keeps the joint speeds
        ctrl.Reset(data_.ReadArm(a).q, first ? q_ref : ctrl.q_ref(),
                   first ? qd_ref : ctrl.qd_ref());
      else
        ctrl.Reset(data_.ReadArm(a).q, first ? q_ref : ctrl.q_ref());
      y_start = ctrl.y();
    }
    chain_prev = chain;
    first = false;
    for (int i = 0; i < 6; ++i)
      ctrl.SetConstraint(i, sm.Constraint(si, i, i < 3 ? ctrl.y()[i] : y_start[i]));
    if (st.has_orientation) {
      OrientationConstraint oc;
      oc.q_F1F2 = st.q_F1F2;
      oc.w_max = st.orientation_w_max;
      ctrl.SetOrientationTarget(oc);
    }
    active_ctrl_ = &ctrl;
    BeginStep(st.name, "skill", sm.name, in.arm);
    result_.steps[open_step_].threshold = st.threshold;
    result_.steps[open_step_].search_output = st.search_output;
    monitor.Enter(data_.time(), ctrl.y().data());
    EnterGrippers(st, &a, 1);
    if (st.tare) Tare(sensor);
    const Vector6 y_enter = ctrl.y();
    // Learned search (thesis 4.3): the first learning velocity output of the state.
    int learn_out = -1;
    for (int i = 0; i < 6 && learn_out < 0; ++i)
      if (st.outputs[i].kind == OutputSpec::Kind::kVelocity && st.outputs[i].learn) learn_out = i;
    const std::string learn_key = sm.name + "/" + st.name;
    std::optional<SearchSchedule> schedule;
    if (learn_out >= 0 && o_.learning != nullptr)
      schedule = o_.learning->Schedule(
          learn_key, st.outputs[learn_out].value,
          learn_out >= 3 ? SearchMotion::kRotation : SearchMotion::kTranslation,
          ctrl.constraint(learn_out).a_max);  // it brakes no harder than its output may
    double commanded_speed = st.outputs[learn_out < 0 ? 0 : learn_out].value;
    // Grasp-offset estimation (thesis 4.3, (4.2)-(4.12)) during this state.
    std::optional<GraspOffsetKalman> kf;
    Eigen::Vector2d s_true = Eigen::Vector2d::Constant(kNaN);
    if (st.estimate_grasp) {
      GraspOffsetKalmanParams kp;
      kp.s0 = GraspOffsetOf(ctrl.chain().X_EF2);
      kp.h = h;
      kf.emplace(kp);
      if (!in.grasp_truth.empty()) {
        // Simulator truth, for the report only: where f2 really is on the flange.
        const FrameSpec* f = p_.station.FindFrame(in.grasp_truth);
        s_true = GraspOffsetOf(data_.TrueFlangePose(a).inverse() *
                               data_.TruePartPose(f->attached_to) * f->X_AF);
      }
    }
    bool grasp_applied = false;
    bool rebase = false;
    while (true) {
      const ArmMeasurement& m = data_.ReadArm(a);
      const FtMeasurement& f = ReadWrench(sensor);
      if (schedule) {
        const double d = std::abs(ctrl.y()[learn_out] - y_enter[learn_out]);
        const double v = schedule->SearchSpeedAt(d);
        if (v != commanded_speed) {
          ConstraintSpec6 c = ctrl.constraint(learn_out);
          c.yd_ref = v;
          c.v_max = std::abs(schedule->fast_speed()) * 1.01;
          ctrl.SetConstraint(learn_out, c);
          commanded_speed = v;
        }
      }
      if (!st.v_W_F1.isZero()) {
        // chi_k (thesis 3.2): o1 rides on a conveyor whose motion the station knows.
        Isometry3 X_WO1 = ca.X_WB * st.X_RF1;
        X_WO1.translation() += st.v_W_F1 * data_.time();
        Vector6 V = Vector6::Zero();
        V.head<3>() = st.v_W_F1;
        ctrl.SetObjectMotion(X_WO1, V);
      }
      ctrl.Tick(m.q, m.qd, f.F_S_S, SensorPose(sensor), h);
      data_.CommandArm(a, ctrl.q_ref(), ctrl.qd_ref(), ArmVector::Zero(m.q.size()));
      if (!TickAndLog()) {
        ok = false;
        break;
      }
      if (rebase) {
        // Held outputs keep the place they had, now in the corrected model's coordinates.
        for (int i = 0; i < 6; ++i)
          if (st.outputs[i].kind == OutputSpec::Kind::kHold)
            ctrl.SetConstraint(i, sm.Constraint(si, i, ctrl.y()[i]));
        y_start.tail<3>() = ctrl.y().tail<3>();
        rebase = false;
      }
      if (kf) {
        // The filter keeps running after its estimate took over (thesis Fig. 4.4).
        // Measurements the robot gives: the flange twist from the measured joints, in f2.
        ArmJacobian J;
        Isometry3 X_BE;
        ArmJacobianAt(rm, ca.chain, m.q, Isometry3::Identity(), &J, &X_BE);
        const Vector6 V_BE_B = J * m.qd;
        const Matrix3 R_BF2 = X_BE.linear() * ctrl.chain().X_EF2.linear();
        const Vector3 w_F2 = R_BF2.transpose() * V_BE_B.tail<3>();
        kf->Predict();
        kf->Update(w_F2.x(), R_BF2.transpose() * V_BE_B.head<3>());
        GraspEstimateSample g;
        g.t = data_.time();
        g.s_hat = kf->estimate();
        g.s_control = kf->control_estimate();
        g.sigma = kf->covariance().diagonal().cwiseSqrt();
        g.s_true = s_true;
        g.converged = kf->converged();
        result_.grasp_estimates.push_back(g);
        if (kf->converged() && !grasp_applied) {
          // Once the covariance has settled the estimate is used for control (thesis 4.4,
          // Fig. 4.4's green line): fed back as the grasp's uncertainty coordinates
          // chi_u2 = -(s - s_guess) (3.9) for the rest of the skill. Held outputs are re-based.
          UncertaintyEstimate u;
          u.chi_u[7] = -(kf->estimate()[0] - kf->initial_guess()[0]);
          u.chi_u[8] = -(kf->estimate()[1] - kf->initial_guess()[1]);
          ctrl.SetUncertainty(u);
          grasp_applied = true;
          rebase = true;  // after the next model update
        }
      }
      const TransitionCheck c =
          CheckState(sm, &monitor, si, ctrl.F_y().data(), ctrl.y().data(), {sensor}, &a, 1);
      if (c.result == TransitionCheck::Result::kStay) continue;
      EndStep(c.reason, c.signal);
      // A rotation this state controlled is held where it ended from now on (rotations no
      // state touched stay where the skill started).
      for (int i = 3; i < 6; ++i)
        if (st.outputs[i].kind != OutputSpec::Kind::kHold || st.has_orientation)
          y_start[i] = ctrl.y()[i];
      if (learn_out >= 0 && (c.result == TransitionCheck::Result::kNext ||
                             c.result == TransitionCheck::Result::kDone)) {
        const double d = std::abs(ctrl.y()[learn_out] - y_enter[learn_out]);
        result_.learned_searches.push_back({learn_key, d, schedule && schedule->learned()});
        if (o_.learning != nullptr) o_.learning->Record(learn_key, d);
      }
      if (!FollowTransition(sm, c, &si, &transitions, &ok)) {
        active_ctrl_ = nullptr;
        data_.SetArmMode(a, ArmMode::kNative);
        return ok;
      }
      break;
    }
  }
  // Hand back to the native controller, which holds the last reference.
  active_ctrl_ = nullptr;
  data_.SetArmMode(a, ArmMode::kNative);
  return ok;
}

TransitionCheck Run::CheckState(const StateMachine& sm, StateMonitor* monitor, int state,
                                const double* F_y, const double* y,
                                const std::vector<int>& sensors, const int* arms, int n_arms) {
  MonitorInput mi;
  mi.t = data_.time();
  mi.F_y = F_y;
  mi.y = y;
  for (int sensor : sensors)
    mi.f_norm = std::max(mi.f_norm, ReadWrench(sensor).F_S_S.head<3>().norm());
  mi.gripper = GripperStates(arms, n_arms);
  return monitor->Check(sm, state, mi);
}

bool Run::FollowTransition(const StateMachine& sm, const TransitionCheck& c, int* state,
                           int* transitions, bool* ok) {
  if (c.result == TransitionCheck::Result::kNext) {
    *state = c.next_state;
    if (++*transitions <= kMaxSkillTransitions) return true;
    Fail("skill " + sm.name + ": more than " + std::to_string(kMaxSkillTransitions) +
         " transitions (a recovery loop that never ends?)");
    *ok = false;
    return true;  // the loop ends on !ok
  }
  if (c.result != TransitionCheck::Result::kDone) {
    Fail("skill " + sm.name + ": " + c.reason);
    *ok = false;
  } else if (!task_->id.empty()) {
    skill_end_[task_->id] = sm.states[*state].name;  // for the <if>s that name it
  }
  return false;
}

// A skill over two arms (thesis 3.3: the screwing skill's chains a and b, the dual-arm lift):
// one MultiChainItasc over both arms' stacked joints, one state machine. Both arms are handed
// over to the external controller at the start and back at the end.
bool Run::TwoArmSkill(const Instruction& in) {
  task_ = &in;
  const StateMachine& sm = *in.skill;
  const int arms[2] = {ArmIndex(in.arm), ArmIndex(in.arm2)};
  std::vector<MultiArm> ma;
  for (int a : arms) {
    const CellArm& ca = cell_->arm(a);
    ma.push_back({&p_.station.robots[ca.robot], &ca.chain, ca.X_WB});
  }
  MultiChainItasc mc(ma);
  mc.SetLevel(sm.level);
  // Each chain reads the skill's sensor on its tip arm, else its first table sensor, else
  // the first one listed.
  const std::vector<int> sensors = SensorIndices(in.sensor);
  for (int sensor : sensors) Tare(sensor);
  std::vector<int> chain_sensor;
  for (const ChainDecl& d : sm.chains) {
    int pick = -1;
    for (int s : sensors)
      if (pick < 0 && SensorArm(s) == arms[d.tip_arm]) pick = s;
    for (int s : sensors)
      if (pick < 0 && SensorArm(s) < 0) pick = s;
    chain_sensor.push_back(pick >= 0 ? pick : sensors.front());
  }
  // Hand-over: both arms start from their native references.
  MultiVector q_meas(mc.ndof()), q_ref(mc.ndof());
  for (int k = 0; k < 2; ++k) {
    data_.SetArmMode(arms[k], ArmMode::kExternal);
    ArmVector qr, qdr;
    data_.HandoverReference(arms[k], &qr, &qdr);
    const int n = static_cast<int>(qr.size());
    q_ref.segment(mc.joint_offset(k), n) = qr;
    q_meas.segment(mc.joint_offset(k), n) = data_.ReadArm(arms[k]).q;
  }
  auto flange = [&](int k, const MultiVector& q) {
    const CellArm& ca = cell_->arm(arms[k]);
    const int n = cell_->arm(arms[k]).chain.ndof;
    const ArmVector qa = q.segment(mc.joint_offset(k), n);
    return Isometry3(ca.X_WB * ArmForward(p_.station.robots[ca.robot], ca.chain, qa));
  };
  for (const ChainDecl& d : sm.chains) {
    ChainSpec c;
    c.base_arm = d.base_arm;
    c.tip_arm = d.tip_arm;
    c.X_EF2 = d.X_ET;
    if (d.base_arm < 0) {
      c.X_WO1 = cell_->arm(arms[0]).X_WB * d.X_RF1;
    } else {
      // f1 on the base arm's flange where the tip's tool is now: the chain holds the
      // relative pose it starts with.
      c.X_O1F1 = flange(d.base_arm, q_meas).inverse() * flange(d.tip_arm, q_meas) * d.X_ET;
    }
    mc.AddChain(c);
  }
  mc.Reset(q_meas, q_ref);
  const double h = cell_->sample_time();
  const int n_out = 6 * static_cast<int>(sm.chains.size());
  StateMonitor monitor;
  monitor.Start();
  int si = 0, transitions = 0;
  bool ok = true;
  active_multi_ = &mc;
  MultiVector q(mc.ndof()), qd(mc.ndof());
  bool first_state = true;
  while (ok) {
    const SkillState& st = sm.states[si];
    for (size_t c = 0; c < sm.chains.size(); ++c)
      for (int i = 0; i < 6; ++i) {
        const int k = mc.output_index(static_cast<int>(c), i);
        // An output held on from a position-controlled state keeps that state's reference,
        // not the measurement of the moment (a contact let go springs the arm back: holding
        // the transient would hold the wrong place).
        const ConstraintSpec6& before = mc.constraint(k);
        const bool keep = !first_state && before.type == ConstraintType::kPosition &&
                          st.chain_outputs[c][i].kind == OutputSpec::Kind::kHold;
        mc.SetConstraint(k, sm.ChainConstraint(si, static_cast<int>(c), i,
                                               keep ? before.y_ref : mc.y()[k]));
      }
    first_state = false;
    BeginStep(st.name, "skill", sm.name, in.arm + "+" + in.arm2);
    result_.steps[open_step_].threshold = st.threshold;
    result_.steps[open_step_].search_output = st.search_output;
    monitor.Enter(data_.time(), mc.y().data(), n_out);
    EnterGrippers(st, arms, 2);
    if (st.tare)
      for (int sensor : sensors) Tare(sensor);
    while (true) {
      for (int k = 0; k < 2; ++k) {
        const ArmMeasurement& m = data_.ReadArm(arms[k]);
        const int n = static_cast<int>(m.q.size());
        q.segment(mc.joint_offset(k), n) = m.q;
        qd.segment(mc.joint_offset(k), n) = m.qd;
      }
      for (size_t c = 0; c < sm.chains.size(); ++c)
        mc.SetWrench(static_cast<int>(c), ReadWrench(chain_sensor[c]).F_S_S,
                     SensorPose(chain_sensor[c]));
      mc.Tick(q, qd, h);
      for (int k = 0; k < 2; ++k) {
        const int n = static_cast<int>(data_.ReadArm(arms[k]).q.size());
        data_.CommandArm(arms[k], mc.q_ref().segment(mc.joint_offset(k), n),
                         mc.qd_ref().segment(mc.joint_offset(k), n), ArmVector::Zero(n));
      }
      if (!TickAndLog()) {
        ok = false;
        break;
      }
      const TransitionCheck c =
          CheckState(sm, &monitor, si, mc.F_y().data(), mc.y().data(), sensors, arms, 2);
      if (c.result == TransitionCheck::Result::kStay) continue;
      EndStep(c.reason, c.signal);
      if (FollowTransition(sm, c, &si, &transitions, &ok)) break;
      active_multi_ = nullptr;
      for (int a : arms) data_.SetArmMode(a, ArmMode::kNative);
      return ok;
    }
  }
  active_multi_ = nullptr;
  for (int a : arms) data_.SetArmMode(a, ArmMode::kNative);
  return ok;
}

void Run::StartNative(const Instruction& in, const std::string& field_prefix) {
  if (in.kind == Instruction::Kind::kWait) return;
  const int a = ArmIndex(in.arm);
  switch (in.kind) {
    case Instruction::Kind::kMoveJ: {
      ArmVector q_target;
      if (!in.target.empty()) {
        const CellArm& ca = cell_->arm(a);
        const RobotModel& rm = p_.station.robots[ca.robot];
        const Isometry3 X_BT = ca.X_WB.inverse() * p_.station.NominalFramePose(in.target);
        ArmVector q_ref, qd_ref;
        data_.HandoverReference(a, &q_ref, &qd_ref);
        const IkResult ik = SolveIk(rm, rm.arms[ca.arm], ca.chain, X_BT,
                                    p_.station.FindTool(in.tool)->X_ET, q_ref);
        if (!ik.converged)
          throw InputError(p_.file, in.line, field_prefix + "movej/@target",
                           "target '" + in.target + "' is not reachable by " + in.arm);
        q_target = ik.q;
      } else {
        q_target = Eigen::Map<const Eigen::VectorXd>(in.q_target.data(), in.q_target.size());
      }
      data_.MoveJ(a, q_target, in.speed);
      break;
    }
    case Instruction::Kind::kMoveL: {
      Isometry3 X_WT = p_.station.NominalFramePose(in.target);
      if (!in.wobj_arm.empty()) {
        // The work object rides on the other arm's tool: where its measured joints put it now
        // (what the robot controller knows; never the simulator's truth).
        const Isometry3 X_WT2 =
            MeasuredFlangePose(ArmIndex(in.wobj_arm)) * p_.station.FindTool(in.wobj_tool)->X_ET;
        X_WT = X_WT2 * p_.station.NominalFramePose(in.wobj_frame).inverse() * X_WT;
      }
      data_.MoveL(a, X_WT, p_.station.FindTool(in.tool)->X_ET, in.speed, in.rot_speed);
      break;
    }
    case Instruction::Kind::kGrip:
      data_.SetGraspOffset(a, in.grasp_offset);
      data_.Grip(a, in.part);
      break;
    case Instruction::Kind::kRelease:
      data_.Release(a);
      break;
    case Instruction::Kind::kCouple:
    case Instruction::Kind::kUncouple: {
      std::string& error = coupling_error_[a];
      error.clear();
      for (const std::string& name : in.couplers) {
        const int c = cell_->FindCoupler(name);
        FC_DEMAND(c >= 0 && cell_->coupler(c).arm == a);  // LoadProject checked both
        if (in.kind == Instruction::Kind::kUncouple) {
          data_.Uncouple(c);
          continue;
        }
        const CouplingCheck check = data_.Couple(c);
        if (!check.engaged && error.empty()) {
          char why[200];
          std::snprintf(why, sizeof why,
                        "couple %s: the tool is %.1f mm and %.1f deg from its seat (capture %.1f mm, %.1f deg)",
                        name.c_str(), check.distance * 1e3, check.angle * 180 / M_PI,
                        cell_->coupler(c).spec.capture * 1e3, cell_->coupler(c).spec.capture_angle * 180 / M_PI);
          error = why;
        }
      }
      break;
    }
    case Instruction::Kind::kWait:
      break;
    case Instruction::Kind::kSkill:
    case Instruction::Kind::kParallel:
      FC_DEMAND(false);  // the parser allows native instructions only
  }
}

Run::Poll Run::PollNative(const Instruction& in, double t_start) {
  if (in.kind == Instruction::Kind::kWait)
    return data_.time() >= t_start + in.duration - 1e-9 ? Poll::kDone : Poll::kRunning;
  const int a = ArmIndex(in.arm);
  const bool ticked = data_.time() > t_start + 1e-9;  // the gripper needs one sample to start
  switch (in.kind) {
    case Instruction::Kind::kMoveJ:
    case Instruction::Kind::kMoveL:
      return data_.MotionDone(a) ? Poll::kDone : Poll::kRunning;
    case Instruction::Kind::kGrip:
      if (!ticked || !data_.GripperSettled(a)) return Poll::kRunning;
      if (!in.part.empty() && !data_.Holding(a)) {
        Fail("grip " + in.part + ": the part is not between the fingers");
        return Poll::kFailed;
      }
      return Poll::kDone;
    case Instruction::Kind::kRelease:
      return ticked && data_.GripperSettled(a) ? Poll::kDone : Poll::kRunning;
    case Instruction::Kind::kCouple:
    case Instruction::Kind::kUncouple: {
      // the locks' pneumatics: the longest lock_time of the couplers
      if (!ticked || data_.time() < t_start + in.duration - 1e-9) return Poll::kRunning;
      if (!coupling_error_[a].empty()) {
        Fail(coupling_error_[a]);
        return Poll::kFailed;
      }
      return Poll::kDone;
    }
    case Instruction::Kind::kWait:
      return data_.time() >= t_start + in.duration - 1e-9 ? Poll::kDone : Poll::kRunning;
    case Instruction::Kind::kSkill:
    case Instruction::Kind::kParallel:
      break;
  }
  FC_DEMAND(false);
  return Poll::kFailed;
}

// Arms working at the same time (thesis 3.3): each sequence advances on its own; one tick of
// the cell serves all of them. Each instruction is a step of its arm in the log. A one-arm
// skill in a sequence runs while the other sequences' native instructions go on (they are
// advanced after every tick of the skill); one skill at a time: a sequence that reaches a
// skill while another runs waits for it.
bool Run::Parallel(const Instruction& par) {
  struct Branch {
    const std::vector<Instruction>* seq;
    size_t next = 0;
    int step = -1;         // index into result_.steps of the running native instruction
    double t_start = 0.0;
    bool done = false;
  };
  std::vector<Branch> branches;
  for (const std::vector<Instruction>& seq : par.branches) branches.push_back({&seq});
  const std::string logged = cell_->arm(log_arm_).name;
  const Branch* in_skill = nullptr;  // the branch whose skill is running
  // Starts the next native instruction of every idle branch; returns a branch whose next
  // instruction is a skill (nullptr when none), and whether every branch is done.
  auto start = [&](bool* all_done) -> Branch* {
    Branch* skill = nullptr;
    *all_done = true;
    for (Branch& b : branches) {
      if (&b == in_skill) {
        *all_done = false;
        continue;
      }
      if (b.done || b.step >= 0) {
        *all_done &= b.done;
        continue;
      }
      while (b.next < b.seq->size() && !Holds((*b.seq)[b.next])) ++b.next;
      if (b.next == b.seq->size()) {
        b.done = true;
        continue;
      }
      *all_done = false;
      const Instruction& in = (*b.seq)[b.next];
      if (in.kind == Instruction::Kind::kSkill) {
        if (skill == nullptr) skill = &b;
        continue;
      }
      StepRecord r;
      r.name = in.label;
      r.kind = "native";
      r.arm = in.arm;
      r.t_start = data_.time();
      r.task = in.task;
      result_.steps.push_back(r);
      b.step = static_cast<int>(result_.steps.size()) - 1;
      b.t_start = data_.time();
      StartNative(in, "project/program/parallel/sequence/");
    }
    log_step_ = -1;
    for (const Branch& b : branches)
      if (b.step >= 0 && (*b.seq)[b.next].arm == logged) log_step_ = b.step;
    return skill;
  };
  // Polls the running native instructions after a tick; false when one failed.
  auto poll = [&]() {
    bool fine = true;
    for (Branch& b : branches) {
      if (b.step < 0) continue;
      const Poll p = PollNative((*b.seq)[b.next], b.t_start);
      if (p == Poll::kRunning) continue;
      result_.steps[b.step].t_end = data_.time();
      result_.steps[b.step].fired_by = p == Poll::kDone ? "done" : FailedNativeReason((*b.seq)[b.next]);
      b.step = -1;
      ++b.next;
      if (p == Poll::kFailed) fine = false;
    }
    return fine;
  };
  bool ok = true;
  try {
    while (ok) {
      bool all_done = false;
      Branch* skill = start(&all_done);
      if (all_done) break;
      if (skill != nullptr) {
        // the skill ticks the cell; after each tick the other branches go on
        in_skill = skill;
        background_ = [&]() {
          if (!poll()) return false;
          bool unused = false;
          start(&unused);
          return true;
        };
        const Instruction& in = (*skill->seq)[skill->next];
        ok = Skill(in);
        background_ = nullptr;
        in_skill = nullptr;
        ++skill->next;
        continue;
      }
      if (!TickAndLog()) {
        ok = false;
        break;
      }
      if (!poll()) ok = false;
    }
  } catch (const InputError& e) {
    Fail(std::string("program line ") + std::to_string(par.line) + ": " + e.what());
    ok = false;
  }
  background_ = nullptr;
  // steps cut short by a failure elsewhere
  for (Branch& b : branches)
    if (b.step >= 0 && result_.steps[b.step].fired_by.empty()) {
      result_.steps[b.step].t_end = data_.time();
      result_.steps[b.step].fired_by = "aborted";
    }
  log_step_ = -1;
  return ok;
}

RunResult Run::Execute() {
  result_.seed = o_.seed;
  for (const SensorSpec& s : p_.station.spec.sensors)
    sensor_arm_.push_back(s.IsWrist() ? cell_->FindArm(s.mount) : -1);
  robot_q_.resize(p_.station.robots.size());
  for (size_t r = 0; r < p_.station.robots.size(); ++r) robot_q_[r] = p_.station.InitialQ(static_cast<int>(r));
  for (const ForceEstimatorSpec& x : p_.station.spec.force_estimators) {
    const int arm = cell_->FindArm(x.mount);
    FC_DEMAND(arm >= 0);
    const CellArm& ca = cell_->arm(arm);
    MotorTorqueWrenchOptions eo;
    eo.sample_time = cell_->sample_time();
    eo.cutoff_hz = x.cutoff_hz;
    const Vector3 g_B = ca.X_WB.linear().transpose() * Vector3(0, 0, -9.81);
    estimators_.push_back(
        {arm, MotorTorqueWrench(p_.station.robots[ca.robot], ca.arm, x.X_MS, g_B, eo), {}});
  }
  // Part poses drawn from their uncertainty with the run's seed (separate stream).
  std::mt19937_64 part_rng(o_.seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // One pose offset drawn uniformly in [-a, a] per axis (in the order the draws always had).
  auto draw = [&](const PoseUncertaintySpec& un) {
    const Vector3 dp(u(part_rng) * un.xyz.x(), u(part_rng) * un.xyz.y(), u(part_rng) * un.xyz.z());
    const Vector3 dr(u(part_rng) * un.rpy.x(), u(part_rng) * un.rpy.y(), u(part_rng) * un.rpy.z());
    return XyzRpy(dp, dr);
  };
  const std::vector<PartSpec>& parts = p_.station.spec.parts;
  std::vector<Isometry3> X_WP;
  for (const PartSpec& part : parts)
    X_WP.push_back(o_.randomize_parts ? part.X_WP * draw(part.uncertainty) : part.X_WP);
  // Either way round: drawn after every part's pose, only for the parts that may be, so
  // the other draws stay what they were without it.
  for (size_t i = 0; i < parts.size(); ++i) {
    if (o_.randomize_parts && parts[i].uncertainty.flip_z && u(part_rng) < 0.0)
      X_WP[i] = X_WP[i] * Isometry3(Eigen::AngleAxisd(M_PI, Vector3::UnitZ()));
    data_.SetPartPose(parts[i].name, X_WP[i]);
    result_.initial_part_poses.emplace_back(parts[i].name, X_WP[i]);
  }
  // Fixtures with a pose uncertainty (e.g. a box clamped in a fixture) are drawn after the
  // parts, from the same stream, so stations without them keep their part draws.
  for (const FixtureSpec& f : p_.station.spec.fixtures)
    if (o_.randomize_parts && f.uncertainty.Any()) data_.OffsetFixture(f.name, draw(f.uncertainty));
  for (const Instruction& in : p_.program) {
    if (in.kind == Instruction::Kind::kParallel) {
      log_arm_ = ArmIndex(in.branches.front().front().arm);
      break;
    }
    if (in.kind != Instruction::Kind::kWait) {
      log_arm_ = ArmIndex(in.arm);
      break;
    }
  }
  for (const Instruction& in : p_.program) {
    if (in.kind == Instruction::Kind::kSkill) {
      log_sensor_ = SensorIndices(in.sensor).front();
      break;
    }
  }
  if (log_sensor_ < 0 && !p_.station.spec.sensors.empty()) log_sensor_ = 0;
  result_.logged_arm = cell_->arm(log_arm_).name;
  if (log_sensor_ >= 0)
    result_.logged_sensor = IsEstimated(log_sensor_)
                                ? p_.station.spec.force_estimators[log_sensor_ - num_ft()].name
                                : p_.station.spec.sensors[log_sensor_].name;
  const CellArm& la = cell_->arm(log_arm_);
  for (int j : p_.station.robots[la.robot].arms[la.arm].joints)
    result_.joint_names.push_back(p_.station.robots[la.robot].joints[j].name);

  try {
    data_.Start();
    for (const Instruction& in : p_.program) {
      if (!Holds(in)) continue;
      const bool ok = in.kind == Instruction::Kind::kParallel ? Parallel(in)
                      : in.kind != Instruction::Kind::kSkill  ? Native(in)
                      : in.skill->two_arm()                   ? TwoArmSkill(in)
                                                              : Skill(in);
      if (!ok) break;
    }
  } catch (const SimulationError& e) {
    Fail(std::string("simulation error: ") + e.what());
  }
  result_.cycle_time_s = data_.time();
  result_.phantom_contacts_dropped = data_.phantom_contacts_dropped();
  for (StepRecord& s : result_.steps)
    if (s.t_end == 0.0 && s.fired_by.empty()) {
      s.t_end = data_.time();
      s.fired_by = "aborted";
    }
  for (const PartSpec& part : p_.station.spec.parts)
    result_.final_part_poses.emplace_back(part.name, data_.TruePartPose(part.name));
  for (int i = 0; i < cell_->num_threads(); ++i)
    result_.final_threads.emplace_back(cell_->thread(i).spec.name, data_.TrueThread(i));
  // Success criteria from the simulator's truth.
  bool criteria_ok = true;
  for (const PoseCriterion& c : p_.success) {
    const FrameSpec* pf = p_.station.FindFrame(c.part_frame);
    const FrameSpec* tf = p_.station.FindFrame(c.target_frame);
    const Isometry3 X_W_pf = data_.TruePartPose(pf->attached_to) * pf->X_AF;
    Isometry3 X_W_tf = p_.station.NominalFramePose(c.target_frame);
    if (const FixtureSpec* fx = p_.station.FindFixture(tf->attached_to))
      X_W_tf = data_.TrueBodyPose(cell_->FindFixtureBody(fx->name)) * tf->X_AF;
    else if (p_.station.FindPart(tf->attached_to) != nullptr)  // part on part: relative
      X_W_tf = data_.TruePartPose(tf->attached_to) * tf->X_AF;
    CriterionResult r;
    r.part_frame = c.part_frame;
    r.target_frame = c.target_frame;
    r.tolerance = c.tolerance;
    r.position_error = (X_W_pf.translation() - X_W_tf.translation()).norm();
    r.rotation_error = Eigen::AngleAxisd(X_W_pf.linear() * X_W_tf.linear().transpose()).angle();
    r.ok = r.position_error <= c.tolerance;
    criteria_ok &= r.ok;
    result_.criteria.push_back(r);
  }
  if (!failed_) {
    if (criteria_ok) {
      result_.success = true;
      result_.outcome = "succeeded";
    } else {
      const CriterionResult* bad = nullptr;
      for (const CriterionResult& r : result_.criteria)
        if (!r.ok) bad = &r;
      result_.outcome = "failed: " + bad->part_frame + " is " +
                        std::to_string(bad->position_error * 1000.0) + " mm from " +
                        bad->target_frame + " (tolerance " +
                        std::to_string(bad->tolerance * 1000.0) + " mm)";
    }
  }
  return std::move(result_);
}

}  // namespace

RunResult RunProject(const Project& project, const std::shared_ptr<const SimCell>& cell,
                     const RunOptions& options, const ProgressFn& progress) {
  Run run(project, cell, options, progress);
  return run.Execute();
}

}  // namespace fc
