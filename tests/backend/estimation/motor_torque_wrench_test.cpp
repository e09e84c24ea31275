// Tests of the motor-torque wrench estimator (thesis 8.3, least-squares form).
//
// The model tests build the motor torques independently of the estimator: gravity from
// GravityHoldTorques on the robot's full q, and the joint torques of a wrench at T from the
// joint axes of ComputeLinkPoses (not from ArmJacobianAt). The simulated-arm test compares
// with a wrist F/T sensor's truth; it needs fc_sim in the test executable (see the end).

#include "backend/estimation/motor_torque_wrench.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "station/kinematics.h"
#include "station/robot_model.h"

#include "backend/sim/sim_cell.h"

namespace fc {
namespace {

RobotModel LoadRobot(const std::string& file) {
  return LoadRobotModel(std::string(FC_SOURCE_DIR) + "/resources/robots/" + file);
}

int ArmIndex(const RobotModel& robot, const std::string& name) {
  for (size_t i = 0; i < robot.arms.size(); ++i)
    if (robot.arms[i].name == name) return static_cast<int>(i);
  ADD_FAILURE() << "no arm " << name;
  return 0;
}

// Joint torques J^T F that the wrench F_T_B (at T's origin, in B) applies to the arm's joints,
// from the joint axes in B: tau_d = a_d . (tau + (p_BT - o_d) x f) for a revolute joint.
ArmVector JointTorquesOfWrench(const RobotModel& robot, const ArmModel& arm,
                               const Eigen::VectorXd& q, const Isometry3& X_ET,
                               const Vector6& F_T_B, Isometry3* X_BT) {
  std::vector<Isometry3> X_BL;
  ComputeLinkPoses(robot, q, &X_BL);
  *X_BT = X_BL[arm.flange_link] * X_ET;
  ArmVector tau(arm.joints.size());
  for (size_t d = 0; d < arm.joints.size(); ++d) {
    const JointModel& j = robot.joints[arm.joints[d]];
    const Isometry3 X_BJ = X_BL[j.parent_link] * j.X_PJ;
    const Vector3 a = X_BJ.linear() * j.axis_J;
    const Vector3 r = X_BT->translation() - X_BJ.translation();
    tau[d] = j.type == JointType::kRevolute
                 ? a.dot(F_T_B.tail<3>() + r.cross(F_T_B.head<3>()))
                 : a.dot(F_T_B.head<3>());
  }
  return tau;
}

Vector6 InB(const Isometry3& X_BT, const Vector6& F_T_T) {
  Vector6 F;
  F << X_BT.linear() * F_T_T.head<3>(), X_BT.linear() * F_T_T.tail<3>();
  return F;
}

// The arm's motor torques at rest under the external wrench F_T_T (8.3), (8.4):
// tau_m = g(q) - J^T F, plus an optional disturbance.
ArmVector MotorTorques(const RobotModel& robot, const ArmModel& arm, const Eigen::VectorXd& q,
                       const Isometry3& X_ET, const Vector3& g_B, const Vector6& F_T_T) {
  const Eigen::VectorXd g = GravityHoldTorques(robot, q, g_B);
  Isometry3 X_BT;
  JointTorquesOfWrench(robot, arm, q, X_ET, Vector6::Zero(), &X_BT);
  const ArmVector tau_F = JointTorquesOfWrench(robot, arm, q, X_ET, InB(X_BT, F_T_T), &X_BT);
  ArmVector tau(arm.joints.size());
  for (size_t d = 0; d < arm.joints.size(); ++d)
    tau[d] = g[robot.joints[arm.joints[d]].q_index] - tau_F[d];
  return tau;
}

ArmVector ArmQ(const RobotModel& robot, const ArmModel& arm, const Eigen::VectorXd& q) {
  ArmVector qa(arm.joints.size());
  for (size_t d = 0; d < arm.joints.size(); ++d) qa[d] = q[robot.joints[arm.joints[d]].q_index];
  return qa;
}

// Half-width of each joint's Coulomb band, from the controller's drive model.
ArmVector CoulombBand(const RobotModel& robot, const ArmModel& arm) {
  ArmVector band(arm.joints.size());
  for (size_t d = 0; d < arm.joints.size(); ++d) {
    const DriveParams& p = robot.joints[arm.joints[d]].drive;
    band[d] = std::max(std::abs(p.tau_c_min), std::abs(p.tau_c_max));
  }
  return band;
}

struct ArmCase {
  const char* urdf;
  const char* arm;
};

class MotorTorqueWrenchModelTest : public ::testing::TestWithParam<ArmCase> {
 protected:
  void SetUp() override {
    robot_ = LoadRobot(GetParam().urdf);
    arm_ = ArmIndex(robot_, GetParam().arm);
  }
  const ArmModel& arm() const { return robot_.arms[arm_]; }

