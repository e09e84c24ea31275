#include "backend/estimation/grasp_offset_kalman.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

namespace fc {
namespace {

constexpr double kH = 0.004;  // research interface sample time [s]

Eigen::Matrix3d RandomSpd3(std::mt19937* rng, double scale) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Matrix3d A;
  for (int i = 0; i < 9; ++i) A(i) = n(*rng);
  return scale * (A * A.transpose() + 0.5 * Eigen::Matrix3d::Identity());
}

TEST(GraspOffsetKalman, MeasurementModelIsTheCrossProduct41) {
  for (double psi_dot : {0.0, 0.3, -0.45, 2.0}) {
    for (const Eigen::Vector2d& s : {Eigen::Vector2d(0.02, -0.035), Eigen::Vector2d(-0.1, 0.07)}) {
      const double x_dist = 0.123;  // drops out
      const Vector3 v = Vector3(psi_dot, 0, 0).cross(Vector3(x_dist, s.x(), s.y()));
      EXPECT_NEAR((GraspOffsetKalman::O2Velocity(psi_dot, s) - v).norm(), 0.0, 1e-17);
      EXPECT_NEAR((GraspOffsetKalman::MeasurementMatrix(psi_dot) * s - v).norm(), 0.0, 1e-17);
    }
  }
}

TEST(GraspOffsetKalman, GraspOffsetInTheToolTransform) {
  const Isometry3 X_O2F2 = XyzRpy(Vector3(0.01, -0.02, 0.11), Vector3(0.3, -0.2, 1.1));
  // Independent: the position of o2 seen from f2, in f2 coordinates.
  const Vector3 p_F2O2_F2 = X_O2F2.rotation().transpose() * (-X_O2F2.translation());
  const Eigen::Vector2d s = GraspOffsetOf(X_O2F2);
  EXPECT_NEAR(s.x(), p_F2O2_F2.y(), 1e-15);
  EXPECT_NEAR(s.y(), p_F2O2_F2.z(), 1e-15);

  const Eigen::Vector2d s_new(0.004, -0.027);
  const Isometry3 X_new = WithGraspOffset(X_O2F2, s_new);
  EXPECT_NEAR((X_new.rotation() - X_O2F2.rotation()).norm(), 0.0, 1e-15);
  const Vector3 p_new = X_new.inverse().translation();
  EXPECT_NEAR(p_new.x(), p_F2O2_F2.x(), 1e-15);  // x-distance kept
  EXPECT_NEAR(p_new.y(), s_new.x(), 1e-15);
  EXPECT_NEAR(p_new.z(), s_new.y(), 1e-15);
}

// (a) With Q = 0 the state is constant and the Kalman filter is recursive least squares:
// s_hat(k|k) minimises |s - s0|^2_{P0^-1} + sum_j |m(j) - C(j) s|^2_{R^-1} and P(k|k) is the
// inverse of that problem's normal matrix. Checked against the stacked, whitened batch
// problem solved by QR, with full (non-diagonal) P0 and R and a rate that changes sign.
TEST(GraspOffsetKalman, WithoutProcessNoiseEqualsBatchRegularisedLeastSquares) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  GraspOffsetKalmanParams p;
  p.s0 = Eigen::Vector2d(0.01, -0.02);
  p.P0 << 4e-4, 1e-4, 1e-4, 9e-4;
  p.Q.setZero();
  p.R = RandomSpd3(&rng, 2e-6);
  GraspOffsetKalman kf(p);

  const Eigen::Vector2d s_true(0.035, 0.012);
  const Eigen::Matrix3d L_R = p.R.llt().matrixL();
  const int n = 600;
  std::vector<double> psi(n);
  std::vector<Vector3> m(n);
  for (int k = 0; k < n; ++k) {
    psi[k] = 0.3 * std::sin(2.0 * M_PI * 0.7 * k * kH) + 0.05;
    const Vector3 e(noise(rng), noise(rng), noise(rng));
    m[k] = GraspOffsetKalman::MeasurementMatrix(psi[k]) * s_true + L_R * e;
  }

