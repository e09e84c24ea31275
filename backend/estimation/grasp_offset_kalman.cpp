#include "backend/estimation/grasp_offset_kalman.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "station/errors.h"

namespace fc {
namespace {

template <int N>
bool IsSymmetric(const Eigen::Matrix<double, N, N>& M) {
  return (M - M.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + M.cwiseAbs().maxCoeff());
}

template <int N>
double MinEigenvalue(const Eigen::Matrix<double, N, N>& M) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, N, N>>(M, Eigen::EigenvaluesOnly)
      .eigenvalues()
      .minCoeff();
}

}  // namespace

GraspOffsetKalman::GraspOffsetKalman(const GraspOffsetKalmanParams& params) : params_(params) {
  const GraspOffsetKalmanParams& p = params_;
  FC_DEMAND(p.s0.allFinite() && p.P0.allFinite() && p.Q.allFinite() && p.R.allFinite());
  FC_DEMAND(IsSymmetric(p.Q) && MinEigenvalue<2>(p.Q) >= 0.0);
  FC_DEMAND(IsSymmetric(p.R) && MinEigenvalue<3>(p.R) > 0.0);
  FC_DEMAND(p.h > 0.0 && p.rate_threshold >= 0.0 && p.hold_time >= 0.0 &&
            p.max_trace_ratio >= 0.0);
  hold_samples_ = std::max(1, static_cast<int>(std::ceil(p.hold_time / p.h - 1e-9)));
  Reset();
}

void GraspOffsetKalman::Reset() { Reset(params_.s0, params_.P0); }

void GraspOffsetKalman::Reset(const Eigen::Vector2d& s0, const Eigen::Matrix2d& P0) {
  FC_DEMAND(s0.allFinite() && P0.allFinite());
  FC_DEMAND(IsSymmetric(P0) && MinEigenvalue<2>(P0) > 0.0);
  s0_ = s0;
  s_ = s0;
  P_ = P0;
  trace_P0_ = P0.trace();
  trace_prev_ = trace_P0_;
  trace_rate_ = 0.0;
  innovation_.setZero();
  quiet_samples_ = 0;
  samples_ = 0;
  converged_samples_ = 0;
  converged_ = false;
}

Eigen::Matrix<double, 3, 2> GraspOffsetKalman::MeasurementMatrix(double psi_dot) {
  Eigen::Matrix<double, 3, 2> C;
  C << 0.0, 0.0,       //
      0.0, -psi_dot,   // (4.4), from (4.1): v_y = -psi_dot z_u
      psi_dot, 0.0;    //                    v_z =  psi_dot y_u
  return C;
}

Vector3 GraspOffsetKalman::O2Velocity(double psi_dot, const Eigen::Vector2d& s) {
  return Vector3(0.0, -psi_dot * s.y(), psi_dot * s.x());  // (4.1)
}

void GraspOffsetKalman::Predict() {
  // A = I (4.4): s_hat(k|k-1) = s_hat(k-1|k-1) (4.6).
  P_ += params_.Q;  // (4.7)
}

void GraspOffsetKalman::Update(double psi_dot, const Vector3& v_WO2_F2) {
  const Eigen::Matrix<double, 3, 2> C = MeasurementMatrix(psi_dot);
  innovation_ = v_WO2_F2 - C * s_;                                        // (4.8)
  const Eigen::Matrix<double, 2, 3> PCt = P_ * C.transpose();
  const Eigen::Matrix3d S = C * PCt + params_.R;                          // (4.9)
  const Eigen::LLT<Eigen::Matrix3d> S_llt(S);
  const Eigen::Matrix<double, 2, 3> K = S_llt.solve(PCt.transpose()).transpose();  // (4.10)
  s_ += K * innovation_;                                                  // (4.11)
  // (4.12) in Joseph form, equal to (I - K C) P for the gain (4.10) but symmetric and
  // positive definite in floating point.
  const Eigen::Matrix2d IKC = Eigen::Matrix2d::Identity() - K * C;
  P_ = IKC * P_ * IKC.transpose() + K * params_.R * K.transpose();
  P_ = 0.5 * (P_ + P_.transpose()).eval();

  ++samples_;
  const double trace = P_.trace();
  trace_rate_ = std::abs(trace - trace_prev_) / params_.h;
  trace_prev_ = trace;
  const bool quiet = trace_rate_ <= params_.rate_threshold &&
                     trace <= params_.max_trace_ratio * trace_P0_;
  quiet_samples_ = quiet ? quiet_samples_ + 1 : 0;
  if (!converged_ && quiet_samples_ >= hold_samples_) {
    converged_ = true;
    converged_samples_ = samples_;
  }
}

Eigen::Vector2d GraspOffsetOf(const Isometry3& X_O2F2) {
  const Vector3 p_F2O2_F2 = X_O2F2.inverse().translation();
  return p_F2O2_F2.tail<2>();
}

Isometry3 WithGraspOffset(const Isometry3& X_O2F2, const Eigen::Vector2d& s) {
  Isometry3 X_F2O2 = X_O2F2.inverse();
  X_F2O2.translation().tail<2>() = s;
  return X_F2O2.inverse();
}

}  // namespace fc
