#pragma once
// Scalar task-level controllers (thesis 3.2, "Feedback controllers on task level"): each turns
// one output's measurement into a desired output velocity yd_d^0 (3.10) at the velocity level,
// or a desired output acceleration ydd_d^0 (3.16) at the acceleration level. Switching between
// them for one output is bumpless at both levels: the new controller starts from the previous
// controller's output velocity (velocity level) or from the measured output position and
// velocity (acceleration level), so the output velocity stays continuous.

#include <Eigen/Core>

#include "backend/control/reference_generator.h"

namespace fc {

enum class ConstraintType { kPosition, kVelocity, kForce };

// Whether the iTaSC controller computes joint velocities (3.11) or joint accelerations (3.17).
// Chosen per skill; the velocity level is the default.
enum class ControlLevel { kVelocity, kAcceleration };

// Limits have safe defaults; units follow the output (m, m/s for translations; rad, rad/s
// for rotations; N or Nm for forces).
struct ConstraintSpec6 {
  ConstraintType type = ConstraintType::kPosition;
  double y_ref = 0.0;          // position reference (kPosition)
  double yd_ref = 0.0;         // velocity reference (kVelocity)
  double F_ref = 0.0;          // force reference (kForce), force acting on the robot side
  double K = 5.0;              // position gain (3.22) [1/s]
  double M = 10.0;             // impedance virtual mass (3.30) [N s^2/m]
  double D = 200.0;            // impedance virtual damping (3.30) [N s/m]
  double v_max = 0.1;          // output velocity limit [m/s or rad/s]
  double a_max = 1.0;          // output acceleration (rate) limit [m/s^2 or rad/s^2]
  // Acceleration level only.
  double K_v = 40.0;  // velocity gain (3.29) [1/s]; Tustin integration needs K_v h < 2
  // Position at the acceleration level: the reference generator (App. A) plans with this
  // fraction of a_max, which leaves the LQ feedback (3.26) room inside the a_max saturation.
  double ffw_fraction = 0.8;
  // LQ weights of the position controller (3.26): cost sum q_pos e1^2 + q_vel e2^2 + r u^2
  // over the sampled double integrator (3.25), e = x - x_ref. Only the ratios matter; the
  // defaults give the continuous-time gains L = -(400, 40), a double pole at -20 rad/s.
  double lq_q_pos = 1.6e5;
  double lq_q_vel = 800.0;
  double lq_r = 1.0;
};

// L of (3.26) for the zero-order-hold double integrator (3.25) with sample time h: the
// stationary solution of the discrete Riccati equation, u = L (x - x_ref) + u_ffw (both
// entries are negative). Solved by the structure-preserving doubling algorithm (quadratic
// convergence); needs h > 0, q_pos > 0, q_vel >= 0, r > 0 (FC_DEMAND).
Eigen::RowVector2d DoubleIntegratorLqGain(double h, double q_pos, double q_vel, double r);

// State of one output's controller. Update (velocity level) returns the desired output
// velocity, UpdateAcceleration (acceleration level) the desired output acceleration. One
// controller is driven at one level at a time; Reset when the level changes.
class OutputController {
 public:
  // Switches to `spec`; the output velocity stays continuous (bumpless transfer). At the
  // acceleration level a new type or a new position reference restarts the controller from
  // the measured output state at the next update (the reference generator replans).
  void Configure(const ConstraintSpec6& spec);
  // Resets the controller state to a given output velocity (at a hand-over or level change).
  void Reset(double yd);
  // One sample of length h at the velocity level: y, F are the measured output and the force
  // along it. Returns yd_d^0 (3.10).
  double Update(double y, double F, double h);
  // One sample of length h at the acceleration level: y, yd, F are the measured output, its
  // velocity and the force along it. Returns ydd_d^0 (3.16), |ydd_d^0| <= a_max.
  double UpdateAcceleration(double y, double yd, double F, double h);
  // Velocity level: the last output velocity. Acceleration level: the output velocity the
  // last acceleration leads to after one sample (the impedance's yd_d^0 of (3.30)).
  double output() const { return yd_; }
  double acceleration() const { return ydd_; }  // last ydd_d^0 (acceleration level)
  const ConstraintSpec6& spec() const { return spec_; }
  // Position at the acceleration level: the reference profile being tracked and the time
  // since it was planned [s].
  const ReferenceProfile& profile() const { return profile_; }
  double profile_time() const { return t_profile_; }

 private:
  const Eigen::RowVector2d& LqGain(double h);

  ConstraintSpec6 spec_;
  double yd_ = 0.0;            // last output velocity
  double ydd_ = 0.0;           // last output acceleration (acceleration level)
  bool restart_ = true;        // acceleration level: start from the measured state
  ReferenceProfile profile_;   // position reference of App. A (acceleration level)
  double t_profile_ = 0.0;
  // LQ gain cache: recomputed when h or the weights change
  Eigen::RowVector2d L_ = Eigen::RowVector2d::Zero();
  double L_h_ = 0.0, L_q_pos_ = 0.0, L_q_vel_ = 0.0, L_r_ = 0.0;
};

}  // namespace fc
