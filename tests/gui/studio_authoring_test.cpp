// Authoring a station from an empty document and editing its assembly graph and operation
// sequence through StudioDocument (no widgets): every edit validated, undoable, and refused
// with the field it is about. Checked against the sample projects' station files and the
// planner run on them directly.

#include "app/studio_document.h"

#include <cmath>
#include <filesystem>
#include <functional>

#include <unistd.h>

#include <gtest/gtest.h>

#include "backend/library/assembly_planner.h"
#include "backend/library/default_library.h"
#include "backend/library/skill_library.h"
#include "gui_test_env.h"

namespace fc::studio {
namespace {
namespace fs = std::filesystem;

const std::string kBoxStation = std::string(FC_SOURCE_DIR) + "/projects/box-in-fixture/station.xml";
const std::string kSnapfitGraph = std::string(FC_SOURCE_DIR) + "/projects/snapfit-graph-yumi/station.xml";

fs::path TempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("fc_gui_author_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

Isometry3 Pose(double x, double y, double z, double roll_deg = 0, double pitch_deg = 0, double yaw_deg = 0) {
  return XyzRpy(Vector3(x, y, z), Vector3(roll_deg, pitch_deg, yaw_deg) * (M_PI / 180.0));
}

ShapeSpec Box(double sx, double sy, double sz, double x, double y, double z, const std::string& rgba) {
  ShapeSpec g;
  g.kind = ShapeSpec::Kind::kBox;
  g.size = Vector3(sx, sy, sz);
  g.X_BG = Pose(x, y, z);
  g.rgba = rgba;
  return g;
}

MaterialSpec Material(const std::string& name, double k, double d, double mu) {
  MaterialSpec m;
  m.name = name;
  m.stiffness = k;
  m.damping = d;
  m.friction = mu;
  return m;
}

FrameSpec Frame(const std::string& name, const std::string& on, const Isometry3& X_AF) {
  FrameSpec f;
  f.name = name;
  f.attached_to = on;
  f.X_AF = X_AF;
  return f;
}

#define ASSERT_OK(expr)                         \
  do {                                          \
    const EditResult r_ = (expr);               \
    ASSERT_TRUE(r_.ok) << #expr << ": " << r_.message; \
  } while (0)

// The box-in-fixture station of projects/box-in-fixture, edit by edit through the document.
void BuildBoxInFixture(StudioDocument* doc) {
  ASSERT_OK(doc->AddMaterial(Material("table", 0, 0, 0.5)));
  ASSERT_OK(doc->AddMaterial(Material("abs", 0, 0, 0.35)));
  ASSERT_OK(doc->AddMaterial(Material("fixture_alu", 1e4, 200, 0.3)));
  RobotPlacementSpec yumi;
  yumi.name = "yumi";
  yumi.urdf = "resource:robots/yumi/yumi.urdf";
  ASSERT_OK(doc->AddRobot(yumi));
  SensorSpec ft;
  ft.name = "table_ft";
  ft.mount = "world";
  ft.X_MS = Pose(0.38, 0.05, 0);
  ft.force_noise = 0.03;
  ft.torque_noise = 0.0008;
  ft.height = 0.03;
  ASSERT_OK(doc->AddSensor(ft));
  FixtureSpec corner;
  corner.name = "corner_fixture";
  corner.mount = "table_ft";
  corner.material = "fixture_alu";
  corner.shapes = {Box(0.1, 0.1, 0.008, 0, 0, 0.004, "0.7 0.72 0.75 1"),
                   Box(0.1, 0.01, 0.012, 0, -0.045, 0.014, "0.55 0.58 0.62 1"),
                   Box(0.01, 0.09, 0.012, 0.045, 0.005, 0.014, "0.55 0.58 0.62 1")};
  ASSERT_OK(doc->AddFixture(corner));
  FixtureSpec tray;
  tray.name = "tray";
  tray.material = "abs";
  tray.X_MF = Pose(0.34, 0.22, 0);
  const std::string blue = "0.2 0.35 0.6 1";
  tray.shapes = {Box(0.068, 0.01, 0.01, 0, 0.029, 0.005, blue), Box(0.068, 0.01, 0.01, 0, -0.029, 0.005, blue),
                 Box(0.01, 0.048, 0.01, 0.029, 0, 0.005, blue), Box(0.01, 0.048, 0.01, -0.029, 0, 0.005, blue)};
  ASSERT_OK(doc->AddFixture(tray));
  PartSpec box;
  box.name = "gray_box";
  box.mass = 0.06;
  box.material = "abs";
  box.X_WP = Pose(0.34, 0.22, 0.02);
  box.shapes = {Box(0.04, 0.04, 0.04, 0, 0, 0, "0.5 0.5 0.52 1")};
  box.uncertainty.xyz = Vector3(0.0025, 0.0025, 0);
  box.uncertainty.rpy = Vector3(0, 0, 3) * (M_PI / 180.0);
  ASSERT_OK(doc->AddPart(box));
  ASSERT_OK(doc->AddFrame(Frame("fixture_corner", "corner_fixture", Pose(0.04, -0.04, 0.008))));
  ASSERT_OK(doc->AddFrame(Frame("box_corner", "gray_box", Pose(0.02, -0.02, -0.02))));
  ASSERT_OK(doc->AddFrame(Frame("box_grasp", "gray_box", Pose(0, 0, 0.0225, 180))));
  ASSERT_OK(doc->AddFrame(Frame("box_above", "gray_box", Pose(0, 0, 0.0825, 180))));
  ASSERT_OK(doc->AddFrame(Frame("fixture_approach", "fixture_corner", Pose(-0.026, 0.026, 0.0505, 180))));
  ASSERT_OK(doc->AddFrame(Frame("fixture_above", "fixture_corner", Pose(-0.026, 0.026, 0.1005, 180))));
  ASSERT_OK(doc->AddFrame(Frame("fixture_retract", "fixture_corner", Pose(-0.02, 0.02, 0.11, 180))));
  ToolSpec gripper;
  gripper.name = "gripper_left";
  gripper.robot = "yumi";
  gripper.arm = "left";
  gripper.X_ET = Pose(0, 0, 0.1132);
  ASSERT_OK(doc->AddTool(gripper));
  // the assembly graph: one operation, the box's corner into the fixture's corner
  ASSERT_OK(doc->SetProduct("box_in_fixture"));
  AssemblyGraspSpec grasp;
  grasp.part = "gray_box";
  grasp.frame = "box_grasp";
  grasp.tool = "gripper_left";
  grasp.approach = 0.06;
  ASSERT_OK(doc->SetGrasp(grasp));
  AssemblyOperationSpec op;
  op.id = "box_into_fixture";
  op.moved = "gray_box";
  op.base = "corner_fixture";
  op.part_frame = "box_corner";
  op.target_frame = "fixture_corner";
  op.tolerance = 0.0005;
  op.skill = "box_in_fixture";
  op.sensor = "table_ft";
  op.start_offset = Vector3(-0.006, 0.006, 0.008);
  AssemblyBindSpec bf, bt;
  bf.frame = "f1";
  bf.to = "fixture_corner";
  bt.tool = "tool1";
  bt.to = "gripper_left";
  op.binds = {bf, bt};
  op.retract = "fixture_retract";
  ASSERT_OK(doc->AddOperation(op));
}

// The spec as a file holds it, without the lines (which differ between a written and a
// hand-written file).
std::string Text(const StationSpec& s) { return WriteStationSpec(s); }

class StudioAuthoringTest : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::App();
    dir = TempDir(::testing::UnitTest::GetInstance()->current_test_info()->name());
    library_path = (dir / "library.db").string();
    doc.SetLibraryPath(library_path);   // a fresh library, seeded from the default bundle
  }
  void TearDown() override { fs::remove_all(dir); }

