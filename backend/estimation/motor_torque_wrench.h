#pragma once
// Sensorless wrench estimate from the joint motor torques (thesis 8.3), in its least-squares
// form: (8.10)-(8.11) solved without the friction band constraint of (8.12) and without the
// prior of (8.13).
//
// At low speed the servo's torque output ("motor torque", ArmMeasurement::tau_ref) is
//   tau_m = g(q) - J_T^T(q) F_T_B + tau_f                                    (8.3), (8.4)
// where F_T_B is the wrench the environment applies to the robot at the tool frame T,
// expressed in the robot base B (the F/T sensor convention of FtMeasurement: the wrench on
// the robot side), J_T = J_BT_B the geometric Jacobian of T (V_BT_B = J qd) and tau_f the
// friction, noise and model error (8.9). The dynamic torques are neglected (thesis: assembly
// moves slowly). Each sample:
//   tau_ext  = tau_m - g_model(q)                                                     (8.10)
//   tau_lp   = first-order low-pass of tau_ext, minus the tare bias
//   F_T_T    = -R^T (J_T W J_T^T)^+ J_T W tau_lp,  R = blockdiag(R_BT, R_BT)     (Gauss-Markov)
// with W = diag(1 / sigma_i^2) (unweighted by default) and the pseudoinverse damped only in
// directions whose (length-scaled) singular value falls below the singularity threshold.
// The result is a reading in the frame and with the sign an F/T sensor at T would give, so
// a skill can use it in place of FtMeasurement::F_S_S (with S = T).
//
// Inputs are only what the robot interface gives (thesis 2.2: q and tau_ref of
// ArmMeasurement) plus the controller's own robot model: g_model is the model's gravity
// torque (as GravityHoldTorques, whole subtree below each joint), evaluated for the robot's
// full joint vector (the arm's entries from each Update, the rest, e.g. finger positions or
// another arm, from SetRobotQ).
//
// Update allocates nothing (fixed-maximum-size Eigen objects and storage sized at
// construction); call it once per interface sample (250 Hz).

#include <Eigen/Core>
#include <vector>

#include "station/kinematics.h"
#include "station/robot_model.h"
#include "station/transforms.h"

namespace fc {

struct MotorTorqueWrenchOptions {
  double sample_time = 0.004;    // interface sample period [s]
  double cutoff_hz = 10.0;       // first-order low-pass on tau_ext; <= 0: no filtering [Hz]
  // Length that makes force and torque columns comparable in the pseudoinverse: the wrench
  // is solved as [f; tau / L] against the Jacobian [J_v; L J_w] (all entries in metres) [m].
  double length_scale = 0.1;
  // Singular values of the scaled Jacobian below this are damped (the arm is near a
  // singularity; the wrench in that direction is not observable) [m] ...
  double singular_threshold = 0.01;
  // ... with 1/s -> s / (s^2 + lambda^2), lambda^2 = max_damping^2 (1 - (s / threshold)^2) [m].
  double max_damping = 0.01;
  // Per-joint standard deviation of tau_f (thesis 8.2: R_e from the friction magnitudes);
  // empty for equal weights. Size ndof when given; only the ratios matter [Nm].
  ArmVector joint_sigma;
  // A point contact at T: the torques at T are taken as zero and only the force is solved
  // for (the limit R_F -> 0 on the torques of the thesis' prior (8.2), (8.13)).
  bool point_contact = false;
};

class MotorTorqueWrench {
 public:
  // model must outlive the estimator. arm indexes model.arms; X_ET is the tool frame on the
  // flange; g_B is gravity in the robot base frame (R_WB^T [0 0 -9.81] for a robot placed
  // at X_WB). FC_DEMAND on bad options (cutoff, scales, joint_sigma size or sign).
  MotorTorqueWrench(const RobotModel& model, int arm, const Isometry3& X_ET, const Vector3& g_B,
                    const MotorTorqueWrenchOptions& options = {});

  // The robot's full joint vector (model.nq) used for the gravity model; the arm's own
  // entries are overwritten by each Update. Starts at the arms' home poses, fingers at 0.
  void SetRobotQ(const Eigen::VectorXd& q_robot);
  // Changes the tool frame (a different TCP or a grasped part's contact point).
  void SetTool(const Isometry3& X_ET) { X_ET_ = X_ET; }

  // One interface sample: the measured joint positions q (encoder, arm order, ndof) and the
  // motor torques tau_m (ArmMeasurement::tau_ref) [rad, Nm]. The first sample after
  // construction or Reset starts the filter at its value (no start-up transient).
  void Update(const ArmVector& q, const ArmVector& tau_m);

