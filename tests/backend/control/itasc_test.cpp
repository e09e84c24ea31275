#include "backend/control/itasc.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace fc {
namespace {

constexpr double kH = 0.004;  // research interface sample time [s]
constexpr double kDeg = std::numbers::pi / 180.0;

// A measured number for the test report.
std::string Sci(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", x);
  return b;
}

TEST(FeatureJacobian, MatchesFiniteDifferencesOfFeatureTransform) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(-0.5, 0.5), ang(-1.2, 1.2);
  constexpr double kStep = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    Vector6 chi;
    for (int i = 0; i < 3; ++i) chi[i] = pos(rng);
    for (int i = 3; i < 6; ++i) chi[i] = ang(rng);  // |theta| < pi/2: away from gimbal lock
    const Matrix6 J_f = FeatureJacobian(chi);
    for (int i = 0; i < 6; ++i) {
      Vector6 cp = chi, cm = chi;
      cp[i] += kStep;
      cm[i] -= kStep;
      const Isometry3 X_F1F2p = FeatureTransform(cp);
      const Isometry3 X_F1F2m = FeatureTransform(cm);
      Vector6 col_fd;  // twist of F2 relative to F1, in F1: [p'; vee(R' R^T)]
      col_fd.head<3>() = (X_F1F2p.translation() - X_F1F2m.translation()) / (2 * kStep);
      const Eigen::AngleAxisd dR(X_F1F2p.linear() * X_F1F2m.linear().transpose());
      col_fd.tail<3>() = dR.axis() * dR.angle() / (2 * kStep);
      EXPECT_LT((J_f.col(i) - col_fd).norm(), 1e-8) << "trial " << trial << " coordinate " << i;
    }
  }
}

TEST(FeatureTransform, IsTranslationThenEulerXyz) {
  // Built here from elementary rotations about the moving axes x, y', z''.
  const Vector6 chi = (Vector6() << 0.1, -0.2, 0.3, 0.4, -0.5, 0.6).finished();
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.block<3, 1>(0, 3) = chi.head<3>();
  const double a = chi[3], b = chi[4], c = chi[5];
  Matrix3 Rx, Ry, Rz;
  Rx << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
  Ry << std::cos(b), 0, std::sin(b), 0, 1, 0, -std::sin(b), 0, std::cos(b);
  Rz << std::cos(c), -std::sin(c), 0, std::sin(c), std::cos(c), 0, 0, 0, 1;
  T.topLeftCorner<3, 3>() = Rx * Ry * Rz;
  EXPECT_LT((FeatureTransform(chi).matrix() - T).norm(), 1e-15);
}

ConstraintSpec6 Velocity(double yd_ref) {
  ConstraintSpec6 s;
  s.type = ConstraintType::kVelocity;
  s.yd_ref = yd_ref;
  return s;
}

// YuMi's left arm with X_WB = identity, driven as an ideal velocity-controlled robot: the
// measured joints are the controller's own q_ref, the measured velocities its qd_ref.
class ItascYumiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    robot_ = LoadRobotModel(std::string(FC_SOURCE_DIR) + "/resources/robots/yumi/yumi.urdf");
    arm_ = &robot_.Arm("left");
    chain_ = MakeArmChain(robot_, *arm_);
    q0_.resize(chain_.ndof);
    for (int d = 0; d < chain_.ndof; ++d) q0_[d] = arm_->home[d];
    X_EF2_ = arm_->gripper.X_ET;
    X_WT0_ = ArmForward(robot_, chain_, q0_) * X_EF2_;
  }

  Isometry3 Tcp(const ArmVector& q) const { return ArmForward(robot_, chain_, q) * X_EF2_; }

  // Controller with O1 at X_WO1 and F1 = O1 * X_O1F1, reset at q0.
  ItascController MakeController(const Isometry3& X_WO1, const Isometry3& X_O1F1) const {
    ItascController c(&robot_, &chain_, Isometry3::Identity());
    KinematicChain k;
    k.X_WO1 = X_WO1;
    k.X_O1F1 = X_O1F1;
    k.X_EF2 = X_EF2_;
    c.SetChain(k);
    c.Reset(q0_, q0_);
    return c;
  }

  // Velocity 0.02 m/s along F1's x, every other feature coordinate held at its start value.
  // The ideal robot integrates q_ref by Euler steps in joint space, so the TCP moves along a
  // chord of the commanded motion: an O(h^2 |qd|^2) error per sample that the hold loops
  // (K = 5/s) balance at a constant offset of O(h) (about 1e-6 m and 3e-6 rad at h = 4 ms;
  // ten times less at h = 0.4 ms). The test therefore measures drift over a 1 s window after
  // 1 s of settling (ramp 20 ms, hold loops 5 time constants), and bounds the offset.
  void CheckPureVelocity(ItascController* c, const Isometry3& X_WF1) const {
    const double v = 0.02;
    c->SetConstraint(0, Velocity(v));
    const Isometry3 X_F1W = X_WF1.inverse();
    const Isometry3 X_F1T_start = X_F1W * Tcp(q0_);
    std::vector<Isometry3> X_F1T;
    const int settle = 250, n = 250;
    for (int k = 0; k <= settle + n; ++k) {
      const ArmVector q = c->q_ref();
      const ArmVector qd = c->qd_ref();
      c->Tick(q, qd, Vector6::Zero(), Isometry3::Identity(), kH);
      if (k >= settle) X_F1T.push_back(X_F1W * Tcp(q));
    }
    auto angle = [](const Isometry3& A, const Isometry3& B) {
      return Eigen::AngleAxisd(A.linear().transpose() * B.linear()).angle();
    };
    const Isometry3& X0 = X_F1T.front();
    for (int k = 1; k < static_cast<int>(X_F1T.size()); ++k) {
      const Vector3 dp = X_F1T[k].translation() - X_F1T[k - 1].translation();
      ASSERT_NEAR(dp.x() / kH, v, 1e-5) << "sample " << k;
      const Vector3 drift = X_F1T[k].translation() - X0.translation();
      ASSERT_LT(std::abs(drift.y()), 1e-6) << "sample " << k;
      ASSERT_LT(std::abs(drift.z()), 1e-6) << "sample " << k;
      ASSERT_LT(angle(X0, X_F1T[k]), 1e-6) << "sample " << k;
      const Vector3 offset = X_F1T[k].translation() - X_F1T_start.translation();
      ASSERT_LT(std::abs(offset.y()) + std::abs(offset.z()), 5e-6) << "sample " << k;
      ASSERT_LT(angle(X_F1T_start, X_F1T[k]), 5e-6) << "sample " << k;
    }
    // Mean speed over the window; the pseudoinverse's regularisation (1e-6 on A W^-1 A^T)
    // alone costs a few 1e-5 of the commanded velocity here.
    const double T = n * kH;
    EXPECT_NEAR((X_F1T.back().translation().x() - X0.translation().x()) / T, v, 2e-6);
  }

  RobotModel robot_;
  const ArmModel* arm_ = nullptr;
  ArmChain chain_;
  ArmVector q0_;
  Isometry3 X_EF2_ = Isometry3::Identity();
  Isometry3 X_WT0_ = Isometry3::Identity();
};