  // The planner run directly on a station file (the independent computation).
  AssemblyPlan PlanFile(const StationSpec& spec, const std::string& name) {
    SkillLibrary lib = OpenLibrary(library_path);
    return PlanAssembly(CompileStation(spec), lib, name);
  }

  fs::path dir;
  std::string library_path;
  StudioDocument doc;
};

TEST_F(StudioAuthoringTest, BuildsBoxInFixtureFromEmptyGeneratesSavesAndReloads) {
  ASSERT_TRUE(doc.spec().robots.empty());
  ASSERT_TRUE(doc.spec().parts.empty());
  BuildBoxInFixture(&doc);
  if (HasFatalFailure()) return;

  // what was authored is the sample project's station, element for element
  const StationSpec file = LoadStationSpec(kBoxStation);
  EXPECT_EQ(Text(doc.spec()), Text(file));
  // the fixture corner in the world, by hand: sensor at (0.38, 0.05, 0), 30 mm high, the
  // fixture on its top, the corner at (0.04, -0.04, 0.008) on the fixture
  const Vector3 p_WC = doc.model()->NominalFramePose("fixture_corner").translation();
  EXPECT_NEAR((p_WC - Vector3(0.42, 0.01, 0.038)).norm(), 0.0, 1e-12) << p_WC.transpose();

  // the sequence: what the planner makes of the sample station file
  ASSERT_OK(doc.GenerateSequence());
  StationSpec file_here = file;
  file_here.source_file = doc.spec().source_file;   // the planned project names its station
  const AssemblyPlan want = PlanFile(file_here, doc.DisplayName());
  const AssemblySequence& seq = doc.sequence();
  ASSERT_EQ(seq.steps.size(), 1u);
  EXPECT_EQ(seq.steps[0].operation, "box_into_fixture");
  EXPECT_EQ(seq.steps[0].skill, "box_in_fixture");
  EXPECT_EQ(seq.steps[0].skill_version, 1);
  EXPECT_EQ(seq.steps[0].moved, "gray_box");
  EXPECT_EQ(seq.steps[0].base, "corner_fixture");
  EXPECT_EQ(seq.steps[0].text, want.steps[0]);
  EXPECT_EQ(seq.project_xml, want.project_xml);
  EXPECT_FALSE(seq.stale);
  EXPECT_NE(seq.project_xml.find("<skill arm=\"yumi/left\" file=\"skills/box_in_fixture.xml\" sensor=\"table_ft\">"),
            std::string::npos)
      << seq.project_xml;

  // save, reload, compare: the assembly graph survives the file, and plans the same again
  const fs::path out = dir / "authored";
  ASSERT_OK(doc.SaveAs(out.string()));
  EXPECT_FALSE(doc.dirty());
  StudioDocument again;
  again.SetLibraryPath(library_path);
  ASSERT_OK(again.Open((out / "station.xml").string()));
  EXPECT_EQ(Text(again.spec()), Text(doc.spec()));
  ASSERT_EQ(again.spec().assembly.operations.size(), 1u);
  EXPECT_EQ(again.spec().assembly.operations[0].binds.size(), 2u);
  EXPECT_EQ(again.spec().assembly.product, "box_in_fixture");
  ASSERT_OK(again.GenerateSequence());
  ASSERT_EQ(again.sequence().steps.size(), 1u);
  EXPECT_EQ(again.sequence().steps[0], seq.steps[0]);
}

TEST_F(StudioAuthoringTest, UndoRedoOfEveryNewEditKind) {
  BuildBoxInFixture(&doc);
  if (HasFatalFailure()) return;
  // each step: an edit that must succeed and change the station or its sequence; undo gives
  // back exactly the spec and sequence before, redo exactly the ones after
  struct Edit {
    const char* what;
    std::function<EditResult()> run;
  };
  RobotPlacementSpec irb;
  irb.name = "irb140";
  irb.urdf = "resource:robots/irb140/irb140.urdf";
  irb.X_WB = Pose(1.0, 0, 0, 0, 0, 180);
  SensorSpec wrist;
  wrist.name = "wrist_ft";
  wrist.mount = "irb140/irb140";
  ForceEstimatorSpec est;
  est.name = "left_est";
  est.mount = "yumi/left";
  est.cutoff_hz = 8;
  FixtureSpec plate;
  plate.name = "plate";
  plate.material = "fixture_alu";
  plate.X_MF = Pose(0.3, -0.2, 0);
  plate.shapes = {Box(0.05, 0.05, 0.005, 0, 0, 0.0025, "0.4 0.4 0.4 1")};
  PartSpec peg;
  peg.name = "peg";
  peg.mass = 0.02;
  peg.material = "abs";
  peg.X_WP = Pose(0.3, -0.2, 0.02);
  peg.shapes = {Box(0.01, 0.01, 0.03, 0, 0, 0, "0.9 0.2 0.2 1")};
  peg.uncertainty.xyz = Vector3(0.001, 0.001, 0);
  ToolSpec tool_right;
  tool_right.name = "gripper_right";
  tool_right.robot = "yumi";
  tool_right.arm = "right";
  tool_right.X_ET = Pose(0, 0, 0.1132);
  AssemblyGraspSpec grasp = doc.spec().assembly.grasps[0];
  grasp.approach = 0.08;
  AssemblyOperationSpec edited = doc.spec().assembly.operations[0];
  edited.id = "box_in_corner";
  edited.tolerance = 0.001;
  AssemblyOperationSpec second = edited;
  second.id = "box_again";
  second.after = {"box_in_corner"};

  const Edit edits[] = {
      {"AddMaterial", [&] { return doc.AddMaterial(Material("rubber", 2e3, 20, 0.9)); }},
      {"AddRobot", [&] { return doc.AddRobot(irb); }},
      {"AddSensor ft", [&] { return doc.AddSensor(wrist); }},
      {"AddSensor estimated", [&] { return doc.AddSensor(est); }},
      {"AddFixture", [&] { return doc.AddFixture(plate); }},
      {"AddPart", [&] { return doc.AddPart(peg); }},
      {"AddTool", [&] { return doc.AddTool(tool_right); }},
      {"RemoveObject tray", [&] { return doc.RemoveObject("tray"); }},
      {"RemoveObject wrist_ft", [&] { return doc.RemoveObject("wrist_ft"); }},
      {"GenerateSequence", [&] { return doc.GenerateSequence(); }},
      {"SetProduct", [&] { return doc.SetProduct("boxed"); }},
      {"SetGrasp", [&] { return doc.SetGrasp(grasp); }},
      {"EditOperation", [&] { return doc.EditOperation("box_into_fixture", edited); }},
      {"AddOperation", [&] { return doc.AddOperation(second); }},
      {"RemoveOperation", [&] { return doc.RemoveOperation("box_again"); }},
      {"GenerateSequence again", [&] { return doc.GenerateSequence(); }},
      {"SetOperationSkill", [&] { return doc.SetOperationSkill("box_in_corner", "guarded_motion"); }},
  };
  for (const Edit& e : edits) {
    SCOPED_TRACE(e.what);
    const std::string spec0 = Text(doc.spec());
    const AssemblySequence seq0 = doc.sequence();
    const int n = doc.undo_stack()->count();
    const EditResult r = e.run();
    ASSERT_TRUE(r.ok) << r.message;
    ASSERT_EQ(doc.undo_stack()->count(), n + 1);
    const std::string spec1 = Text(doc.spec());
    const AssemblySequence seq1 = doc.sequence();
    EXPECT_TRUE(spec1 != spec0 || !(seq1 == seq0));
    doc.undo_stack()->undo();
    EXPECT_EQ(Text(doc.spec()), spec0);
    EXPECT_TRUE(doc.sequence() == seq0);
    EXPECT_EQ(Text(doc.model()->spec), spec0);   // the model follows
    doc.undo_stack()->redo();
    EXPECT_EQ(Text(doc.spec()), spec1);
    EXPECT_TRUE(doc.sequence() == seq1);
  }
  // the effects, spot-checked
  EXPECT_EQ(doc.model()->robots.size(), 2u);
  EXPECT_EQ(doc.spec().robots[1].urdf, ResolvePath("resource:robots/irb140/irb140.urdf", ""));
  EXPECT_TRUE(fs::path(doc.spec().robots[1].urdf).is_absolute());
  EXPECT_EQ(doc.model()->FindFixture("tray"), nullptr);
  EXPECT_EQ(doc.model()->FindSensor("wrist_ft"), nullptr);
  EXPECT_NE(doc.model()->FindForceEstimator("left_est"), nullptr);
  EXPECT_DOUBLE_EQ(doc.spec().assembly.grasps[0].approach, 0.08);
  const AssemblyOperationSpec& op = doc.spec().assembly.operations.at(0);
  EXPECT_EQ(op.id, "box_in_corner");
  EXPECT_EQ(op.skill, "guarded_motion");
  // guarded_motion has one frame (f1) and one tool (tcp): tool1's binding did not fit, so the
  // planner binds them from the relation
  EXPECT_TRUE(op.binds.empty());
  ASSERT_EQ(doc.sequence().steps.size(), 1u);
  EXPECT_EQ(doc.sequence().steps[0].skill, "guarded_motion");
  EXPECT_NE(doc.sequence().project_xml.find("skills/guarded_motion.xml"), std::string::npos);
  EXPECT_EQ(doc.sequence().project_xml, PlanFile(doc.spec(), doc.DisplayName()).project_xml);
  // an ordinary edit after planning leaves the sequence, marked out of date; undo clears it
  ASSERT_OK(doc.SetPartMass("gray_box", 0.07));
  EXPECT_TRUE(doc.sequence().stale);
  doc.undo_stack()->undo();
  EXPECT_FALSE(doc.sequence().stale);
  // all the way back: the empty document
  while (doc.undo_stack()->canUndo()) doc.undo_stack()->undo();
  StudioDocument empty;
  EXPECT_EQ(Text(doc.spec()), Text(empty.spec()));
  EXPECT_TRUE(doc.sequence().Empty());
  EXPECT_FALSE(doc.dirty());
}

TEST_F(StudioAuthoringTest, ReorderingTheSequenceFollowsTheAssemblyGraph) {
  ASSERT_OK(doc.Open(kSnapfitGraph));
  ASSERT_OK(doc.GenerateSequence());
  ASSERT_EQ(doc.sequence().steps.size(), 2u);
  EXPECT_EQ(doc.sequence().steps[0].operation, "box_in_pocket");
  EXPECT_EQ(doc.sequence().steps[1].operation, "snapfit");
  EXPECT_EQ(doc.sequence().steps[1].skill, "snapfit");
  // the snapfit builds on the box in the pocket (its base is that result): refused
  const std::string spec0 = Text(doc.spec());
  const int n = doc.undo_stack()->count();
  EditResult r = doc.MoveSequenceStep(1, 0);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.field, "assembly/operation[snapfit]") << r.message;
  EXPECT_NE(r.message.find("'snapfit' cannot come before 'box_in_pocket'"), std::string::npos) << r.message;
  EXPECT_EQ(Text(doc.spec()), spec0);
  EXPECT_EQ(doc.undo_stack()->count(), n);
  EXPECT_FALSE(doc.MoveSequenceStep(0, 5).ok);

