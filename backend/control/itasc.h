#pragma once
// iTaSC control (thesis 3.2), one kinematic chain
//   W -> O1 -> F1' -> F1 -> F2 -> F2' -> O2 -> W
// with O1 fixed or moving with a known motion in the world (chi_k), the modelled F1' fixed on
// O1 (chi_fI = (-)), O2 the arm's flange E, the modelled F2' fixed on O2 (chi_fIII = (-), the
// tool transform), the uncertainty coordinates chi_u between the modelled and the true F1 and
// F2 (zero unless an estimate is set), and the six feature coordinates chi_fII = (x, y, z, phi,
// theta, psi) between F1 and F2: three translations along F1's axes, then Euler XYZ angles
// (3.1). The outputs are y = chi_f (3.3).
//
// Each Tick: model update by Newton iterations on the loop closure (3.31)-(3.34), output
// velocities from (3.9), forces in the output directions (3.35)-(3.36), one scalar task
// controller per output (or one orientation controller for the three rotations together),
// and then, by the chosen level,
//   velocity level:     qd = A^+ (yd_d^0 + B_u chi_u' + B_k chi_k')                   (3.11)
//   acceleration level: qdd = A^+ (ydd_d^0 - A' qd + B_u' chi_u' + B_u chi_u''
//                                   + B_k' chi_k' + B_k chi_k'')                        (3.17)
//                       integrated into qd_ref, q_ref by Tustin's method (3.19),
// with A^+ the weighted pseudoinverse (3.20); at the acceleration level the redundant
// joints' self-motion is damped as well (SetNullSpaceDamping). The time derivatives A', B_u',
// B_k' (the B_{a,q} qd + B_{a,f} chi_f' and B_{a,u2}, B_{a,k2} terms of (3.15)) are backward
// finite differences over the sample. The tick allocates nothing.

#include <array>

#include "backend/control/task_controllers.h"
#include "station/kinematics.h"

namespace fc {

struct KinematicChain {
  Isometry3 X_WO1 = Isometry3::Identity();   // object frame o1 in the world
  Isometry3 X_O1F1 = Isometry3::Identity();  // feature frame f1 on o1 (the modelled f1')
  Isometry3 X_EF2 = Isometry3::Identity();   // feature frame f2 on the flange (tool; the
                                             // modelled f2')
  // chi_k: the known motion of o1 in the world, e.g. a part on a conveyor. X_WO1 is the pose
  // at the present sample (ItascController::SetObjectMotion each sample); the velocity is fed
  // forward through B_k (3.11), its derivative at the acceleration level (3.17), where a
  // change of V_WO1_W without A_WO1_W reaches the robot through the task controllers only.
  Vector6 V_WO1_W = Vector6::Zero();  // [v of O1's origin; w], in W [m/s; rad/s]
  Vector6 A_WO1_W = Vector6::Zero();  // d/dt V_WO1_W [m/s^2; rad/s^2]
};

using Matrix6N = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxArmDof>;
using MatrixN6 = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, kMaxArmDof, 6>;
using Vector12 = Eigen::Matrix<double, 12, 1>;
using Matrix6x12 = Eigen::Matrix<double, 6, 12>;

// chi_u (thesis 3.2, 4.2), twelve coordinates: chi_u = (chi_u1, chi_u2), each parametrised like
// chi_fII (translation, then Euler XYZ angles; FeatureTransform):
//   chi_u1 = chi_u[0..5]:  the true f1 in the modelled f1' = o1 * X_O1F1,    X_F1UF1 = T(chi_u1)
//   chi_u2 = chi_u[6..11]: the true f2 in the modelled f2' = E * X_EF2,      X_F2UF2 = T(chi_u2)
// chi_u1 models an uncertain part or fixture pose (thesis 4.3, f1'), chi_u2 an uncertain grasp:
// for the grasp offset s = p_F2O2_F2 = (x, y_u, z_u) of thesis 4.3 (f2 and f2' sharing their
// orientation), chi_u2 = (-(s - s_nominal), 0, 0, 0), s_nominal the offset modelled in X_EF2.
struct UncertaintyEstimate {
  Vector12 chi_u = Vector12::Zero();       // estimate [m, rad]
  Vector12 chi_u_dot = Vector12::Zero();   // estimate of d/dt chi_u, fed back through B_u (3.11)
  Vector12 chi_u_ddot = Vector12::Zero();  // estimate of d2/dt2 chi_u (acceleration level, (3.17))
};

// Orientation target for the three rotational outputs together: f2 turns towards the target
// orientation relative to f1 along the shortest rotation (the axis of R_target R^T, which stays
// fixed while turning). The angular velocity w of f2 relative to f1 (in F1) is mapped to the
// Euler rates of the outputs through the feature Jacobian, w = J_w(chi) [phi'; theta'; psi'].
//   velocity level:     w_d = K a_err, |w_d| <= w_max, |dw_d/dt| <= alpha_max, with a_err the
//                       axis-angle vector of R_target R^T (in F1)
//   acceleration level: the angle along the axis follows the time-optimal profile of App. A
//                       (w_max, ffw_fraction alpha_max), with the LQ feedback of (3.26) on the
//                       rotation vector from the profile's orientation to the measured one
//                       and on the angular velocity error; |w_d'| <= alpha_max.
// J_w is singular at theta = +-pi/2, as the Euler-angle outputs themselves are.
struct OrientationConstraint {
  Quaternion q_F1F2 = Quaternion::Identity();  // target orientation of f2 relative to f1
  double K = 5.0;                              // velocity-level gain [1/s]
  double w_max = 0.5;                          // angular velocity limit [rad/s]
  double alpha_max = 2.0;                      // angular acceleration limit [rad/s^2]
  double ffw_fraction = 0.8;  // acceleration level, as ConstraintSpec6::ffw_fraction
  double lq_q_pos = 1.6e5;    // acceleration level LQ weights, as in ConstraintSpec6
  double lq_q_vel = 800.0;
  double lq_r = 1.0;
};

// X_F1F2(chi) = Trans(x, y, z) Rx(phi) Ry(theta) Rz(psi), (3.1).
Isometry3 FeatureTransform(const Vector6& chi);
// J_f: maps chi_dot to the twist of F2 relative to F1, [v; w] in F1 coordinates (v is the
// velocity of F2's origin).
Matrix6 FeatureJacobian(const Vector6& chi);
// d/dt J_f along chi_dot (only the rotational block, J_w, depends on chi).
Matrix6 FeatureJacobianDerivative(const Vector6& chi, const Vector6& chi_dot);
// Model update (3.31)-(3.34): Newton iterations chi <- chi - J_f^-1 [t_err; a_err] from the
// present chi until FeatureTransform(chi) = X_F1F2 (at most 5). Returns the iterations taken;
// *closure_error is |t_err| + |a_err| after the last one [m + rad].
int SolveFeatureCoordinates(const Isometry3& X_F1F2, Vector6* chi, double* closure_error);
// [v; w] -> the velocity of the point at r (from the frame's origin) on the moving body with
// its angular velocity: [v + w x r; w] = P(r) [v; w]. P(a) P(b) = P(a + b).
Matrix6 TwistShift(const Vector3& r);
// diag(R, R): rotates a twist or a wrench [v; w] (or a 6-row Jacobian) into another frame.
Matrix6 BlockRotation(const Matrix3& R);

class ItascController {
 public:
  // The robot model and arm chain must outlive the controller.
  ItascController(const RobotModel* robot, const ArmChain* chain, const Isometry3& X_WB);

