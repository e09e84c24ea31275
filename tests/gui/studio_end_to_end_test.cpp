// Authoring a task the way a user does (issue 5): from an empty station, through the
// studio's own dialogs, panels and docks, add YuMi, a table F/T sensor, a corner fixture on
// it (a plate and two walls), the gray box, the frames and the gripper's tool; compose the
// three guarded motions of thesis 6.4 in the skill composer and add them to the library; add
// the assembly operation, generate the sequence (it takes the composed skill), save; then the
// saved station runs headless through `forcecell run` (planned from its assembly graph) and
// succeeds. Screenshots of the authored station, the composer and the sequence are saved.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <sstream>
#include <utility>

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QLineEdit>
#include <QTest>
#include <gtest/gtest.h>

#include "app/main_window.h"
#include "app/object_dialogs.h"
#include "app/property_panel.h"
#include "app/sequence_panel.h"
#include "app/skill_composer.h"
#include "app/skill_composer_widget.h"
#include "gui_test_env.h"

namespace fc::studio {
namespace {
namespace fs = std::filesystem;
using Fields = std::initializer_list<std::pair<const char*, const char*>>;

// Opens the add dialog of `kind`, types the fields and picks the combos as a user does, OK.
void Add(MainWindow* w, NewObjectKind kind, Fields fields, Fields combos = {}) {
  AddObjectDialog d(w->document(), kind, w);
  for (const auto& [name, text] : fields) {
    QLineEdit* e = d.field(name);
    ASSERT_NE(e, nullptr) << name;
    e->selectAll();
    QTest::keyClick(e, Qt::Key_Backspace);
    QTest::keyClicks(e, text);
  }
  for (const auto& [name, text] : combos) {
    QComboBox* c = d.combo(name);
    ASSERT_NE(c, nullptr) << name;
    c->setCurrentText(text);
  }
  const EditResult r = d.Apply();
  ASSERT_TRUE(r.ok) << NewObjectKindName(kind) << ": " << r.message;
}

// Selects `on`, adds a frame (Ctrl+F) and types its name and pose into the property panel.
void AddFrame(MainWindow* w, ItemKind on_kind, const char* on, Fields values) {
  w->SelectItem({on_kind, on});
  w->action("add_frame")->trigger();
  for (const auto& [name, text] : values) {
    QLineEdit* e = w->properties()->field(name);
    ASSERT_NE(e, nullptr) << name;
    e->setFocus();
    e->selectAll();
    QTest::keyClick(e, Qt::Key_Backspace);
    QTest::keyClicks(e, text);
    QTest::keyClick(e, Qt::Key_Return);
  }
}

std::string Shot(QWidget* w, const std::string& name) {
  QApplication::processEvents();
  const fs::path dir = FC_GUI_ARTIFACT_DIR;
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  EXPECT_TRUE(w->grab().save(QString::fromStdString(path)));
  std::cout << "screenshot: " << path << "\n";
  return path;
}

TEST(StudioEndToEndTest, AnEmptyStationIsAuthoredComposedPlannedSavedAndRunsHeadless) {
  testing::App();
  const fs::path dir = fs::temp_directory_path() / ("fc_gui_e2e_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string lib = (dir / "library.db").string();
  MainWindow w(/*use_settings=*/false, /*interactive=*/false);
  w.document()->SetLibraryPath(lib);
  w.composer()->SetLibrary(lib);
  w.resize(1600, 1000);
  w.show();
  QApplication::processEvents();
  ASSERT_TRUE(w.document()->spec().robots.empty());

  // the station, object by object (mm, degrees, N/mm in the dialogs)
  Add(&w, NewObjectKind::kMaterial, {{"name", "table"}, {"stiffness", "0"}, {"damping", "0"}, {"friction", "0.5"}});
  Add(&w, NewObjectKind::kMaterial, {{"name", "abs"}, {"stiffness", "0"}, {"damping", "0"}, {"friction", "0.35"}});
  Add(&w, NewObjectKind::kMaterial, {{"name", "fixture_alu"}, {"stiffness", "10"}, {"damping", "200"}, {"friction", "0.3"}});
  Add(&w, NewObjectKind::kRobot, {{"name", "yumi"}}, {{"urdf", "resource:robots/yumi/yumi.urdf"}});
  Add(&w, NewObjectKind::kSensor,
      {{"name", "table_ft"}, {"x", "380"}, {"y", "50"}, {"force_noise", "0.03"}, {"torque_noise", "0.0008"}, {"height", "30"}},
      {{"type", "ft"}, {"mount", "world"}});
  Add(&w, NewObjectKind::kFixture, {{"name", "corner_fixture"}, {"size_x", "100"}, {"size_y", "100"}, {"size_z", "8"}},
      {{"mount", "table_ft"}, {"material", "fixture_alu"}});
  // the corner's two walls: shapes added to the fixture
  Add(&w, NewObjectKind::kShape, {{"size_x", "100"}, {"size_y", "10"}, {"size_z", "12"}, {"y", "-45"}, {"z", "14"}},
      {{"object", "corner_fixture"}});
  Add(&w, NewObjectKind::kShape, {{"size_x", "10"}, {"size_y", "90"}, {"size_z", "12"}, {"x", "45"}, {"y", "5"}, {"z", "14"}},
      {{"object", "corner_fixture"}});
  Add(&w, NewObjectKind::kPart,
      {{"name", "gray_box"}, {"mass", "0.06"}, {"size_x", "40"}, {"size_y", "40"}, {"size_z", "40"}, {"x", "340"},
       {"y", "220"}, {"z", "20"}, {"unc_x", "2.5"}, {"unc_y", "2.5"}, {"unc_yaw", "3"}},
      {{"material", "abs"}});
  Add(&w, NewObjectKind::kTool, {{"name", "gripper_left"}, {"z", "113.2"}}, {{"arm", "yumi/left"}});
  if (::testing::Test::HasFatalFailure()) return;
  ASSERT_EQ(w.document()->spec().fixtures[0].shapes.size(), 3u);
  // the frames of the relation and the grasp, typed into the property panel
  AddFrame(&w, ItemKind::kFixture, "corner_fixture", {{"name", "fixture_corner"}, {"x", "40"}, {"y", "-40"}, {"z", "8"}});
  AddFrame(&w, ItemKind::kPart, "gray_box", {{"name", "box_corner"}, {"x", "20"}, {"y", "-20"}, {"z", "-20"}});
  AddFrame(&w, ItemKind::kPart, "gray_box", {{"name", "box_grasp"}, {"z", "22.5"}, {"roll", "180"}});
  AddFrame(&w, ItemKind::kFrame, "fixture_corner",
           {{"name", "fixture_retract"}, {"x", "-20"}, {"y", "20"}, {"z", "110"}, {"roll", "180"}});
  if (::testing::Test::HasFatalFailure()) return;
  for (const char* f : {"fixture_corner", "box_corner", "box_grasp", "fixture_retract"})
    ASSERT_NE(w.document()->model()->FindFrame(f), nullptr) << f;
  EXPECT_NEAR((w.document()->model()->NominalFramePose("fixture_corner").translation() - Vector3(0.42, 0.01, 0.038)).norm(),
              0.0, 1e-12);
  Shot(&w, "e2e_station.png");

  // the skill: three guarded motions in the composer's tables (mm/s, N), into the library
  SkillComposerWidget* c = w.composer();
  ASSERT_TRUE(c->SetStation(w.document()->spec()));
  SkillComposer* comp = c->composer();
  ASSERT_TRUE(comp->SetName("composed_box_in_fixture").ok);
  ASSERT_TRUE(comp->SetController({"z-controller", 10.0, 200.0, 0}).ok);
  ASSERT_TRUE(comp->SetController({"y-controller", 20.0, 600.0, 0}).ok);
  ActionTableModel* a = c->actions_model();
  ConstraintTableModel* k = c->constraints_model();
  auto set = [](QAbstractItemModel* m, int row, int col, const char* text) {
    return m->setData(m->index(row, col), QString(text), Qt::EditRole);
  };
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(c->AddAction().ok);
  const char* ids[] = {"z-search", "y-search", "x-search"};
  const char* dirs[] = {"-z", "-y", "+x"};
  const char* speeds[] = {"30", "40", "40"};
  const char* thresholds[] = {"3", "3", "-6"};
  for (int r = 0; r < 3; ++r) {
    ASSERT_TRUE(set(a, r, ActionTableModel::kId, ids[r]));
    ASSERT_TRUE(set(a, r, ActionTableModel::kDirection, dirs[r]));
    ASSERT_TRUE(set(a, r, ActionTableModel::kSpeed, speeds[r]));
    ASSERT_TRUE(set(a, r, ActionTableModel::kThreshold, thresholds[r]));
  }
  c->SelectAction(1);
  ASSERT_TRUE(comp->AddConstraint(1).ok);
  ASSERT_TRUE(set(k, 0, ConstraintTableModel::kValue, "3"));
  ASSERT_TRUE(set(k, 0, ConstraintTableModel::kController, "z-controller"));
  c->SelectAction(2);
  ASSERT_TRUE(comp->AddConstraint(2).ok);
  ASSERT_TRUE(comp->AddConstraint(2).ok);
  ASSERT_TRUE(set(k, 0, ConstraintTableModel::kDir, "z"));
  ASSERT_TRUE(set(k, 0, ConstraintTableModel::kValue, "2"));
  ASSERT_TRUE(set(k, 1, ConstraintTableModel::kDir, "y"));
  ASSERT_TRUE(set(k, 1, ConstraintTableModel::kValue, "3"));
  ASSERT_TRUE(set(k, 1, ConstraintTableModel::kController, "y-controller"));
  ASSERT_TRUE(comp->valid()) << comp->messages().front().text;
  int version = 0;
  ASSERT_TRUE(c->AddToLibrary(&version).ok) << c->status().toStdString();
  EXPECT_EQ(version, 1);
  if (auto* dock = w.findChild<QDockWidget*>("dock_skill_composer")) dock->raise();
  Shot(&w, "e2e_composer.png");

  // the assembly graph: the box's corner into the fixture's corner, with the composed skill
  {
    OperationDialog d(w.document(), {}, &w);
    d.field("id")->setText("box_into_fixture");
    d.combo("moved")->setCurrentText("gray_box");
    d.combo("base")->setCurrentText("corner_fixture");
    d.combo("part_frame")->setCurrentText("box_corner");
    d.combo("target_frame")->setCurrentText("fixture_corner");
    d.field("tolerance")->setText("0.5");
    ASSERT_GE(d.combo("skill")->findText("composed_box_in_fixture"), 0);   // runnable here
    d.combo("skill")->setCurrentText("composed_box_in_fixture");
    d.combo("sensor")->setCurrentText("table_ft");
    d.field("start_offset")->setText("-6 6 8");
    d.combo("grasp_frame")->setCurrentText("box_grasp");
    d.combo("tool")->setCurrentText("gripper_left");
    d.field("approach")->setText("60");
    const EditResult r = d.Apply();
    ASSERT_TRUE(r.ok) << r.message;
  }
  ASSERT_TRUE(w.document()->SetProduct("box_in_fixture").ok);
  // the sequence (F7)
  SequencePanel* s = w.sequence();
  s->generate_action()->trigger();
  ASSERT_EQ(w.document()->sequence().steps.size(), 1u) << s->status().toStdString();
  EXPECT_EQ(w.document()->sequence().steps[0].skill, "composed_box_in_fixture");
  if (auto* dock = w.findChild<QDockWidget*>("dock_sequence")) dock->raise();
  Shot(&w, "e2e_sequence.png");

  // saved into a folder: the station with its assembly graph
  const fs::path folder = dir / "authored";
  ASSERT_TRUE(w.SaveProjectAs(QString::fromStdString(folder.string())).ok);
  ASSERT_TRUE(fs::exists(folder / "station.xml"));

  // and run headless by the CLI, planned from the graph with the same library
  const fs::path out = dir / "run";
  const std::string cmd = std::string(FC_CLI_PATH) + " run " + folder.string() + " --out " + out.string() +
                          " --library " + lib + " --seed 1 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string output;
  char buf[4096];
  while (fgets(buf, sizeof buf, pipe)) output += buf;
  const int status = pclose(pipe);
  EXPECT_EQ(WEXITSTATUS(status), 0) << output;
  EXPECT_NE(output.find("composed_box_in_fixture v1 (sensor skill, table_ft)"), std::string::npos) << output;
  EXPECT_NE(output.find("succeeded"), std::string::npos) << output;
  std::ifstream report(out / "report.json");
  std::stringstream text;
  text << report.rdbuf();
  EXPECT_NE(text.str().find("\"success\": true"), std::string::npos) << output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fc::studio
