#include "backend/control/task_controllers.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "station/errors.h"

namespace fc {

Eigen::RowVector2d DoubleIntegratorLqGain(double h, double q_pos, double q_vel, double r) {
  FC_DEMAND(h > 0.0 && q_pos > 0.0 && q_vel >= 0.0 && r > 0.0);
  // (3.25): x(k+1) = Phi x(k) + Gamma u(k).
  Eigen::Matrix2d Phi;
  Phi << 1.0, h, 0.0, 1.0;
  const Eigen::Vector2d Gamma(0.5 * h * h, h);
  // Structure-preserving doubling for P = Phi^T P Phi - Phi^T P Gamma (r + Gamma^T P Gamma)^-1
  // Gamma^T P Phi + Q: A_0 = Phi, G_0 = Gamma r^-1 Gamma^T, H_0 = Q, and with W = I + G H
  //   A' = A W^-1 A,  G' = G + A W^-1 G A^T,  H' = H + A^T H W^-1 A;  H -> P.
  Eigen::Matrix2d A = Phi;
  Eigen::Matrix2d G = Gamma * Gamma.transpose() / r;
  Eigen::Matrix2d H = Eigen::Vector2d(q_pos, q_vel).asDiagonal();
  for (int it = 0; it < 100; ++it) {
    const Eigen::Matrix2d W_inv = (Eigen::Matrix2d::Identity() + G * H).inverse();
    const Eigen::Matrix2d H_next = H + A.transpose() * H * W_inv * A;
    const Eigen::Matrix2d G_next = G + A * W_inv * G * A.transpose();
    A = (A * W_inv * A).eval();
    G = G_next;
    const bool converged = (H_next - H).norm() <= 1e-15 * H_next.norm();
    H = 0.5 * (H_next + H_next.transpose());
    if (converged) break;
  }
  const double s = r + Gamma.dot(H * Gamma);
  return -(Gamma.transpose() * H * Phi) / s;
}

void OutputController::Configure(const ConstraintSpec6& spec) {
  const ConstraintSpec6& o = spec_;
  if (spec.type != o.type || (spec.type == ConstraintType::kPosition &&
                              (spec.y_ref != o.y_ref || spec.v_max != o.v_max ||
                               spec.a_max != o.a_max || spec.ffw_fraction != o.ffw_fraction)))
    restart_ = true;
  spec_ = spec;
}

void OutputController::Reset(double yd) {
  yd_ = yd;
  ydd_ = 0.0;
  restart_ = true;
}

double OutputController::Update(double y, double F, double h) {
  const ConstraintSpec6& s = spec_;
  double target = 0.0;
  switch (s.type) {
    case ConstraintType::kPosition:
      // (3.22), output limited; no feed-forward.
      target = std::clamp(s.K * (s.y_ref - y), -s.v_max, s.v_max);
      break;
    case ConstraintType::kVelocity:
      // (3.28): pure feed-forward.
      target = std::clamp(s.yd_ref, -s.v_max, s.v_max);
      break;
    case ConstraintType::kForce: {
      // (3.30) yd' = (F - F_ref - D yd) / M, integrated exactly over the sample (zero-order
      // hold on F): first-order lag towards (F - F_ref) / D with time constant M / D, so the
      // discretisation stays stable for any sample time. Acceleration and velocity limited.
      const double a = std::exp(-h * s.D / s.M);
      const double yd_inf = (F - s.F_ref) / s.D;
      target = std::clamp(a * yd_ + (1.0 - a) * yd_inf, -s.v_max, s.v_max);
      break;
    }
  }
  // Rate limit (acceleration) for every controller type.
  const double dv = std::clamp(target - yd_, -s.a_max * h, s.a_max * h);
  yd_ += dv;
  return yd_;
}

const Eigen::RowVector2d& OutputController::LqGain(double h) {
  const ConstraintSpec6& s = spec_;
  if (h != L_h_ || s.lq_q_pos != L_q_pos_ || s.lq_q_vel != L_q_vel_ || s.lq_r != L_r_) {
    L_ = DoubleIntegratorLqGain(h, s.lq_q_pos, s.lq_q_vel, s.lq_r);
    L_h_ = h;
    L_q_pos_ = s.lq_q_pos;
    L_q_vel_ = s.lq_q_vel;
    L_r_ = s.lq_r;
  }
  return L_;
}

double OutputController::UpdateAcceleration(double y, double yd, double F, double h) {
  const ConstraintSpec6& s = spec_;
  FC_DEMAND(h > 0.0);
  double a = 0.0;
  double v = yd;  // the velocity the acceleration acts on
  switch (s.type) {
    case ConstraintType::kPosition: {
      // (3.23)-(3.27): LQ state feedback around the time-optimal reference of App. A, planned
      // from the measured state so that a switch or a new reference is bumpless.
      if (restart_) {
        FC_DEMAND(s.ffw_fraction > 0.0 && s.ffw_fraction <= 1.0);
        profile_ = PlanTimeOptimal(y, yd, s.y_ref, s.v_max, s.ffw_fraction * s.a_max);
        t_profile_ = 0.0;
      }
      const double x1_ref = profile_.Position(t_profile_);
      const double x2_ref = profile_.Velocity(t_profile_);
      // u_ffw: the reference's mean acceleration over the coming sample, so that the sampled
      // model (3.25) driven by it passes through the reference's velocity samples.
      const double u_ffw = (profile_.Velocity(t_profile_ + h) - x2_ref) / h;
      const Eigen::RowVector2d& L = LqGain(h);
      a = L[0] * (y - x1_ref) + L[1] * (yd - x2_ref) + u_ffw;  // (3.26)
      t_profile_ += h;
      break;
    }
    case ConstraintType::kVelocity:
      // (3.29)
      a = s.K_v * (std::clamp(s.yd_ref, -s.v_max, s.v_max) - yd);
      break;
    case ConstraintType::kForce: {
      // (3.30) with the controller's own output velocity yd_d^0 in the damping term, stepped
      // exactly over the sample as at the velocity level; the acceleration is the step's
      // mean. It starts from the measured output velocity (bumpless).
      if (restart_) yd_ = yd;
      v = yd_;
      const double e = std::exp(-h * s.D / s.M);
      const double yd_next = e * yd_ + (1.0 - e) * (F - s.F_ref) / s.D;
      a = (yd_next - yd_) / h;
      break;
    }
  }
  // Impedance: the velocity limit through the acceleration, so that the next sample's
  // velocity stays within v_max (thesis: "modifying the acceleration such that the velocity
  // in the next sample would not exceed the maximum velocity"). The position profile and the
  // clamped velocity reference keep to v_max by themselves (and a too-fast start brakes
  // along the profile, (A.2)). Then the acceleration limit for every type.
  if (s.type == ConstraintType::kForce) a = std::clamp(a, (-s.v_max - v) / h, (s.v_max - v) / h);
  a = std::clamp(a, -s.a_max, s.a_max);
  yd_ = v + a * h;
  ydd_ = a;
  restart_ = false;
  return a;
}

}  // namespace fc