  // A random full q inside the joint limits whose scaled Jacobian is well away from a
  // singularity (min singular value > 3x the damping threshold: no damping bias).
  Eigen::VectorXd Pose(std::mt19937* rng, const MotorTorqueWrenchOptions& options) {
    for (;;) {
      Eigen::VectorXd q(robot_.nq);
      for (const JointModel& j : robot_.joints) {
        if (j.q_index < 0) continue;
        std::uniform_real_distribution<double> u(j.lower, j.upper);
        q[j.q_index] = u(*rng);
      }
      MotorTorqueWrench probe(robot_, arm_, X_ET_, g_B_, options);
      probe.SetRobotQ(q);
      probe.Update(ArmQ(robot_, arm(), q), ArmVector::Zero(arm().joints.size()));
      if (probe.min_singular_value() > 3.0 * probe.options().singular_threshold) return q;
    }
  }

  RobotModel robot_;
  int arm_ = 0;
  // A tool frame off the flange axis and a tilted robot base (gravity not along -z of B).
  const Isometry3 X_ET_ = XyzRpy(Vector3(0.01, -0.02, 0.1), Vector3(0.3, -0.2, 0.5));
  const Vector3 g_B_ = XyzRpy(Vector3::Zero(), Vector3(0.2, -0.1, 0.7)).linear().transpose() *
                       Vector3(0, 0, -9.81);
};

// (8.10)-(8.11) without disturbance: the least-squares estimate is the applied wrench.
TEST_P(MotorTorqueWrenchModelTest, RecoversTheAppliedWrenchAtSeveralPoses) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> uf(-30.0, 30.0), ut(-2.0, 2.0);
  MotorTorqueWrenchOptions o;
  o.cutoff_hz = 0.0;
  MotorTorqueWrench est(robot_, arm_, X_ET_, g_B_, o);
  for (int pose = 0; pose < 8; ++pose) {
    const Eigen::VectorXd q = Pose(&rng, est.options());
    Vector6 F;
    F << uf(rng), uf(rng), uf(rng), ut(rng), ut(rng), ut(rng);
    est.SetRobotQ(q);
    est.Update(ArmQ(robot_, arm(), q), MotorTorques(robot_, arm(), q, X_ET_, g_B_, F));
    EXPECT_LT((est.F_T_T() - F).norm(), 1e-9)
        << "pose " << pose << ": " << est.F_T_T().transpose() << " vs " << F.transpose();
    // The model gravity is the controller's (GravityHoldTorques on the full q).
    const Eigen::VectorXd g = GravityHoldTorques(robot_, q, g_B_);
    for (size_t d = 0; d < arm().joints.size(); ++d)
      EXPECT_NEAR(est.tau_gravity()[d], g[robot_.joints[arm().joints[d]].q_index], 1e-12);
  }
}

// Weights (thesis 8.2: R_e from the friction magnitudes) do not bias a consistent solve, and
// a point contact recovers a pure force at T.
TEST_P(MotorTorqueWrenchModelTest, WeightedAndPointContactSolvesAreExactWithoutDisturbance) {
  std::mt19937 rng(12);
  MotorTorqueWrenchOptions o;
  o.cutoff_hz = 0.0;
  o.joint_sigma = CoulombBand(robot_, arm());
  MotorTorqueWrench weighted(robot_, arm_, X_ET_, g_B_, o);
  o.point_contact = true;
  MotorTorqueWrench point(robot_, arm_, X_ET_, g_B_, o);
  for (int pose = 0; pose < 4; ++pose) {
    const Eigen::VectorXd q = Pose(&rng, weighted.options());
    Vector6 F;
    F << 12.0, -7.0, 25.0, 0.0, 0.0, 0.0;
    const ArmVector tau = MotorTorques(robot_, arm(), q, X_ET_, g_B_, F);
    for (MotorTorqueWrench* e : {&weighted, &point}) {
      e->SetRobotQ(q);
      e->Update(ArmQ(robot_, arm(), q), tau);
      EXPECT_LT((e->F_T_T() - F).norm(), 1e-9) << e->F_T_T().transpose();
    }
  }
}

// ErrorBound is the worst case over disturbances inside the bands: attained by the band
// edges with the signs of P's row, and never exceeded by random disturbances in the band.
TEST_P(MotorTorqueWrenchModelTest, ErrorBoundIsTheWorstCaseOfTheBand) {
  std::mt19937 rng(13);
  MotorTorqueWrenchOptions o;
  o.cutoff_hz = 0.0;
  MotorTorqueWrench est(robot_, arm_, X_ET_, g_B_, o);
  const Eigen::VectorXd q = Pose(&rng, est.options());
  const ArmVector qa = ArmQ(robot_, arm(), q);
  const ArmVector band = CoulombBand(robot_, arm());
  const ArmVector tau0 = MotorTorques(robot_, arm(), q, X_ET_, g_B_, Vector6::Zero());
  est.SetRobotQ(q);
  est.Update(qa, tau0);
  const Vector6 bound = est.ErrorBound(band);
  for (int k = 0; k < 6; ++k) {
    ArmVector tau_f(qa.size());
    for (int i = 0; i < qa.size(); ++i) tau_f[i] = est.P()(k, i) >= 0 ? band[i] : -band[i];
    est.Update(qa, tau0 + tau_f);
    EXPECT_NEAR(est.F_T_T()[k], bound[k], 1e-9 * (1.0 + bound[k]));
  }
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    ArmVector tau_f(qa.size());
    for (int i = 0; i < qa.size(); ++i) tau_f[i] = u(rng) * band[i];
    est.Update(qa, tau0 + tau_f);
    for (int k = 0; k < 6; ++k) EXPECT_LE(std::abs(est.F_T_T()[k]), bound[k] + 1e-9);
  }
}