TEST_F(ItascYumiTest, LoopClosesAfterEveryTick) {
  Isometry3 X_WO1 = Isometry3::Identity();
  X_WO1.translation() = X_WT0_.translation() + Vector3(0.02, -0.01, 0.03);
  X_WO1.linear() = X_WT0_.linear() * Eigen::AngleAxisd(0.3, Vector3::UnitZ()) *
                   Eigen::AngleAxisd(0.2, Vector3::UnitX());
  const Isometry3 X_O1F1 = XyzRpy(Vector3(0.01, 0.0, -0.005), Vector3(0.0, 0.1, 0.0));
  ItascController c = MakeController(X_WO1, X_O1F1);
  const Isometry3 X_F1W = (X_WO1 * X_O1F1).inverse();
  c.SetConstraint(0, Velocity(0.02));
  c.SetConstraint(2, Velocity(-0.01));
  c.SetConstraint(5, Velocity(0.1));
  const Vector6 y0 = c.y();
  for (int k = 0; k < 250; ++k) {
    const ArmVector q = c.q_ref();
    const ArmVector qd = c.qd_ref();
    c.Tick(q, qd, Vector6::Zero(), Isometry3::Identity(), kH);
    const Isometry3 X_F1F2 = X_F1W * Tcp(q);
    ASSERT_LT((FeatureTransform(c.y()).matrix() - X_F1F2.matrix()).norm(), 1e-9) << "tick " << k;
    ASSERT_LT(c.loop_closure_error(), 1e-9) << "tick " << k;
  }
  // The loop was exercised over a real motion (0.98 s at speed after a 20 ms ramp).
  EXPECT_NEAR(c.y()[0] - y0[0], 0.02 * 0.98, 1e-3);
  EXPECT_NEAR(c.y()[2] - y0[2], -0.01 * 0.98, 1e-3);
  EXPECT_NEAR(c.y()[5] - y0[5], 0.1 * 0.9, 1e-2);
}

TEST_F(ItascYumiTest, VelocityConstraintMovesAlongWorldAlignedF1x) {
  Isometry3 X_WO1 = Isometry3::Identity();
  X_WO1.translation() = X_WT0_.translation() + Vector3(0.05, 0.02, -0.03);
  ItascController c = MakeController(X_WO1, Isometry3::Identity());
  CheckPureVelocity(&c, X_WO1);
}

TEST_F(ItascYumiTest, VelocityConstraintMovesAlongRotatedF1x) {
  Isometry3 X_WO1 = Isometry3::Identity();
  X_WO1.translation() = X_WT0_.translation() + Vector3(0.05, 0.02, -0.03);
  // F1's x is 30 deg from the world x: a motion along the world x would fail the checks.
  const Isometry3 X_O1F1 = XyzRpy(Vector3::Zero(), Vector3(0, 0, 30 * kDeg));
  ItascController c = MakeController(X_WO1, X_O1F1);
  const Isometry3 X_WF1 = X_WO1 * X_O1F1;
  CheckPureVelocity(&c, X_WF1);
  // In the world the TCP moved along (cos 30, sin 30, 0).
  const Vector3 d_W = Tcp(c.q_ref()).translation() - X_WT0_.translation();
  EXPECT_NEAR(std::atan2(d_W.y(), d_W.x()), 30 * kDeg, 1e-3);
}