  const Eigen::Matrix2d W0 = p.P0.llt().matrixL().solve(Eigen::Matrix2d::Identity());  // L0^-1
  const Eigen::Matrix3d WR = L_R.triangularView<Eigen::Lower>().solve(Eigen::Matrix3d::Identity());
  const std::vector<int> checkpoints = {1, 2, 3, 10, 57, 200, 600};
  int next = 0;
  for (int k = 1; k <= n; ++k) {
    kf.Predict();
    kf.Update(psi[k - 1], m[k - 1]);
    if (k != checkpoints[next]) continue;
    ++next;
    Eigen::MatrixXd A(2 + 3 * k, 2);
    Eigen::VectorXd b(2 + 3 * k);
    A.topRows<2>() = W0;
    b.head<2>() = W0 * p.s0;
    for (int j = 0; j < k; ++j) {
      A.block<3, 2>(2 + 3 * j, 0) = WR * GraspOffsetKalman::MeasurementMatrix(psi[j]);
      b.segment<3>(2 + 3 * j) = WR * m[j];
    }
    const Eigen::Vector2d s_batch = A.colPivHouseholderQr().solve(b);
    const Eigen::Matrix2d P_batch = (A.transpose() * A).inverse();
    // Measured: 1e-17 m and 2e-15 relative.
    EXPECT_NEAR((kf.estimate() - s_batch).norm(), 0.0, 1e-15) << "k " << k;
    EXPECT_NEAR((kf.covariance() - P_batch).norm() / P_batch.norm(), 0.0, 1e-12) << "k " << k;
  }
  EXPECT_EQ(next, static_cast<int>(checkpoints.size()));
  // The data determine s: the final estimate is near the truth (std ~ 0.1 mm here).
  EXPECT_LT((kf.estimate() - s_true).norm(), 1e-3);
}

// One simulated rotation in psi with force control keeping the contact (thesis 4.4):
// psi_dot ramps up at 2 rad/s^2 to a constant rate; the measured o2 velocity (white noise
// 1 mm/s, the default R) and rate (5 mrad/s) feed the filter with its default tuning.
// Ideal: the o2 velocity is exactly (4.1). With lag: the robot rotates about the f2' of the
// control estimate and the force controller adds the missing velocity
// psi_dot x (s - s_control) with the first-order lag of an impedance controller
// (M / D = 50 ms, the ConstraintSpec6 defaults), an unmodelled transient at the start and
// when the control estimate switches.
struct RotationRun {
  double error_below_1mm_time = NAN;   // from then on until the end both |errors| < 1 mm [s]
  double convergence_time = NAN;       // the detector's flag [s]
  double control_error_at_flag = NAN;  // max |s_control - s| when the flag was set [m]
  double sigma_at_flag = NAN;          // largest standard deviation sqrt(P_ii) then [m]
  double error_over_sigma_at_flag = NAN;  // max |s_control - s|_i / sqrt(P_ii) then [-]
  double final_error = NAN;            // [m]
};

RotationRun SimulateRotation(const Eigen::Vector2d& s_true, const Eigen::Vector2d& s0,
                             double psi_dot_max, bool lag, double T, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> v_noise(0.0, 1e-3);  // [m/s]
  std::normal_distribution<double> w_noise(0.0, 5e-3);  // [rad/s]
  GraspOffsetKalmanParams p;
  p.s0 = s0;
  GraspOffsetKalman kf(p);
  const double a_psi = 2.0, tau_fc = 0.05;
  double psi_dot = 0.0;
  Vector3 v_fc = Vector3::Zero();
  RotationRun r;
  double last_bad = 0.0;
  const int n = static_cast<int>(std::lround(T / kH));
  for (int k = 1; k <= n; ++k) {
    psi_dot = std::min(psi_dot_max, psi_dot + a_psi * kH);
    const Vector3 v_needed = GraspOffsetKalman::O2Velocity(psi_dot, s_true - kf.control_estimate());
    v_fc = lag ? Vector3(v_fc + (1.0 - std::exp(-kH / tau_fc)) * (v_needed - v_fc)) : v_needed;
    const Vector3 v_WO2_F2 = GraspOffsetKalman::O2Velocity(psi_dot, kf.control_estimate()) + v_fc +
                             Vector3(v_noise(rng), v_noise(rng), v_noise(rng));
    kf.Predict();
    kf.Update(psi_dot + w_noise(rng), v_WO2_F2);
    if ((kf.estimate() - s_true).cwiseAbs().maxCoeff() >= 1e-3) last_bad = k * kH;
    if (kf.converged() && std::isnan(r.control_error_at_flag)) {
      r.convergence_time = kf.convergence_time();
      const Eigen::Vector2d e = kf.control_estimate() - s_true;
      const Eigen::Vector2d sigma = kf.covariance().diagonal().cwiseSqrt();
      r.control_error_at_flag = e.cwiseAbs().maxCoeff();
      r.sigma_at_flag = sigma.maxCoeff();
      r.error_over_sigma_at_flag = e.cwiseAbs().cwiseQuotient(sigma).maxCoeff();
    }
  }
  r.error_below_1mm_time = last_bad;
  r.final_error = (kf.estimate() - s_true).cwiseAbs().maxCoeff();
  return r;
}

