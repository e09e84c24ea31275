#pragma once
// Kalman filter for the grasp uncertainty of thesis 4.3, (4.1)-(4.12).
//
// The uncertainty coordinates s = [y_u, z_u] are the y- and z-components of p_F2O2_F2, the
// position of the gripper object frame o2's origin relative to the contact feature frame f2,
// expressed in f2 (thesis Fig. 4.1). While the part rotates about f2's x-axis at the rate
// psi_dot and force control keeps f2's origin still at the contact, o2 moves with
//   v_WO2_F2 = [psi_dot, 0, 0] x [x, y_u, z_u] = [0, -psi_dot z_u, psi_dot y_u]      (4.1)
// so the measurement m(k) = v_WO2_F2 (linear velocity of o2's origin in the world,
// expressed in f2; f2 and the modelled f2' share their orientation) is linear in s with
//   C(k) = [0 0; 0 -psi_dot(k); psi_dot(k) 0]                                         (4.4)
// (the thesis prints psi for psi_dot). Its x-component carries no information on s.
//
// The filter runs once per sample: Predict() then Update(). Everything is fixed-size;
// neither call allocates.
//
// Convergence (thesis 4.4: "the rate of change of the covariance had decreased below a
// threshold"): after each Update the detector looks at |d tr P / dt| =
// |tr P(k|k) - tr P(k-1|k-1)| / h. The filter counts as converged once, for at least
// hold_time, that rate is at most rate_threshold AND tr P(k|k) <= max_trace_ratio tr P0.
// The second condition keeps a filter that never saw a rotation (C = 0: P constant, or
// growing by tr Q per sample, i.e. a small rate) from being declared converged. The flag
// latches until Reset. The estimate used for control is the initial guess until then and
// the filter estimate afterwards (thesis Fig. 4.4, green line).

#include <Eigen/Core>
#include <limits>

#include "station/transforms.h"

namespace fc {

struct GraspOffsetKalmanParams {
  Eigen::Vector2d s0 = Eigen::Vector2d::Zero();        // initial guess [y_u, z_u] [m]
  Eigen::Matrix2d P0 = 2.5e-3 * Eigen::Matrix2d::Identity();  // initial covariance [m^2]
                                                       // (50 mm std: a poor initial guess)
  // Process noise per sample, E[w w^T] (4.5) [m^2]: lets the estimate follow slow changes
  // and forget the early transients; 0 gives the batch least-squares estimate.
  Eigen::Matrix2d Q = 1e-10 * Eigen::Matrix2d::Identity();  // (0.01 mm)^2 per sample
  // Measurement noise of v_WO2_F2, E[e e^T] (4.5) [(m/s)^2]; must be positive definite.
  Eigen::Matrix3d R = 1e-6 * Eigen::Matrix3d::Identity();   // (1 mm/s)^2
  double h = 0.004;                      // sample time [s] (robot interface, 250 Hz)
  // With the defaults and psi_dot = 0.2-0.5 rad/s the flag comes after 0.5-1 s, when the
  // standard deviations are 0.2-0.35 mm (tests/backend/estimation, 1 mm/s noise).
  double rate_threshold = 3e-7;          // converged when |d tr P / dt| <= this [m^2/s] ...
  double hold_time = 0.1;                // ... for at least this long [s] ...
  double max_trace_ratio = 0.01;         // ... and tr P <= this * tr P0 [-]
};

class GraspOffsetKalman {
 public:
  // Checks the parameters (FC_DEMAND: P0 and R positive definite, Q positive
  // semi-definite and symmetric, h > 0, thresholds >= 0) and resets to s0, P0.
  explicit GraspOffsetKalman(const GraspOffsetKalmanParams& params = {});

  // Back to params' initial guess and covariance; clears the convergence flag and time.
  void Reset();
  // Starts a new estimation from another initial guess (e.g. the last converged estimate).
  void Reset(const Eigen::Vector2d& s0, const Eigen::Matrix2d& P0);

  // Time update (4.6)-(4.7), A = I.
  void Predict();
  // Measurement update (4.8)-(4.12) with C(k) from the measured rotation rate psi_dot of f2
  // about its own x-axis [rad/s] and the measured velocity v_WO2_F2 [m/s]; then one step of
  // the convergence detector. Call once per sample of length params().h, after Predict().
  void Update(double psi_dot, const Vector3& v_WO2_F2);

  // C(k) of (4.4) for the rotation rate psi_dot [rad/s].
  static Eigen::Matrix<double, 3, 2> MeasurementMatrix(double psi_dot);
  // v_WO2_F2 predicted by (4.1) for the offsets s (and any x-distance: it drops out).
  static Vector3 O2Velocity(double psi_dot, const Eigen::Vector2d& s);

  const Eigen::Vector2d& estimate() const { return s_; }  // s_hat(k|k) [m] (blue, Fig. 4.4)
  const Eigen::Matrix2d& covariance() const { return P_; }  // P(k|k) [m^2]
  // Estimate used for control: s0 until converged, then estimate() (green, Fig. 4.4) [m].
  const Eigen::Vector2d& control_estimate() const { return converged_ ? s_ : s0_; }
  const Eigen::Vector2d& initial_guess() const { return s0_; }
  bool converged() const { return converged_; }
  // |d tr P / dt| of the last Update [m^2/s] (0 before the first).
  double trace_rate() const { return trace_rate_; }
  // Time since Reset, params().h per Update [s]; convergence_time() is the time at which the
  // flag was set (NaN while not converged).
  double time() const { return samples_ * params_.h; }
  double convergence_time() const {
    return converged_ ? converged_samples_ * params_.h : std::numeric_limits<double>::quiet_NaN();
  }
  const Eigen::Vector3d& innovation() const { return innovation_; }  // m~(k) (4.8) [m/s]
  const GraspOffsetKalmanParams& params() const { return params_; }

 private:
  GraspOffsetKalmanParams params_;
  int hold_samples_ = 1;           // hold_time in samples (at least one)
  Eigen::Vector2d s0_;
  double trace_P0_ = 0.0;
  Eigen::Vector2d s_;
  Eigen::Matrix2d P_;
  Eigen::Vector3d innovation_ = Eigen::Vector3d::Zero();
  double trace_prev_ = 0.0;        // tr P(k-1|k-1)
  double trace_rate_ = 0.0;
  int quiet_samples_ = 0;          // consecutive samples meeting the convergence condition
  long samples_ = 0;
  long converged_samples_ = 0;
  bool converged_ = false;
};

// The grasp offsets in the tool transform X_O2F2 (the pose of f2 in o2, e.g.
// KinematicChain::X_EF2 with o2 the flange): s = y, z of p_F2O2_F2 = -R_O2F2^T p_O2F2.
Eigen::Vector2d GraspOffsetOf(const Isometry3& X_O2F2);
// X_O2F2 with the y, z of p_F2O2_F2 replaced by s (rotation and the x-distance kept): the
// tool transform the controller should use for the estimate s.
Isometry3 WithGraspOffset(const Isometry3& X_O2F2, const Eigen::Vector2d& s);

}  // namespace fc