// Step response of M x'' + D x' = F - F_ref against the spring F = K (z0 - x), x(0) = z0 = 0,
// integrated with RK4 at a fine step. In contact (D_env = 0) this ODE has the transfer
// function F/F_ref = (K/M) / (s^2 + D/M s + K/M): no D/M s term in the numerator.
std::vector<double> ContinuousForceResponse(double M, double D, double K, double F_ref,
                                            double h_out, int n_out) {
  const int sub = 400;
  const double dt = h_out / sub;
  auto f = [&](const Eigen::Vector2d& s) {
    const double F = s[0] < 0 ? -K * s[0] : 0.0;
    return Eigen::Vector2d(s[1], (F - F_ref - D * s[1]) / M);
  };
  std::vector<double> F_out;
  Eigen::Vector2d s(0.0, 0.0);
  for (int k = 0; k < n_out; ++k) {
    F_out.push_back(s[0] < 0 ? -K * s[0] : 0.0);
    for (int i = 0; i < sub; ++i) {
      const Eigen::Vector2d k1 = f(s), k2 = f(s + dt / 2 * k1), k3 = f(s + dt / 2 * k2),
                            k4 = f(s + dt * k3);
      s += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
  }
  return F_out;
}

TEST_F(ItascYumiTest, ImpedanceAgainstSpringFollowsSecondOrderResponse) {
  const double M = 10.0, D = 200.0, K_env = 2000.0, F_ref = 3.0;
  // F1 at the TCP's start pose: the spring's surface z0 = 0 is where the TCP starts.
  const Isometry3 X_WF1 = X_WT0_;
  ItascController c = MakeController(X_WF1, Isometry3::Identity());
  ConstraintSpec6 force;
  force.type = ConstraintType::kForce;
  force.F_ref = F_ref;
  force.M = M;
  force.D = D;
  force.v_max = 1.0;
  force.a_max = 10.0;  // peak |x''| is F_ref / M = 0.3 m/s^2: the limits stay inactive
  c.SetConstraint(2, force);

  const Isometry3 X_F1W = X_WF1.inverse();
  const int n = 750;  // 3 s
  std::vector<double> F_ctrl;
  for (int k = 0; k < n; ++k) {
    const ArmVector q = c.q_ref();
    const ArmVector qd = c.qd_ref();
    const Isometry3 X_WE = ArmForward(robot_, chain_, q);
    const Isometry3 X_WT = X_WE * X_EF2_;
    const double z = (X_F1W * X_WT).translation().z();
    const double Fz = z < 0 ? -K_env * z : 0.0;  // pushes the robot towards +z of F1
    const Vector3 f_W = X_WF1.linear() * Vector3(0, 0, Fz);
    // Wrist sensor frame at the flange (S = E): the contact force acts at the TCP, so S
    // sees the moment of the lever from S to T.
    const Isometry3& X_WS = X_WE;
    const Matrix3 R_SW = X_WS.linear().transpose();
    Vector6 F_S_S;
    F_S_S << R_SW * f_W, R_SW * (X_WT.translation() - X_WS.translation()).cross(f_W);
    c.Tick(q, qd, F_S_S, X_WS, kH);
    // The controller moved the wrench to F2 (the TCP): pure force along z, no moment.
    ASSERT_NEAR(c.F_y()[2], Fz, 1e-9) << "tick " << k;
    ASSERT_LT(c.F_y().head<2>().norm() + c.F_y().tail<3>().norm(), 1e-9) << "tick " << k;
    F_ctrl.push_back(Fz);
  }

  const std::vector<double> F_ode = ContinuousForceResponse(M, D, K_env, F_ref, kH, n);
  // The reference itself: K/M = 200, D/M = 20 -> poles -10 +- 10i, and the response to the
  // F_ref step is F_ref (1 - e^-10t (cos 10t + sin 10t)).
  for (int k = 0; k < n; ++k) {
    const double t = k * kH;
    ASSERT_NEAR(F_ode[k],
                F_ref * (1 - std::exp(-10 * t) * (std::cos(10 * t) + std::sin(10 * t))), 1e-9);
  }
  // The controller samples F every 4 ms and holds it (ZOH), and the ideal robot moves with
  // the velocity computed from it over the next sample: about an h/2 delay in the force
  // loop. With |dF/dt| <= 20 F_ref e^-10t sin 10t <= 19.4 N/s that is ~0.04 N (1.3 % of
  // F_ref; measured 0.038 N); 3 % leaves room for the exact form of the delay while still
  // failing for a wrong M, D or sign.
  double max_err = 0.0;
  for (int k = 0; k < 250; ++k) max_err = std::max(max_err, std::abs(F_ctrl[k] - F_ode[k]));
  EXPECT_LT(max_err, 0.03 * F_ref);
  // Overshoot and its time as in the continuous response (4.3 % at t = pi/10 s).
  const auto peak = std::max_element(F_ctrl.begin(), F_ctrl.begin() + 250);
  EXPECT_NEAR(*peak, F_ref * (1 + std::exp(-std::numbers::pi)), 0.01 * F_ref);
  EXPECT_NEAR((peak - F_ctrl.begin()) * kH, std::numbers::pi / 10, 3 * kH);
  // Settled at F_ref.
  EXPECT_NEAR(F_ctrl.back(), F_ref, 1e-6);
  RecordProperty("max_force_error_first_second_N", std::to_string(max_err));
}

// ---------------------------------------------------------------------------------------
// Acceleration level, chi_k, chi_u, orientation targets

TEST(FeatureJacobianDerivative, MatchesFiniteDifferencesAlongChiDot) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  constexpr double kStep = 1e-6;
  for (int trial = 0; trial < 50; ++trial) {
    Vector6 chi, chi_dot;
    for (int i = 0; i < 6; ++i) {
      chi[i] = u(rng);
      chi_dot[i] = u(rng);
    }
    const Matrix6 Jd_fd =
        (FeatureJacobian(chi + kStep * chi_dot) - FeatureJacobian(chi - kStep * chi_dot)) /
        (2 * kStep);
    EXPECT_LT((FeatureJacobianDerivative(chi, chi_dot) - Jd_fd).norm(), 1e-8) << trial;
  }
}

// One sample of an ideal robot: the measured joints are the controller's previous q_ref and
// qd_ref (as in ItascYumiTest's velocity-level tests).
void IdealTick(ItascController* c, double h = kH, const Vector6& F_S_S = Vector6::Zero(),
               const Isometry3& X_WS = Isometry3::Identity()) {
  const ArmVector q = c->q_ref();
  const ArmVector qd = c->qd_ref();
  c->Tick(q, qd, F_S_S, X_WS, h);
}

ConstraintSpec6 Hold(double y) {
  ConstraintSpec6 s;
  s.type = ConstraintType::kPosition;
  s.y_ref = y;
  return s;
}

// chi_f computed here from the loop closure (3.5) for q, o1's pose and the uncertainty
// coordinates: an independent model for the Jacobians A, B_k, B_u of (3.9).
class ItascJacobianTest : public ItascYumiTest {
 protected:
  Vector6 Chi(const ArmVector& q, const Isometry3& X_WO1, const Vector12& chi_u) const {
    const Isometry3 X_WF1 = X_WO1 * X_O1F1_ * FeatureTransform(chi_u.head<6>());
    const Isometry3 X_WF2 =
        ArmForward(robot_, chain_, q) * X_EF2_ * FeatureTransform(chi_u.tail<6>());
    const Isometry3 X_F1F2 = X_WF1.inverse() * X_WF2;
    Vector6 chi;
    chi << X_F1F2.translation(), RotationToEulerXyz(X_F1F2.linear());
    return chi;
  }
  Isometry3 X_O1F1_ = XyzRpy(Vector3(0.01, -0.02, 0.005), Vector3(0.2, -0.1, 0.3));
};