// (b) thesis 4.4: "estimation errors of up to 30 mm converge in less than 2 s". Three
// initial guesses as in Fig. 4.4 (+-30 mm in both), three realistic rates, five noise seeds
// each; the worst case over them is reported and checked. Runs last 3 s.
TEST(GraspOffsetKalman, ThirtyMillimetreErrorConvergesWithinOneMillimetreInUnderTwoSeconds) {
  const Eigen::Vector2d s_true(0.015, -0.04);
  const std::vector<Eigen::Vector2d> errors = {{0.03, 0.03}, {-0.03, -0.03}, {0.03, -0.03}};
  for (bool lag : {false, true}) {
    for (double psi_dot : {0.2, 0.3, 0.5}) {
      RotationRun worst;
      worst.error_below_1mm_time = worst.convergence_time = 0.0;
      worst.control_error_at_flag = worst.final_error = 0.0;
      worst.sigma_at_flag = worst.error_over_sigma_at_flag = 0.0;
      unsigned seed = 100;
      for (const Eigen::Vector2d& e0 : errors) {
        for (int i = 0; i < 5; ++i) {
          const RotationRun r = SimulateRotation(s_true, s_true + e0, psi_dot, lag, 3.0, ++seed);
          ASSERT_FALSE(std::isnan(r.convergence_time)) << psi_dot << " lag " << lag;
          worst.error_below_1mm_time = std::max(worst.error_below_1mm_time, r.error_below_1mm_time);
          worst.convergence_time = std::max(worst.convergence_time, r.convergence_time);
          worst.control_error_at_flag =
              std::max(worst.control_error_at_flag, r.control_error_at_flag);
          worst.final_error = std::max(worst.final_error, r.final_error);
          worst.sigma_at_flag = std::max(worst.sigma_at_flag, r.sigma_at_flag);
          worst.error_over_sigma_at_flag =
              std::max(worst.error_over_sigma_at_flag, r.error_over_sigma_at_flag);
        }
      }
      std::printf("%s, psi_dot %.1f rad/s, worst of 15: |error| < 1 mm after %.3f s, flagged "
                  "converged at %.3f s (std %.2f mm) with control error %.2f mm (%.1f std), "
                  "error at 3 s %.2f mm\n",
                  lag ? "force-controller lag" : "ideal (4.1)", psi_dot,
                  worst.error_below_1mm_time, worst.convergence_time, 1e3 * worst.sigma_at_flag,
                  1e3 * worst.control_error_at_flag, worst.error_over_sigma_at_flag,
                  1e3 * worst.final_error);
      EXPECT_LT(worst.error_below_1mm_time, 2.0) << psi_dot << " lag " << lag;
      EXPECT_LT(worst.convergence_time, 2.0) << psi_dot << " lag " << lag;
      EXPECT_LT(worst.final_error, 1e-3) << psi_dot << " lag " << lag;
      // At the flag the filter is sure to a third of a millimetre; with the ideal model its
      // error is consistent with that. The covariance cannot see the unmodelled transient
      // (thesis 4.4: "temporary estimation errors"), so with the lag the control estimate
      // can still be off by a few standard deviations when it is switched in.
      EXPECT_LT(worst.sigma_at_flag, 0.4e-3) << psi_dot << " lag " << lag;
      if (!lag) {
        EXPECT_LT(worst.error_over_sigma_at_flag, 4.0) << psi_dot;
      }
    }
  }
}

// (c) Without rotation C = 0: no information. The estimate stays at the prior, the
// covariance does not shrink (it grows by Q each sample) and the filter never converges.
TEST(GraspOffsetKalman, NoRotationGivesNoInformation) {
  std::mt19937 rng(3);
  std::normal_distribution<double> v_noise(0.0, 2e-3);
  for (double q : {0.0, 4e-10}) {
    GraspOffsetKalmanParams p;
    p.s0 = Eigen::Vector2d(0.02, -0.01);
    p.Q = q * Eigen::Matrix2d::Identity();
    p.rate_threshold = 1.0;  // any rate counts as quiet: only the trace guard stops it
    GraspOffsetKalman kf(p);
    const int n = 1250;  // 5 s
    for (int k = 0; k < n; ++k) {
      kf.Predict();
      kf.Update(0.0, Vector3(v_noise(rng), v_noise(rng), v_noise(rng)));
    }
    EXPECT_EQ(kf.estimate(), p.s0) << q;
    EXPECT_NEAR((kf.covariance() - (p.P0 + n * p.Q)).norm(), 0.0, 1e-15) << q;
    EXPECT_GE(kf.covariance().trace(), p.P0.trace()) << q;
    EXPECT_FALSE(kf.converged()) << q;
    EXPECT_EQ(kf.control_estimate(), p.s0) << q;
    EXPECT_TRUE(std::isnan(kf.convergence_time())) << q;
  }
}