// ResolvableForce along T's axis k loads the most sensitive joint to exactly its band edge.
TEST_P(MotorTorqueWrenchModelTest, ResolvableForceReachesTheBandEdge) {
  std::mt19937 rng(14);
  MotorTorqueWrench est(robot_, arm_, X_ET_, g_B_);
  const Eigen::VectorXd q = Pose(&rng, est.options());
  const ArmVector band = CoulombBand(robot_, arm());
  est.SetRobotQ(q);
  est.Update(ArmQ(robot_, arm(), q), ArmVector::Zero(band.size()));
  const Vector6 r = est.ResolvableForce(band);
  for (int k = 0; k < 6; ++k) {
    ASSERT_TRUE(std::isfinite(r[k]));
    Vector6 F = Vector6::Zero();
    F[k] = r[k];
    Isometry3 X_BT;
    JointTorquesOfWrench(robot_, arm(), q, X_ET_, Vector6::Zero(), &X_BT);
    const ArmVector tau = JointTorquesOfWrench(robot_, arm(), q, X_ET_, InB(X_BT, F), &X_BT);
    EXPECT_NEAR(tau.cwiseAbs().cwiseQuotient(band).maxCoeff(), 1.0, 1e-9) << "axis " << k;
  }
}

// Tare makes the present estimate zero and keeps the bias as joint torques: a held part's
// weight and a gravity-model error vanish, a later contact wrench shows exactly, and Reset
// brings the bias back.
TEST_P(MotorTorqueWrenchModelTest, TareRemovesTheHeldLoadAndModelError) {
  std::mt19937 rng(15);
  MotorTorqueWrenchOptions o;
  o.cutoff_hz = 0.0;
  MotorTorqueWrench est(robot_, arm_, X_ET_, g_B_, o);
  const Eigen::VectorXd q = Pose(&rng, est.options());
  const ArmVector qa = ArmQ(robot_, arm(), q);
  est.SetRobotQ(q);
  // A 0.3 kg part 30 mm beyond T (its weight as a wrench at T) and a per-joint model error.
  Isometry3 X_BT;
  JointTorquesOfWrench(robot_, arm(), q, X_ET_, Vector6::Zero(), &X_BT);
  const Vector3 w_B = 0.3 * g_B_;
  const Vector3 r_B = X_BT.linear() * Vector3(0, 0, 0.03);
  Vector6 W_T_B;
  W_T_B << w_B, r_B.cross(w_B);
  ArmVector model_error(qa.size());
  for (int i = 0; i < qa.size(); ++i) model_error[i] = 0.05 * (i % 3 - 1);
  const ArmVector tau_held = MotorTorques(robot_, arm(), q, X_ET_, g_B_, Vector6::Zero()) -
                             JointTorquesOfWrench(robot_, arm(), q, X_ET_, W_T_B, &X_BT) +
                             model_error;
  est.Update(qa, tau_held);
  ASSERT_GT(est.F_T_T().head<3>().norm(), 2.0);  // the weight shows before the tare
  est.Tare();
  EXPECT_EQ(est.F_T_T(), Vector6::Zero());
  est.Update(qa, tau_held);
  EXPECT_LT(est.F_T_T().norm(), 1e-12);
  Vector6 F;
  F << -4.0, 9.0, 15.0, 0.3, -0.2, 0.1;
  const ArmVector tau_contact =
      tau_held - JointTorquesOfWrench(robot_, arm(), q, X_ET_, InB(X_BT, F), &X_BT);
  est.Update(qa, tau_contact);
  EXPECT_LT((est.F_T_T() - F).norm(), 1e-9) << est.F_T_T().transpose();
  est.Reset();
  est.Update(qa, tau_contact);
  EXPECT_GT((est.F_T_T() - F).norm(), 2.0);  // the bias is gone again
}