TEST_F(ItascJacobianTest, AandBkAndBuMatchFiniteDifferencesOfTheLoopClosure) {
  Isometry3 X_WO1 = Isometry3::Identity();
  X_WO1.translation() = X_WT0_.translation() + Vector3(0.03, -0.02, 0.04);
  X_WO1.linear() = X_WT0_.linear() * Eigen::AngleAxisd(0.4, Vector3(1, 2, 3).normalized());
  ItascController c(&robot_, &chain_, Isometry3::Identity());
  KinematicChain k;
  k.X_WO1 = X_WO1;
  k.X_O1F1 = X_O1F1_;
  k.X_EF2 = X_EF2_;
  k.V_WO1_W << 0.05, -0.01, 0.02, 0.1, -0.2, 0.3;  // makes the controller compute B_k
  c.SetChain(k);
  UncertaintyEstimate u;
  u.chi_u << 0.002, -0.001, 0.003, 0.02, -0.01, 0.03, 0.001, 0.004, -0.002, -0.02, 0.01, 0.015;
  c.SetUncertainty(u);
  c.Reset(q0_, q0_);
  c.Tick(q0_, ArmVector::Zero(q0_.size()), Vector6::Zero(), Isometry3::Identity(), kH);
  const Vector6 chi0 = Chi(q0_, X_WO1, u.chi_u);
  ASSERT_LT((c.y() - chi0).norm(), 1e-12);

  constexpr double kStep = 1e-6;
  // A: chi' = A qd for the robot alone.
  for (int j = 0; j < chain_.ndof; ++j) {
    ArmVector qp = q0_, qm = q0_;
    qp[j] += kStep;
    qm[j] -= kStep;
    const Vector6 col = (Chi(qp, X_WO1, u.chi_u) - Chi(qm, X_WO1, u.chi_u)) / (2 * kStep);
    EXPECT_LT((c.A().col(j) - col).norm(), 1e-8) << "joint " << j;
  }
  // B_k: chi' = -B_k V_WO1_W when o1 moves with the twist V (v of O1's origin, w; in W).
  const Vector6 V = k.V_WO1_W;
  auto moved = [&](double dt) {
    Isometry3 X = X_WO1;
    X.translation() += V.head<3>() * dt;
    X.linear() =
        Eigen::AngleAxisd(V.tail<3>().norm() * dt, V.tail<3>().normalized()) * X_WO1.linear();
    return X;
  };
  const Vector6 chi_dot_k =
      (Chi(q0_, moved(kStep), u.chi_u) - Chi(q0_, moved(-kStep), u.chi_u)) / (2 * kStep);
  EXPECT_LT((-c.B_k() * V - chi_dot_k).norm(), 1e-8);
  // B_u: chi' = -B_u chi_u'.
  for (int j = 0; j < 12; ++j) {
    Vector12 up = u.chi_u, um = u.chi_u;
    up[j] += kStep;
    um[j] -= kStep;
    const Vector6 col = (Chi(q0_, X_WO1, up) - Chi(q0_, X_WO1, um)) / (2 * kStep);
    EXPECT_LT((-c.B_u().col(j) - col).norm(), 1e-8) << "chi_u " << j;
  }
}

// Closed form of the rest-to-rest profile of App. A (peak speed min(v_max, sqrt(d a))).
double RestToRestPosition(double d, double v_max, double a, double t) {
  const double s = d > 0 ? 1.0 : -1.0;
  const double D = std::abs(d);
  const double v1 = std::min(v_max, std::sqrt(D * a));
  const double t1 = v1 / a, t2 = D / v1, t3 = t2 + t1;
  double p;
  if (t <= t1)
    p = 0.5 * a * t * t;
  else if (t <= t2)
    p = 0.5 * a * t1 * t1 + v1 * (t - t1);
  else if (t <= t3)
    p = D - 0.5 * a * (t3 - t) * (t3 - t);
  else
    p = D;
  return s * p;
}

TEST_F(ItascYumiTest, AccelerationLevelPositionStepFollowsTheProfileWithoutOvershoot) {
  // F1 at the TCP's start pose; a 20 mm step on x (case 2: v_max = 0.1 m/s reached with the
  // profile's 0.8 m/s^2), every other output held.
  ItascController c = MakeController(X_WT0_, Isometry3::Identity());
  c.SetLevel(ControlLevel::kAcceleration);
  const double d = 0.02;
  ConstraintSpec6 step = Hold(d);
  c.SetConstraint(0, step);
  const Isometry3 X_F1W = X_WT0_.inverse();
  double max_lag = 0.0, overshoot = 0.0, max_other = 0.0, max_angle = 0.0, v_peak = 0.0;
  const int n = 500;  // 2 s
  for (int k = 0; k < n; ++k) {
    IdealTick(&c);
    // the robot at the next sample, checked with the forward kinematics
    const Isometry3 X_F1T = X_F1W * Tcp(c.q_ref());
    const double x = X_F1T.translation().x();
    // q_ref of tick k is where the robot is one sample later: compare with p_ref((k+1) h)
    max_lag = std::max(max_lag, std::abs(x - RestToRestPosition(d, 0.1, 0.8, (k + 1) * kH)));
    overshoot = std::max(overshoot, x - d);
    max_other = std::max(max_other, X_F1T.translation().tail<2>().norm());
    max_angle = std::max(max_angle, Eigen::AngleAxisd(X_F1T.linear()).angle());
    v_peak = std::max(v_peak, std::abs(c.yd()[0]));
    ASSERT_LE(std::abs(c.ydd_desired()[0]), step.a_max) << k;
  }
  const Isometry3 X_F1T = X_F1W * Tcp(c.q_ref());
  EXPECT_NEAR(X_F1T.translation().x(), d, 1e-7);
  // Tustin's integration and the ideal robot's sample delay make the motion lag the profile;
  // the LQ feedback catches up (measured: lag 4.9e-5 m, overshoot 2.0e-5 m = 0.1 % of the
  // step, peak speed 0.1018 m/s). The held outputs see the joint-space integration's chord
  // error, O(h^2 |qd|^2) per sample as at the velocity level, here at up to 0.1 m/s
  // (measured 7.6e-6 m, 2.4e-5 rad; 1.3e-4 m and 3.9e-4 rad without the A' qd term).
  EXPECT_LT(max_lag, 1e-4);
  EXPECT_LT(overshoot, 5e-5);
  EXPECT_LT(max_other, 2e-5);
  EXPECT_LT(max_angle, 5e-5);
  EXPECT_LT(v_peak, 0.1 * 1.03);
  // at rest, the redundant arm's self-motion damped out too
  EXPECT_LT(c.qd_ref().norm(), 1e-6);
  RecordProperty("lag_m", Sci(max_lag));
  RecordProperty("overshoot_m", Sci(overshoot));
  RecordProperty("held_translation_m", Sci(max_other));
  RecordProperty("held_rotation_rad", Sci(max_angle));
}

