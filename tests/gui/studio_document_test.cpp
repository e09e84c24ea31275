// The station document without widgets: open, the edit commands (validated, undoable), the
// atomic save and the open/save round trip.

#include "app/studio_document.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "gui_test_env.h"

namespace fc::studio {
namespace {
namespace fs = std::filesystem;

const std::string kBox = std::string(FC_SOURCE_DIR) + "/projects/box-in-fixture";

const FrameSpec& Frame(const StudioDocument& d, const std::string& name) {
  for (const FrameSpec& f : d.spec().frames)
    if (f.name == name) return f;
  throw std::runtime_error("no frame " + name);
}

fs::path TempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("fc_gui_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

class StudioDocumentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::App();
    const EditResult r = doc.Open(kBox);
    ASSERT_TRUE(r.ok) << r.message;
  }
  StudioDocument doc;
};

TEST_F(StudioDocumentTest, OpensAProjectFolder) {
  EXPECT_EQ(doc.DisplayName(), "box-in-fixture");
  EXPECT_EQ(fs::path(doc.station_path()).filename(), "station.xml");
  EXPECT_EQ(doc.spec().parts.size(), 1u);
  EXPECT_EQ(doc.spec().frames.size(), 7u);
  EXPECT_FALSE(doc.dirty());
  ASSERT_NE(doc.model(), nullptr);
  EXPECT_EQ(doc.model()->robots.size(), 1u);
}

TEST_F(StudioDocumentTest, OpenRefusesABrokenFileAndKeepsTheDocument) {
  const fs::path dir = TempDir("broken");
  fs::create_directories(dir);
  {
    std::ofstream(dir / "station.xml") << "<station version=\"1\">\n  <part name=\"p\" mass=\"-1\"/>\n</station>\n";
  }
  const EditResult r = doc.Open((dir / "station.xml").string());
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.message.find("station.xml:2"), std::string::npos) << r.message;
  EXPECT_EQ(doc.DisplayName(), "box-in-fixture");
  fs::remove_all(dir);
}

TEST_F(StudioDocumentTest, MoveFrameUndoRedo) {
  const Isometry3 X0 = Frame(doc, "fixture_corner").X_AF;
  Isometry3 X = X0;
  X.translation().x() = 0.055;
  ASSERT_TRUE(doc.MoveFrame("fixture_corner", X).ok);
  EXPECT_DOUBLE_EQ(Frame(doc, "fixture_corner").X_AF.translation().x(), 0.055);
  EXPECT_TRUE(doc.dirty());
  doc.undo_stack()->undo();
  EXPECT_TRUE(Frame(doc, "fixture_corner").X_AF.isApprox(X0));
  EXPECT_FALSE(doc.dirty());
  doc.undo_stack()->redo();
  EXPECT_DOUBLE_EQ(Frame(doc, "fixture_corner").X_AF.translation().x(), 0.055);
  // the compiled model follows the spec
  EXPECT_DOUBLE_EQ(doc.model()->FindFrame("fixture_corner")->X_AF.translation().x(), 0.055);
}

TEST_F(StudioDocumentTest, AddRenameRemoveFrame) {
  FrameSpec f;
  f.name = "probe";
  f.attached_to = "gray_box";
  f.X_AF.translation() = Vector3(0.0, 0.0, 0.03);
  ASSERT_TRUE(doc.AddFrame(f).ok);
  EXPECT_EQ(doc.spec().frames.size(), 8u);
  // renaming a frame renames its references (frames on it, the assembly graph)
  ASSERT_TRUE(doc.RenameFrame("fixture_corner", "corner").ok);
  EXPECT_EQ(Frame(doc, "fixture_approach").attached_to, "corner");
  EXPECT_EQ(doc.spec().assembly.operations[0].target_frame, "corner");
  ASSERT_TRUE(doc.RemoveFrame("probe").ok);
  EXPECT_EQ(doc.spec().frames.size(), 7u);
  doc.undo_stack()->undo();
  doc.undo_stack()->undo();
  EXPECT_EQ(Frame(doc, "fixture_approach").attached_to, "fixture_corner");
  doc.undo_stack()->undo();
  EXPECT_EQ(doc.spec().frames.size(), 7u);
  EXPECT_FALSE(doc.dirty());
}

TEST_F(StudioDocumentTest, RefusedEditsNameTheFieldAndChangeNothing) {
  const std::string before = WriteStationSpec(doc.spec());
  struct Case {
    EditResult r;
    std::string field;
  };
  FrameSpec dup;
  dup.name = "box_grasp";
  const Case cases[] = {
      {doc.SetPartMass("gray_box", -0.5), "part[gray_box]/@mass"},
      {doc.SetPartMass("gray_box", 0.0), "part[gray_box]/@mass"},
      {doc.SetFrameAttachment("box_corner", "nowhere"), "frame[box_corner]/@attached_to"},
      {doc.RenameFrame("box_corner", "box_grasp"), "frame[box_corner]/@name"},
      {doc.AddFrame(dup), "frame[box_grasp]/@name"},
      // fixture_approach and the assembly graph hang on it
      {doc.RemoveFrame("fixture_corner"), "frame[fixture_approach]/@attached_to"},
      {doc.MoveFrame("no_such_frame", Isometry3::Identity()), "frame"},
  };
  for (const Case& c : cases) {
    EXPECT_FALSE(c.r.ok);
    EXPECT_EQ(c.r.field, c.field) << c.r.message;
    EXPECT_NE(c.r.message.find(c.field), std::string::npos) << c.r.message;
    EXPECT_NE(c.r.message.find("station.xml"), std::string::npos) << c.r.message;
  }
  // a reference problem names the line of the file the station came from
  EXPECT_NE(cases[5].r.message.find("station.xml:47:"), std::string::npos) << cases[5].r.message;
  EXPECT_EQ(WriteStationSpec(doc.spec()), before);
  EXPECT_FALSE(doc.dirty());
  EXPECT_EQ(doc.undo_stack()->count(), 0);
}

TEST_F(StudioDocumentTest, PartMassAndFixturePose) {
  ASSERT_TRUE(doc.SetPartMass("gray_box", 0.25).ok);
  EXPECT_DOUBLE_EQ(doc.spec().parts[0].mass, 0.25);
  const Isometry3 X_MF = XyzRpy(Vector3(0.01, -0.02, 0.0), Vector3(0.0, 0.0, 10.0 * M_PI / 180.0));
  ASSERT_TRUE(doc.SetFixturePose("tray", X_MF).ok);
  EXPECT_TRUE(doc.model()->FindFixture("tray")->X_MF.isApprox(X_MF));
  EXPECT_FALSE(doc.SetFixturePose("no_fixture", X_MF).ok);
  doc.undo_stack()->undo();
  doc.undo_stack()->undo();
  EXPECT_DOUBLE_EQ(doc.spec().parts[0].mass, 0.06);
}

TEST_F(StudioDocumentTest, SaveAsAndReloadGiveTheSameStation) {
  Isometry3 X = Frame(doc, "box_grasp").X_AF;
  X.translation().z() = 0.0231;
  ASSERT_TRUE(doc.MoveFrame("box_grasp", X).ok);
  ASSERT_TRUE(doc.SetPartMass("gray_box", 0.07).ok);
  const fs::path dir = TempDir("saveas");
  const EditResult r = doc.SaveAs(dir.string());
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_FALSE(doc.dirty());
  EXPECT_TRUE(fs::exists(dir / "project.xml"));      // the project came along
  EXPECT_TRUE(fs::exists(dir / "skills"));
  EXPECT_FALSE(fs::exists(dir / "station.xml.tmp"));
  StudioDocument again;
  const EditResult r2 = again.Open(dir.string());
  ASSERT_TRUE(r2.ok) << r2.message;
  EXPECT_EQ(WriteStationSpec(again.spec()), WriteStationSpec(doc.spec()));
  EXPECT_DOUBLE_EQ(again.spec().parts[0].mass, 0.07);
  // Save (in place) again after one more edit: the reload sees it
  ASSERT_TRUE(doc.SetPartMass("gray_box", 0.08).ok);
  ASSERT_TRUE(doc.Save().ok);
  ASSERT_TRUE(again.Open(dir.string()).ok);
  EXPECT_EQ(WriteStationSpec(again.spec()), WriteStationSpec(doc.spec()));
  fs::remove_all(dir);
}

TEST(StudioAutosave, EditsOfAKilledSessionAreRecoveredAsOneUndoableEdit) {
  testing::App();
  const fs::path dir = TempDir("crash");
  fs::copy(kBox, dir, fs::copy_options::recursive);
  const double saved_mass = [&] {
    StudioDocument d;
    EXPECT_TRUE(d.Open(dir.string()).ok);
    EXPECT_FALSE(d.has_recovery());
    return d.spec().parts[0].mass;
  }();
  // a session edits, autosaves and is killed before it saves
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    StudioDocument d;
    if (!d.Open(dir.string()).ok || !d.SetPartMass("gray_box", 0.0777).ok || !d.Autosave().ok) _exit(3);
    ::kill(::getpid(), SIGKILL);
    _exit(4);
  }
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the session was to be killed (exit " << WEXITSTATUS(status) << ")";
  EXPECT_TRUE(fs::exists(dir / ".station.xml.autosave"));

  StudioDocument doc;
  ASSERT_TRUE(doc.Open(dir.string()).ok);
  EXPECT_DOUBLE_EQ(doc.spec().parts[0].mass, saved_mass);   // the file as saved
  ASSERT_TRUE(doc.has_recovery());
  EXPECT_EQ(doc.recovery_time().size(), 19u) << doc.recovery_time();
  ASSERT_TRUE(doc.Recover().ok);
  EXPECT_DOUBLE_EQ(doc.spec().parts[0].mass, 0.0777);
  EXPECT_TRUE(doc.dirty());
  EXPECT_FALSE(doc.has_recovery());
  doc.undo_stack()->undo();                                  // back to the saved station
  EXPECT_DOUBLE_EQ(doc.spec().parts[0].mass, saved_mass);
  doc.undo_stack()->redo();
  ASSERT_TRUE(doc.Save().ok);                                // saved: the autosave goes
  EXPECT_FALSE(fs::exists(dir / ".station.xml.autosave"));
  StudioDocument again;
  ASSERT_TRUE(again.Open(dir.string()).ok);
  EXPECT_FALSE(again.has_recovery());
  EXPECT_DOUBLE_EQ(again.spec().parts[0].mass, 0.0777);
  fs::remove_all(dir);
}

TEST(StudioAutosave, NothingUnsavedRemovesItAndAnOlderAutosaveIsNotOffered) {
  testing::App();
  const fs::path dir = TempDir("autosave");
  fs::copy(kBox, dir, fs::copy_options::recursive);
  StudioDocument doc;
  ASSERT_TRUE(doc.Open(dir.string()).ok);
  EXPECT_EQ(doc.autosave_path(), (dir / ".station.xml.autosave").string());
  ASSERT_TRUE(doc.SetPartMass("gray_box", 0.06).ok);
  ASSERT_TRUE(doc.Autosave().ok);
  ASSERT_TRUE(fs::exists(doc.autosave_path()));
  // the autosave reads as a station (a comment says what it is)
  EXPECT_DOUBLE_EQ(LoadStationSpec(doc.autosave_path()).parts[0].mass, 0.06);
  doc.undo_stack()->undo();   // nothing unsaved any more
  ASSERT_TRUE(doc.Autosave().ok);
  EXPECT_FALSE(fs::exists(doc.autosave_path()));
  // an autosave older than the station file (saved since by other means) is not offered
  ASSERT_TRUE(doc.SetPartMass("gray_box", 0.06).ok);
  ASSERT_TRUE(doc.Autosave().ok);
  fs::last_write_time(dir / "station.xml", fs::last_write_time(doc.autosave_path()) + std::chrono::seconds(5));
  StudioDocument other;
  ASSERT_TRUE(other.Open(dir.string()).ok);
  EXPECT_FALSE(other.has_recovery());
  // discarding (the user let the edits go) removes it
  doc.DiscardAutosave();
  EXPECT_FALSE(fs::exists(doc.autosave_path()));
  fs::remove_all(dir);
}

TEST(StudioMath, RotationToRpyInvertsXyzRpy) {
  for (const Vector3& rpy : {Vector3(0.1, -0.4, 2.5), Vector3(M_PI, 0.0, 0.0), Vector3(-1.0, 1.2, -3.0)}) {
    const Matrix3 R = XyzRpy(Vector3::Zero(), rpy).linear();
    EXPECT_TRUE(XyzRpy(Vector3::Zero(), RotationToRpy(R)).linear().isApprox(R, 1e-12));
  }
}

}  // namespace
}  // namespace fc::studio

namespace fc::studio {
namespace {

// Thesis Fig. 6.4: the relation taken from the part moved into its assembled place. Placing
// the box so that its corner frame lies on the fixture's corner frame must make a target
// frame on the fixture where fixture_corner is (computed here from the nominal poses).
TEST(StudioRelationTest, ARelationIsDefinedByPlacingThePart) {
  testing::App();
  StudioDocument doc;
  ASSERT_TRUE(doc.Open(std::string(FC_SOURCE_DIR) + "/projects/box-in-fixture").ok);
  const StationModel& m = *doc.model();
  const FrameSpec* corner = m.FindFrame("box_corner");
  ASSERT_NE(corner, nullptr);
  ASSERT_EQ(corner->attached_to, "gray_box");
  const Isometry3 X_WP0 = m.FindPart("gray_box")->X_WP;
  const Isometry3 X_WC = m.NominalFramePose("fixture_corner");
  StudioDocument::RelationByPlacement r;
  r.part_frame = "box_corner";
  r.base = "corner_fixture";
  r.operation = "box_into_fixture";
  r.X_WP_placed = X_WC * corner->X_AF.inverse();   // box_corner on fixture_corner
  const int undo0 = doc.undo_stack()->count();
  const EditResult e = doc.DefineRelationByPlacement(r);
  ASSERT_TRUE(e.ok) << e.message;
  EXPECT_EQ(doc.undo_stack()->count(), undo0 + 1);
  const FrameSpec* t = doc.model()->FindFrame("corner_fixture_box_corner");
  ASSERT_NE(t, nullptr);
  EXPECT_EQ(t->attached_to, "corner_fixture");
  EXPECT_TRUE(doc.model()->NominalFramePose(t->name).isApprox(X_WC, 1e-9));
  const AssemblyOperationSpec& op = doc.spec().assembly.operations.at(0);
  EXPECT_EQ(op.id, "box_into_fixture");
  EXPECT_EQ(op.part_frame, "box_corner");
  EXPECT_EQ(op.target_frame, "corner_fixture_box_corner");
  EXPECT_TRUE(doc.model()->FindPart("gray_box")->X_WP.isApprox(X_WP0, 0.0));   // the box stays in its tray
  // a new operation when none is named; a tilted, shifted placement lands in the frame too
  StudioDocument::RelationByPlacement r2 = r;
  r2.operation.clear();
  r2.target_frame = "tilted_target";
  r2.X_WP_placed = Isometry3(Eigen::AngleAxisd(0.3, Vector3::UnitZ())) * r.X_WP_placed;
  ASSERT_TRUE(doc.DefineRelationByPlacement(r2).ok);
  EXPECT_TRUE(doc.model()->NominalFramePose("tilted_target").isApprox(r2.X_WP_placed * corner->X_AF, 1e-9));
  ASSERT_EQ(doc.spec().assembly.operations.size(), 2u);
  EXPECT_EQ(doc.spec().assembly.operations[1].id, "gray_box_onto_corner_fixture");
  EXPECT_EQ(doc.spec().assembly.operations[1].moved, "gray_box");
  // undo: the first relation again, then the station as opened
  doc.undo_stack()->undo();
  EXPECT_EQ(doc.model()->FindFrame("tilted_target"), nullptr);
  doc.undo_stack()->undo();
  EXPECT_EQ(doc.model()->FindFrame("corner_fixture_box_corner"), nullptr);
  EXPECT_EQ(doc.spec().assembly.operations.at(0).target_frame, "fixture_corner");
  // refusals name the field
  StudioDocument::RelationByPlacement bad = r;
  bad.part_frame = "fixture_corner";   // on the fixture, not on a part
  EditResult b = doc.DefineRelationByPlacement(bad);
  EXPECT_FALSE(b.ok);
  EXPECT_EQ(b.field, "assembly/operation[box_into_fixture]/@part_frame") << b.message;
  bad = r;
  bad.base = "no_such_fixture";
  b = doc.DefineRelationByPlacement(bad);
  EXPECT_FALSE(b.ok);
  EXPECT_EQ(b.field, "assembly/operation[box_into_fixture]/@base") << b.message;
  bad = r;
  bad.base = "tray";   // box_into_fixture puts the box into corner_fixture
  b = doc.DefineRelationByPlacement(bad);
  EXPECT_FALSE(b.ok);
  EXPECT_EQ(b.field, "assembly/operation[box_into_fixture]/@base") << b.message;
  bad = r;
  bad.target_frame = "tray";   // a fixture's name: the station's one namespace
  b = doc.DefineRelationByPlacement(bad);
  EXPECT_FALSE(b.ok);
  EXPECT_EQ(b.field, "frame[tray]/@name") << b.message;
  bad = r;
  bad.target_frame = "box_grasp";   // taken
  b = doc.DefineRelationByPlacement(bad);
  EXPECT_FALSE(b.ok);
  EXPECT_EQ(b.field, "frame[box_grasp]/@name") << b.message;
  EXPECT_EQ(doc.undo_stack()->index(), undo0);
}

}  // namespace
}  // namespace fc::studio