// The low-pass is first order with the given cutoff, and the first sample starts it.
TEST_P(MotorTorqueWrenchModelTest, LowPassIsFirstOrderWithTheGivenCutoff) {
  std::mt19937 rng(16);
  MotorTorqueWrench est(robot_, arm_, X_ET_, g_B_);  // 10 Hz at 250 Hz by default
  const Eigen::VectorXd q = Pose(&rng, est.options());
  const ArmVector qa = ArmQ(robot_, arm(), q);
  est.SetRobotQ(q);
  Vector6 F;
  F << 10.0, 0.0, -20.0, 0.0, 0.5, 0.0;
  est.Update(qa, MotorTorques(robot_, arm(), q, X_ET_, g_B_, Vector6::Zero()));
  EXPECT_LT(est.F_T_T().norm(), 1e-9);
  const ArmVector tau = MotorTorques(robot_, arm(), q, X_ET_, g_B_, F);
  const double a = std::exp(-2.0 * M_PI * 10.0 * 0.004);
  for (int k = 1; k <= 25; ++k) {
    est.Update(qa, tau);
    EXPECT_LT((est.F_T_T() - (1.0 - std::pow(a, k)) * F).norm(), 1e-9) << "sample " << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Arms, MotorTorqueWrenchModelTest,
                         ::testing::Values(ArmCase{"yumi/yumi.urdf", "left"},
                                           ArmCase{"yumi/yumi.urdf", "right"},
                                           ArmCase{"irb140/irb140.urdf", "irb140"}),
                         [](const auto& info) {
                           return std::string(info.param.urdf).substr(
                                      0, std::string(info.param.urdf).find('/')) +
                                  "_" + info.param.arm;
                         });

// Near a singularity (IRB140 with its wrist stretched, q5 = 0: axes 4 and 6 aligned) the
// damped pseudoinverse stays finite and flags the lost direction.
TEST(MotorTorqueWrenchTest, SingularWristStaysFinite) {
  const RobotModel robot = LoadRobot("irb140/irb140.urdf");
  MotorTorqueWrench est(robot, 0, Isometry3::Identity(), Vector3(0, 0, -9.81));
  ArmVector q = ArmVector::Zero(6);
  q[1] = 0.3;
  q[2] = 0.2;
  est.Update(q, ArmVector::Constant(6, 1.0));
  EXPECT_LT(est.min_singular_value(), 1e-9);
  EXPECT_TRUE(est.F_T_T().allFinite());
  EXPECT_LT(est.F_T_T().norm(), 1e4);
}


StationModel Station(const std::string& body) {
  return CompileStation(ParseStationSpec("<station version=\"1\">" + body + "</station>",
                                         "test-station.xml", FC_SOURCE_DIR));
}

struct SimArmCase {
  const char* label;
  const char* robot_xml;
  const char* arm;        // "<robot>/<arm>"
  const char* tool_body;  // MuJoCo body of the tool link beyond the wrist sensor
  std::vector<double> forces;  // push magnitudes [N]
};

struct ForceLevelStats {
  double max_force_error = 0.0;      // |f_hat - f_true| [N], worst direction
  double max_point_error = 0.0;      // the same for the point-contact estimate at the CoM
  double max_torque_error = 0.0;     // |tau_hat - tau_true| at S [Nm]
  double max_angle_deg = 0.0;        // angle between f_hat and f_true
  double max_bound = 0.0;            // |ErrorBound| of the force components [N]
  double max_point_bound = 0.0;      // the same for the point-contact estimate [N]
  double max_weighted_error = 0.0;   // |f err| of the band-weighted estimate [N]
  double max_weighted_bound = 0.0;
};

class MotorTorqueWrenchSimTest : public ::testing::TestWithParam<SimArmCase> {};

// The arm is handed to the external controller and held still; a known force pushes on the
// tool link (xfrc_applied at its CoM, between ticks: a test may). The estimate, fed only
// from ReadArm and the controller's model, is compared with the wrist sensor's truth. Both
// are tared before each push, as a skill biases its sensor when it starts.
//
// Tolerance: joint friction at rest sits anywhere in the Coulomb band [-tau_c_max,
// -tau_c_min] (thesis 8.3, (8.5)), and the tare removes the value it had before the push,
// so the stuck friction changes by at most the full band width tau_c_max - tau_c_min per
// joint; through the estimator's map that is ErrorBound(width). The margin covers torque
// noise after the 10 Hz filter, the tool's motion and the interface delay.
TEST_P(MotorTorqueWrenchSimTest, EstimateFollowsTheWristSensorWithinTheFrictionBound) {
  const SimArmCase& c = GetParam();
  const auto cell = SimCell::Create(
      Station(std::string(c.robot_xml) + "<sensor name=\"wrist\" mount=\"" + c.arm + "\"/>"));
  SimCellData d(cell, 3);
  d.Start();
  const int arm = cell->FindArm(c.arm);
  const int sensor = cell->FindSensor("wrist");
  ASSERT_GE(arm, 0);
  ASSERT_GE(sensor, 0);
  const CellArm& ca = cell->arm(arm);
  const StationModel& st = cell->station();
  const RobotModel& robot = st.robots[ca.robot];
  const ArmModel& am = robot.arms[ca.arm];
  const int body = mj_name2id(d.mj_model(), mjOBJ_BODY, c.tool_body);
  ASSERT_GE(body, 0);

  // S on the flange (a wrist sensor's pose is given in the flange frame); the controller's
  // gravity in its base frame; T = S for the full-wrench estimate.
  const Isometry3 X_ES = st.spec.sensors[sensor].X_MS;
  const Vector3 g_B = st.spec.robots[ca.robot].X_WB.linear().transpose() * Vector3(0, 0, -9.81);
  MotorTorqueWrench est(robot, ca.arm, X_ES, g_B);
  // A point-contact estimate at the tool link's CoM, where the push acts (the thesis' prior
  // of zero contact torque, in its limit), with the flange's orientation.
  int tool_link = -1;
  Isometry3 X_EC = Isometry3::Identity();
  for (const JointModel& j : robot.joints)
    if (j.parent_link == am.flange_link && j.type == JointType::kFixed) {
      tool_link = j.child_link;
      X_EC.translation() = j.X_PJ * robot.links[tool_link].inertial.p_LCm;
    }
  ASSERT_GE(tool_link, 0);
  MotorTorqueWrenchOptions po;
  po.point_contact = true;
  MotorTorqueWrench point(robot, ca.arm, X_EC, g_B, po);

  ArmVector band(am.joints.size()), width(am.joints.size());
  for (size_t k = 0; k < am.joints.size(); ++k) {
    const DriveParams& p = robot.joints[am.joints[k]].drive;
    band[k] = std::max(std::abs(p.tau_c_min), std::abs(p.tau_c_max));
    width[k] = p.tau_c_max - p.tau_c_min;
  }
  // Gauss-Markov weights from the friction bands (thesis 8.2: R_e from the Coulomb levels).
  MotorTorqueWrenchOptions wo;
  wo.joint_sigma = band;
  MotorTorqueWrench weighted(robot, ca.arm, X_ES, g_B, wo);

  d.SetArmMode(arm, ArmMode::kExternal);
  ArmVector q_ref, qd_ref;
  d.HandoverReference(arm, &q_ref, &qd_ref);
  const ArmVector zero = ArmVector::Zero(q_ref.size());
  auto tick = [&]() {
    d.CommandArm(arm, q_ref, zero, zero);
    d.Tick();
    const ArmMeasurement& m = d.ReadArm(arm);
    est.Update(m.q, m.tau_ref);
    point.Update(m.q, m.tau_ref);
    weighted.Update(m.q, m.tau_ref);
  };
  for (int i = 0; i < 250; ++i) tick();
  // Untared: the model is the simulator's, so what remains is friction held at rest (and
  // the fingers' pose, which the estimator does not know).
  const Vector6 F_untared = est.F_T_T() - d.TrueFtRaw(sensor);
  std::printf("[%s] untared at rest: |f err| = %.2f N (bound %.2f N), |tau err| = %.3f Nm\n",
              c.label, F_untared.head<3>().norm(), est.ErrorBound(band).head<3>().norm(),
              F_untared.tail<3>().norm());
  EXPECT_LE(F_untared.head<3>().norm(), est.ErrorBound(band).head<3>().norm() + 0.5);

  const std::vector<Vector3> dirs = {Vector3(1, 0, 0), Vector3(0, -1, 0), Vector3(0, 0, 1),
                                     Vector3(0, 0, -1), Vector3(-1, 1, 1).normalized()};
  const double margin_f = 0.5, margin_tau = 0.05;
  const Vector3 resolvable = est.ResolvableForce(band).head<3>();
  std::printf("[%s] ResolvableForce along S's x, y, z at the held pose: %.1f %.1f %.1f N\n",
              c.label, resolvable[0], resolvable[1], resolvable[2]);
  for (const double f : c.forces) {
    ForceLevelStats s;
    for (const Vector3& dir : dirs) {
      d.TareFt(sensor);
      est.Tare();
      point.Tare();
      weighted.Tare();
      const Vector3 f_W = f * dir;
      for (int a = 0; a < 3; ++a) d.mutable_mj()->xfrc_applied[6 * body + a] = f_W[a];
      Vector6 F_hat = Vector6::Zero(), F_true = Vector6::Zero(), F_point = Vector6::Zero();
      Vector6 F_weighted = Vector6::Zero();
      const int settle = 250, avg = 50;
      for (int i = 0; i < settle + avg; ++i) {
        tick();
        if (i < settle) continue;
        F_hat += est.F_T_T() / avg;
        F_point += point.F_T_T() / avg;
        F_weighted += weighted.F_T_T() / avg;
        F_true += d.TrueFtRaw(sensor) / avg;
      }
      for (int a = 0; a < 3; ++a) d.mutable_mj()->xfrc_applied[6 * body + a] = 0.0;
      for (int i = 0; i < 125; ++i) tick();

      const Vector6 e = F_hat - F_true;
      const Vector6 bound = est.ErrorBound(width);
      for (int k = 0; k < 6; ++k)
        EXPECT_LE(std::abs(e[k]), bound[k] + (k < 3 ? margin_f : margin_tau))
            << c.label << " " << f << " N along " << dir.transpose() << ", component " << k;
      // The point-contact estimate at the CoM sees the same force (S and C share axes).
      const Vector3 e_point = F_point.head<3>() - F_true.head<3>();
      const Vector3 bound_point = point.ErrorBound(width).head<3>();
      for (int k = 0; k < 3; ++k)
        EXPECT_LE(std::abs(e_point[k]), bound_point[k] + margin_f)
            << c.label << " point contact, " << f << " N along " << dir.transpose();
      const Vector6 e_weighted = F_weighted - F_true;
      const Vector6 bound_weighted = weighted.ErrorBound(width);
      for (int k = 0; k < 6; ++k)
        EXPECT_LE(std::abs(e_weighted[k]), bound_weighted[k] + (k < 3 ? margin_f : margin_tau))
            << c.label << " weighted, " << f << " N along " << dir.transpose();
      // Direction: an error of at most b on a force of f > b turns it by at most asin(b / f).
      const double b = bound.head<3>().norm() + std::sqrt(3.0) * margin_f;
      const double cosang = F_hat.head<3>().dot(F_true.head<3>()) /
                            (F_hat.head<3>().norm() * F_true.head<3>().norm() + 1e-12);
      const double angle = std::acos(std::clamp(cosang, -1.0, 1.0));
      if (f > b) {
        EXPECT_LE(angle, std::asin(b / f))
            << c.label << " " << f << " N along " << dir.transpose() << ": " << F_hat.transpose()
            << " vs " << F_true.transpose();
      }
      s.max_force_error = std::max(s.max_force_error, e.head<3>().norm());
      s.max_point_error = std::max(s.max_point_error, e_point.norm());
      s.max_torque_error = std::max(s.max_torque_error, e.tail<3>().norm());
      s.max_angle_deg = std::max(s.max_angle_deg, angle * 180.0 / M_PI);
      s.max_bound = std::max(s.max_bound, bound.head<3>().norm());
      s.max_point_bound = std::max(s.max_point_bound, bound_point.norm());
      s.max_weighted_error = std::max(s.max_weighted_error, e_weighted.head<3>().norm());
      s.max_weighted_bound = std::max(s.max_weighted_bound, bound_weighted.head<3>().norm());
    }
    std::printf(
        "[%s] %5.0f N: max |f err| %5.2f N (bound %5.2f), point contact %5.2f N (bound %5.2f), "
        "weighted %5.2f N (bound %5.2f); max |tau err| %.3f Nm; max angle %.1f deg\n",
        c.label, f, s.max_force_error, s.max_bound, s.max_point_error, s.max_point_bound,
        s.max_weighted_error, s.max_weighted_bound, s.max_torque_error, s.max_angle_deg);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Robots, MotorTorqueWrenchSimTest,
    ::testing::Values(
        SimArmCase{"yumi", "<robot name=\"yumi\" urdf=\"resource:robots/yumi/yumi.urdf\"/>",
                   "yumi/left", "yumi/yumi_gripper_base_l", {5.0, 10.0, 20.0, 40.0}},
        SimArmCase{"irb140",
                   "<robot name=\"irb140\" urdf=\"resource:robots/irb140/irb140.urdf\"/>",
                   "irb140/irb140", "irb140/irb140_gripper_base", {5.0, 10.0, 20.0, 40.0, 150.0}}),
    [](const auto& info) { return std::string(info.param.label); });


}  // namespace
}  // namespace fc