TEST_F(ItascYumiTest, AccelerationLevelVelocityConstraintMovesAtTheCommandedSpeed) {
  Isometry3 X_WO1 = Isometry3::Identity();
  X_WO1.translation() = X_WT0_.translation() + Vector3(0.05, 0.02, -0.03);
  const Isometry3 X_O1F1 = XyzRpy(Vector3::Zero(), Vector3(0, 0, 30 * kDeg));
  ItascController c = MakeController(X_WO1, X_O1F1);
  c.SetLevel(ControlLevel::kAcceleration);
  c.SetConstraint(0, Velocity(0.02));
  const Isometry3 X_F1W = (X_WO1 * X_O1F1).inverse();
  const Isometry3 X_F1T0 = X_F1W * Tcp(q0_);
  std::vector<Vector3> p;
  double max_off = 0.0, max_angle = 0.0;
  for (int k = 0; k < 500; ++k) {
    IdealTick(&c);
    const Isometry3 X_F1T = X_F1W * Tcp(c.q_ref());
    p.push_back(X_F1T.translation());
    max_off = std::max(max_off, (X_F1T.translation() - X_F1T0.translation()).tail<2>().norm());
    max_angle = std::max(max_angle,
                         Eigen::AngleAxisd(X_F1T0.linear().transpose() * X_F1T.linear()).angle());
  }
  // After the 40/s velocity loop has settled (1 s): the commanded speed along F1's x.
  double max_speed_err = 0.0;
  for (int k = 250; k < 500; ++k)
    max_speed_err = std::max(max_speed_err, std::abs((p[k].x() - p[k - 1].x()) / kH - 0.02));
  EXPECT_LT(max_speed_err, 1e-6);
  RecordProperty("speed_error_m_s", Sci(max_speed_err));
  // measured: speed error 8.6e-8 m/s; held outputs 2.7e-7 m, 1.2e-6 rad (the velocity-level
  // test allows 5e-6 for its chord-error offsets at this speed)
  EXPECT_LT(max_off, 5e-6);
  EXPECT_LT(max_angle, 5e-6);
}

TEST_F(ItascYumiTest, AccelerationLevelImpedanceKeepsTheVelocityLimit) {
  // Free space (F = 0) with F_ref = 5 N: the impedance asks for (0 - 5) / 200 = -25 mm/s
  // along F1's z, v_max = 10 mm/s limits it through the acceleration.
  ItascController c = MakeController(X_WT0_, Isometry3::Identity());
  c.SetLevel(ControlLevel::kAcceleration);
  ConstraintSpec6 f;
  f.type = ConstraintType::kForce;
  f.F_ref = 5.0;
  f.v_max = 0.01;
  f.a_max = 1.0;
  c.SetConstraint(2, f);
  const Isometry3 X_F1W = X_WT0_.inverse();
  double v_peak = 0.0, z_prev = 0.0, v_world_peak = 0.0;
  for (int k = 0; k < 250; ++k) {
    IdealTick(&c);
    v_peak = std::max(v_peak, std::abs(c.yd()[2]));
    const double z = (X_F1W * Tcp(c.q_ref())).translation().z();
    if (k > 0) v_world_peak = std::max(v_world_peak, std::abs(z - z_prev) / kH);
    z_prev = z;
  }
  EXPECT_LE(v_peak, f.v_max * (1 + 1e-9));
  EXPECT_LE(v_world_peak, f.v_max * (1 + 1e-9));
  // The impedance's own velocity is exactly -v_max; the robot's follows it through the
  // integration of (3.17) without feedback (it has no position reference), which leaves a
  // drift of O(h^2) per sample (measured 1.5e-6 m/s after 1 s).
  EXPECT_NEAR(c.yd_desired()[2], -f.v_max, 1e-15);
  EXPECT_NEAR(c.yd()[2], -f.v_max, 5e-6);
  RecordProperty("peak_output_speed_m_s", Sci(v_peak));
  RecordProperty("peak_tcp_speed_m_s", Sci(v_world_peak));
}

TEST_F(ItascYumiTest, AccelerationLevelImpedanceAgainstSpringFollowsSecondOrderResponse) {
  // As the velocity-level test above: M x'' + D x' = F - F_ref against a 2000 N/m spring.
  const double M = 10.0, D = 200.0, K_env = 2000.0, F_ref = 3.0;
  const Isometry3 X_WF1 = X_WT0_;
  ItascController c = MakeController(X_WF1, Isometry3::Identity());
  c.SetLevel(ControlLevel::kAcceleration);
  ConstraintSpec6 force;
  force.type = ConstraintType::kForce;
  force.F_ref = F_ref;
  force.M = M;
  force.D = D;
  force.v_max = 1.0;
  force.a_max = 10.0;
  c.SetConstraint(2, force);
  const Isometry3 X_F1W = X_WF1.inverse();
  const int n = 750;
  std::vector<double> F_ctrl;
  for (int k = 0; k < n; ++k) {
    const Isometry3 X_WT = Tcp(c.q_ref());
    const double z = (X_F1W * X_WT).translation().z();
    const double Fz = z < 0 ? -K_env * z : 0.0;
    const Vector3 f_W = X_WF1.linear() * Vector3(0, 0, Fz);
    Vector6 F_S_S;  // sensor at the TCP, world-aligned
    F_S_S << f_W, Vector3::Zero();
    Isometry3 X_WS = Isometry3::Identity();
    X_WS.translation() = X_WT.translation();
    IdealTick(&c, kH, F_S_S, X_WS);
    F_ctrl.push_back(Fz);
  }
  const std::vector<double> F_ode = ContinuousForceResponse(M, D, K_env, F_ref, kH, n);
  double max_err = 0.0;
  for (int k = 0; k < 250; ++k) max_err = std::max(max_err, std::abs(F_ctrl[k] - F_ode[k]));
  // Tustin's half-sample lag comes on top of the velocity level's h/2 (measured 0.048 N, 1.6 %
  // of F_ref; the velocity level: 0.038 N); in the end F_ref up to the integration drift
  // (measured 5.5e-6 N).
  EXPECT_LT(max_err, 0.03 * F_ref);
  EXPECT_NEAR(F_ctrl.back(), F_ref, 1e-4);
  RecordProperty("max_force_error_first_second_N", Sci(max_err));
}