  // put the switch into its own tray instead: nothing orders the two any more
  AssemblyOperationSpec snap = doc.spec().assembly.operations[1];
  snap.base = "switch_tray";
  ASSERT_OK(doc.EditOperation("snapfit", snap));
  EXPECT_TRUE(doc.sequence().stale);
  EXPECT_FALSE(doc.MoveSequenceStep(1, 0).ok);   // out of date: generate first
  ASSERT_OK(doc.GenerateSequence());
  const AssemblySequence planned = doc.sequence();
  const std::string spec1 = Text(doc.spec());
  ASSERT_OK(doc.MoveSequenceStep(1, 0));
  ASSERT_EQ(doc.sequence().steps.size(), 2u);
  EXPECT_EQ(doc.sequence().steps[0].operation, "snapfit");
  EXPECT_EQ(doc.sequence().steps[1].operation, "box_in_pocket");
  // kept in the station: the operations in that order, which the planner follows
  EXPECT_EQ(doc.spec().assembly.operations[0].id, "snapfit");
  StationSpec by_hand = LoadStationSpec(kSnapfitGraph);
  by_hand.assembly.operations[1].base = "switch_tray";
  std::swap(by_hand.assembly.operations[0], by_hand.assembly.operations[1]);
  const AssemblyPlan want = PlanFile(by_hand, doc.DisplayName());
  EXPECT_EQ((std::vector<std::string>{"snapfit", "box_in_pocket"}), want.order);
  EXPECT_EQ(doc.sequence().steps[0].text, want.steps[0]);
  EXPECT_EQ(doc.sequence().steps[1].text, want.steps[1]);
  EXPECT_EQ(doc.sequence().project_xml, want.project_xml);
  // the snapfit's frames on the box are no longer re-expressed from the pocket
  EXPECT_NE(planned.project_xml, doc.sequence().project_xml);
  doc.undo_stack()->undo();
  EXPECT_EQ(Text(doc.spec()), spec1);
  EXPECT_TRUE(doc.sequence() == planned);
  doc.undo_stack()->redo();
  EXPECT_EQ(doc.sequence().steps[0].operation, "snapfit");
}

