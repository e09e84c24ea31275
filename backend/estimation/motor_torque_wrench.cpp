#include "backend/estimation/motor_torque_wrench.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "station/errors.h"

namespace fc {
namespace {

// (A)^+ of a symmetric positive semi-definite A = Js Js^T whose eigenvalues are the squared
// singular values s^2 of Js: 1/s^2 where s >= threshold, 1/(s^2 + lambda^2) below it with
// lambda^2 = max_damping^2 (1 - (s / threshold)^2), 0 where even that vanishes.
template <int N>
Eigen::Matrix<double, N, N> DampedInverse(const Eigen::Matrix<double, N, N>& A, double threshold,
                                          double max_damping, double* min_singular_value) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>> es(A);
  Eigen::Matrix<double, N, 1> inv;
  for (int i = 0; i < N; ++i) {
    const double s2 = std::max(es.eigenvalues()[i], 0.0);
    double d = s2;
    if (s2 < threshold * threshold) {
      const double r = 1.0 - s2 / (threshold * threshold);
      d += max_damping * max_damping * r;
    }
    inv[i] = d > 1e-300 ? 1.0 / d : 0.0;
  }
  *min_singular_value = std::sqrt(std::max(es.eigenvalues()[0], 0.0));
  return es.eigenvectors() * inv.asDiagonal() * es.eigenvectors().transpose();
}

}  // namespace

MotorTorqueWrench::MotorTorqueWrench(const RobotModel& model, int arm, const Isometry3& X_ET,
                                     const Vector3& g_B, const MotorTorqueWrenchOptions& options)
    : model_(&model), arm_(arm), X_ET_(X_ET), g_B_(g_B), options_(options) {
  FC_DEMAND(arm >= 0 && arm < static_cast<int>(model.arms.size()));
  FC_DEMAND(options.sample_time > 0.0);
  FC_DEMAND(options.length_scale > 0.0);
  FC_DEMAND(options.singular_threshold >= 0.0 && options.max_damping >= 0.0);
  const ArmModel& am = model.arms[arm];
  chain_ = MakeArmChain(model, am);
  const int n = chain_.ndof;
  FC_DEMAND(options.joint_sigma.size() == 0 || options.joint_sigma.size() == n);
  // Only the ratios of the weights matter to the estimate; normalised to a geometric mean
  // of 1 they leave the Jacobian's scale, and so the singularity threshold, unchanged.
  sqrt_w_ = ArmVector::Ones(n);
  if (options.joint_sigma.size() == n) {
    double log_mean = 0.0;
    for (int i = 0; i < n; ++i) {
      FC_DEMAND(options.joint_sigma[i] > 0.0);
      log_mean += std::log(options.joint_sigma[i]) / n;
    }
    for (int i = 0; i < n; ++i) sqrt_w_[i] = std::exp(log_mean) / options.joint_sigma[i];
  }
  alpha_ = options.cutoff_hz > 0.0
               ? 1.0 - std::exp(-2.0 * M_PI * options.cutoff_hz * options.sample_time)
               : 1.0;
  arm_dof_of_q_.assign(model.nq, -1);
  for (int d = 0; d < n; ++d) {
    const int qi = model.joints[am.joints[d]].q_index;
    FC_DEMAND(qi >= 0);
    q_index_.push_back(qi);
    arm_dof_of_q_[qi] = d;
  }
  q_robot_ = Eigen::VectorXd::Zero(model.nq);
  for (const ArmModel& a : model.arms)
    for (size_t d = 0; d < a.joints.size() && d < a.home.size(); ++d)
      q_robot_[model.joints[a.joints[d]].q_index] = a.home[d];
  X_BL_.resize(model.links.size());
  tau_grav_ = tau_ext_ = tau_lp_ = tau_bias_ = tau_used_ = ArmVector::Zero(n);
  ArmVector q_home(n);
  for (int d = 0; d < n; ++d) q_home[d] = q_robot_[q_index_[d]];
  ArmJacobianAt(model, chain_, q_home, X_ET_, &J_BT_B_, &X_BT_);
  P_ = ArmJacobian::Zero(6, n);
}

void MotorTorqueWrench::SetRobotQ(const Eigen::VectorXd& q_robot) {
  FC_DEMAND(q_robot.size() == model_->nq);
  q_robot_ = q_robot;
}