TEST_F(ItascYumiTest, LevelSwitchDuringMotionIsBumpless) {
  // Velocity constraint at 20 mm/s along F1's x; level changes while moving, both ways.
  ItascController c = MakeController(X_WT0_, Isometry3::Identity());
  c.SetConstraint(0, Velocity(0.02));
  double max_dqd = 0.0, max_dyd = 0.0, max_dqd_steady = 0.0;
  ArmVector qd_prev = c.qd_ref();
  double yd_prev = 0.0;
  for (int k = 0; k < 750; ++k) {
    if (k == 250) c.SetLevel(ControlLevel::kAcceleration);
    if (k == 500) c.SetLevel(ControlLevel::kVelocity);
    IdealTick(&c);
    const double dqd = (c.qd_ref() - qd_prev).norm();
    if (k > 10) {
      if (std::abs(k - 250) < 5 || std::abs(k - 500) < 5) {
        max_dqd = std::max(max_dqd, dqd);
        max_dyd = std::max(max_dyd, std::abs(c.yd()[0] - yd_prev));
      } else if (k > 100) {
        max_dqd_steady = std::max(max_dqd_steady, dqd);
      }
    }
    qd_prev = c.qd_ref();
    yd_prev = c.yd()[0];
  }
  // Across the switches the output velocity changes by far less than a_max h = 4 mm/s
  // (measured 3.1e-6 m/s), the joint velocities by no more than from sample to sample while
  // moving (measured 1.05e-4 vs 9.9e-5 rad/s; 1.25e-3 if the acceleration level's
  // self-motion stopped at once on the change back).
  EXPECT_LT(max_dyd, 1e-5);
  EXPECT_LT(max_dqd, 1.5 * max_dqd_steady);
  // the velocity level's damped pseudoinverse costs ~5e-5 of the commanded velocity
  EXPECT_NEAR(c.yd()[0], 0.02, 5e-6);
  RecordProperty("output_velocity_jump_m_s", Sci(max_dyd));
  RecordProperty("joint_velocity_jump_rad_s", Sci(max_dqd));
  RecordProperty("joint_velocity_step_moving_rad_s", Sci(max_dqd_steady));
}

// The rotation angle between two orientations and the axis of R_b R_a^T.
Vector3 RotationVector(const Matrix3& R_a, const Matrix3& R_b) {
  return RotationToAxisAngle(R_b * R_a.transpose());
}

class ItascOrientationTest : public ItascYumiTest,
                             public ::testing::WithParamInterface<ControlLevel> {};

TEST_P(ItascOrientationTest, TurnsBackAlongTheShortestRotation) {
  // F2 (the TCP) starts tilted 10 deg about an oblique axis n from F1; the target is F1's
  // orientation itself. The TCP position is held.
  const Vector3 n = Vector3(1.0, 2.0, 0.5).normalized();
  const double tilt = 10 * kDeg;
  Isometry3 X_WF1 = X_WT0_;
  X_WF1.linear() = X_WT0_.linear() * Eigen::AngleAxisd(-tilt, n).toRotationMatrix();
  // In F1 the TCP is rotated by R_F1T = R_n(tilt): the error to the identity target is a
  // rotation by -tilt about n (in F1).
  ItascController c = MakeController(X_WF1, Isometry3::Identity());
  c.SetLevel(GetParam());
  OrientationConstraint o;  // target: identity
  c.SetOrientationTarget(o);
  EXPECT_TRUE(c.orientation_target_active());
  EXPECT_EQ(c.constraint(3).type, ConstraintType::kPosition);
  const Isometry3 X_F1W = X_WF1.inverse();
  const Matrix3 R0 = (X_F1W * Tcp(q0_)).linear();
  // the shortest rotation back: about -n (n has the same coordinates in the TCP's start frame
  // and in F1, which differ by a rotation about n)
  const Vector3 axis0 = RotationVector(R0, Matrix3::Identity()).normalized();
  ASSERT_NEAR(axis0.dot(-n), 1.0, 1e-12);
  double max_off_axis = 0.0, max_pos = 0.0, w_peak = 0.0, max_angle_overshoot = 0.0;
  double angle_prev = tilt;
  const int n_samples = 750;
  for (int k = 0; k < n_samples; ++k) {
    IdealTick(&c);
    const Isometry3 X_F1T = X_F1W * Tcp(c.q_ref());
    // Turned so far: a rotation about the initial error axis only.
    const Vector3 turned = RotationVector(R0, X_F1T.linear());
    max_off_axis = std::max(max_off_axis, turned.cross(axis0).norm());
    max_pos = std::max(max_pos, (X_F1T.translation() - (X_F1W * Tcp(q0_)).translation()).norm());
    const double angle = Eigen::AngleAxisd(X_F1T.linear()).angle();  // to the target
    max_angle_overshoot = std::max(max_angle_overshoot, turned.dot(axis0) - tilt);
    w_peak = std::max(w_peak, std::abs(angle_prev - angle) / kH);
    angle_prev = angle;
  }
  const double final_angle = Eigen::AngleAxisd((X_F1W * Tcp(c.q_ref())).linear()).angle();
  EXPECT_LT(final_angle, 1e-6);
  // The rotation stays on the initial axis up to the chord error of the joint-space
  // integration at 0.5 rad/s (measured off the axis: 1.4e-4 rad at the velocity level,
  // 5.9e-5 rad at the acceleration level, against 3.4e-2 rad for Euler-angle position control
  // below); the TCP position likewise (2.6e-5 m, 1.1e-5 m). Peak 0.4997 and 0.5023 rad/s.
  EXPECT_LT(max_off_axis, 3e-4);
  EXPECT_LT(max_pos, 5e-5);
  EXPECT_LT(max_angle_overshoot, 1e-5);
  EXPECT_LT(w_peak, o.w_max * 1.01);
  RecordProperty("off_axis_rad", Sci(max_off_axis));
  RecordProperty("tcp_offset_m", Sci(max_pos));
  RecordProperty("peak_rate_rad_s", Sci(w_peak));
  RecordProperty("final_angle_rad", Sci(final_angle));
}

INSTANTIATE_TEST_SUITE_P(Levels, ItascOrientationTest,
                         ::testing::Values(ControlLevel::kVelocity, ControlLevel::kAcceleration));

