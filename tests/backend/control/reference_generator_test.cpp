#include "backend/control/reference_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "station/errors.h"

namespace fc {
namespace {

struct Start {
  double p0, v0, p_r;
};

// Times at which the acceleration may switch, in order.
std::array<double, 5> Knots(const ReferenceProfile& r) { return {0.0, r.t0, r.t1, r.t2, r.t3}; }

void ExpectOrderedFinite(const ReferenceProfile& r) {
  for (double t : Knots(r)) ASSERT_TRUE(std::isfinite(t));
  EXPECT_GE(r.t0, 0.0);
  EXPECT_LE(r.t0, r.t1);
  EXPECT_LE(r.t1, r.t2);
  EXPECT_LE(r.t2, r.t3);
  EXPECT_TRUE(std::isfinite(r.a_star));
  EXPECT_EQ(std::abs(r.a_star), r.a_max);
}

// Position/velocity scale of a problem, for relative tolerances.
double PosScale(const ReferenceProfile& r) {
  return std::abs(r.p_r - r.p0) + r.v0 * r.v0 / r.a_max + r.v_max * r.t3 +
         1e-6 * (std::abs(r.p0) + std::abs(r.p_r)) + 1e-300;
}

// Integrates the acceleration exactly phase by phase (it is piecewise constant): an
// evaluation of (A.6) that only uses Acceleration() at phase midpoints.
void IntegratePhases(const ReferenceProfile& r, double* p_end, double* v_end) {
  double p = r.p0, v = r.v0;
  const auto k = Knots(r);
  for (size_t i = 0; i + 1 < k.size(); ++i) {
    const double tau = k[i + 1] - k[i];
    if (tau <= 0.0) continue;
    const double a = r.Acceleration(0.5 * (k[i] + k[i + 1]));
    p += v * tau + 0.5 * a * tau * tau;
    v += a * tau;
  }
  *p_end = p;
  *v_end = v;
}

// (a) fine-step numerical integration of Acceleration() reproduces Velocity/Position.
void ExpectIntegrationMatches(const ReferenceProfile& r) {
  const int n = 200000;
  const double T = r.Duration();
  ASSERT_GT(T, 0.0);
  const double dt = 1.2 * T / n;  // run past the end to see it stay at rest
  double p = r.p0, v = r.v0;
  double max_dv = 0.0, max_dp = 0.0;
  for (int i = 0; i < n; ++i) {
    const double t = i * dt;
    const double a = r.Acceleration(t + 0.5 * dt);  // midpoint rule
    const double v_next = v + a * dt;
    p += 0.5 * (v + v_next) * dt;
    v = v_next;
    max_dv = std::max(max_dv, std::abs(v - r.Velocity(t + dt)));
    max_dp = std::max(max_dp, std::abs(p - r.Position(t + dt)));
  }
  // each of the <= 4 switches inside a step costs at most a_max*dt in velocity
  const double tol_v = 4.0 * r.a_max * dt + 1e-12 * r.v_max;
  const double tol_p = tol_v * 1.2 * T + 1e-12 * PosScale(r);
  EXPECT_LE(max_dv, tol_v);
  EXPECT_LE(max_dp, tol_p);
  EXPECT_NEAR(v, 0.0, tol_v);
  EXPECT_NEAR(p, r.p_r, tol_p);
}

// (b) the limits hold everywhere (after the braking phase of a too-fast start).
void ExpectWithinLimits(const ReferenceProfile& r, int samples = 5000) {
  const double T = r.Duration();
  const double v_tol = r.v_max * (1.0 + 1e-9);
  std::vector<double> ts;
  for (int i = 0; i <= samples; ++i) ts.push_back(T * i / samples);
  for (double k : Knots(r)) {
    ts.push_back(k);
    ts.push_back(std::nextafter(k, 0.0));
  }
  for (double t : ts) {
    const double v = r.Velocity(t), a = r.Acceleration(t), p = r.Position(t);
    ASSERT_TRUE(std::isfinite(v) && std::isfinite(a) && std::isfinite(p)) << "t=" << t;
    EXPECT_LE(std::abs(a), r.a_max) << "t=" << t;
    if (t >= r.t0) {
      EXPECT_LE(std::abs(v), v_tol) << "t=" << t;
    } else {
      EXPECT_LE(std::abs(v), std::abs(r.v0)) << "t=" << t;
    }
  }
}

// Continuity of position and velocity across every switch, and rest at p_r at the end.
void ExpectContinuousAndArrives(const ReferenceProfile& r) {
  const double tol_p = 1e-9 * PosScale(r);
  const double tol_v = 1e-9 * (std::abs(r.v0) + r.v_max);
  for (double k : Knots(r)) {
    if (k <= 0.0) continue;
    const double before = std::nextafter(k, 0.0);
    // one ulp of time still moves the state by a * ulp and v * ulp
    const double ulp = k - before;
    const double v_big = std::max(std::abs(r.v0), r.v_max);
    EXPECT_NEAR(r.Position(before), r.Position(k), tol_p + 2.0 * v_big * ulp) << "knot " << k;
    EXPECT_NEAR(r.Velocity(before), r.Velocity(k), tol_v + 2.0 * r.a_max * ulp) << "knot " << k;
  }
  EXPECT_EQ(r.Position(r.t3), r.p_r);
  EXPECT_EQ(r.Velocity(r.t3), 0.0);
  EXPECT_EQ(r.Position(r.t3 + 1.0), r.p_r);
  EXPECT_EQ(r.Acceleration(r.t3 + 1.0), 0.0);
  // phase lengths are differences of absolute switch times, each rounded to ulp(t3)
  const double ulp_t3 = std::nextafter(r.t3, INFINITY) - r.t3;
  double p_end, v_end;
  IntegratePhases(r, &p_end, &v_end);
  EXPECT_NEAR(p_end, r.p_r, tol_p + 8.0 * (std::abs(r.v0) + r.v_max) * ulp_t3);
  EXPECT_NEAR(v_end, 0.0, tol_v + 8.0 * r.a_max * ulp_t3);
}

constexpr double kVmax = 0.5, kAmax = 2.0;

const std::vector<Start>& MixedStarts() {
  static const std::vector<Start> s = {
      {0.0, 0.0, 0.02},    // case 1 from rest
      {0.1, 0.0, -0.9},    // case 2 from rest, negative
      {0.0, 0.3, 1.0},     // moving towards, case 2
      {0.0, -0.3, 0.05},   // moving away, case 1
      {0.0, 0.45, 0.02},   // too close to stop: overshoot and come back
      {0.0, -0.5, -2.0},   // at v_max towards, negative
      {0.0, 0.4, 0.0},     // at the target but moving
      {0.3, 1.4, 0.5},     // too fast, towards
      {0.3, -1.4, 0.5},    // too fast, away
      {-0.2, -2.0, -0.3},  // too fast, towards, negative, overshoots
      {0.0, 1.2, -1.5},    // too fast, away, negative target
  };
  return s;
}

TEST(ReferenceGenerator, IntegratingAccelerationReproducesVelocityAndPosition) {
  for (const Start& s : MixedStarts()) {
    SCOPED_TRACE(testing::Message() << "p0=" << s.p0 << " v0=" << s.v0 << " p_r=" << s.p_r);
    const ReferenceProfile r = PlanTimeOptimal(s.p0, s.v0, s.p_r, kVmax, kAmax);
    ExpectOrderedFinite(r);
    ExpectIntegrationMatches(r);
    ExpectContinuousAndArrives(r);
  }
}

TEST(ReferenceGenerator, RespectsVelocityAndAccelerationLimits) {
  for (const Start& s : MixedStarts()) {
    SCOPED_TRACE(testing::Message() << "p0=" << s.p0 << " v0=" << s.v0 << " p_r=" << s.p_r);
    ExpectWithinLimits(PlanTimeOptimal(s.p0, s.v0, s.p_r, kVmax, kAmax));
  }
}

TEST(ReferenceGenerator, ClosedFormDurationsFromRest) {
  // case 1: d < v_max^2 / a_max = 0.125
  for (double d : {1e-6, 0.01, 0.1, 0.124}) {
    for (double sign : {1.0, -1.0}) {
      const ReferenceProfile r = PlanTimeOptimal(1.0, 0.0, 1.0 + sign * d, kVmax, kAmax);
      EXPECT_EQ(r.case_id, 1) << d;
      EXPECT_NEAR(r.Duration(), 2.0 * std::sqrt(d / kAmax), 1e-12) << d;
      EXPECT_NEAR(r.t1, std::sqrt(d / kAmax), 1e-12);
      EXPECT_EQ(r.t1, r.t2);
      EXPECT_EQ(r.a_star, sign * kAmax);
      EXPECT_NEAR(std::abs(r.Velocity(r.t1)), std::sqrt(d * kAmax), 1e-12);
    }
  }
  // case 2
  for (double d : {0.126, 0.5, 3.0, 100.0}) {
    for (double sign : {1.0, -1.0}) {
      const ReferenceProfile r = PlanTimeOptimal(-2.0, 0.0, -2.0 + sign * d, kVmax, kAmax);
      EXPECT_EQ(r.case_id, 2) << d;
      EXPECT_NEAR(r.Duration(), d / kVmax + kVmax / kAmax, 1e-9 * (1.0 + d)) << d;
      EXPECT_NEAR(r.t1, kVmax / kAmax, 1e-12);
      EXPECT_NEAR(r.t3 - r.t2, kVmax / kAmax, 1e-9);
      EXPECT_NEAR(r.Velocity(0.5 * (r.t1 + r.t2)), sign * kVmax, 1e-12);
    }
  }
  // exactly at the boundary d = v_max^2 / a_max both cases give the same time
  const double d_b = kVmax * kVmax / kAmax;
  const ReferenceProfile rb = PlanTimeOptimal(0.0, 0.0, d_b, kVmax, kAmax);
  EXPECT_NEAR(rb.Duration(), 2.0 * kVmax / kAmax, 1e-12);
  ExpectWithinLimits(rb);
}

TEST(ReferenceGenerator, AlreadyAtTargetIsCaseZero) {
  const ReferenceProfile r = PlanTimeOptimal(0.25, 0.0, 0.25, kVmax, kAmax);
  EXPECT_EQ(r.case_id, 0);
  EXPECT_EQ(r.Duration(), 0.0);
  EXPECT_EQ(r.Position(0.0), 0.25);
  EXPECT_EQ(r.Position(1.0), 0.25);
  EXPECT_EQ(r.Velocity(0.0), 0.0);
  EXPECT_EQ(r.Acceleration(0.0), 0.0);
}

TEST(ReferenceGenerator, TinyDistancesAreFinite) {
  for (double d : {1e-300, 1e-200, 1e-30, 1e-15, 1e-12}) {
    const ReferenceProfile r = PlanTimeOptimal(0.0, 0.0, d, kVmax, kAmax);
    ExpectOrderedFinite(r);
    EXPECT_EQ(r.case_id, 1);
    EXPECT_NEAR(r.Duration(), 2.0 * std::sqrt(d / kAmax), 1e-12 * std::sqrt(d));
    EXPECT_EQ(r.Position(r.Duration()), d);
    // a distance that vanishes next to the position itself still gives a finite plan
    const ReferenceProfile q = PlanTimeOptimal(1e3, 0.0, 1e3 + d, kVmax, kAmax);
    ExpectOrderedFinite(q);
    ExpectContinuousAndArrives(q);
  }
  // a tiny velocity at the target
  const ReferenceProfile r = PlanTimeOptimal(0.0, 1e-200, 0.0, kVmax, kAmax);
  ExpectOrderedFinite(r);
  ExpectContinuousAndArrives(r);
}

// (d) the too-fast start: braking phase (A.2)-(A.5), then an independently derived rest.
TEST(ReferenceGenerator, TooFastStart) {
  const double v_max = kVmax, a_max = kAmax;
  for (double dir : {1.0, -1.0}) {
    const double v0 = dir * 3.0 * v_max;
    const double t0 = (3.0 * v_max - v_max) / a_max;
    const double brake0 = (v0 * v0 - v_max * v_max) / (2.0 * a_max);  // distance over t0
    const double stop = v0 * v0 / (2.0 * a_max);  // distance to rest when braking at once

    // towards a far target: brake to v_max, cruise, brake to rest
    {
      const double D = 5.0;
      const ReferenceProfile r = PlanTimeOptimal(1.0, v0, 1.0 + dir * D, v_max, a_max);
      EXPECT_NEAR(r.t0, t0, 1e-12);
      EXPECT_NEAR(r.v_t0, dir * v_max, 1e-12);
      EXPECT_NEAR(r.p_t0, 1.0 + dir * brake0, 1e-12);
      EXPECT_EQ(r.Acceleration(0.5 * t0), -dir * a_max);
      EXPECT_EQ(r.case_id, 2);
      const double cruise = D - brake0 - v_max * v_max / (2.0 * a_max);
      EXPECT_NEAR(r.Duration(), t0 + cruise / v_max + v_max / a_max, 1e-9);
      ExpectWithinLimits(r);
      ExpectContinuousAndArrives(r);
    }
    // towards a target too close to stop at: keep braking, reverse, come back (case 1)
    {
      const double D = 0.52;  // < stop = 0.5625
      const ReferenceProfile r = PlanTimeOptimal(0.0, v0, dir * D, v_max, a_max);
      EXPECT_NEAR(r.t0, t0, 1e-12);
      EXPECT_EQ(r.case_id, 1);
      EXPECT_EQ(r.a_star, -dir * a_max);
      const double back = stop - D;
      ASSERT_LE(std::sqrt(back * a_max), v_max);  // return peak stays below v_max
      EXPECT_NEAR(r.Duration(), 3.0 * v_max / a_max + 2.0 * std::sqrt(back / a_max), 1e-9);
      ExpectWithinLimits(r);
      ExpectContinuousAndArrives(r);
    }
    // away from the target: brake to rest, then a rest-to-rest move back (case 2)
    {
      const double D = 1.0;
      const ReferenceProfile r = PlanTimeOptimal(0.0, v0, -dir * D, v_max, a_max);
      EXPECT_NEAR(r.t0, t0, 1e-12);
      EXPECT_EQ(r.Acceleration(0.5 * t0), -dir * a_max);
      EXPECT_EQ(r.a_star, -dir * a_max);
      EXPECT_EQ(r.case_id, 2);
      const double back = D + stop;
      EXPECT_NEAR(r.Duration(), 3.0 * v_max / a_max + back / v_max + v_max / a_max, 1e-9);
      // the turning point is where braking from v0 ends
      EXPECT_NEAR(r.Position(3.0 * v_max / a_max), dir * stop, 1e-12);
      ExpectWithinLimits(r);
      ExpectContinuousAndArrives(r);
    }
  }
}

// (e) brute force over bang-bang profiles: phases A and B with a in {-a_max, 0, a_max} and
// durations on a grid, then braking to rest (phase C) at a_max. Returns the shortest time of a
// profile within the velocity limit that ends within pos_tol of p_r.
double BruteForceMinTime(const Start& s, double v_max, double a_max, double t_span, int n,
                         double pos_tol) {
  const double h = t_span / n;
  const double v_lim = v_max * (1.0 + 1e-12);
  double best = std::numeric_limits<double>::infinity();
  for (double a_a : {-a_max, 0.0, a_max}) {
    for (int i = 0; i <= n; ++i) {
      const double ta = i * h;
      const double va = s.v0 + a_a * ta;
      if (std::abs(va) > v_lim) continue;  // velocity is linear in a phase: check the ends
      const double pa = s.p0 + s.v0 * ta + 0.5 * a_a * ta * ta;
      for (double a_b : {-a_max, 0.0, a_max}) {
        for (int j = 0; j <= n; ++j) {
          const double tb = j * h;
          const double vb = va + a_b * tb;
          if (std::abs(vb) > v_lim) continue;
          const double pb = pa + va * tb + 0.5 * a_b * tb * tb;
          const double tc = std::abs(vb) / a_max;
          const double pc = pb + 0.5 * vb * tc;
          const double total = ta + tb + tc;
          if (total < best && std::abs(pc - s.p_r) <= pos_tol) best = total;
        }
      }
    }
  }
  return best;
}

TEST(ReferenceGenerator, NoBangBangProfileOnAGridIsFaster) {
  const std::vector<Start> starts = {
      {0.0, 0.0, 0.05},  {0.0, 0.0, -0.8},  {0.0, 0.3, 1.0}, {0.0, -0.3, 0.05},
      {0.0, 0.45, 0.02}, {0.2, -0.4, -2.0}, {0.0, 0.4, 0.0}, {0.0, 0.5, 0.3},
  };
  for (const Start& s : starts) {
    SCOPED_TRACE(testing::Message() << "p0=" << s.p0 << " v0=" << s.v0 << " p_r=" << s.p_r);
    const ReferenceProfile r = PlanTimeOptimal(s.p0, s.v0, s.p_r, kVmax, kAmax);
    const double T = r.Duration();
    const int n = 1000;
    const double t_span = 1.5 * T;
    const double h = t_span / n;
    double v_peak = 0.0;
    for (int i = 0; i <= 1000; ++i) v_peak = std::max(v_peak, std::abs(r.Velocity(T * i / 1000)));
    // the grid neighbour of the optimum ends within this distance of p_r
    const double pos_tol = 2.0 * (v_peak + kAmax * h) * h;
    const double bf = BruteForceMinTime(s, kVmax, kAmax, t_span, n, pos_tol);
    ASSERT_TRUE(std::isfinite(bf));
    // accepting an end within pos_tol may save about pos_tol / |v(t1)| of time
    const double v1 = std::max(std::abs(r.Velocity(r.t1)), 0.1 * v_peak);
    const double slack = 0.005 * T + 2.0 * pos_tol / v1;
    EXPECT_GE(bf, T - slack) << "brute force " << bf << " planned " << T;
    // and the search is fine enough to find the optimum itself
    EXPECT_LE(bf, T + 0.01 * T) << "brute force " << bf << " planned " << T;
  }
}

// (f) randomized sweep
TEST(ReferenceGenerator, RandomizedSweepIsFiniteAndArrives) {
  std::mt19937_64 rng(20150612);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  auto log_uniform = [&](double lo, double hi) { return lo * std::pow(hi / lo, unit(rng)); };
  int cases[3] = {0, 0, 0};
  for (int k = 0; k < 2000; ++k) {
    const double v_max = log_uniform(1e-3, 10.0);
    const double a_max = log_uniform(1e-2, 100.0);
    const double p0 = 4.0 * unit(rng) - 2.0;
    const double roll = unit(rng);
    double d = (unit(rng) < 0.5 ? -1.0 : 1.0) * log_uniform(1e-12, 10.0);
    if (roll < 0.05) d = 0.0;
    double v0 = (6.0 * unit(rng) - 3.0) * v_max;
    const double roll_v = unit(rng);
    if (roll_v < 0.1)
      v0 = 0.0;
    else if (roll_v < 0.15)
      v0 = (unit(rng) < 0.5 ? -1.0 : 1.0) * v_max;
    const double p_r = p0 + d;
    SCOPED_TRACE(testing::Message() << "k=" << k << " p0=" << p0 << " v0=" << v0 << " p_r=" << p_r
                                    << " v_max=" << v_max << " a_max=" << a_max);
    const ReferenceProfile r = PlanTimeOptimal(p0, v0, p_r, v_max, a_max);
    ASSERT_GE(r.case_id, 0);
    ASSERT_LE(r.case_id, 2);
    ++cases[r.case_id];
    ExpectOrderedFinite(r);
    ExpectWithinLimits(r, 50);
    ExpectContinuousAndArrives(r);
    if (testing::Test::HasFailure()) break;
  }
  // the sweep exercises every case
  EXPECT_GT(cases[0], 0);
  EXPECT_GT(cases[1], 100);
  EXPECT_GT(cases[2], 100);
}

// A bang-bang profile written as its phases (duration, constant acceleration) from (p0, v0),
// evaluated by exact integration: the closed form the tests below derive by hand.
struct Phases {
  double p0, v0;
  std::vector<std::pair<double, double>> phases;  // (duration [s], acceleration [m/s^2])
  double Duration() const {
    double T = 0.0;
    for (const auto& ph : phases) T += ph.first;
    return T;
  }
  // (position, velocity, acceleration) at t
  std::array<double, 3> At(double t) const {
    double p = p0, v = v0, t_start = 0.0;
    for (const auto& [tau, a] : phases) {
      if (t < t_start + tau) {
        const double dt = t - t_start;
        return {p + v * dt + 0.5 * a * dt * dt, v + a * dt, a};
      }
      p += v * tau + 0.5 * a * tau * tau;
      v += a * tau;
      t_start += tau;
    }
    return {p, v, 0.0};
  }
};

// Compares the planned profile with the hand-derived phases at 2000 times up to 1.1 T,
// away from the switch times by more than the rounding of the times themselves.
void ExpectMatchesPhases(const ReferenceProfile& r, const Phases& ref) {
  const double T = ref.Duration();
  ASSERT_NEAR(r.Duration(), T, 1e-12 * (1.0 + T));
  std::vector<double> switches;
  double t_s = 0.0;
  for (const auto& ph : ref.phases) switches.push_back(t_s += ph.first);
  for (int i = 0; i <= 2000; ++i) {
    const double t = 1.1 * T * i / 2000;
    bool near_switch = false;
    for (double ts : switches) near_switch |= std::abs(t - ts) < 1e-9;
    if (near_switch) continue;
    const auto [p, v, a] = ref.At(t);
    ASSERT_NEAR(r.Position(t), p, 1e-12) << "t=" << t;
    ASSERT_NEAR(r.Velocity(t), v, 1e-12) << "t=" << t;
    ASSERT_EQ(r.Acceleration(t), a) << "t=" << t;
  }
}

TEST(ReferenceGenerator, Case1TriangularMatchesClosedForm) {
  // From rest over d = 0.05 < v_max^2 / a_max = 0.125: accelerate for sqrt(d / a), brake as
  // long; peak speed sqrt(d a) = 0.316 < v_max.
  {
    const double d = 0.05, tau = std::sqrt(d / kAmax);
    const ReferenceProfile r = PlanTimeOptimal(0.1, 0.0, 0.1 + d, kVmax, kAmax);
    EXPECT_EQ(r.case_id, 1);
    ExpectMatchesPhases(r, Phases{0.1, 0.0, {{tau, kAmax}, {tau, -kAmax}}});
    EXPECT_NEAR(r.Velocity(tau), std::sqrt(d * kAmax), 1e-12);
  }
  // Moving towards the target at v0 = 0.2: the peak v1 follows from the distance,
  // (v1^2 - v0^2) / 2a + v1^2 / 2a = d, so v1 = sqrt(a d + v0^2 / 2) = sqrt(0.12) < v_max.
  {
    const double d = 0.05, v0 = 0.2, v1 = std::sqrt(kAmax * d + 0.5 * v0 * v0);
    ASSERT_LT(v1, kVmax);
    const ReferenceProfile r = PlanTimeOptimal(0.0, v0, d, kVmax, kAmax);
    EXPECT_EQ(r.case_id, 1);
    ExpectMatchesPhases(r, Phases{0.0, v0, {{(v1 - v0) / kAmax, kAmax}, {v1 / kAmax, -kAmax}}});
  }
  // Moving away at v0 = -0.2, negative direction mirrored: brake through zero, then the
  // same accelerate-brake pair: v1 = sqrt(a d + v0^2 / 2) again, the first phase is longer.
  {
    const double d = 0.05, v0 = 0.2, v1 = std::sqrt(kAmax * d + 0.5 * v0 * v0);
    const ReferenceProfile r = PlanTimeOptimal(0.0, v0, -d, kVmax, kAmax);
    // braking to rest covers v0^2 / 2a = 0.01 beyond 0; the return over d + 0.01 = 0.06
    // from rest peaks at sqrt(0.06 a) = sqrt(0.12): the same v1
    EXPECT_EQ(r.case_id, 1);
    ExpectMatchesPhases(r, Phases{0.0, v0, {{(v0 + v1) / kAmax, -kAmax}, {v1 / kAmax, kAmax}}});
  }
}

TEST(ReferenceGenerator, Case2TrapezoidalMatchesClosedForm) {
  // From rest over d = 1: accelerate to v_max in v_max / a, cruise over
  // d - v_max^2 / a = 0.875, brake.
  {
    const double d = 1.0, ta = kVmax / kAmax, cruise = (d - kVmax * kVmax / kAmax) / kVmax;
    const ReferenceProfile r = PlanTimeOptimal(-0.3, 0.0, -0.3 - d, kVmax, kAmax);
    EXPECT_EQ(r.case_id, 2);
    ExpectMatchesPhases(r, Phases{-0.3, 0.0, {{ta, -kAmax}, {cruise, 0.0}, {ta, kAmax}}});
  }
  // Moving towards it at v0 = 0.2: accelerating to v_max covers (v_max^2 - v0^2) / 2a, braking
  // v_max^2 / 2a, the cruise the rest.
  {
    const double d = 1.0, v0 = 0.2;
    const double acc = (kVmax * kVmax - v0 * v0) / (2 * kAmax), brake = kVmax * kVmax / (2 * kAmax);
    const ReferenceProfile r = PlanTimeOptimal(0.0, v0, d, kVmax, kAmax);
    EXPECT_EQ(r.case_id, 2);
    ExpectMatchesPhases(r, Phases{0.0,
                                  v0,
                                  {{(kVmax - v0) / kAmax, kAmax},
                                   {(d - acc - brake) / kVmax, 0.0},
                                   {kVmax / kAmax, -kAmax}}});
  }
}

TEST(ReferenceGenerator, TooFastStartMatchesClosedForm) {
  const double v0 = 1.4;                   // 2.8 v_max
  const double t0 = (v0 - kVmax) / kAmax;  // (A.4)
  // Towards a far target: brake to v_max (A.2), cruise, brake to rest.
  {
    const double d = 2.0;
    const double brake0 = (v0 * v0 - kVmax * kVmax) / (2 * kAmax);
    const double brake1 = kVmax * kVmax / (2 * kAmax);
    const ReferenceProfile r = PlanTimeOptimal(0.5, v0, 0.5 + d, kVmax, kAmax);
    EXPECT_NEAR(r.t0, t0, 1e-12);
    ExpectMatchesPhases(
        r, Phases{0.5,
                  v0,
                  {{t0, -kAmax}, {(d - brake0 - brake1) / kVmax, 0.0}, {kVmax / kAmax, -kAmax}}});
  }
  // Towards a target closer than the stopping distance v0^2 / 2a = 0.49: brake through it to
  // rest, then return from rest over 0.49 - d = 0.09 (< v_max^2 / a: triangular).
  {
    const double d = 0.4, back = v0 * v0 / (2 * kAmax) - d;
    const ReferenceProfile r = PlanTimeOptimal(0.0, v0, d, kVmax, kAmax);
    EXPECT_EQ(r.case_id, 1);
    const double tau = std::sqrt(back / kAmax);
    ExpectMatchesPhases(r, Phases{0.0, v0, {{v0 / kAmax + tau, -kAmax}, {tau, kAmax}}});
    EXPECT_NEAR(r.Position(v0 / kAmax), v0 * v0 / (2 * kAmax), 1e-12);  // the turning point
  }
  // Away from the target: brake to rest, then a trapezoid back over d + v0^2 / 2a = 1.49.
  {
    const double d = 1.0, back = d + v0 * v0 / (2 * kAmax);
    const ReferenceProfile r = PlanTimeOptimal(0.0, v0, -d, kVmax, kAmax);
    EXPECT_EQ(r.case_id, 2);
    ExpectMatchesPhases(r, Phases{0.0,
                                  v0,
                                  {{(v0 + kVmax) / kAmax, -kAmax},
                                   {(back - kVmax * kVmax / kAmax) / kVmax, 0.0},
                                   {kVmax / kAmax, kAmax}}});
  }
}

TEST(ReferenceGenerator, RejectsNonPositiveLimits) {
  EXPECT_THROW(PlanTimeOptimal(0.0, 0.0, 1.0, 0.0, 1.0), InternalError);
  EXPECT_THROW(PlanTimeOptimal(0.0, 0.0, 1.0, 1.0, -1.0), InternalError);
  EXPECT_THROW(PlanTimeOptimal(0.0, 0.0, NAN, 1.0, 1.0), InternalError);
}

}  // namespace
}  // namespace fc