TEST_F(StudioAuthoringTest, RefusedEditsNameTheFieldAndChangeNothing) {
  BuildBoxInFixture(&doc);
  if (HasFatalFailure()) return;
  ASSERT_OK(doc.GenerateSequence());
  const std::string before = Text(doc.spec());
  const AssemblySequence seq_before = doc.sequence();
  const int n = doc.undo_stack()->count();

  PartSpec heavy;
  heavy.name = "p";
  heavy.mass = -1;
  heavy.material = "abs";
  PartSpec no_material = heavy;
  no_material.mass = 0.1;
  no_material.material = "gold";
  PartSpec clash = no_material;
  clash.name = "tray";
  RobotPlacementSpec bad_urdf;
  bad_urdf.name = "r2";
  bad_urdf.urdf = "resource:robots/none/none.urdf";
  ForceEstimatorSpec nose;
  nose.name = "nose_est";
  nose.mount = "yumi/nose";
  SensorSpec wrist;
  wrist.name = "w";
  wrist.mount = "yumi/third";
  FixtureSpec floating;
  floating.name = "floating";
  floating.mount = "nowhere";
  floating.material = "abs";
  ToolSpec tool;
  tool.name = "t";
  tool.robot = "yumi";
  tool.arm = "middle";
  AssemblyOperationSpec late = doc.spec().assembly.operations[0];
  late.id = "late";
  late.after = {"never"};
  AssemblyOperationSpec wrong_frame = late;
  wrong_frame.after.clear();
  wrong_frame.part_frame = "fixture_corner";   // not on the moved part
  struct Case {
    EditResult r;
    std::string field;    // the field (the end of it: the parser's paths start with station/)
    std::string mention;  // and a word the message must hold
  };
  const Case cases[] = {
      {doc.AddPart(heavy), "part[p]/@mass", "positive"},
      {doc.AddPart(no_material), "part[p]/@material", "gold"},
      {doc.AddPart(clash), "part[tray]/@name", "duplicated name"},
      {doc.AddMaterial(Material("abs", 1, 1, 0.1)), "material[abs]/@name", "duplicated name"},
      {doc.AddMaterial(Material("glue", -5, 1, 0.1)), "material[glue]/@stiffness", ">= 0"},
      {doc.AddRobot(bad_urdf), "robot[r2]/@urdf", "none.urdf"},
      {doc.AddSensor(nose), "sensor[nose_est]/@mount", "yumi/nose"},
      {doc.AddSensor(wrist), "sensor[w]/@mount", "yumi/third"},
      {doc.AddFixture(floating), "fixture[floating]/@mount", "nowhere"},
      {doc.AddTool(tool), "tool[t]/@arm", "middle"},
      // removing what something refers to names the referrer
      {doc.RemoveObject("table_ft"), "fixture[corner_fixture]/@mount", "cannot remove 'table_ft'"},
      {doc.RemoveObject("gray_box"), "frame[box_corner]/@attached_to", "cannot remove 'gray_box'"},
      {doc.RemoveObject("fixture_alu"), "fixture[corner_fixture]/@material", "cannot remove"},
      {doc.RemoveObject("gripper_left"), "assembly/grasp[gray_box]/@tool", "cannot remove"},
      {doc.RemoveObject("yumi"), "tool[gripper_left]/@robot", "cannot remove 'yumi'"},
      {doc.RemoveObject("nothing"), "name", "nothing"},
      {doc.RemoveGrasp("gray_box"), "assembly/operation[box_into_fixture]/@moved", "cannot remove the grasp"},
      {doc.AddOperation(late), "assembly/operation[late]/@after", "never"},
      {doc.AddOperation(wrong_frame), "assembly/operation[late]/relation/@frame", "not attached"},
      {doc.SetProduct(""), "assembly/@product", "product"},
      {doc.SetOperationSkill("box_into_fixture", "no_such_skill"), "assembly/operation[box_into_fixture]/skill/@name",
       "no_such_skill"},
      // the IRB140's skill on a YuMi station: the planner says what is missing
      {doc.SetOperationSkill("box_into_fixture", "estimate_grasp"),
       "assembly/operation[box_into_fixture]/skill/@name", "lacks"},
  };
  for (const Case& c : cases) {
    EXPECT_FALSE(c.r.ok) << c.field;
    EXPECT_TRUE(c.r.field.ends_with(c.field)) << c.r.field << " vs " << c.field << ": " << c.r.message;
    EXPECT_NE(c.r.message.find(c.field), std::string::npos) << c.r.message;
    EXPECT_NE(c.r.message.find(c.mention), std::string::npos) << c.r.message;
  }
  EXPECT_EQ(Text(doc.spec()), before);
  EXPECT_TRUE(doc.sequence() == seq_before);
  EXPECT_EQ(doc.undo_stack()->count(), n);
}