TEST_F(ItascYumiTest, EulerAnglePositionControlDoesNotTurnAlongTheShortestRotation) {
  // The same tilt with three scalar position controllers on (phi, theta, psi): the rotation
  // leaves the axis (so the orientation target's straight path is not automatic).
  const Vector3 n = Vector3(1.0, 2.0, 0.5).normalized();
  Isometry3 X_WF1 = X_WT0_;
  X_WF1.linear() = X_WT0_.linear() * Eigen::AngleAxisd(-10 * kDeg, n).toRotationMatrix();
  ItascController c = MakeController(X_WF1, Isometry3::Identity());
  for (int i = 3; i < 6; ++i) c.SetConstraint(i, Hold(0.0));
  const Isometry3 X_F1W = X_WF1.inverse();
  const Matrix3 R0 = (X_F1W * Tcp(q0_)).linear();
  const Vector3 axis0 = RotationVector(R0, Matrix3::Identity()).normalized();
  double max_off_axis = 0.0;
  for (int k = 0; k < 750; ++k) {
    IdealTick(&c);
    const Vector3 turned = RotationVector(R0, (X_F1W * Tcp(c.q_ref())).linear());
    max_off_axis = std::max(max_off_axis, turned.cross(axis0).norm());
  }
  EXPECT_GT(max_off_axis, 1e-2);  // measured 3.4e-2 rad
  RecordProperty("off_axis_rad", Sci(max_off_axis));
}

// A conveyor: o1 moves along the world's x at 50 mm/s; every output is held. With chi_k fed
// forward the TCP follows; without, the velocity level lags by v / K.
class ItascConveyorTest : public ItascYumiTest {
 protected:
  // Returns the largest |y - y(0)| (translations) over 1.5 s.
  double Run(ControlLevel level, bool feed_forward, double* final_err) {
    Isometry3 X_WO1_0 = Isometry3::Identity();
    X_WO1_0.translation() = X_WT0_.translation() + Vector3(0.04, -0.03, -0.05);
    X_WO1_0.linear() = Eigen::AngleAxisd(0.3, Vector3::UnitZ()).toRotationMatrix();
    ItascController c = MakeController(X_WO1_0, Isometry3::Identity());
    c.SetLevel(level);
    const Vector6 y0 = c.y();
    double max_err = 0.0;
    const double v = 0.05, t_ramp = 0.1;  // speeds up at 0.5 m/s^2 for 0.1 s
    double x = 0.0;
    for (int k = 0; k < 375; ++k) {
      const double t = k * kH;
      const double a = t < t_ramp ? v / t_ramp : 0.0;
      const double vel = std::min(t, t_ramp) * v / t_ramp;
      x = t < t_ramp ? 0.5 * a * t * t : 0.5 * v * t_ramp + v * (t - t_ramp);
      Isometry3 X_WO1 = X_WO1_0;
      X_WO1.translation().x() += x;
      Vector6 V = Vector6::Zero(), A = Vector6::Zero();
      V[0] = vel;
      A[0] = a;
      if (feed_forward)
        c.SetObjectMotion(X_WO1, V, A);
      else
        c.SetObjectMotion(X_WO1, Vector6::Zero());
      IdealTick(&c);
      // The robot at the next sample against the conveyor at the next sample.
      Isometry3 X_WO1_next = X_WO1_0;
      const double tn = t + kH;
      X_WO1_next.translation().x() +=
          tn < t_ramp ? 0.5 * (v / t_ramp) * tn * tn : 0.5 * v * t_ramp + v * (tn - t_ramp);
      const Isometry3 X_O1T = X_WO1_next.inverse() * Tcp(c.q_ref());
      const double err = (X_O1T.translation() - y0.head<3>()).norm();
      max_err = std::max(max_err, err);
      *final_err = err;
    }
    return max_err;
  }
};

TEST_F(ItascConveyorTest, KnownMotionFeedForwardKeepsThePositionHeld) {
  for (ControlLevel level : {ControlLevel::kVelocity, ControlLevel::kAcceleration}) {
    double end_ff, end_no;
    const double with_ff = Run(level, true, &end_ff);
    const double without = Run(level, false, &end_no);
    // Measured with chi_k: 7.9e-5 m at the velocity level (while the conveyor speeds up: the
    // sample uses the velocity at its start), 4.9e-6 m at the end; 2.0e-5 m and 1.4e-7 m at
    // the acceleration level. Without: the velocity level lags by v / K = 10 mm, the
    // acceleration level by -L2 / L1 v = 5.1 mm (its velocity measurement misses the
    // conveyor's, (3.9), so the LQ settles where L1 e + L2 v = 0).
    const bool vel = level == ControlLevel::kVelocity;
    EXPECT_LT(with_ff, vel ? 1.5e-4 : 5e-5);
    EXPECT_LT(end_ff, vel ? 1e-5 : 1e-6);
    if (vel) {
      EXPECT_NEAR(end_no, 0.05 / 5.0, 0.1e-3);
    } else {
      const Eigen::RowVector2d L = DoubleIntegratorLqGain(kH, 1.6e5, 800.0, 1.0);
      EXPECT_NEAR(end_no, L[1] / L[0] * 0.05, 0.1e-3);
    }
    EXPECT_GT(without, 50 * with_ff);
    RecordProperty(vel ? "velocity_level_with_m" : "acceleration_level_with_m", Sci(with_ff));
    RecordProperty(vel ? "velocity_level_without_m" : "acceleration_level_without_m", Sci(without));
  }
}

// Uncertainty coordinates: the grasp estimate chi_u2 (true f2 in the modelled f2') changes by
// 5 mm along f2's y at up to 10 mm/s while every output is held. The estimated true f2 stays where
// it was, so the flange moves by -5 mm along f2''s y; feeding chi_u' back through B_u keeps
// the outputs held during the change.
class ItascUncertaintyTest : public ItascYumiTest {
 protected:
  struct Result {
    double max_err;           // largest output deviation during the change [m]
    Vector3 p_F2U_moved_F2U;  // motion of the modelled f2' in its start frame [m]
    Vector3 p_F2_moved_W;     // motion of the estimated true f2 [m]
  };
  Result Run(ControlLevel level, int block, bool feed_back) {
    ItascController c = MakeController(X_WT0_, Isometry3::Identity());
    c.SetLevel(level);
    const Vector6 y0 = c.y();
    const Isometry3 X_WF2U0 = Tcp(q0_);
    UncertaintyEstimate u;
    const int idx = block == 2 ? 7 : 0;  // chi_u2's y, or chi_u1's x
    // The estimate moves smoothly: 5 mm at up to 10 mm/s, 0.1 m/s^2 (a trapezoid).
    const ReferenceProfile change = PlanTimeOptimal(0.0, 0.0, 0.005, 0.01, 0.1);
    Result r{0.0, Vector3::Zero(), Vector3::Zero()};
    for (int k = 0; k < 750; ++k) {
      const double t = k * kH;
      u.chi_u[idx] = change.Position(t);
      u.chi_u_dot[idx] = feed_back ? change.Velocity(t) : 0.0;
      u.chi_u_ddot[idx] = feed_back ? change.Acceleration(t) : 0.0;
      c.SetUncertainty(u);
      IdealTick(&c);
      r.max_err = std::max(r.max_err, (c.y() - y0).norm());
    }
    const Isometry3 X_WF2U = Tcp(c.q_ref());
    r.p_F2U_moved_F2U = X_WF2U0.inverse() * X_WF2U.translation();
    r.p_F2_moved_W =
        (X_WF2U * FeatureTransform(u.chi_u.tail<6>())).translation() - X_WF2U0.translation();
    return r;
  }
};