  // The present estimate becomes zero (the held part's weight, the gravity model's error and
  // the friction stuck at this pose), as FtMeasurement's TareFt. The bias is kept as joint
  // torques, not as a wrench: the errors it removes are per joint (a stuck friction torque,
  // a link's mass error) and for a 7-joint arm partly outside the range of J^T, so a joint
  // bias cancels them exactly at the tare pose, and stays right while the pose changes
  // little (as during a contact skill). A held part's weight after a large reorientation
  // would need a base-frame wrench bias instead; re-tare after large motions.
  void Tare();
  // Clears the bias and the filter.
  void Reset();

  // Estimated wrench the environment applies to the robot at T, expressed in T:
  // [f; tau] [N, Nm]. Zero before the first Update.
  const Vector6& F_T_T() const { return F_T_T_; }
  // The same wrench expressed in the robot base B (still acting at T's origin).
  Vector6 F_T_B() const;
  // Pose of T in the robot base at the last Update.
  const Isometry3& X_BT() const { return X_BT_; }
  // tau_m - g_model(q) of the last sample, unfiltered and without bias [Nm].
  const ArmVector& tau_ext() const { return tau_ext_; }
  // The filtered, tared joint torque the estimate maps (tau_lp above) [Nm].
  const ArmVector& tau_used() const { return tau_used_; }
  const ArmVector& tau_bias() const { return tau_bias_; }
  // Model gravity torques of the last sample [Nm].
  const ArmVector& tau_gravity() const { return tau_grav_; }
  // The linear map of the last Update: F_T_T = P * tau_used (6 x ndof).
  const ArmJacobian& P() const { return P_; }
  // Smallest scaled singular value of the last Update [m] (below singular_threshold:
  // damped, the estimate is biased towards zero in that direction).
  double min_singular_value() const { return min_singular_value_; }

  // Confidence, the simple version of the thesis' intervals (8.14)-(8.20): tau_band[i] is
  // the half-width of joint i's disturbance band (|tau_f,i| <= tau_band[i]: the Coulomb band
  // at rest, plus noise and model error), without the Gaussian tails and without a prior.
  //
  // ErrorBound: the largest error per wrench component (in T) that disturbances inside the
  // bands can cause in the present estimate: sum_i |P_ki| tau_band_i (a guaranteed bound,
  // attained when each joint's friction sits at its band edge with the worst sign). After a
  // Tare the bias holds the friction stuck at that moment, so the change since then can be
  // the full band width tau_c_max - tau_c_min: pass that, not the half-width.
  Vector6 ErrorBound(const ArmVector& tau_band) const;
  // ResolvableForce: per T axis (fx, fy, fz, then torques tx, ty, tz), the smallest pure
  // force at T (or pure torque) along that axis whose joint torques J^T F leave the band in
  // at least one joint: 1 / max_i (|J^T e_k|_i / tau_band_i). Below it, stiction can hold
  // the whole load and nothing moves in the motor torques (thesis 9.5); above it the wrench
  // shows, but only to within ErrorBound. Infinity where no joint sees that axis.
  Vector6 ResolvableForce(const ArmVector& tau_band) const;

  int ndof() const { return chain_.ndof; }
  const ArmChain& chain() const { return chain_; }
  const MotorTorqueWrenchOptions& options() const { return options_; }

 private:
  void ComputeGravity();

  const RobotModel* model_;
  int arm_;
  ArmChain chain_;
  Isometry3 X_ET_;
  Vector3 g_B_;
  MotorTorqueWrenchOptions options_;
  double alpha_ = 1.0;                 // low-pass gain per sample
  ArmVector sqrt_w_;                   // sqrt of the joint weights 1 / sigma_i
  std::vector<int> q_index_;           // robot q index per arm joint
  std::vector<int> arm_dof_of_q_;      // per robot q index: arm dof, -1 for other joints
  Eigen::VectorXd q_robot_;
  std::vector<Isometry3> X_BL_;        // link poses, sized once
  bool started_ = false;

  ArmVector tau_grav_, tau_ext_, tau_lp_, tau_bias_, tau_used_;
  ArmJacobian J_BT_B_;
  ArmJacobian P_;
  Isometry3 X_BT_ = Isometry3::Identity();
  Vector6 F_T_T_ = Vector6::Zero();
  double min_singular_value_ = 0.0;
};

}  // namespace fc
