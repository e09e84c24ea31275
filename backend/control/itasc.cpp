#include "backend/control/itasc.h"

#include <Eigen/LU>
#include <cmath>

#include "station/errors.h"

namespace fc {
namespace {

constexpr double kPinvDamping = 1e-6;   // regularisation of A W^-1 A^T near singularities
constexpr int kMaxNewton = 5;

bool NonZero(const auto& v) { return (v.array() != 0.0).any(); }

// Scales v down to norm at most n_max.
Vector3 ClampNorm(const Vector3& v, double n_max) {
  const double n = v.norm();
  return n > n_max ? Vector3(v * (n_max / n)) : v;
}

}  // namespace

Isometry3 FeatureTransform(const Vector6& chi) {
  Isometry3 X = Isometry3::Identity();
  X.translation() = chi.head<3>();
  X.linear() = EulerXyzToRotation(chi.tail<3>());
  return X;
}

Matrix6 FeatureJacobian(const Vector6& chi) {
  // w = e_x phi' + Rx(phi) e_y theta' + Rx(phi) Ry(theta) e_z psi' (Euler XYZ rates).
  const Matrix3 Rx = Eigen::AngleAxisd(chi[3], Vector3::UnitX()).toRotationMatrix();
  const Matrix3 Ry = Eigen::AngleAxisd(chi[4], Vector3::UnitY()).toRotationMatrix();
  Matrix6 J = Matrix6::Zero();
  J.topLeftCorner<3, 3>().setIdentity();
  J.block<3, 1>(3, 3) = Vector3::UnitX();
  J.block<3, 1>(3, 4) = Rx * Vector3::UnitY();
  J.block<3, 1>(3, 5) = Rx * Ry * Vector3::UnitZ();
  return J;
}

Matrix6 FeatureJacobianDerivative(const Vector6& chi, const Vector6& chi_dot) {
  // The column Rx e_y turns with phi' e_x, the column Rx Ry e_z with phi' e_x + theta' Rx e_y.
  const Matrix6 J = FeatureJacobian(chi);
  const Vector3 c4 = J.block<3, 1>(3, 4);
  const Vector3 c5 = J.block<3, 1>(3, 5);
  const Vector3 w_x = chi_dot[3] * Vector3::UnitX();
  Matrix6 Jd = Matrix6::Zero();
  Jd.block<3, 1>(3, 4) = w_x.cross(c4);
  Jd.block<3, 1>(3, 5) = (w_x + chi_dot[4] * c4).cross(c5);
  return Jd;
}

int SolveFeatureCoordinates(const Isometry3& X_F1F2, Vector6* chi, double* closure_error) {
  // (3.32)-(3.34): chi <- chi - J_f^-1 [t_err; a_err] until the loop closes.
  int it = 0;
  for (; it < kMaxNewton; ++it) {
    const Isometry3 X = FeatureTransform(*chi);
    Vector6 err;
    err.head<3>() = X.translation() - X_F1F2.translation();
    err.tail<3>() = RotationToAxisAngle(X.linear() * X_F1F2.linear().transpose());
    if (err.norm() < 1e-13) break;
    *chi -= FeatureJacobian(*chi).partialPivLu().solve(err);
  }
  const Isometry3 X = FeatureTransform(*chi);
  *closure_error = (X.translation() - X_F1F2.translation()).norm() +
                   RotationToAxisAngle(X.linear() * X_F1F2.linear().transpose()).norm();
  return it;
}

Matrix6 TwistShift(const Vector3& r) {
  Matrix6 P = Matrix6::Identity();
  P.topRightCorner<3, 3>() = -Skew(r);  // v + w x r = v - r x w
  return P;
}

Matrix6 BlockRotation(const Matrix3& R) {
  Matrix6 T = Matrix6::Zero();
  T.topLeftCorner<3, 3>() = R;
  T.bottomRightCorner<3, 3>() = R;
  return T;
}

ItascController::ItascController(const RobotModel* robot, const ArmChain* chain,
                                 const Isometry3& X_WB)
    : robot_(robot), arm_(chain), X_WB_(X_WB) {
  const int n = arm_->ndof;
  w_ = ArmVector::Ones(n);
  q_ref_ = ArmVector::Zero(n);
  qd_ref_ = ArmVector::Zero(n);
  qdd_ref_ = ArmVector::Zero(n);
  qdd_prev_ = ArmVector::Zero(n);
  qd_self_ = ArmVector::Zero(n);
  J_BT_B_.resize(6, n);
  A_ = Matrix6N::Zero(6, n);
  A_prev_ = Matrix6N::Zero(6, n);
}

void ItascController::SetChain(const KinematicChain& chain) {
  if (chain.X_O1F1.matrix() != chain_.X_O1F1.matrix() ||
      chain.X_EF2.matrix() != chain_.X_EF2.matrix())
    have_prev_ = false;
  chain_ = chain;
}

void ItascController::SetObjectMotion(const Isometry3& X_WO1, const Vector6& V_WO1_W,
                                      const Vector6& A_WO1_W) {
  chain_.X_WO1 = X_WO1;
  chain_.V_WO1_W = V_WO1_W;
  chain_.A_WO1_W = A_WO1_W;
}

void ItascController::SetUncertainty(const UncertaintyEstimate& u) {
  const bool was_uncertain = uncertain_;
  u_ = u;
  uncertain_ = NonZero(u.chi_u) || NonZero(u.chi_u_dot) || NonZero(u.chi_u_ddot);
  if (uncertain_ != was_uncertain) have_prev_ = false;  // B_u starts or stops being computed
  if (!uncertain_) B_u_.setZero();
}

void ItascController::SetLevel(ControlLevel level) {
  if (level == level_) return;
  if (level == ControlLevel::kVelocity && arm_->ndof > 6 && NonZero(qd_ref_)) {
    // The velocity level's pseudoinverse has no self-motion; the one the acceleration level
    // left in qd_ref fades out over the next samples instead of stopping at once.
    ArmVector qd_out;
    SolveWeighted(A_ * qd_ref_, &qd_out);
    qd_self_ = qd_ref_ - qd_out;
    carry_self_ = true;
  }
  level_ = level;
  // Every controller restarts from the measured output velocity of the last sample.
  for (int i = 0; i < 6; ++i) ctrl_[i].Reset(yd_[i]);
  ori_restart_ = true;
  have_prev_ = false;
  qdd_ref_.setZero();
  qdd_prev_.setZero();
}

void ItascController::ModelUpdate(const Isometry3& X_F1F2_meas) {
  newton_iterations_ = SolveFeatureCoordinates(X_F1F2_meas, &chi_, &closure_error_);
}

void ItascController::InitOutputControllers(const Vector6& yd0) {
  for (int i = 0; i < 6; ++i) {
    ctrl_[i].Reset(yd0[i]);
    ConstraintSpec6 hold;
    hold.type = ConstraintType::kPosition;
    hold.y_ref = chi_[i];
    ctrl_[i].Configure(hold);
  }
}

void ItascController::Reset(const ArmVector& q_meas, const ArmVector& q_ref) {
  FC_DEMAND(q_meas.size() == arm_->ndof && q_ref.size() == arm_->ndof);
  q_ref_ = q_ref;
  qd_ref_.setZero();
  qdd_ref_.setZero();
  qdd_prev_.setZero();
  have_prev_ = false;
  ori_active_ = false;
  carry_self_ = false;
  Isometry3 X_EF2 = chain_.X_EF2;
  Isometry3 X_WF1 = chain_.X_WO1 * chain_.X_O1F1;
  if (uncertain_) {
    X_EF2 = X_EF2 * FeatureTransform(u_.chi_u.tail<6>());
    X_WF1 = X_WF1 * FeatureTransform(u_.chi_u.head<6>());
  }
  Isometry3 X_BT;
  ArmJacobianAt(*robot_, *arm_, q_meas, X_EF2, &J_BT_B_, &X_BT);
  const Isometry3 X_F1F2 = X_WF1.inverse() * X_WB_ * X_BT;
  chi_.head<3>() = X_F1F2.translation();
  chi_.tail<3>() = RotationToEulerXyz(X_F1F2.linear());
  ModelUpdate(X_F1F2);
  InitOutputControllers(Vector6::Zero());
  yd_.setZero();
  yd_d0_.setZero();
  ydd_d0_.setZero();
  F_y_.setZero();
}

void ItascController::Reset(const ArmVector& q_meas, const ArmVector& q_ref,
                            const ArmVector& qd_ref) {
  FC_DEMAND(qd_ref.size() == arm_->ndof);
  Reset(q_meas, q_ref);
  qd_ref_ = qd_ref;
  // The output velocity of the hand-over reference (3.9), robot part only.
  const Isometry3 X_WF1 =
      chain_.X_WO1 * chain_.X_O1F1 *
      (uncertain_ ? FeatureTransform(u_.chi_u.head<6>()) : Isometry3::Identity());
  const Matrix6 R_F1B = BlockRotation(X_WF1.linear().transpose() * X_WB_.linear());
  A_.noalias() = FeatureJacobian(chi_).partialPivLu().solve(R_F1B * J_BT_B_);
  yd_.noalias() = A_ * qd_ref;
  yd_d0_ = yd_;
  InitOutputControllers(yd_);
}

void ItascController::SetConstraint(int output, const ConstraintSpec6& spec) {
  FC_DEMAND(output >= 0 && output < 6);
  if (ori_active_ && output >= 3) {
    // The per-output controllers take over from the orientation controller's output.
    for (int j = 3; j < 6; ++j)
      ctrl_[j].Reset(level_ == ControlLevel::kVelocity ? yd_d0_[j] : yd_[j]);
    ori_active_ = false;
  }
  ctrl_[output].Configure(spec);
}

void ItascController::SetOrientationTarget(const OrientationConstraint& target) {
  FC_DEMAND(target.K >= 0.0 && target.w_max > 0.0 && target.alpha_max > 0.0);
  FC_DEMAND(target.ffw_fraction > 0.0 && target.ffw_fraction <= 1.0);
  FC_DEMAND(target.q_F1F2.norm() > 0.0);
  const OrientationConstraint& o = ori_;
  if (!ori_active_ || target.q_F1F2.coeffs() != o.q_F1F2.coeffs() || target.K != o.K ||
      target.w_max != o.w_max || target.alpha_max != o.alpha_max ||
      target.ffw_fraction != o.ffw_fraction || target.lq_q_pos != o.lq_q_pos ||
      target.lq_q_vel != o.lq_q_vel || target.lq_r != o.lq_r)
    ori_restart_ = true;
  ori_ = target;
  ori_active_ = true;
  const Vector3 euler = RotationToEulerXyz(target.q_F1F2.normalized().toRotationMatrix());
  for (int j = 3; j < 6; ++j) {
    ConstraintSpec6 hold = ctrl_[j].spec();
    hold.type = ConstraintType::kPosition;
    hold.y_ref = euler[j - 3];
    hold.v_max = target.w_max;
    hold.a_max = target.alpha_max;
    ctrl_[j].Configure(hold);
  }
}

void ItascController::OrientationVelocity(const Matrix6& J_f, double h) {
  const Matrix3 J_w = J_f.bottomRightCorner<3, 3>();
  if (ori_restart_) {
    w_d_ = J_w * yd_d0_.tail<3>();  // continue from the last commanded angular velocity
    ori_restart_ = false;
  }
  const Matrix3 R_F1F2 = EulerXyzToRotation(chi_.tail<3>());
  const Matrix3 R_target = ori_.q_F1F2.normalized().toRotationMatrix();
  // The shortest rotation to the target: R_target = exp(a_err) R_F1F2, a_err in F1.
  const Vector3 a_err = RotationToAxisAngle(R_target * R_F1F2.transpose());
  const Vector3 w = ClampNorm(ori_.K * a_err, ori_.w_max);
  w_d_ += ClampNorm(w - w_d_, ori_.alpha_max * h);
  yd_d0_.tail<3>() = J_w.partialPivLu().solve(w_d_);
}

void ItascController::OrientationAcceleration(const Matrix6& J_f, double h) {
  const Matrix3 J_w = J_f.bottomRightCorner<3, 3>();
  const Eigen::PartialPivLU<Matrix3> J_w_lu(J_w);
  const Vector3 chi_rate = yd_.tail<3>();
  const Vector3 w = J_w * chi_rate;  // measured angular velocity of f2 relative to f1, in F1
  const Matrix3 R_F1F2 = EulerXyzToRotation(chi_.tail<3>());
  if (ori_restart_) {
    // One-dimensional time-optimal profile (App. A) of the angle along the shortest rotation,
    // from the measured orientation and the angular velocity's component along the axis.
    const Matrix3 R_target = ori_.q_F1F2.normalized().toRotationMatrix();
    const Vector3 a_err = RotationToAxisAngle(R_target * R_F1F2.transpose());
    const double angle = a_err.norm();
    if (angle > 1e-12)
      ori_axis_ = a_err / angle;
    else if (w.norm() > 0.0)
      ori_axis_ = w.normalized();
    else
      ori_axis_ = Vector3::UnitX();
    R_F1F2_start_ = R_F1F2;
    ori_profile_ = PlanTimeOptimal(0.0, ori_axis_.dot(w), angle, ori_.w_max,
                                   ori_.ffw_fraction * ori_.alpha_max);
    ori_t_ = 0.0;
    ori_L_h_ = 0.0;
    ori_restart_ = false;
  }
  if (h != ori_L_h_) {
    ori_L_ = DoubleIntegratorLqGain(h, ori_.lq_q_pos, ori_.lq_q_vel, ori_.lq_r);
    ori_L_h_ = h;
  }
  const double s = ori_profile_.Position(ori_t_);
  const double s_dot = ori_profile_.Velocity(ori_t_);
  const double s_ddot = (ori_profile_.Velocity(ori_t_ + h) - s_dot) / h;
  ori_t_ += h;
  const Matrix3 R_ref = Eigen::AngleAxisd(s, ori_axis_).toRotationMatrix() * R_F1F2_start_;
  // (3.26) on the rotation vector of x relative to x_ref and on the angular velocity error.
  const Vector3 e = RotationToAxisAngle(R_F1F2 * R_ref.transpose());
  Vector3 alpha = ori_L_[0] * e + ori_L_[1] * (w - s_dot * ori_axis_) + s_ddot * ori_axis_;
  // The next sample's angular velocity within w_max, then |alpha| <= alpha_max.
  const Vector3 w_next = w + alpha * h;
  if (w_next.norm() > ori_.w_max) alpha = (w_next * (ori_.w_max / w_next.norm()) - w) / h;
  alpha = ClampNorm(alpha, ori_.alpha_max);
  // w' = J_w chi_rot'' + J_w' chi_rot'
  const Matrix6 J_f_dot = FeatureJacobianDerivative(chi_, yd_);
  ydd_d0_.tail<3>() = J_w_lu.solve(alpha - J_f_dot.bottomRightCorner<3, 3>() * chi_rate);
  yd_d0_.tail<3>() = J_w_lu.solve(w + alpha * h);
}

void ItascController::SolveWeighted(const Vector6& rhs, ArmVector* x) const {
  // The weighted pseudoinverse (3.20): x = W^-1 A^T (A W^-1 A^T)^-1 rhs.
  const ArmVector w_inv = w_.cwiseInverse();
  MatrixN6 WinvAt = w_inv.asDiagonal() * A_.transpose();
  Matrix6 AWAt = A_ * WinvAt;
  AWAt.diagonal().array() += kPinvDamping;
  x->noalias() = WinvAt * AWAt.ldlt().solve(rhs);
}

void ItascController::Tick(const ArmVector& q, const ArmVector& qd, const Vector6& F_S_S,
                           const Isometry3& X_WS, double h) {
  const bool accel = level_ == ControlLevel::kAcceleration;
  // The modelled f1', f2' and, with an uncertainty estimate, the true f1, f2.
  const Isometry3 X_WF1U = chain_.X_WO1 * chain_.X_O1F1;
  Isometry3 X_EF2 = chain_.X_EF2;
  Isometry3 X_WF1 = X_WF1U;
  if (uncertain_) {
    X_EF2 = X_EF2 * FeatureTransform(u_.chi_u.tail<6>());
    X_WF1 = X_WF1U * FeatureTransform(u_.chi_u.head<6>());
  }
  // Forward kinematics of the measured joints: X_BT with T = F2.
  Isometry3 X_BT;
  ArmJacobianAt(*robot_, *arm_, q, X_EF2, &J_BT_B_, &X_BT);
  const Isometry3 X_F1W = X_WF1.inverse();
  const Isometry3 X_F1F2_meas = X_F1W * X_WB_ * X_BT;
  ModelUpdate(X_F1F2_meas);

  // (3.8)-(3.9) with y = chi_f (C_f = I, C_q = 0): A = J_f^-1 J_q, where J_q gives the
  // robot's twist of F2 in F1 coordinates.
  const Matrix6 J_f = FeatureJacobian(chi_);
  const Eigen::PartialPivLU<Matrix6> J_f_lu(J_f);
  const Matrix6 R_F1B = BlockRotation(X_F1W.linear() * X_WB_.linear());
  A_.noalias() = J_f_lu.solve(R_F1B * J_BT_B_);
  yd_.noalias() = A_ * qd;

  // B_k, B_u of (3.9), A qd = yd + B_u chi_u' + B_k chi_k'. The twist of F2 relative to F1
  // (in F1) is R_F1W (T_F2 - P(p_WF2 - p_WF1) T_F1) with T the frames' twists in W: o1's known
  // motion moves f1 rigidly, chi_u1' moves f1 in f1', chi_u2' moves f2 in f2'.
  const bool known_motion = NonZero(chain_.V_WO1_W) || NonZero(chain_.A_WO1_W);
  if (known_motion || accel || uncertain_) {
    const Vector3 p_WF2 = (X_WB_ * X_BT).translation();
    const Matrix6 R_F1W = BlockRotation(X_F1W.linear());
    if (known_motion || accel)
      B_k_.noalias() = J_f_lu.solve(R_F1W * TwistShift(p_WF2 - chain_.X_WO1.translation()));
    if (uncertain_) {
      const Matrix3 R_WF2U =
          X_WB_.linear() * X_BT.linear() * X_EF2.linear().transpose() * chain_.X_EF2.linear();
      B_u_.leftCols<6>().noalias() =
          J_f_lu.solve(R_F1W * TwistShift(p_WF2 - X_WF1.translation()) *
                       BlockRotation(X_WF1U.linear()) * FeatureJacobian(u_.chi_u.head<6>()));
      B_u_.rightCols<6>().noalias() =
          -J_f_lu.solve(R_F1W * BlockRotation(R_WF2U) * FeatureJacobian(u_.chi_u.tail<6>()));
    }
  }
  // Feed-forward velocity B_u chi_u' + B_k chi_k' (3.11); exactly zero without chi_k, chi_u.
  const bool feed_forward = known_motion || uncertain_;
  Vector6 yd_ff = Vector6::Zero();
  if (feed_forward) {
    if (known_motion) yd_ff.noalias() += B_k_ * chain_.V_WO1_W;
    if (uncertain_) yd_ff.noalias() += B_u_ * u_.chi_u_dot;
    yd_ -= yd_ff;
  }

  // (3.35)-(3.36): the wrench on the robot side at F2's origin, in F1, then along the
  // feature coordinates: F_f = J_f^T F, F_y = C_f^-T F_f = F_f.
  const Matrix3 R_F1S = X_F1W.linear() * X_WS.linear();
  const Vector3 f_F1 = R_F1S * F_S_S.head<3>();
  const Vector3 p_F2S_F1 = X_F1W.linear() * (X_WS.translation() - (X_WB_ * X_BT).translation());
  Vector6 F_F2_F1;
  F_F2_F1 << f_F1, R_F1S * F_S_S.tail<3>() + p_F2S_F1.cross(f_F1);
  F_y_.noalias() = J_f.transpose() * F_F2_F1;

  const int n_scalar = ori_active_ ? 3 : 6;
  if (!accel) {
    // (3.10) one scalar controller per output.
    for (int i = 0; i < n_scalar; ++i) yd_d0_[i] = ctrl_[i].Update(chi_[i], F_y_[i], h);
    if (ori_active_) OrientationVelocity(J_f, h);

    // (3.11) with the weighted pseudoinverse (3.20): qd = W^-1 A^T (A W^-1 A^T)^-1 yd_d^0.
    if (feed_forward) {
      SolveWeighted(yd_d0_ + yd_ff, &qd_ref_);
    } else {
      SolveWeighted(yd_d0_, &qd_ref_);
    }
    if (carry_self_) {
      // after a change from the acceleration level: its self-motion, decaying at k_null
      ArmVector qd_out;
      SolveWeighted(A_ * qd_self_, &qd_out);
      qd_self_ -= qd_out;
      qd_self_ *= std::exp(-k_null_ * h);
      qd_ref_ += qd_self_;
      if (qd_self_.norm() < 1e-12) carry_self_ = false;
    }
    q_ref_ += qd_ref_ * h;
    return;
  }

  // (3.16) one scalar controller per output.
  for (int i = 0; i < n_scalar; ++i) {
    ydd_d0_[i] = ctrl_[i].UpdateAcceleration(chi_[i], yd_[i], F_y_[i], h);
    yd_d0_[i] = ctrl_[i].output();
  }
  if (ori_active_) OrientationAcceleration(J_f, h);
  // (3.17): A qdd = ydd_d^0 - A' qd + B_u' chi_u' + B_u chi_u'' + B_k' chi_k' + B_k chi_k''.
  Vector6 rhs = ydd_d0_;
  if (have_prev_) {
    rhs.noalias() -= (A_ - A_prev_) * qd / h;
    if (known_motion) rhs.noalias() += (B_k_ - B_k_prev_) * chain_.V_WO1_W / h;
    if (uncertain_) rhs.noalias() += (B_u_ - B_u_prev_) * u_.chi_u_dot / h;
  }
  if (known_motion) rhs.noalias() += B_k_ * chain_.A_WO1_W;
  if (uncertain_) rhs.noalias() += B_u_ * u_.chi_u_ddot;
  // (3.20) for qdd, with one step of iterative refinement towards the undamped solution:
  // the damping's residual kPinvDamping * lambda is solved for once more. Far from
  // singularities that squares the damping's relative bias (1e-6 / sigma^2), near one the
  // step at most doubles the damped solution.
  const ArmVector w_inv = w_.cwiseInverse();
  MatrixN6 WinvAt = w_inv.asDiagonal() * A_.transpose();
  Matrix6 AWAt = A_ * WinvAt;
  AWAt.diagonal().array() += kPinvDamping;
  const Eigen::LDLT<Matrix6> ldlt(AWAt);
  auto pinv = [&](const Vector6& b) {
    Vector6 lambda = ldlt.solve(b);
    lambda += ldlt.solve(kPinvDamping * lambda);
    return ArmVector(WinvAt * lambda);
  };
  // The solution closest to qdd0 = -k qd_self (in M), with qd_self the reference's
  // self-motion, the part of qd_ref that moves no output: qdd = qdd0 + A^+ (rhs - A qdd0).
  // A qdd0 is (nearly) zero, so the damped solve does not leak the output velocity away.
  const ArmVector qd_self = qd_ref_ - pinv(A_ * qd_ref_);
  const ArmVector qdd0 = -k_null_ * qd_self;
  qdd_ref_ = qdd0 + pinv(rhs - A_ * qdd0);
  // (3.19) Tustin: qd(k+1) = qd(k) + h/2 (qdd(k+1) + qdd(k)), q likewise from qd.
  const ArmVector qd_next = qd_ref_ + 0.5 * h * (qdd_ref_ + qdd_prev_);
  q_ref_ += 0.5 * h * (qd_next + qd_ref_);
  qd_ref_ = qd_next;
  qdd_prev_ = qdd_ref_;
  A_prev_ = A_;
  B_k_prev_ = B_k_;
  B_u_prev_ = B_u_;
  have_prev_ = true;
}

}  // namespace fc
