#include "backend/control/task_controllers.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace fc {
namespace {

constexpr double kH = 0.004;  // research interface sample time [s]

// A measured number for the test report.
std::string Sci(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", x);
  return b;
}

ConstraintSpec6 Position(double y_ref, double K, double v_max, double a_max) {
  ConstraintSpec6 s;
  s.type = ConstraintType::kPosition;
  s.y_ref = y_ref;
  s.K = K;
  s.v_max = v_max;
  s.a_max = a_max;
  return s;
}

ConstraintSpec6 Velocity(double yd_ref, double v_max, double a_max) {
  ConstraintSpec6 s;
  s.type = ConstraintType::kVelocity;
  s.yd_ref = yd_ref;
  s.v_max = v_max;
  s.a_max = a_max;
  return s;
}

ConstraintSpec6 Force(double F_ref, double M, double D, double v_max, double a_max) {
  ConstraintSpec6 s;
  s.type = ConstraintType::kForce;
  s.F_ref = F_ref;
  s.M = M;
  s.D = D;
  s.v_max = v_max;
  s.a_max = a_max;
  return s;
}

TEST(PositionController, UnlimitedOutputIsGainTimesError) {
  OutputController c;
  c.Configure(Position(0.3, 5.0, 10.0, 1e6));
  for (double y : {0.3, 0.29, 0.31, 0.2, 0.5}) {
    c.Reset(0.0);  // a_max h = 4000 m/s: the rate limit is not involved
    EXPECT_NEAR(c.Update(y, 0.0, kH), 5.0 * (0.3 - y), 1e-15) << y;
  }
}

TEST(PositionController, ClosedLoopErrorDecaysGeometrically) {
  // y_{k+1} = y_k + h K (y_ref - y_k)  =>  e_k = e_0 (1 - K h)^k.
  OutputController c;
  const double K = 5.0, y_ref = 0.01;
  c.Configure(Position(y_ref, K, 1.0, 1e6));
  double y = 0.0;
  for (int k = 0; k < 500; ++k) {
    const double e_expected = y_ref * std::pow(1.0 - K * kH, k);
    ASSERT_NEAR(y_ref - y, e_expected, 1e-15) << k;
    y += kH * c.Update(y, 0.0, kH);
  }
}

TEST(PositionController, OutputIsClampedAtVmaxAndRateLimited) {
  const double v_max = 0.1, a_max = 1.0;
  for (double sign : {1.0, -1.0}) {
    OutputController c;
    c.Configure(Position(sign * 1.0, 5.0, v_max, a_max));  // K e = 5 m/s >> v_max
    for (int k = 1; k <= 50; ++k) {
      // Ramp at a_max from zero, then the velocity limit.
      const double expected = sign * std::min(k * a_max * kH, v_max);
      ASSERT_NEAR(c.Update(0.0, 0.0, kH), expected, 1e-12) << "sign " << sign << " k " << k;
    }
  }
}

TEST(VelocityController, ReachesReferenceWithRateLimit) {
  const double a_max = 1.0;
  OutputController c;
  c.Configure(Velocity(0.05, 0.1, a_max));
  int k_reached = -1;
  for (int k = 1; k <= 40; ++k) {
    const double out = c.Update(123.0, 45.0, kH);  // measurements are ignored
    ASSERT_NEAR(out, std::min(k * a_max * kH, 0.05), 1e-12) << k;
    if (k_reached < 0 && out == 0.05) k_reached = k;
  }
  EXPECT_EQ(k_reached, static_cast<int>(std::ceil(0.05 / (a_max * kH) - 1e-9)));
}

TEST(VelocityController, ReferenceBeyondVmaxIsClamped) {
  OutputController c;
  c.Configure(Velocity(-0.5, 0.1, 1e6));
  EXPECT_DOUBLE_EQ(c.Update(0.0, 0.0, kH), -0.1);
}

TEST(ImpedanceController, ConstantForceErrorGivesFirstOrderLag) {
  // M yd' + D yd = F - F_ref with constant F: yd(t) = (F - F_ref)/D (1 - exp(-t D/M)).
  const double M = 10.0, D = 200.0, F_ref = 3.0, F = 9.0;
  OutputController c;
  c.Configure(Force(F_ref, M, D, 1.0, 1e6));
  const double yd_inf = (F - F_ref) / D;
  for (int k = 1; k <= 500; ++k) {  // 40 time constants
    const double t = k * kH;
    ASSERT_NEAR(c.Update(0.0, F, kH), yd_inf * (1.0 - std::exp(-t * D / M)), 1e-14) << k;
  }
  EXPECT_NEAR(c.output(), yd_inf, 1e-12);
}

TEST(ImpedanceController, ExactForAnySampleTime) {
  // The exact discretisation samples the continuous solution even for h >> M/D, where an
  // explicit Euler step (|1 - h D/M| > 1) would diverge.
  const double M = 1.0, D = 200.0, F_ref = -2.0, F = 4.0, h = 0.05;
  OutputController c;
  c.Configure(Force(F_ref, M, D, 1.0, 1e6));
  c.Reset(-0.01);
  const double yd_inf = (F - F_ref) / D;
  for (int k = 1; k <= 20; ++k) {
    const double t = k * h;
    const double expected = yd_inf + (-0.01 - yd_inf) * std::exp(-t * D / M);
    ASSERT_NEAR(c.Update(0.0, F, h), expected, 1e-15) << k;
  }
}

TEST(ImpedanceController, IsRateAndVelocityLimited) {
  const double a_max = 1.0, v_max = 0.1;
  OutputController c;
  c.Configure(Force(0.0, 10.0, 200.0, v_max, a_max));
  // (F - F_ref)/D = 0.5 m/s: first unlimited step would be 0.5 (1 - e^-0.08) = 0.038 m/s.
  for (int k = 1; k <= 60; ++k) {
    ASSERT_NEAR(c.Update(0.0, 100.0, kH), std::min(k * a_max * kH, v_max), 1e-12) << k;
  }
}

TEST(ImpedanceController, ZeroForceErrorHoldsStill) {
  OutputController c;
  c.Configure(Force(5.0, 10.0, 200.0, 0.1, 1.0));
  for (int k = 0; k < 10; ++k) EXPECT_EQ(c.Update(0.7, 5.0, kH), 0.0);
}

// Runs `from` until its output settles, switches to `to`, and checks the first sample after
// the switch differs from the previous output by at most a_max h (in the new spec) and moves
// towards the new controller's target.
void ExpectBumpless(const ConstraintSpec6& from, const ConstraintSpec6& to, double y, double F,
                    double target_after) {
  OutputController c;
  c.Configure(from);
  for (int k = 0; k < 200; ++k) c.Update(y, F, kH);
  const double before = c.output();
  ASSERT_GT(std::abs(before - target_after), to.a_max * kH) << "switch would not be a bump";
  c.Configure(to);
  EXPECT_EQ(c.output(), before) << "Configure alone must not change the output";
  const double after = c.Update(y, F, kH);
  EXPECT_LE(std::abs(after - before), to.a_max * kH * (1 + 1e-12));
  EXPECT_NEAR(after - before, std::copysign(to.a_max * kH, target_after - before), 1e-12);
}

TEST(Switching, VelocityToPositionIsBumpless) {
  // After the switch the position controller asks for K (y_ref - y) = -0.1 (clamped).
  ExpectBumpless(Velocity(0.05, 0.1, 1.0), Position(-1.0, 5.0, 0.1, 1.0), 0.0, 0.0, -0.1);
}

TEST(Switching, ForceToVelocityIsBumpless) {
  // Force error 6 N -> 0.03 m/s, then a velocity reference of -0.02 m/s.
  ExpectBumpless(Force(3.0, 10.0, 200.0, 0.1, 1.0), Velocity(-0.02, 0.1, 1.0), 0.0, 9.0, -0.02);
}

TEST(Switching, PositionToForceIsBumpless) {
  // A position controller held at its v_max = 0.08 by a large error, then a force
  // controller whose steady output is (0 - 10)/200 = -0.05.
  ExpectBumpless(Position(1.0, 5.0, 0.08, 1.0), Force(10.0, 10.0, 200.0, 0.1, 1.0), 0.0, 0.0,
                 -0.05);
}

}  // namespace
}  // namespace fc