  // The chain's frames; a change of X_O1F1 or X_EF2 restarts the finite differences of the
  // acceleration level. For a moving o1 use SetObjectMotion.
  void SetChain(const KinematicChain& chain);
  const KinematicChain& chain() const { return chain_; }
  // chi_k: the present pose of o1, its velocity and acceleration (call each sample).
  void SetObjectMotion(const Isometry3& X_WO1, const Vector6& V_WO1_W,
                       const Vector6& A_WO1_W = Vector6::Zero());
  // chi_u: the uncertainty estimate and its derivatives (call when the estimator updates).
  // The estimate should change continuously, with chi_u_dot (and, at the acceleration level,
  // chi_u_ddot) describing the change: a step moves the model, and the outputs, at once and
  // reaches the robot through the task controllers only.
  void SetUncertainty(const UncertaintyEstimate& u);
  const UncertaintyEstimate& uncertainty() const { return u_; }
  // Joint weighting M of (3.20)-(3.21), diagonal; default identity.
  void SetJointWeights(const ArmVector& w) { w_ = w; }
  // Velocity (default) or acceleration level, chosen per skill. A change restarts every
  // output controller from the measured output velocity: bumpless.
  void SetLevel(ControlLevel level);
  ControlLevel level() const { return level_; }
  // Acceleration level: the redundant joints' self-motion (the part of qd_ref that moves no
  // output) is damped by solving for the qdd closest (in M) to -k qd_self instead of to 0,
  // the thesis' "quadratic objective in qdd" with its minimum moved; k = 0 gives A^+ of
  // (3.20). Default 10 1/s.
  void SetNullSpaceDamping(double k) { k_null_ = k; }
  // Hand-over: starts integrating from q_ref, solves chi_f from the measured q, and resets
  // every output controller to zero output velocity.
  void Reset(const ArmVector& q_meas, const ArmVector& q_ref);
  // Hand-over from a moving reference: as above, starting from the joint velocity qd_ref;
  // the output controllers start from the output velocity it gives.
  void Reset(const ArmVector& q_meas, const ArmVector& q_ref, const ArmVector& qd_ref);
  // Changes the constraint of one output (bumpless: its output velocity is kept). On a
  // rotational output (3..5) this ends an orientation target.
  void SetConstraint(int output, const ConstraintSpec6& spec);
  const ConstraintSpec6& constraint(int output) const { return ctrl_[output].spec(); }
  // Controls outputs 3..5 together towards a target orientation (bumpless). While it is
  // active, constraint(3..5) report position constraints at the target's Euler angles, which
  // the outputs keep when a later SetConstraint on one of them ends the target.
  void SetOrientationTarget(const OrientationConstraint& target);
  bool orientation_target_active() const { return ori_active_; }

