// Tests of the simulated cell: stiction, contact stiffness per material, interface delays,
// grasping. Every test fails on any MuJoCo warning (SimCellData::Tick throws).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <mujoco/mujoco.h>

#include "backend/sim/sim_cell.h"
#include "station/errors.h"
#include "station/mesh.h"

namespace fc {
namespace {

StationModel Station(const std::string& body) {
  return CompileStation(ParseStationSpec("<station version=\"1\">" + body + "</station>",
                                         "test-station.xml", FC_SOURCE_DIR));
}

const char* kYumi = "<robot name=\"yumi\" urdf=\"resource:robots/yumi/yumi.urdf\"/>";

// Servo gains zero (only the controller's gravity feed-forward remains) and a constant
// torque of `band_fraction` times the upper Coulomb band edge on joint 1 through tau_ffw,
// for `samples` interface samples. Returns the joints' motion.
ArmVector LoadJointOne(double band_fraction, int samples, const std::string& robot = kYumi) {
  const auto cell = SimCell::Create(Station(robot));
  SimCellData d(cell, 1);
  d.Start();
  const int arm = cell->FindArm("yumi/left");
  EXPECT_GE(arm, 0);
  d.SetArmMode(arm, ArmMode::kExternal);
  ServoGains g = d.Gains(arm);
  g.kp.setZero();
  g.kv.setZero();
  g.ki.setZero();
  d.SetGains(arm, g);
  ArmVector q_ref, qd_ref;
  d.HandoverReference(arm, &q_ref, &qd_ref);
  ArmVector tau = ArmVector::Zero(q_ref.size());
  tau[0] = band_fraction * cell->arm(arm).drive[0].tau_c_max;
  const ArmVector q0 = d.TrueQ(arm);
  for (int k = 0; k < samples; ++k) {
    d.CommandArm(arm, q_ref, ArmVector::Zero(q_ref.size()), tau);
    d.Tick();
  }
  return d.TrueQ(arm) - q0;
}

// YuMi, a 40 mm box on the table in front of its left arm, the gripper TCP as tool, and
// `extra` station elements.
std::string BoxStation(const std::string& extra = "") {
  return std::string(kYumi) +
         "<material name=\"abs\" stiffness=\"0\" damping=\"0\" friction=\"0.4\"/>"
         "<part name=\"box\" mass=\"0.05\" material=\"abs\" xyz=\"0.35 0.2 0.02\">"
         "<box size=\"0.04 0.04 0.04\"/></part>"
         "<tool name=\"g\" robot=\"yumi\" arm=\"left\" xyz=\"0 0 0.1132\"/>" + extra;
}

// Moves the gripper TCP (tool z down) in a straight line to (x, y, z).
void MoveTcp(SimCellData* d, int arm, const Vector3& p) {
  const Isometry3 X_ET = d->cell().station().FindTool("g")->X_ET;
  d->MoveL(arm, XyzRpy(p, Vector3(M_PI, 0, 0)), X_ET, 0.1, 1.0);
  while (!d->MotionDone(arm)) d->Tick();
}

// Goes down to the box of BoxStation and grips it (with an optional grasp offset).
void GripBox(SimCellData* d, int arm, const Isometry3& offset = Isometry3::Identity()) {
  MoveTcp(d, arm, Vector3(0.35, 0.2, 0.0425));
  d->SetGraspOffset(arm, offset);
  d->Grip(arm, "box");
  d->Tick();
  while (!d->GripperSettled(arm)) d->Tick();
  ASSERT_TRUE(d->Holding(arm));
}

// A joint loaded inside its Coulomb band (60 %) does not drift in 10 s of simulated time.
TEST(SimCellTest, JointInsideFrictionBandHoldsFor10Seconds) {
  const ArmVector drift = LoadJointOne(0.6, 2500);
  EXPECT_LT(std::abs(drift[0]), 1e-4) << "joint 1 crept " << drift[0] << " rad in 10 s";
  EXPECT_LT(drift.cwiseAbs().maxCoeff(), 2e-3);
}

// The same load at 150 % of the band makes the joint slide within half a second.
TEST(SimCellTest, JointOutsideFrictionBandMoves) {
  EXPECT_GT(LoadJointOne(1.5, 125)[0], 1e-3);
}

// An asymmetric band [-0.2, 0.6] Nm on joint 1: a load of +0.5 Nm is held, -0.5 Nm is not.
TEST(SimCellTest, AsymmetricFrictionBandHoldsOnlyInsideIt) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "fc_asym_yumi";
  fs::remove_all(dir);
  fs::copy(std::string(FC_SOURCE_DIR) + "/resources/robots/yumi", dir, fs::copy_options::recursive);
  std::ifstream in(dir / "yumi.urdf");
  std::stringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  const std::string band = "tau_c_min=\"-0.6\" tau_c_max=\"0.6\"";
  const size_t at = urdf.find(band);  // the first drive is yumi_joint_1_l
  ASSERT_NE(at, std::string::npos);
  ASSERT_LT(at, urdf.find("yumi_joint_2_l"));
  urdf.replace(at, band.size(), "tau_c_min=\"-0.2\" tau_c_max=\"0.6\"");
  std::ofstream(dir / "yumi.urdf") << urdf;
  const std::string robot = "<robot name=\"yumi\" urdf=\"" + (dir / "yumi.urdf").string() + "\"/>";
  // band_fraction scales tau_c_max = 0.6: +0.5 Nm and -0.5 Nm.
  EXPECT_LT(std::abs(LoadJointOne(5.0 / 6.0, 500, robot)[0]), 1e-4);
  EXPECT_LT(LoadJointOne(-5.0 / 6.0, 125, robot)[0], -1e-3);
}

// Push a heavy probe onto a surface with known forces and measure the deflection:
// k = dF / dz reproduces the material stiffness (thesis 7.3: foam to ~100 N/mm table).
class StiffnessTest : public ::testing::TestWithParam<double> {};

TEST_P(StiffnessTest, PushWithKnownForceGivesMaterialStiffness) {
  const double k = GetParam();
  const std::string xml =
      "<material name=\"m\" stiffness=\"" + std::to_string(k) + "\" damping=\"" +
      std::to_string(2.0 * std::sqrt(k * 0.3)) + "\" friction=\"0.5\"/>"
      "<material name=\"steel\" stiffness=\"0\" damping=\"0\" friction=\"0.5\"/>"
      "<fixture name=\"pad\" mount=\"world\" material=\"m\" xyz=\"0 0 0.08\">"
      "<box size=\"0.1 0.1 0.02\"/></fixture>"
      "<part name=\"probe\" mass=\"2\" material=\"steel\" xyz=\"0 0 0.1005\">"
      "<box size=\"0.03 0.03 0.02\"/></part>";
  const auto cell = SimCell::Create(Station(xml));
  SimCellData d(cell, 1);
  d.Start();
  const int body = cell->FindPartBody("probe");
  auto settle_z = [&](double push) {
    d.mutable_mj()->xfrc_applied[6 * body + 2] = -push;
    for (int i = 0; i < 500; ++i) d.Tick();
    return d.TruePartPose("probe").translation().z();
  };
  // Pushes that deflect the surface by 2 mm and 6 mm more than the probe's weight does.
  const double z1 = settle_z(0.002 * k);
  const double z2 = settle_z(0.006 * k);
  const double k_measured = 0.004 * k / (z1 - z2);
  EXPECT_NEAR(k_measured / k, 1.0, 0.05) << "k = " << k << " N/m, measured " << k_measured;
}

// foam 1 N/mm, mouse pad 10 N/mm, table 100 N/mm.
INSTANTIATE_TEST_SUITE_P(Materials, StiffnessTest, ::testing::Values(1e3, 1e4, 1e5));

// The table F/T sensor is the whole load path of its fixture: a known push on a part lying
// on the fixture shows in full in the reading (nothing bypasses the sensor, e.g. a contact
// between the fixture and the sensor housing).
TEST(SimCellTest, TableSensorMeasuresTheWholeLoadOnItsFixture) {
  const std::string xml =
      "<material name=\"m\" stiffness=\"1e4\" damping=\"200\" friction=\"0.5\"/>"
      "<material name=\"abs\" stiffness=\"0\" damping=\"0\" friction=\"0.5\"/>"
      "<sensor name=\"ft\" mount=\"world\" xyz=\"0.3 0 0\" height=\"0.03\"/>"
      "<fixture name=\"plate\" mount=\"ft\" material=\"m\">"
      "<box size=\"0.1 0.1 0.008\" xyz=\"0 0 0.004\"/></fixture>"
      "<part name=\"block\" mass=\"0.2\" material=\"abs\" xyz=\"0.3 0 0.0481\">"
      "<box size=\"0.03 0.03 0.02\"/></part>";
  const auto cell = SimCell::Create(Station(xml));
  SimCellData d(cell, 1);
  d.Start();  // tares the sensor with the block lying on the plate
  const int sensor = cell->FindSensor("ft");
  d.mutable_mj()->xfrc_applied[6 * cell->FindPartBody("block") + 2] = -10.0;
  for (int i = 0; i < 250; ++i) d.Tick();
  const Vector6 F = d.TrueFtRaw(sensor);
  EXPECT_NEAR(F[2], 10.0, 0.1);  // the push, on the robot side's sign convention
  EXPECT_NEAR(F.head<2>().norm(), 0.0, 0.05);
}

// A wrist sensor between flange and gripper feels a push on a gripped part: the reading is
// the wrench the environment applies to the tool side, at S, in S.
TEST(SimCellTest, WristSensorMeasuresAPushOnTheGrippedPart) {
  const auto cell = SimCell::Create(Station(BoxStation("<sensor name=\"wrist\" mount=\"yumi/left\"/>")));
  SimCellData d(cell, 1);
  d.Start();
  const int arm = cell->FindArm("yumi/left");
  GripBox(&d, arm);
  MoveTcp(&d, arm, Vector3(0.35, 0.2, 0.12));
  for (int i = 0; i < 100; ++i) d.Tick();
  const int sensor = cell->FindSensor("wrist");
  d.TareFt(sensor);  // the held box's weight
  const int body = cell->FindPartBody("box");
  const Vector3 f_W(2.0, 0.0, 5.0);  // at the box's centre of mass
  for (int c = 0; c < 3; ++c) d.mutable_mj()->xfrc_applied[6 * body + c] = f_W[c];
  for (int i = 0; i < 250; ++i) d.Tick();
  // Expected from the truth: the push in S, and its moment about S.
  const Isometry3 X_WS = d.TrueFlangePose(arm);  // S = E (no offset given)
  const Vector3 p_SC_W = Vector3(d.mj()->xipos[3 * body], d.mj()->xipos[3 * body + 1],
                                 d.mj()->xipos[3 * body + 2]) - X_WS.translation();
  const Vector3 f_S = X_WS.linear().transpose() * f_W;
  const Vector3 tau_S = X_WS.linear().transpose() * p_SC_W.cross(f_W);
  const Vector6 F = d.TrueFtRaw(sensor);
  EXPECT_LT((F.head<3>() - f_S).norm(), 0.15) << F.transpose();
  EXPECT_LT((F.tail<3>() - tau_S).norm(), 0.02) << F.transpose() << " vs " << tau_S.transpose();
}

TEST(SimCellTest, WristSensorWithoutAToolLinkIsAnInputError) {
  const StationModel st = Station(
      "<robot name=\"irb\" urdf=\"resource:robots/irb120/irb120.urdf\"/>"
      "<sensor name=\"w\" mount=\"irb/irb120\"/>");
  try {
    SimCell::Create(st);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("test-station.xml:1: sensor[w]/@mount"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(Station("<sensor name=\"w\" mount=\"nobody/left\"/>"), InputError);
}

// Commands reach the servo two samples after they are sent; measurements are one sample
// old (thesis 2.2: three samples in all).
TEST(SimCellTest, InterfaceDelaysSumToThreeSamples) {
  const auto cell = SimCell::Create(Station(kYumi));
  SimCellData d(cell, 1);
  d.Start();
  const int arm = cell->FindArm("yumi/left");
  d.SetArmMode(arm, ArmMode::kExternal);
  ArmVector q_ref, qd_ref;
  d.HandoverReference(arm, &q_ref, &qd_ref);
  const ArmVector zero = ArmVector::Zero(q_ref.size());
  ArmVector q_step = q_ref;
  q_step[0] += 0.01;
  d.CommandArm(arm, q_step, zero, zero);
  d.Tick();
  EXPECT_DOUBLE_EQ(d.QRefActive(arm)[0], q_ref[0]);
  d.CommandArm(arm, q_step, zero, zero);
  d.Tick();
  EXPECT_DOUBLE_EQ(d.QRefActive(arm)[0], q_ref[0]);
  d.CommandArm(arm, q_step, zero, zero);
  d.Tick();
  EXPECT_DOUBLE_EQ(d.QRefActive(arm)[0], q_step[0]);
  EXPECT_NEAR(d.ReadArm(arm).t, d.time() - cell->sample_time(), 1e-12);
}

// Encoder quantisation: measured positions are multiples of 2 pi / (2^bits * gear ratio).
TEST(SimCellTest, MeasuredPositionIsQuantised) {
  const auto cell = SimCell::Create(Station(kYumi));
  SimCellData d(cell, 1);
  d.Start();
  const int arm = cell->FindArm("yumi/left");
  const CellArm& a = cell->arm(arm);
  for (int k = 0; k < 7; ++k) {
    const double quantum =
        2 * M_PI / (std::ldexp(1.0, a.drive[k].encoder_bits) * a.drive[k].gear_ratio);
    const double counts = d.ReadArm(arm).q[k] / quantum;
    EXPECT_NEAR(counts, std::round(counts), 1e-6);
  }
}

// A gripped part follows the flange: the weld keeps the pose it had at closing.
TEST(SimCellTest, GripWeldsThePartAtItsClosingPose) {
  const auto cell = SimCell::Create(Station(BoxStation()));
  SimCellData d(cell, 1);
  d.Start();
  const int arm = cell->FindArm("yumi/left");
  GripBox(&d, arm);
  const Isometry3 X_EP0 = d.TrueFlangePose(arm).inverse() * d.TruePartPose("box");
  MoveTcp(&d, arm, Vector3(0.35, 0.15, 0.12));
  const Isometry3 X_EP1 = d.TrueFlangePose(arm).inverse() * d.TruePartPose("box");
  EXPECT_LT((X_EP1.translation() - X_EP0.translation()).norm(), 1e-4);
  EXPECT_GT(d.TruePartPose("box").translation().z(), 0.05);  // it was lifted
}

// The configured grasp offset moves the welded part by that much in its own frame.
TEST(SimCellTest, GraspOffsetShiftsTheWeldedPart) {
  const auto cell = SimCell::Create(Station(BoxStation()));
  auto grasp = [&](const Isometry3& offset) {
    SimCellData d(cell, 1);
    d.Start();
    const int arm = cell->FindArm("yumi/left");
    GripBox(&d, arm, offset);
    for (int i = 0; i < 50; ++i) d.Tick();
    return Isometry3(d.TrueFlangePose(arm).inverse() * d.TruePartPose("box"));
  };
  const Isometry3 X_EP = grasp(Isometry3::Identity());
  const Isometry3 offset = XyzRpy(Vector3(0, 0.004, 0), Vector3::Zero());
  const Isometry3 X_EP_off = grasp(offset);
  EXPECT_LT(((X_EP * offset).translation() - X_EP_off.translation()).norm(), 3e-4);
  EXPECT_GT((X_EP.translation() - X_EP_off.translation()).norm(), 3e-3);
}

TEST(SimCellTest, GripOnNothingIsReported) {
  const std::string xml = std::string(kYumi) +
      "<material name=\"abs\" stiffness=\"0\" damping=\"0\" friction=\"0.4\"/>"
      "<part name=\"box\" mass=\"0.05\" material=\"abs\" xyz=\"0.35 0.0 0.02\">"
      "<box size=\"0.04 0.04 0.04\"/></part>";
  const auto cell = SimCell::Create(Station(xml));
  SimCellData d(cell, 1);
  d.Start();
  const int arm = cell->FindArm("yumi/left");
  d.Grip(arm, "box");
  d.Tick();
  while (!d.GripperSettled(arm)) d.Tick();
  EXPECT_FALSE(d.Holding(arm));
}

TEST(SimCellTest, AMeshPartRestsLikeTheSameBoxAndHasItsMass) {
  // The same 40 x 30 x 20 mm block as an STL in mm (a mesh shape, scaled) and as a box: both
  // stand on the table at half their height, and the mesh part weighs its mass.
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("fc_mesh_part_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const Vector3 size_mm(40, 30, 20);
  WriteBinaryStl((dir / "block.stl").string(), Transform(MakeBox(size_mm), Isometry3(Eigen::Translation3d(0, 0, 10))));
  const auto rest_z = [&](const std::string& shape) {
    const std::string body = std::string(kYumi) +
                             "<material name=\"abs\" stiffness=\"0\" damping=\"0\" friction=\"0.4\"/>"
                             "<part name=\"block\" mass=\"0.03\" material=\"abs\" xyz=\"0.35 0.2 0.0\">" +
                             shape + "</part>";
    const StationModel st =
        CompileStation(ParseStationSpec("<station version=\"1\">" + body + "</station>", (dir / "station.xml").string(), dir.string()));
    const auto cell = SimCell::Create(st);
    SimCellData d(cell, 1);
    d.Start();
    for (int k = 0; k < 250; ++k) d.Tick();
    const int block = mj_name2id(cell->mj(), mjOBJ_BODY, "part/block");
    EXPECT_GE(block, 0);
    return std::pair<double, double>(d.TruePartPose("block").translation().z(), cell->mj()->body_mass[block]);
  };
  // the mesh's origin is at its bottom (file z from 0 to 20 mm); the box is centred
  const auto [z_mesh, m_mesh] = rest_z("<mesh file=\"block.stl\" scale=\"0.001\"/>");
  const auto [z_box, m_box] = rest_z("<box size=\"0.04 0.03 0.02\" xyz=\"0 0 0.01\"/>");
  EXPECT_NEAR(z_mesh, z_box, 2e-4);
  EXPECT_NEAR(z_mesh, 0.0, 5e-4);   // the part frame (the block's bottom) on the table
  EXPECT_NEAR(m_mesh, 0.03, 1e-9);
  EXPECT_NEAR(m_box, 0.03, 1e-9);
  std::filesystem::remove_all(dir);
}

TEST(SimCellTest, AMeshShapeIsParsedScaledAndWrittenBackRelative) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("fc_mesh_parse_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir / "meshes");
  WriteBinaryStl((dir / "meshes" / "plate.stl").string(), MakeBox(Vector3(100, 60, 8)));
  const std::string xml =
      "<station version=\"1\">\n<material name=\"steel\" stiffness=\"0\" damping=\"0\" friction=\"0.4\"/>\n"
      "<fixture name=\"plate\" mount=\"world\" material=\"steel\">\n"
      "  <mesh file=\"meshes/plate.stl\" scale=\"0.001\" xyz=\"0 0 0.004\"/>\n</fixture>\n</station>\n";
  const StationSpec spec = ParseStationSpec(xml, (dir / "station.xml").string(), dir.string());
  ASSERT_EQ(spec.fixtures[0].shapes.size(), 1u);
  const ShapeSpec& g = spec.fixtures[0].shapes[0];
  EXPECT_EQ(g.kind, ShapeSpec::Kind::kMesh);
  EXPECT_EQ(g.file, (dir / "meshes" / "plate.stl").string());
  EXPECT_TRUE(g.size.isApprox(Vector3(0.1, 0.06, 0.008), 1e-9)) << g.size.transpose();
  const std::string out = WriteStationSpec(spec);
  EXPECT_NE(out.find("<mesh file=\"meshes/plate.stl\" scale=\"0.001\""), std::string::npos) << out;
  EXPECT_NO_THROW(SimCell::Create(CompileStation(spec)));
  // a file that is not there: the element's line and field
  std::string bad = xml;
  bad.replace(bad.find("meshes/plate.stl"), 16, "meshes/nosuch.stl");
  try {
    ParseStationSpec(bad, (dir / "station.xml").string(), dir.string());
    FAIL() << "a missing mesh file was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("station.xml:4: station/fixture[plate]/mesh/@file"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fc