// ---------------------------------------------------------------------------------------
// Acceleration level

namespace fc {
namespace {

// The Riccati recursion P <- Phi^T P Phi - Phi^T P G (r + G^T P G)^-1 G^T P Phi + Q iterated
// to its fixed point: an independent computation of the stationary LQ gain (3.25)-(3.26).
Eigen::RowVector2d RiccatiIterationGain(double h, double q_pos, double q_vel, double r) {
  Eigen::Matrix2d Phi;
  Phi << 1.0, h, 0.0, 1.0;
  const Eigen::Vector2d G(0.5 * h * h, h);
  const Eigen::Matrix2d Q = Eigen::Vector2d(q_pos, q_vel).asDiagonal();
  Eigen::Matrix2d P = Q;
  for (int k = 0; k < 2000000; ++k) {
    const double s = r + G.dot(P * G);
    const Eigen::Matrix2d P_next =
        Phi.transpose() * P * Phi - Phi.transpose() * P * G * G.transpose() * P * Phi / s + Q;
    const double change = (P_next - P).norm();
    P = P_next;
    if (change <= 1e-14 * P.norm()) break;
  }
  return -(G.transpose() * P * Phi) / (r + G.dot(P * G));
}

TEST(LqGain, MatchesRiccatiIteration) {
  for (double h : {0.0004, 0.004, 0.02}) {
    for (const Eigen::Vector3d& w :
         {Eigen::Vector3d(1.6e5, 800.0, 1.0), Eigen::Vector3d(1e4, 0.0, 1.0),
          Eigen::Vector3d(1.0, 1.0, 1e-3)}) {
      const Eigen::RowVector2d L = DoubleIntegratorLqGain(h, w[0], w[1], w[2]);
      const Eigen::RowVector2d L_it = RiccatiIterationGain(h, w[0], w[1], w[2]);
      EXPECT_LT((L - L_it).norm(), 1e-9 * L_it.norm()) << "h " << h << " L " << L << " vs " << L_it;
      // The closed loop Phi + Gamma L is stable.
      Eigen::Matrix2d Phi;
      Phi << 1.0, h, 0.0, 1.0;
      const Eigen::Vector2d Gamma(0.5 * h * h, h);
      const Eigen::Matrix2d Acl = Phi + Gamma * L;
      EXPECT_LT(Acl.eigenvalues().cwiseAbs().maxCoeff(), 1.0);
    }
  }
}

TEST(LqGain, ApproachesContinuousTimeGainForShortSamples) {
  // Continuous LQ for x'' = u: L = -(sqrt(q1/r), sqrt(q2/r + 2 sqrt(q1/r))) = -(400, 40)
  // for the default weights.
  const ConstraintSpec6 d;
  const Eigen::RowVector2d L = DoubleIntegratorLqGain(1e-5, d.lq_q_pos, d.lq_q_vel, d.lq_r);
  EXPECT_NEAR(L[0], -400.0, 0.5);
  EXPECT_NEAR(L[1], -40.0, 0.05);
}

// The double integrator sampled with zero-order hold (3.25), the process model of the LQ.
struct DoubleIntegrator {
  double x = 0.0, v = 0.0;
  void Step(double u, double h) {
    x += v * h + 0.5 * u * h * h;
    v += u * h;
  }
};

// Closed form of the rest-to-rest profile of App. A with peak speed v1 = min(v_max,
// sqrt(d a)): accelerate, cruise, brake.
struct RestToRest {
  double p0, d, a, v1, t1, t2, t3;
  RestToRest(double p0_, double p_r, double v_max, double a_max) : p0(p0_), d(p_r - p0_) {
    const double s = d > 0 ? 1.0 : -1.0;
    a = s * a_max;
    v1 = s * std::min(v_max, std::sqrt(std::abs(d) * a_max));
    t1 = v1 / a;
    t2 = d / v1;  // cruise ends where braking over v1 / a covers the rest
    t3 = t2 + t1;
  }
  double P(double t) const {
    if (t <= t1) return p0 + 0.5 * a * t * t;
    if (t <= t2) return p0 + 0.5 * a * t1 * t1 + v1 * (t - t1);
    if (t <= t3) return p0 + d - 0.5 * a * (t3 - t) * (t3 - t);
    return p0 + d;
  }
};

TEST(PositionControllerAcceleration, TracksTheTimeOptimalProfileAndSettles) {
  // Case 2 (v_max reached) and case 1, both directions, on the model the LQ was designed for.
  for (double d : {0.05, 0.004, -0.05}) {
    ConstraintSpec6 s = Position(0.2 + d, 5.0, 0.1, 1.0);
    OutputController c;
    c.Configure(s);
    DoubleIntegrator p{0.2, 0.0};
    const RestToRest ref(0.2, 0.2 + d, s.v_max, s.ffw_fraction * s.a_max);
    double max_err = 0.0, overshoot = 0.0, v_peak = 0.0;
    for (int k = 0; k < 500; ++k) {
      max_err = std::max(max_err, std::abs(p.x - ref.P(k * kH)));
      overshoot = std::max(overshoot, (p.x - (0.2 + d)) * (d > 0 ? 1 : -1));
      const double u = c.UpdateAcceleration(p.x, p.v, 0.0, kH);
      ASSERT_LE(std::abs(u), s.a_max) << k;
      p.Step(u, kH);
      // the feedback may add to the profile's v_max what it corrects
      v_peak = std::max(v_peak, std::abs(p.v));
    }
    EXPECT_LT(v_peak, s.v_max + 2e-5) << d;
    // The feed-forward passes through the reference's velocity samples; the position differs
    // where a switch falls inside a sample, by about a h^2 / 8 per switch, and the LQ removes
    // it (measured: 1.2e-6 m for the 50 mm moves, 2.8e-6 m for the 4 mm one; overshoot 1.2e-6
    // and 2.5e-7 m; peak speed v_max + 8.8e-6 m/s).
    EXPECT_LT(max_err, 5e-6) << d;
    EXPECT_LT(overshoot, 2.5e-6) << d;
    EXPECT_NEAR(p.x, 0.2 + d, 1e-9) << d;
    EXPECT_NEAR(p.v, 0.0, 1e-9) << d;
    RecordProperty("max_tracking_error_m_" + std::to_string(d), Sci(max_err));
  }
}

TEST(PositionControllerAcceleration, StartsOnItsReference) {
  // Planned from the measured state: the first sample has no feedback part, the acceleration
  // is the profile's (+ffw_fraction a_max from rest towards the target).
  OutputController c;
  c.Configure(Position(1.0, 5.0, 0.1, 1.0));
  EXPECT_NEAR(c.UpdateAcceleration(0.3, 0.0, 0.0, kH), 0.8, 1e-12);
  EXPECT_EQ(c.profile().case_id, 2);
  EXPECT_EQ(c.profile().p0, 0.3);
}

TEST(PositionControllerAcceleration, TooFastStartBrakesFirst) {
  // Output moving at 3 v_max towards a far target when the position constraint starts: the
  // profile brakes to v_max (A.2)-(A.4), the acceleration is at most a_max meanwhile.
  OutputController c;
  const ConstraintSpec6 s = Position(1.0, 5.0, 0.1, 1.0);
  c.Configure(s);
  DoubleIntegrator p{0.0, 0.3};
  const double a = s.ffw_fraction * s.a_max;
  const double t0 = (0.3 - 0.1) / a;  // (A.4)
  for (int k = 0; k * kH < t0 - kH; ++k) {
    const double u = c.UpdateAcceleration(p.x, p.v, 0.0, kH);
    ASSERT_NEAR(u, -a, 1e-9) << k;
    ASSERT_NEAR(p.v, 0.3 - a * k * kH, 1e-9) << k;
    p.Step(u, kH);
  }
  for (int k = 0; k < 3000; ++k) p.Step(c.UpdateAcceleration(p.x, p.v, 0.0, kH), kH);
  EXPECT_NEAR(p.x, 1.0, 1e-9);
}

TEST(PositionControllerAcceleration, NewReferenceReplansFromTheMeasuredState) {
  OutputController c;
  ConstraintSpec6 s = Position(0.1, 5.0, 0.1, 1.0);
  c.Configure(s);
  DoubleIntegrator p{0.0, 0.0};
  for (int k = 0; k < 100; ++k) p.Step(c.UpdateAcceleration(p.x, p.v, 0.0, kH), kH);
  ASSERT_NEAR(p.v, 0.1, 1e-6);  // cruising
  const double t_before = c.profile_time();
  c.Configure(s);  // same reference: the profile continues
  c.UpdateAcceleration(p.x, p.v, 0.0, kH);
  EXPECT_EQ(c.profile_time(), t_before + kH);
  s.y_ref = -0.1;  // reverse
  c.Configure(s);
  const double u = c.UpdateAcceleration(p.x, p.v, 0.0, kH);
  EXPECT_EQ(c.profile().p0, p.x);
  EXPECT_EQ(c.profile().v0, p.v);
  EXPECT_NEAR(u, -0.8, 1e-12);  // brake at once, no feedback part
}

TEST(VelocityControllerAcceleration, IsProportionalAndSaturated) {
  OutputController c;
  ConstraintSpec6 s = Velocity(0.05, 0.1, 1.0);
  s.K_v = 40.0;
  c.Configure(s);
  // (3.29): K_v (yd_ref - yd) = 40 * 0.01 = 0.4 m/s^2
  EXPECT_DOUBLE_EQ(c.UpdateAcceleration(0.0, 0.04, 0.0, kH), 40.0 * (0.05 - 0.04));
  EXPECT_DOUBLE_EQ(c.UpdateAcceleration(0.0, 0.0, 0.0, kH), 1.0);  // 2 m/s^2 saturated
  EXPECT_DOUBLE_EQ(c.UpdateAcceleration(0.0, 0.2, 0.0, kH), -1.0);
  // The reference is clamped at v_max first: from 0.09 m/s the gain would ask for
  // 40 * (0.1 - 0.09) = 0.4 m/s^2 whatever yd_ref above v_max.
  s.yd_ref = 1.0;
  c.Configure(s);
  EXPECT_NEAR(c.UpdateAcceleration(0.0, 0.09, 0.0, kH), 0.4, 1e-12);
}

TEST(ImpedanceControllerAcceleration, IntegratesToTheExactFirstOrderLag) {
  const double M = 10.0, D = 200.0, F_ref = 3.0, F = 9.0;
  OutputController c;
  c.Configure(Force(F_ref, M, D, 1.0, 1e6));
  c.UpdateAcceleration(0.0, 0.0, F_ref, kH);  // starts from the measured velocity 0
  const double yd_inf = (F - F_ref) / D;
  double v = 0.0;
  for (int k = 1; k <= 500; ++k) {
    v += kH * c.UpdateAcceleration(0.0, 123.0, F, kH);  // the measured velocity is not used
    ASSERT_NEAR(v, yd_inf * (1.0 - std::exp(-k * kH * D / M)), 1e-14) << k;
    ASSERT_NEAR(c.output(), v, 1e-15);
  }
}

TEST(ImpedanceControllerAcceleration, VelocityLimitedThroughTheAcceleration) {
  // (F - F_ref) / D = 0.5 m/s but v_max = 0.03: the acceleration is cut at the sample where
  // the velocity would pass v_max, so the velocity lands on v_max and stays there.
  const double v_max = 0.03, a_max = 10.0;
  OutputController c;
  c.Configure(Force(0.0, 10.0, 200.0, v_max, a_max));
  double v = 0.0;
  int k_limit = -1;
  for (int k = 0; k < 100; ++k) {
    const double a = c.UpdateAcceleration(0.0, v, 100.0, kH);
    ASSERT_LE(std::abs(a), a_max);
    const double v_next = v + a * kH;
    ASSERT_LE(v_next, v_max * (1 + 1e-12)) << k;
    if (k_limit < 0 && v_next >= v_max * (1 - 1e-12)) k_limit = k;
    v = v_next;
  }
  EXPECT_NEAR(v, v_max, 1e-12);
  // The unlimited lag 0.5 (1 - e^-20t) passes 0.03 m/s at t = 3.1 ms, in the first sample
  // (whose unlimited step would reach 0.5 (1 - e^-0.08) = 0.038 m/s).
  EXPECT_EQ(k_limit, 0);
}

// At the acceleration level, switching keeps the output velocity continuous: the controller
// that takes over starts from the measured output velocity, and its first acceleration is
// within a_max.
TEST(SwitchingAcceleration, OutputVelocityStaysContinuous) {
  struct Case {
    ConstraintSpec6 from, to;
    double F;
  };
  const std::vector<Case> cases = {
      {Velocity(0.05, 0.1, 1.0), Position(-1.0, 5.0, 0.1, 1.0), 0.0},
      {Force(3.0, 10.0, 200.0, 0.1, 1.0), Velocity(-0.02, 0.1, 1.0), 9.0},
      {Position(1.0, 5.0, 0.08, 1.0), Force(10.0, 10.0, 200.0, 0.1, 1.0), 0.0},
  };
  for (const Case& cs : cases) {
    OutputController c;
    c.Configure(cs.from);
    DoubleIntegrator p{0.0, 0.0};
    for (int k = 0; k < 200; ++k) p.Step(c.UpdateAcceleration(p.x, p.v, cs.F, kH), kH);
    ASSERT_GT(std::abs(p.v), 0.01);
    const double v_before = p.v;
    c.Configure(cs.to);
    const double a = c.UpdateAcceleration(p.x, p.v, cs.F, kH);
    EXPECT_LE(std::abs(a), cs.to.a_max);
    EXPECT_NEAR(c.output(), v_before + a * kH, 1e-15);  // continues from the measured velocity
  }
}

}  // namespace
}  // namespace fc
