// Benchmarks of the headless run (README: "Benchmarks").
//   BM_BoxInFixtureRun, BM_SnapfitYumiRun, BM_SnapfitIrb140Run, BM_DualArmLiftRun: one seeded
//     run of the stock project without writing the report; counter real_time_factor =
//     simulated time / wall time on one core (target >= 20).
//   BM_ItascTick: one velocity-level iTaSC tick for YuMi's 7-DOF left arm (target <= 20 us).

#include <benchmark/benchmark.h>

#include <chrono>

#include "backend/control/itasc.h"
#include "backend/control/multi_chain.h"
#include "backend/skills/executor.h"
#include "station/robot_model.h"

namespace {

// One seeded run of a stock project (report not written); counter real_time_factor =
// simulated time / wall time on one core.
void RunProjectBench(benchmark::State& state, const char* name) {
  const fc::Project project = fc::LoadProject(std::string(FC_SOURCE_DIR) + "/projects/" + name);
  const auto cell = fc::SimCell::Create(project.station);
  double sim = 0.0, wall = 0.0;
  uint64_t seed = 1;
  for (auto _ : state) {
    fc::RunOptions o;
    o.seed = seed++;
    const auto t0 = std::chrono::steady_clock::now();
    const fc::RunResult r = fc::RunProject(project, cell, o);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    // Settling before t = 0 is simulated too.
    sim += r.cycle_time_s + o.sim.settle_time;
    benchmark::DoNotOptimize(r.success);
  }
  state.counters["real_time_factor"] = sim / wall;
  state.counters["sim_s_per_run"] = sim / state.iterations();
}
void BM_BoxInFixtureRun(benchmark::State& state) { RunProjectBench(state, "box-in-fixture"); }
BENCHMARK(BM_BoxInFixtureRun)->Unit(benchmark::kMillisecond)->MinTime(3.0);
void BM_SnapfitYumiRun(benchmark::State& state) { RunProjectBench(state, "snapfit-yumi"); }
BENCHMARK(BM_SnapfitYumiRun)->Unit(benchmark::kMillisecond)->MinTime(3.0);
void BM_SnapfitIrb140Run(benchmark::State& state) { RunProjectBench(state, "snapfit-irb140"); }
BENCHMARK(BM_SnapfitIrb140Run)->Unit(benchmark::kMillisecond)->MinTime(3.0);
void BM_DualArmLiftRun(benchmark::State& state) { RunProjectBench(state, "dual-arm-lift-yumi"); }
BENCHMARK(BM_DualArmLiftRun)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// YuMi's left arm at home with the box-in-fixture chain (f1 at the fixture corner, f2 the
// gripper TCP), for the tick benchmarks.
struct YumiLeft {
  fc::RobotModel robot =
      fc::LoadRobotModel(std::string(FC_SOURCE_DIR) + "/resources/robots/yumi/yumi.urdf");
  fc::ArmChain chain = fc::MakeArmChain(robot, robot.Arm("left"));
  fc::ArmVector Home() const {
    const std::vector<double>& h = robot.Arm("left").home;
    return Eigen::Map<const Eigen::VectorXd>(h.data(), h.size());
  }
  static fc::KinematicChain BoxChain() {
    fc::KinematicChain kc;
    kc.X_WO1.translation() = fc::Vector3(0.42, 0.01, 0.038);
    kc.X_EF2.translation() = fc::Vector3(0, 0, 0.1132);
    return kc;
  }
};

void BM_ItascTick(benchmark::State& state) {
  const YumiLeft arm;
  fc::ItascController ctrl(&arm.robot, &arm.chain, fc::Isometry3::Identity());
  ctrl.SetChain(YumiLeft::BoxChain());
  fc::ArmVector q = arm.Home();
  ctrl.Reset(q, q);
  fc::ConstraintSpec6 v;
  v.type = fc::ConstraintType::kVelocity;
  v.yd_ref = -0.03;
  ctrl.SetConstraint(2, v);
  fc::ConstraintSpec6 f;
  f.type = fc::ConstraintType::kForce;
  f.F_ref = 3.0;
  ctrl.SetConstraint(1, f);
  fc::Vector6 F = fc::Vector6::Zero();
  F[2] = 1.0;
  const fc::ArmVector qd = fc::ArmVector::Zero(q.size());
  for (auto _ : state) {
    ctrl.Tick(q, qd, F, fc::Isometry3::Identity(), 0.004);
    q = ctrl.q_ref();
    benchmark::DoNotOptimize(q.data());
  }
}
BENCHMARK(BM_ItascTick)->Unit(benchmark::kMicrosecond);


// One acceleration-level iTaSC tick for YuMi's 7-DOF left arm: position (reference generator
// and LQ), velocity and force constraints, known object motion (chi_k) and an uncertainty
// estimate (chi_u) fed back, finite-difference A', Tustin integration.
void BM_ItascTickAcceleration(benchmark::State& state) {
  const YumiLeft arm;
  fc::ItascController ctrl(&arm.robot, &arm.chain, fc::Isometry3::Identity());
  fc::KinematicChain kc = YumiLeft::BoxChain();
  kc.V_WO1_W[0] = 0.05;
  ctrl.SetChain(kc);
  ctrl.SetLevel(fc::ControlLevel::kAcceleration);
  fc::UncertaintyEstimate u;
  u.chi_u[7] = 0.002;
  u.chi_u_dot[7] = 0.001;
  ctrl.SetUncertainty(u);
  fc::ArmVector q = arm.Home();
  ctrl.Reset(q, q);
  fc::ConstraintSpec6 p;
  p.type = fc::ConstraintType::kPosition;
  p.y_ref = ctrl.y()[0] + 0.05;
  ctrl.SetConstraint(0, p);
  fc::ConstraintSpec6 f;
  f.type = fc::ConstraintType::kForce;
  f.F_ref = 3.0;
  ctrl.SetConstraint(1, f);
  fc::ConstraintSpec6 v;
  v.type = fc::ConstraintType::kVelocity;
  v.yd_ref = -0.03;
  ctrl.SetConstraint(2, v);
  fc::Vector6 F = fc::Vector6::Zero();
  F[2] = 1.0;
  for (auto _ : state) {
    ctrl.Tick(q, ctrl.qd_ref(), F, fc::Isometry3::Identity(), 0.004);
    q = ctrl.q_ref();
    benchmark::DoNotOptimize(q.data());
  }
}
BENCHMARK(BM_ItascTickAcceleration)->Unit(benchmark::kMicrosecond);

// One velocity-level (arg 0) or acceleration-level (arg 1) tick of the screwing skill's two
// chains on YuMi's 14 joints: the left flange held in the world, the right flange moved
// relative to it (12 outputs).
void BM_MultiChainTick(benchmark::State& state) {
  const fc::RobotModel robot =
      fc::LoadRobotModel(std::string(FC_SOURCE_DIR) + "/resources/robots/yumi/yumi.urdf");
  const fc::ArmChain left = fc::MakeArmChain(robot, robot.Arm("left"));
  const fc::ArmChain right = fc::MakeArmChain(robot, robot.Arm("right"));
  fc::MultiVector q(14);
  for (int d = 0; d < 7; ++d) {
    q[d] = robot.Arm("left").home[d];
    q[7 + d] = robot.Arm("right").home[d];
  }
  fc::MultiChainItasc ctrl(
      {{&robot, &left, fc::Isometry3::Identity()}, {&robot, &right, fc::Isometry3::Identity()}});
  fc::ChainSpec a;
  a.X_WO1 = fc::ArmForward(robot, left, fc::ArmVector(q.head(7)));
  a.tip_arm = 0;
  fc::ChainSpec b;
  b.base_arm = 0;
  b.X_O1F1 = a.X_WO1.inverse() * fc::ArmForward(robot, right, fc::ArmVector(q.tail(7)));
  b.tip_arm = 1;
  ctrl.AddChain(a);
  const int chain_b = ctrl.AddChain(b);
  ctrl.SetLevel(state.range(0) == 0 ? fc::ControlLevel::kVelocity
                                    : fc::ControlLevel::kAcceleration);
  ctrl.Reset(q, q);
  fc::ConstraintSpec6 v;
  v.type = fc::ConstraintType::kVelocity;
  v.yd_ref = 0.02;
  ctrl.SetConstraint(ctrl.output_index(chain_b, 2), v);
  for (auto _ : state) {
    ctrl.Tick(q, ctrl.qd_ref(), 0.004);
    q = ctrl.q_ref();
    benchmark::DoNotOptimize(q.data());
  }
}
BENCHMARK(BM_MultiChainTick)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace
