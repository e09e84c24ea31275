// Tests of the simulated screw thread (station <thread>, SimCellData::ApplyThread): a heavy
// bolt standing on the table, a nut dropped onto its end and turned by an applied torque (a
// test may push bodies through xfrc_applied; the thread keeps its own share separate).
// Numbers are checked against the thread's geometry: pitch per turn, pilot, seat.

#include <gtest/gtest.h>

#include <cmath>

#include "backend/sim/sim_cell.h"
#include "station/errors.h"

namespace fc {
namespace {

constexpr double kPitch = 0.0015, kPilot = 0.002, kLength = 0.0048;

// A 1 kg bolt (a 60 mm square foot, its end 40 mm above the table) and a 12 mm square nut of
// 50 g whose bottom face is `dx` off the thread's axis and `gap` above the bolt's end.
StationModel ThreadStation(double dx, double gap) {
  const double end = 0.04;  // the bolt's end above its frame (at the table)
  std::string xml =
      "<station version=\"1\">"
      "<material name=\"steel\" stiffness=\"0\" damping=\"0\" friction=\"0.3\"/>"
      "<part name=\"bolt\" mass=\"1\" material=\"steel\" xyz=\"0.5 0 0.0\">"
      "<box size=\"0.06 0.06 0.02\" xyz=\"0 0 0.01\"/>"
      "<box size=\"0.03 0.03 0.0132\" xyz=\"0 0 0.0266\"/>"  // the seat at z = 33.2 mm
      "<cylinder radius=\"0.004\" length=\"0.0068\" xyz=\"0 0 0.0366\" collide=\"false\"/>"
      "</part>"
      "<part name=\"nut\" mass=\"0.05\" material=\"steel\" xyz=\"" +
      std::to_string(0.5 + dx) + " 0 " + std::to_string(end + gap + 0.004) +
      "\"><box size=\"0.012 0.012 0.008\"/></part>"
      "<thread name=\"t\" bolt=\"bolt\" nut=\"nut\" xyz=\"0 0 0.04\" rpy_deg=\"180 0 0\" "
      "nut_xyz=\"0 0 -0.004\" nut_rpy_deg=\"180 0 0\" pitch=\"" +
      std::to_string(kPitch) + "\" length=\"" + std::to_string(kLength) + "\" pilot=\"" +
      std::to_string(kPilot) +
      "\" capture_radius=\"0.0015\" face_radius=\"0.009\" stiffness=\"1e5\" "
      "radial_play=\"0.0003\" radial_stiffness=\"3e4\" tilt_stiffness=\"0.2\" "
      "running_torque=\"0.004\" friction=\"0.2\" mean_radius=\"0.0037\"/>"
      "</station>";
  return CompileStation(ParseStationSpec(xml, "thread-station.xml", FC_SOURCE_DIR));
}

// Ticks `samples` interface samples with torque tz about world z (down the thread's axis:
// A's z points down, so a negative world-z torque tightens) on the nut.
void Turn(SimCellData* d, int nut_body, double tz, int samples) {
  for (int k = 0; k < samples; ++k) {
    d->mutable_mj()->xfrc_applied[6 * nut_body + 5] = tz;
    d->Tick();
  }
  d->mutable_mj()->xfrc_applied[6 * nut_body + 5] = 0.0;
}

TEST(SimThreadTest, ANutOnTheAxisSlidesOverThePilotAndStopsWhereTheThreadStarts) {
  const auto cell = SimCell::Create(ThreadStation(0.0, 0.001));
  SimCellData d(cell, 1);
  d.Start();
  for (int k = 0; k < 250; ++k) d.Tick();
  const ThreadTruth& t = d.TrueThread(0);
  EXPECT_TRUE(t.engaged);
  // On the helix: depth - pilot = pitch * turns, plus the nut's weight (0.49 N) over the
  // flanks' 1e5 N/m (5 micrometres).
  EXPECT_NEAR(t.depth - kPilot - kPitch * t.turns, 0.49 / 1e5, 3e-6);
  // A real thread is self-locking; this one's friction is smoothed near zero speed (for the
  // explicit integration of a free nut), so the weight screws it in slowly: under 0.05 turns
  // in the second after the drop.
  EXPECT_GE(t.turns, 0.0);
  EXPECT_LT(t.turns, 0.05);
  EXPECT_LT(t.depth, kPilot + 0.05 * kPitch + 1e-5);
}

TEST(SimThreadTest, ANutOffTheAxisRestsOnTheBoltsEnd) {
  const auto cell = SimCell::Create(ThreadStation(0.0025, 0.001));
  SimCellData d(cell, 1);
  d.Start();
  for (int k = 0; k < 250; ++k) d.Tick();
  const ThreadTruth& t = d.TrueThread(0);
  EXPECT_FALSE(t.engaged);
  EXPECT_NEAR(t.depth, 0.0, 2e-5);  // on the end face, a pilot higher than a caught nut
}

TEST(SimThreadTest, TurningAdvancesOnePitchPerTurnUntilTheSeatThenClamps) {
  const auto cell = SimCell::Create(ThreadStation(0.0, 0.001));
  SimCellData d(cell, 1);
  d.Start();
  for (int k = 0; k < 250; ++k) d.Tick();
  const int nut = cell->FindPartBody("nut");
  // Turn two turns' worth, checking the helix on the way: depth - pilot = pitch * turns.
  const ThreadTruth& t = d.TrueThread(0);
  while (t.turns < 2.0) {
    Turn(&d, nut, -0.006, 5);
    ASSERT_LT(d.time(), 30.0) << "the nut does not turn";
    EXPECT_NEAR(t.depth - kPilot, kPitch * t.turns, 3e-5) << "at " << t.turns << " turns";
    EXPECT_LT(std::abs(t.clamp_force), 3.0);  // running free: the weight and the lead's share
  }
  // On to the seat (3.2 turns) and beyond: the nut stops, the thread loads up.
  Turn(&d, nut, -0.03, 2500);
  EXPECT_NEAR(t.depth, kPilot + kLength, 1e-4);
  EXPECT_GT(t.turns, kLength / kPitch);
  EXPECT_GT(t.clamp_force, 10.0);
  // The clamp holds the nut against a loosening torque below its friction: it stays put.
  const double turns = t.turns;
  Turn(&d, nut, 0.01, 250);
  EXPECT_NEAR(t.turns, turns, 0.01);
}

TEST(SimThreadTest, BadThreadsNameFileLineAndField) {
  auto parse = [](const std::string& thread) {
    ParseStationSpec(
        "<station version=\"1\">\n"
        "<material name=\"m\" stiffness=\"0\" damping=\"0\" friction=\"0.3\"/>\n"
        "<part name=\"a\" mass=\"1\" material=\"m\"><box size=\"0.01 0.01 0.01\"/></part>\n"
        "<part name=\"b\" mass=\"1\" material=\"m\"><box size=\"0.01 0.01 0.01\"/></part>\n" +
            thread + "\n</station>",
        "s.xml", ".");
  };
  try {
    parse("<thread name=\"t\" bolt=\"a\" nut=\"b\" pitch=\"-1\"/>");
    FAIL() << "negative pitch accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.xml:5"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("pitch"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse("<thread name=\"t\" bolt=\"a\" nut=\"a\"/>"), InputError);
  EXPECT_THROW(parse("<thread name=\"t\" bolt=\"a\" nut=\"b\" capture_radius=\"0.01\" "
                     "face_radius=\"0.005\"/>"),
               InputError);
  try {
    CompileStation(ParseStationSpec(
        "<station version=\"1\">\n"
        "<material name=\"m\" stiffness=\"0\" damping=\"0\" friction=\"0.3\"/>\n"
        "<part name=\"a\" mass=\"1\" material=\"m\"><box size=\"0.01 0.01 0.01\"/></part>\n"
        "<thread name=\"t\" bolt=\"a\" nut=\"missing\"/>\n</station>",
        "s.xml", "."));
    FAIL() << "unknown nut accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("thread[t]/@nut"), std::string::npos) << e.what();
  }
}

TEST(SimThreadTest, ThreadsEstimatedSensorsAndFlipsSurviveAWriteAndRead) {
  const StationModel a = ThreadStation(0.0, 0.001);
  StationSpec spec = a.spec;
  ForceEstimatorSpec x;
  x.name = "est";
  x.mount = "yumi/left";
  x.cutoff_hz = 7.0;
  spec.force_estimators.push_back(x);
  spec.parts[1].uncertainty.flip_z = true;  // the nut may lie either way round
  const StationSpec b = ParseStationSpec(WriteStationSpec(spec), "w.xml", FC_SOURCE_DIR);
  ASSERT_EQ(b.threads.size(), 1u);
  const ThreadSpec& t = b.threads[0];
  EXPECT_EQ(t.bolt, "bolt");
  EXPECT_EQ(t.nut, "nut");
  EXPECT_DOUBLE_EQ(t.pitch, kPitch);
  EXPECT_DOUBLE_EQ(t.pilot, kPilot);
  EXPECT_DOUBLE_EQ(t.radial_play, 0.0003);
  EXPECT_NEAR((t.X_NA.translation() - a.spec.threads[0].X_NA.translation()).norm(), 0.0, 1e-12);
  EXPECT_TRUE(t.X_NA.linear().isApprox(a.spec.threads[0].X_NA.linear(), 1e-9));
  ASSERT_EQ(b.force_estimators.size(), 1u);
  EXPECT_EQ(b.force_estimators[0].mount, "yumi/left");
  EXPECT_DOUBLE_EQ(b.force_estimators[0].cutoff_hz, 7.0);
  // a shape that is only seen keeps its flag
  ASSERT_EQ(b.parts[0].shapes.size(), 3u);
  EXPECT_FALSE(b.parts[0].shapes[2].collide);
  EXPECT_TRUE(b.parts[0].shapes[0].collide);
  EXPECT_TRUE(b.parts[1].uncertainty.flip_z);
  EXPECT_FALSE(b.parts[0].uncertainty.flip_z);
}

}  // namespace
}  // namespace fc

namespace fc {
namespace {

TEST(SimPartLatchTest, APartsLatchIsASpringLipThatTravelsWithThePart) {
  // A 50 g box dropped 5 mm onto the table with a latch on its side: the lip body is the
  // box's child on a preloaded slide, so it lands with the box and stays at its stop.
  const StationModel st = CompileStation(ParseStationSpec(
      "<station version=\"1\">"
      "<material name=\"abs\" stiffness=\"0\" damping=\"0\" friction=\"0.3\"/>"
      "<part name=\"box\" mass=\"0.05\" material=\"abs\" xyz=\"0.5 0 0.025\">"
      "<box size=\"0.04 0.04 0.04\"/>"
      "<latch name=\"lip\" xyz=\"0.021 0 0.01\" axis=\"-1 0 0\" stiffness=\"5000\" damping=\"2\" "
      "preload=\"2\" travel=\"0.002\" mass=\"0.001\">"
      "<capsule radius=\"0.0015\" length=\"0.008\" rpy_deg=\"90 0 0\"/></latch>"
      "</part></station>",
      "latch-station.xml", FC_SOURCE_DIR));
  ASSERT_EQ(st.spec.parts[0].latches.size(), 1u);
  // the writer keeps it
  const StationSpec back = ParseStationSpec(WriteStationSpec(st.spec), "w.xml", FC_SOURCE_DIR);
  ASSERT_EQ(back.parts[0].latches.size(), 1u);
  EXPECT_DOUBLE_EQ(back.parts[0].latches[0].preload, 2.0);
  const auto cell = SimCell::Create(st);
  const int lip = mj_name2id(cell->mj(), mjOBJ_BODY, "part/box/latch/lip");
  ASSERT_GE(lip, 0);
  EXPECT_EQ(cell->mj()->body_parentid[lip], cell->FindPartBody("box"));
  SimCellData d(cell, 1);
  d.Start();
  for (int k = 0; k < 100; ++k) d.Tick();
  const Isometry3 X_box = d.TruePartPose("box");
  EXPECT_NEAR(X_box.translation().z(), 0.02, 2e-4);  // landed
  const Isometry3 X_lip = X_box.inverse() * d.TrueBodyPose(lip);
  // at its stop, to within MuJoCo's soft joint limit (its solref is the stiffest allowed,
  // 2 time steps; the limit still gives 0.1 mm under the 2 N preload on a 1 g lip)
  EXPECT_NEAR((X_lip.translation() - Vector3(0.021, 0, 0.01)).norm(), 0.0, 2e-4);
  EXPECT_NEAR(X_lip.translation().y(), 0.0, 1e-6);  // and only along its axis
}

}  // namespace
}  // namespace fc