void MotorTorqueWrench::ComputeGravity() {
  // GravityHoldTorques restricted to this arm's joints, into preallocated storage: each
  // link's weight at its CoM loads every movable joint above it.
  const RobotModel& m = *model_;
  ComputeLinkPoses(m, q_robot_, &X_BL_);
  tau_grav_.setZero();
  for (size_t i = 0; i < m.links.size(); ++i) {
    const Inertial& in = m.links[i].inertial;
    if (in.mass <= 0.0) continue;
    const Vector3 p_BCm = X_BL_[i] * in.p_LCm;
    const Vector3 f_B = in.mass * g_B_;
    for (int pj = m.links[i].parent_joint; pj >= 0; pj = m.links[m.joints[pj].parent_link].parent_joint) {
      const JointModel& j = m.joints[pj];
      if (j.q_index < 0 || arm_dof_of_q_[j.q_index] < 0) continue;
      const Isometry3 X_BJ = X_BL_[j.parent_link] * j.X_PJ;
      const Vector3 a_B = X_BJ.linear() * j.axis_J;
      const double Q = j.type == JointType::kRevolute
                           ? a_B.dot((p_BCm - X_BJ.translation()).cross(f_B))
                           : a_B.dot(f_B);
      tau_grav_[arm_dof_of_q_[j.q_index]] -= Q;
    }
  }
}

void MotorTorqueWrench::Update(const ArmVector& q, const ArmVector& tau_m) {
  const int n = chain_.ndof;
  FC_DEMAND(q.size() == n && tau_m.size() == n);
  for (int d = 0; d < n; ++d) q_robot_[q_index_[d]] = q[d];
  ComputeGravity();
  tau_ext_ = tau_m - tau_grav_;  // (8.10)
  if (started_) {
    tau_lp_ += alpha_ * (tau_ext_ - tau_lp_);
  } else {
    tau_lp_ = tau_ext_;
    started_ = true;
  }
  tau_used_ = tau_lp_ - tau_bias_;

  ArmJacobianAt(*model_, chain_, q, X_ET_, &J_BT_B_, &X_BT_);
  // Scaled, weighted Jacobian Js = diag(I, L I) J diag(sqrt w): tau_m - g = -J^T F (8.11)
  // becomes sqrt(w) tau_ext = -Js^T [f; tau / L], solved in the least-squares sense.
  const double L = options_.length_scale;
  ArmJacobian Js = J_BT_B_ * sqrt_w_.asDiagonal();
  Js.bottomRows<3>() *= L;
  ArmJacobian P_s = ArmJacobian::Zero(6, n);  // F_s = -P_s tau
  if (options_.point_contact) {
    const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxArmDof> Jv = Js.topRows<3>();
    const Matrix3 Ainv = DampedInverse<3>(Jv * Jv.transpose(), options_.singular_threshold,
                                          options_.max_damping, &min_singular_value_);
    P_s.topRows<3>() = Ainv * Jv * sqrt_w_.asDiagonal();
  } else {
    const Matrix6 Ainv = DampedInverse<6>(Js * Js.transpose(), options_.singular_threshold,
                                          options_.max_damping, &min_singular_value_);
    P_s = Ainv * Js * sqrt_w_.asDiagonal();
  }
  // Back to [f; tau] (tau = L * (tau / L)), then from B into T's axes, with the minus sign.
  const Matrix3 R_TB = X_BT_.linear().transpose();
  P_.resize(6, n);
  P_.topRows<3>() = -R_TB * P_s.topRows<3>();
  P_.bottomRows<3>() = -L * R_TB * P_s.bottomRows<3>();
  F_T_T_ = P_ * tau_used_;
}

void MotorTorqueWrench::Tare() {
  tau_bias_ = tau_lp_;
  tau_used_.setZero();
  F_T_T_.setZero();
}

void MotorTorqueWrench::Reset() {
  started_ = false;
  tau_lp_.setZero();
  tau_bias_.setZero();
  tau_used_.setZero();
  F_T_T_.setZero();
}

Vector6 MotorTorqueWrench::F_T_B() const {
  Vector6 F;
  F << X_BT_.linear() * F_T_T_.head<3>(), X_BT_.linear() * F_T_T_.tail<3>();
  return F;
}

Vector6 MotorTorqueWrench::ErrorBound(const ArmVector& tau_band) const {
  FC_DEMAND(tau_band.size() == chain_.ndof);
  return P_.cwiseAbs() * tau_band.cwiseAbs();
}

Vector6 MotorTorqueWrench::ResolvableForce(const ArmVector& tau_band) const {
  const int n = chain_.ndof;
  FC_DEMAND(tau_band.size() == n);
  Vector6 r;
  for (int k = 0; k < 6; ++k) {
    // A unit force (k < 3) or torque along T's axis k, expressed in B.
    Vector6 w_B = Vector6::Zero();
    w_B.segment<3>(k < 3 ? 0 : 3) = X_BT_.linear().col(k % 3);
    const ArmVector t = J_BT_B_.transpose() * w_B;
    double m = 0.0;
    for (int i = 0; i < n; ++i) {
      FC_DEMAND(tau_band[i] > 0.0);
      m = std::max(m, std::abs(t[i]) / tau_band[i]);
    }
    r[k] = m > 0.0 ? 1.0 / m : std::numeric_limits<double>::infinity();
  }
  return r;
}

}  // namespace fc