TEST_F(ItascUncertaintyTest, GraspEstimateChangeMovesTheFlangeConsistently) {
  for (ControlLevel level : {ControlLevel::kVelocity, ControlLevel::kAcceleration}) {
    const Result fb = Run(level, 2, true);
    const Result no = Run(level, 2, false);
    // both end with the modelled f2' 5 mm back along its y and the true f2 in place
    for (const Result& r : {fb, no}) {
      EXPECT_LT((r.p_F2U_moved_F2U - Vector3(0.0, -0.005, 0.0)).norm(), 1e-6);
      EXPECT_LT(r.p_F2_moved_W.norm(), 1e-6);
    }
    // Feeding chi_u' (and chi_u'') back keeps the outputs held: measured 1.6e-5 m at the
    // velocity level (the sample uses the rate at its start while the rate changes) and
    // 4.1e-6 m at the acceleration level; without, the position loops see the change
    // (1.8 mm, 1.0 mm).
    EXPECT_LT(fb.max_err, level == ControlLevel::kVelocity ? 5e-5 : 1e-5);
    EXPECT_GT(no.max_err, 50 * fb.max_err);
    const std::string l = level == ControlLevel::kVelocity ? "velocity_" : "acceleration_";
    RecordProperty(l + "with_feedback_m", Sci(fb.max_err));
    RecordProperty(l + "without_feedback_m", Sci(no.max_err));
    RecordProperty(l + "true_f2_moved_m", Sci(fb.p_F2_moved_W.norm()));
  }
}

TEST_F(ItascUncertaintyTest, FixtureEstimateChangeMovesTheToolWithIt) {
  // chi_u1: the true f1 is 5 mm along the modelled f1''s x: the held TCP follows it.
  for (ControlLevel level : {ControlLevel::kVelocity, ControlLevel::kAcceleration}) {
    const Result fb = Run(level, 1, true);
    const Vector3 expected = X_WT0_.linear() * Vector3(0.005, 0.0, 0.0);  // f1' = TCP start
    const Vector3 moved_W = X_WT0_.linear() * fb.p_F2U_moved_F2U;
    EXPECT_LT((moved_W - expected).norm(), 1e-6);
    EXPECT_LT(fb.max_err, level == ControlLevel::kVelocity ? 5e-5 : 1e-5);
    RecordProperty(level == ControlLevel::kVelocity ? "velocity_m" : "acceleration_m",
                   Sci((moved_W - expected).norm()));
  }
}

TEST_F(ItascYumiTest, HandOverFromAMovingReferenceKeepsTheJointVelocity) {
  // The previous controller left the joints moving with qd0; the hand-over with qd0 starts
  // the output controllers from the output velocity it gives, so the first samples continue
  // it (within the rate limit a_max h = 4 mm/s) instead of stopping at once.
  ArmVector qd0 = ArmVector::Zero(q0_.size());
  qd0[0] = 0.05;
  qd0[3] = -0.04;
  for (ControlLevel level : {ControlLevel::kVelocity, ControlLevel::kAcceleration}) {
    ItascController c(&robot_, &chain_, Isometry3::Identity());
    KinematicChain k;
    k.X_WO1 = X_WT0_;
    k.X_EF2 = X_EF2_;
    c.SetChain(k);
    c.SetLevel(level);
    c.Reset(q0_, q0_, qd0);
    // the outputs' velocity of qd0, independently: finite differences of the TCP pose
    constexpr double kStep = 1e-6;
    const Isometry3 X_F1W = X_WT0_.inverse();
    const Isometry3 Xp = X_F1W * Tcp(q0_ + kStep * qd0), Xm = X_F1W * Tcp(q0_ - kStep * qd0);
    Vector6 yd0;
    yd0 << (Xp.translation() - Xm.translation()) / (2 * kStep),
        (RotationToEulerXyz(Xp.linear()) - RotationToEulerXyz(Xm.linear())) / (2 * kStep);
    EXPECT_LT((c.yd() - yd0).norm(), 1e-8);
    EXPECT_EQ(c.qd_ref(), qd0);
    c.Tick(q0_, qd0, Vector6::Zero(), Isometry3::Identity(), kH);
    // measured output velocity after one sample: still yd0, up to a_max h
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(c.yd_desired()[i], yd0[i], 1.0 * kH + 1e-8) << i;
    EXPECT_GT(c.yd_desired().head<3>().norm(), 0.5 * yd0.head<3>().norm());
  }
}

TEST_F(ItascYumiTest, ScalarConstraintEndsTheOrientationTargetBumplessly) {
  const Vector3 n = Vector3(0.0, 1.0, 1.0).normalized();
  Isometry3 X_WF1 = X_WT0_;
  X_WF1.linear() = X_WT0_.linear() * Eigen::AngleAxisd(-0.2, n).toRotationMatrix();
  ItascController c = MakeController(X_WF1, Isometry3::Identity());
  c.SetOrientationTarget(OrientationConstraint{});
  for (int k = 0; k < 40; ++k) IdealTick(&c);  // turning at w_max
  const Vector6 before = c.yd_desired();
  ASSERT_GT(before.tail<3>().norm(), 0.3);
  c.SetConstraint(5, Velocity(0.0));
  EXPECT_FALSE(c.orientation_target_active());
  IdealTick(&c);
  // each rotational output changes by at most its a_max h (alpha_max h = 0.008 rad/s)
  for (int i = 3; i < 6; ++i)
    EXPECT_LE(std::abs(c.yd_desired()[i] - before[i]), 2.0 * kH * (1 + 1e-9)) << i;
}
}  // namespace
}  // namespace fc