  // One control sample of length h. q, qd: measured joints; F_S_S: wrench on the robot side
  // at the F/T sensor frame S (in S), X_WS: the sensor's pose in the world.
  void Tick(const ArmVector& q, const ArmVector& qd, const Vector6& F_S_S, const Isometry3& X_WS,
            double h);

  const ArmVector& q_ref() const { return q_ref_; }      // integrated joint reference [rad]
  const ArmVector& qd_ref() const { return qd_ref_; }    // joint velocity reference (3.11)
  const ArmVector& qdd_ref() const {
    return qdd_ref_;
  }                                                      // joint acceleration (3.17), 0 at
                                                         // the velocity level [rad/s^2]
  const Vector6& y() const { return chi_; }              // outputs y = chi_f
  const Vector6& yd() const { return yd_; }              // measured output velocities (3.9)
  const Vector6& yd_desired() const {
    return yd_d0_;
  }                                                       // yd_d^0 (3.10); acceleration level:
                                                          // the velocity ydd_d^0 leads to
  const Vector6& ydd_desired() const { return ydd_d0_; }  // ydd_d^0 (3.16), acceleration level
  const Vector6& F_y() const { return F_y_; }            // forces along the outputs (3.36)
  const Matrix6N& A() const { return A_; }               // A of (3.9)
  const Matrix6& B_k() const { return B_k_; }            // B_k of (3.9), for chi_k' = V_WO1_W
  const Matrix6x12& B_u() const { return B_u_; }         // B_u of (3.9)
  double loop_closure_error() const { return closure_error_; }  // after the model update
  int newton_iterations() const { return newton_iterations_; }

 private:
  void ModelUpdate(const Isometry3& X_F1F2_meas);
  void InitOutputControllers(const Vector6& yd0);
  void OrientationVelocity(const Matrix6& J_f, double h);
  void OrientationAcceleration(const Matrix6& J_f, double h);
  void SolveWeighted(const Vector6& rhs, ArmVector* x) const;

  const RobotModel* robot_;
  const ArmChain* arm_;
  Isometry3 X_WB_;
  KinematicChain chain_;
  UncertaintyEstimate u_;
  bool uncertain_ = false;  // an uncertainty estimate has been set (nonzero)
  ControlLevel level_ = ControlLevel::kVelocity;
  ArmVector w_;
  double k_null_ = 10.0;
  ArmVector q_ref_, qd_ref_, qdd_ref_;
  Vector6 chi_ = Vector6::Zero();
  Vector6 yd_ = Vector6::Zero();
  Vector6 yd_d0_ = Vector6::Zero();
  Vector6 ydd_d0_ = Vector6::Zero();
  Vector6 F_y_ = Vector6::Zero();
  double closure_error_ = 0.0;
  int newton_iterations_ = 0;
  std::array<OutputController, 6> ctrl_;
  // orientation target
  OrientationConstraint ori_;
  bool ori_active_ = false;
  bool ori_restart_ = true;        // start from the measured state at the next tick
  Vector3 w_d_ = Vector3::Zero();  // velocity level: last w_d [rad/s], in F1
  ReferenceProfile ori_profile_;   // acceleration level: angle along the axis
  double ori_t_ = 0.0;
  Vector3 ori_axis_ = Vector3::UnitX();  // in F1
  Matrix3 R_F1F2_start_ = Matrix3::Identity();
  Eigen::RowVector2d ori_L_ = Eigen::RowVector2d::Zero();
  double ori_L_h_ = 0.0;
  // acceleration level: previous sample for the finite differences
  bool have_prev_ = false;
  Matrix6N A_prev_;
  Matrix6 B_k_prev_ = Matrix6::Zero();
  Matrix6x12 B_u_prev_ = Matrix6x12::Zero();
  ArmVector qdd_prev_;
  // velocity level after the acceleration level: the self-motion left over, fading out
  bool carry_self_ = false;
  ArmVector qd_self_;
  // scratch (fixed size: no allocation in Tick)
  ArmJacobian J_BT_B_;
  Matrix6N A_;
  Matrix6 B_k_ = Matrix6::Zero();
  Matrix6x12 B_u_ = Matrix6x12::Zero();
};

}  // namespace fc