TEST_F(StudioAuthoringTest, GenerateReportsThePlannersRefusal) {
  StudioDocument d;
  d.SetLibraryPath(library_path);
  EditResult r = d.GenerateSequence();
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.field, "assembly");
  EXPECT_NE(r.message.find("no assembly operations"), std::string::npos) << r.message;
  EXPECT_EQ(d.undo_stack()->count(), 0);

  BuildBoxInFixture(&doc);
  if (HasFatalFailure()) return;
  // an operation without a skill or a mating: the planner offers the assembly skills the
  // station can run
  AssemblyOperationSpec op = doc.spec().assembly.operations[0];
  op.skill.clear();
  op.binds.clear();
  ASSERT_OK(doc.EditOperation("box_into_fixture", op));
  r = doc.GenerateSequence();
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.field, "assembly/operation[box_into_fixture]/skill");
  EXPECT_NE(r.message.find("box_in_fixture (fixture_corner)"), std::string::npos) << r.message;
  EXPECT_TRUE(doc.sequence().Empty());
  // among the list the document offers for the sequence's skill combos
  const std::vector<std::string> runnable = doc.RunnableSkills();
  EXPECT_NE(std::find(runnable.begin(), runnable.end(), "box_in_fixture"), runnable.end());
  EXPECT_EQ(std::find(runnable.begin(), runnable.end(), "estimate_grasp"), runnable.end());   // IRB140 only
  // with its mating the planner chooses the skill
  op.mating = "fixture_corner";
  ASSERT_OK(doc.EditOperation("box_into_fixture", op));
  ASSERT_OK(doc.GenerateSequence());
  ASSERT_EQ(doc.sequence().steps.size(), 1u);
  EXPECT_EQ(doc.sequence().steps[0].skill, "box_in_fixture");
  // naming it plans the same
  ASSERT_OK(doc.SetOperationSkill("box_into_fixture", "box_in_fixture"));
  ASSERT_EQ(doc.sequence().steps.size(), 1u);
  EXPECT_EQ(doc.sequence().steps[0].skill, "box_in_fixture");
}

}  // namespace
}  // namespace fc::studio