// (d) The detector against its definition, evaluated on the closed-form covariance: with
// Q = 0, diagonal P0 and R and a constant rate w, y_u is seen through the z-row and z_u
// through the y-row, so P_yy(k) = 1 / (1/p0 + k w^2 / r_z), P_zz(k) = 1 / (1/p0 + k w^2 / r_y).
TEST(GraspOffsetKalman, ConvergenceFlagAndControlEstimateSwitch) {
  GraspOffsetKalmanParams p;
  p.s0 = Eigen::Vector2d(0.0, 0.0);
  p.P0 = 2.5e-3 * Eigen::Matrix2d::Identity();
  p.Q.setZero();
  p.R = Eigen::Vector3d(1e-6, 9e-6, 2.5e-5).asDiagonal();  // the x-row's variance is irrelevant
  p.rate_threshold = 1e-6;
  p.hold_time = 0.1;
  p.max_trace_ratio = 0.01;
  const double w = 0.3;
  const Eigen::Vector2d s_true(0.03, 0.03);

  auto trace = [&](int k) {
    return 1.0 / (1.0 / 2.5e-3 + k * w * w / 2.5e-5) + 1.0 / (1.0 / 2.5e-3 + k * w * w / 9e-6);
  };
  const int hold = 25;  // 0.1 s / 4 ms
  int run = 0, k_expected = -1;
  for (int k = 1; k < 100000 && k_expected < 0; ++k) {
    const double rate = std::abs(trace(k) - trace(k - 1)) / kH;
    const bool quiet = rate <= p.rate_threshold && trace(k) <= 0.01 * trace(0);
    run = quiet ? run + 1 : 0;
    if (run >= hold) k_expected = k;
  }
  ASSERT_GT(k_expected, hold);
  std::printf("closed form: converged at sample %d (%.3f s)\n", k_expected, k_expected * kH);

  GraspOffsetKalman kf(p);
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int k = 1; k <= k_expected + 100; ++k) {
    const Vector3 m = GraspOffsetKalman::O2Velocity(w, s_true) +
                      Vector3(1e-3 * n(rng), 3e-3 * n(rng), 5e-3 * n(rng));
    kf.Predict();
    kf.Update(w, m);
    ASSERT_NEAR(kf.covariance().trace(), trace(k), 1e-12 * trace(k)) << k;
    if (k < k_expected) {
      ASSERT_FALSE(kf.converged()) << k;
      ASSERT_EQ(kf.control_estimate(), p.s0) << k;
    } else {
      ASSERT_TRUE(kf.converged()) << k;
      ASSERT_EQ(kf.control_estimate(), kf.estimate()) << k;
      ASSERT_NEAR(kf.convergence_time(), k_expected * kH, 1e-12);
    }
  }
  EXPECT_NEAR(kf.time(), (k_expected + 100) * kH, 1e-9);
  const Eigen::Vector2d e = kf.control_estimate() - s_true;
  EXPECT_LT(std::abs(e.x()), 4.0 * std::sqrt(kf.covariance()(0, 0)));
  EXPECT_LT(std::abs(e.y()), 4.0 * std::sqrt(kf.covariance()(1, 1)));

  // A new execution starts over from the converged estimate.
  const Eigen::Vector2d s_learned = kf.estimate();
  kf.Reset(s_learned, 1e-6 * Eigen::Matrix2d::Identity());
  EXPECT_FALSE(kf.converged());
  EXPECT_EQ(kf.control_estimate(), s_learned);
  EXPECT_EQ(kf.time(), 0.0);
}

TEST(GraspOffsetKalman, ConvergenceLatchesWhenTheRotationStops) {
  GraspOffsetKalmanParams p;
  p.Q = 1e-9 * Eigen::Matrix2d::Identity();  // tr Q / h = 5e-7 m^2/s > rate_threshold
  p.rate_threshold = 1e-7;
  GraspOffsetKalman kf(p);
  const Eigen::Vector2d s_true(0.02, 0.01);
  for (int k = 0; k < 2500 && !kf.converged(); ++k) {
    kf.Predict();
    kf.Update(0.3, GraspOffsetKalman::O2Velocity(0.3, s_true));
  }
  ASSERT_TRUE(kf.converged());
  const Eigen::Vector2d s_at_stop = kf.estimate();
  for (int k = 0; k < 50; ++k) {
    kf.Predict();
    kf.Update(0.0, Vector3::Zero());
  }
  EXPECT_GT(kf.trace_rate(), p.rate_threshold);  // the condition no longer holds ...
  EXPECT_TRUE(kf.converged());                    // ... the flag stays
  EXPECT_EQ(kf.control_estimate(), s_at_stop);
  kf.Reset();
  EXPECT_FALSE(kf.converged());
  EXPECT_EQ(kf.control_estimate(), p.s0);
  EXPECT_EQ(kf.covariance(), p.P0);
}

}  // namespace
}  // namespace fc
