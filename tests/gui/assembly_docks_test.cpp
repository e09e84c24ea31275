// The main window's "Assembly graph" and "Sequence" docks and the add-object dialogs, driven
// by clicks and keys under Qt's offscreen platform; screenshots are written as test
// artifacts and checked not blank (the node colours of each kind must show).

#include <cmath>
#include <filesystem>
#include <iostream>
#include <set>

#include <unistd.h>

#include <QAbstractItemView>
#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QGraphicsItem>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsView>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QTest>
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include "app/assembly_graph_view.h"
#include "app/assembly_tree.h"
#include "app/main_window.h"
#include "app/object_dialogs.h"
#include "app/sequence_panel.h"
#include "app/snapping.h"
#include "app/viewport.h"
#include "backend/sim/sim_cell.h"
#include "gui_test_env.h"
#include "station/mesh.h"

namespace fc::studio {
namespace {
namespace fs = std::filesystem;

const std::string kSnapfitGraph = std::string(FC_SOURCE_DIR) + "/projects/snapfit-graph-yumi/station.xml";

TEST(AssemblyTree, SnapfitGraphIsTheTreeOfFig62) {
  const StationSpec spec = LoadStationSpec(kSnapfitGraph);
  const AssemblyTree t = BuildAssemblyTree(spec);
  ASSERT_EQ(t.nodes.size(), 5u);
  ASSERT_EQ(t.edges.size(), 4u);
  using K = AssemblyTreeNode::Kind;
  auto node = [&](const std::string& n) -> const AssemblyTreeNode& {
    const int i = t.Find(n);
    EXPECT_GE(i, 0) << n;
    return t.nodes.at(i);
  };
  EXPECT_EQ(node("gray_box").kind, K::kPart);
  EXPECT_EQ(node("switch").kind, K::kPart);
  EXPECT_EQ(node("box_pocket").kind, K::kFixture);
  EXPECT_EQ(node("fixed_box").kind, K::kSubassembly);
  EXPECT_EQ(node("fixed_box").operation, "box_in_pocket");
  EXPECT_EQ(node("fixed_box").fixture, "box_pocket");
  EXPECT_EQ(t.nodes[t.root].kind, K::kProduct);
  EXPECT_EQ(t.nodes[t.root].name, "switch_in_box");
  EXPECT_EQ(t.nodes[t.root].operation, "snapfit");
  EXPECT_EQ(t.nodes[t.root].fixture, "box_pocket");   // done on the box, which is in the pocket
  EXPECT_EQ(t.depth, 2);
  // layout by hand: leaves in depth-first order (switch, gray_box, box_pocket) at slots 0, 1,
  // 2; fixed_box over its two, the root over switch and fixed_box
  EXPECT_DOUBLE_EQ(node("switch").x, 0.0);
  EXPECT_DOUBLE_EQ(node("gray_box").x, 1.0);
  EXPECT_DOUBLE_EQ(node("box_pocket").x, 2.0);
  EXPECT_DOUBLE_EQ(node("fixed_box").x, 1.5);
  EXPECT_DOUBLE_EQ(t.nodes[t.root].x, 0.75);
  EXPECT_EQ(node("gray_box").depth, 2);
  EXPECT_EQ(node("switch").depth, 1);
  // the moved parts' edges carry the relation
  int labelled = 0;
  for (const AssemblyTreeEdge& e : t.edges) {
    if (!e.moved) continue;
    ++labelled;
    if (t.nodes[e.child].name == "switch") {
      EXPECT_EQ(e.label, "snapfit: switch_centre = slot_seat (1 mm)");
    } else {
      EXPECT_EQ(t.nodes[e.child].name, "gray_box");
      EXPECT_EQ(e.label, "box_in_pocket: box_corner = pocket_corner (4.5 mm)");
    }
  }
  EXPECT_EQ(labelled, 2);
  // listed the other way round in the file, the tree is the same
  StationSpec swapped = spec;
  std::swap(swapped.assembly.operations[0], swapped.assembly.operations[1]);
  const AssemblyTree t2 = BuildAssemblyTree(swapped);
  ASSERT_EQ(t2.nodes.size(), 5u);
  EXPECT_EQ(t2.nodes[t2.root].name, "switch_in_box");
  EXPECT_EQ(t2.nodes[t2.Find("fixed_box")].kind, K::kSubassembly);
  // no operations: no tree
  EXPECT_EQ(BuildAssemblyTree(StationSpec()).root, -1);
}

// Distinct colours in a region of an image.
int Colours(const QImage& img, const QRect& r) {
  std::set<QRgb> c;
  for (int y = r.top(); y <= r.bottom(); y += 2)
    for (int x = r.left(); x <= r.right(); x += 2) c.insert(img.pixel(x, y));
  return static_cast<int>(c.size());
}
bool HasColour(const QImage& img, const QRect& r, const QColor& want) {
  for (int y = r.top(); y <= r.bottom(); ++y)
    for (int x = r.left(); x <= r.right(); ++x)
      if (img.pixelColor(x, y).rgb() == want.rgb()) return true;
  return false;
}

class AssemblyDocksTest : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::App();
    dir = fs::temp_directory_path() / ("fc_gui_docks_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    w = std::make_unique<MainWindow>(/*use_settings=*/false, /*interactive=*/false);
    w->document()->SetLibraryPath((dir / "library.db").string());
    w->resize(1600, 1000);
    ASSERT_TRUE(w->OpenProject(QString::fromStdString(kSnapfitGraph)).ok);
    w->show();
    w->activateWindow();
    ASSERT_TRUE(QTest::qWaitForWindowActive(w.get()));
    QApplication::processEvents();
  }
  void TearDown() override {
    w.reset();
    fs::remove_all(dir);
  }
  // Clicks the node of `name` in the assembly view.
  void ClickNode(const std::string& name) {
    AssemblyGraphPanel* g = w->assembly_graph();
    QGraphicsItem* node = nullptr;
    for (QGraphicsItem* i : g->scene()->items()) {
      auto* t = dynamic_cast<QGraphicsSimpleTextItem*>(i);
      if (t && t->text() == QString::fromStdString(name) && t->parentItem() &&
          (t->parentItem()->flags() & QGraphicsItem::ItemIsSelectable))
        node = t->parentItem();
    }
    ASSERT_NE(node, nullptr) << name;
    const QPoint p = g->view()->mapFromScene(node->sceneBoundingRect().center());
    ASSERT_TRUE(g->view()->viewport()->rect().contains(p)) << name;
    QTest::mouseClick(g->view()->viewport(), Qt::LeftButton, {}, p);
  }
  fs::path dir;
  std::unique_ptr<MainWindow> w;
};

TEST_F(AssemblyDocksTest, GraphDockDrawsTheTreeAndEditsIt) {
  AssemblyGraphPanel* g = w->assembly_graph();
  EXPECT_EQ(g->tree().nodes.size(), 5u);
  QStringList texts;
  for (QGraphicsItem* i : g->scene()->items())
    if (auto* t = dynamic_cast<QGraphicsSimpleTextItem*>(i)) texts << t->text();
  for (const char* s : {"switch_in_box", "fixed_box", "gray_box", "switch", "box_pocket", "in box_pocket", "product",
                        "subassembly", "fixture", "part", "snapfit", "box_in_pocket",
                        "switch_centre = slot_seat (1 mm)", "box_corner = pocket_corner (4.5 mm)"})
    EXPECT_TRUE(texts.contains(s)) << s;
  // the whole tree is in view
  const QRect shown = g->view()->mapFromScene(g->scene()->sceneRect()).boundingRect();
  EXPECT_TRUE(g->view()->viewport()->rect().adjusted(-2, -2, 2, 2).contains(shown));

  // click the subassembly: its operation; removing it is refused, the snapfit builds on it
  ClickNode("fixed_box");
  EXPECT_EQ(g->selected_operation(), "box_in_pocket");
  EXPECT_TRUE(g->remove_action()->isEnabled());
  const std::string before = WriteStationSpec(w->document()->spec());
  g->remove_action()->trigger();
  EXPECT_TRUE(w->status_message().contains("cannot remove operation 'box_in_pocket'")) << w->status_message().toStdString();
  EXPECT_TRUE(w->status_message().contains("assembly/operation[snapfit]/@base")) << w->status_message().toStdString();
  EXPECT_EQ(WriteStationSpec(w->document()->spec()), before);
  // the product's operation can go: the box in the pocket is the product then
  ClickNode("switch_in_box");
  EXPECT_EQ(g->selected_operation(), "snapfit");
  g->remove_action()->trigger();
  ASSERT_EQ(w->document()->spec().assembly.operations.size(), 1u);
  EXPECT_EQ(g->tree().nodes.size(), 3u);
  EXPECT_EQ(g->tree().nodes[g->tree().root].name, "switch_in_box");
  EXPECT_EQ(g->tree().nodes[g->tree().root].operation, "box_in_pocket");
  QTest::keyClick(w.get(), Qt::Key_Z, Qt::ControlModifier);   // undo
  EXPECT_EQ(WriteStationSpec(w->document()->spec()), before);
  EXPECT_EQ(g->tree().nodes.size(), 5u);

  // an operation added through its dialog shows up as a node
  OperationDialog d(w->document(), {}, w.get());
  d.field("id")->setText("switch_again");
  d.combo("moved")->setCurrentText("switch");
  d.combo("base")->setCurrentText("switch_tray");
  d.combo("part_frame")->setCurrentText("switch_centre");
  d.combo("target_frame")->setCurrentText("nowhere");
  d.combo("skill")->setCurrentText("snapfit");
  d.combo("sensor")->setCurrentText("table_ft");
  d.combo("grasp_frame")->setCurrentText("switch_grasp");
  d.combo("tool")->setCurrentText("gripper_left");
  d.show();
  QTest::mouseClick(d.findChild<QPushButton*>("ok"), Qt::LeftButton);
  EXPECT_TRUE(d.isVisible());   // refused, stays open
  EXPECT_TRUE(d.error().contains("relation/@target")) << d.error().toStdString();
  d.combo("target_frame")->setCurrentText("slot_seat");
  QTest::mouseClick(d.findChild<QPushButton*>("ok"), Qt::LeftButton);
  EXPECT_FALSE(d.isVisible()) << d.error().toStdString();
  EXPECT_EQ(d.result(), QDialog::Accepted);
  // it consumes the product so far: it makes the product now, over the snapfit's subassembly
  const AssemblyTree& t = g->tree();
  EXPECT_EQ(t.nodes[t.root].operation, "switch_again");
  EXPECT_EQ(t.nodes[t.root].name, "switch_in_box");
  ASSERT_GE(t.Find("snapfit"), 0);
  EXPECT_EQ(t.nodes[t.Find("snapfit")].kind, AssemblyTreeNode::Kind::kSubassembly);
  EXPECT_EQ(t.nodes[t.Find("snapfit")].parent, t.root);
  EXPECT_EQ(w->document()->spec().assembly.operations.back().tolerance, 0.001);
}

TEST_F(AssemblyDocksTest, SequenceDockGeneratesReordersAndPicksSkills) {
  SequencePanel* s = w->sequence();
  EXPECT_EQ(s->table()->rowCount(), 0);
  EXPECT_FALSE(s->up_action()->isEnabled());
  s->generate_action()->trigger();
  ASSERT_EQ(s->table()->rowCount(), 2) << s->status().toStdString();
  EXPECT_EQ(s->table()->item(0, 1)->text(), "box_in_pocket");
  EXPECT_EQ(s->table()->item(1, 1)->text(), "snapfit");
  ASSERT_NE(s->skill_combo(0), nullptr);
  EXPECT_EQ(s->skill_combo(0)->currentText(), "box_in_fixture");
  EXPECT_EQ(s->skill_combo(1)->currentText(), "snapfit");
  EXPECT_TRUE(s->status().contains("2 steps planned")) << s->status().toStdString();
  EXPECT_EQ(s->table()->item(1, 2)->text().toStdString(), "switch \u2192 fixed_box");

  // the snapfit cannot come first: refused, shown in the panel
  s->table()->setCurrentCell(1, 1);
  EXPECT_TRUE(s->up_action()->isEnabled());
  EXPECT_FALSE(s->down_action()->isEnabled());
  s->up_action()->trigger();
  EXPECT_TRUE(s->status().contains("'snapfit' cannot come before 'box_in_pocket'")) << s->status().toStdString();
  EXPECT_EQ(s->table()->item(0, 1)->text(), "box_in_pocket");

  // another skill for the box: picked in the combo with the keyboard
  QComboBox* c = s->skill_combo(0);
  const int want = c->findText("guarded_motion");
  ASSERT_GE(want, 0);
  c->showPopup();
  QAbstractItemView* list = c->view();
  const QModelIndex item = list->model()->index(want, 0);
  list->scrollTo(item);
  QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualRect(item).center());
  ASSERT_EQ(w->document()->sequence().steps.size(), 2u);
  EXPECT_EQ(w->document()->sequence().steps[0].skill, "guarded_motion") << s->status().toStdString();
  EXPECT_EQ(w->document()->spec().assembly.operations[0].skill, "guarded_motion");
  EXPECT_EQ(s->skill_combo(0)->currentText(), "guarded_motion");
  w->document()->undo_stack()->undo();
  EXPECT_EQ(s->skill_combo(0)->currentText(), "box_in_fixture");
  EXPECT_EQ(w->document()->spec().assembly.operations[0].skill, "box_in_fixture");

  // with the switch going into its own tray, the two are free: Down moves the box last
  AssemblyOperationSpec snap = w->document()->spec().assembly.operations[1];
  snap.base = "switch_tray";
  ASSERT_TRUE(w->document()->EditOperation("snapfit", snap).ok);
  EXPECT_TRUE(s->status().contains("changed since")) << s->status().toStdString();
  EXPECT_FALSE(s->up_action()->isEnabled());
  QTest::keyClick(w.get(), Qt::Key_F7);   // Generate
  EXPECT_FALSE(w->document()->sequence().stale);
  s->table()->setCurrentCell(0, 1);
  s->down_action()->trigger();
  EXPECT_EQ(s->table()->item(0, 1)->text(), "snapfit") << s->status().toStdString();
  EXPECT_EQ(s->table()->item(1, 1)->text(), "box_in_pocket");
  EXPECT_EQ(s->current_step(), 1);   // the moved step stays selected
  EXPECT_EQ(w->document()->spec().assembly.operations[0].id, "snapfit");
}

TEST_F(AssemblyDocksTest, AddActionsHaveShortcutsAndTheDialogsConvertUnits) {
  const std::pair<const char*, Qt::Key> keys[] = {{"add_robot", Qt::Key_R}, {"add_sensor", Qt::Key_S},
                                                  {"add_fixture", Qt::Key_X}, {"add_part", Qt::Key_P},
                                                  {"add_tool", Qt::Key_T}, {"add_material", Qt::Key_M}};
  for (const auto& [name, key] : keys) {
    QAction* a = w->action(name);
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->shortcut(), QKeySequence(Qt::CTRL | Qt::ALT | key)) << name;
    EXPECT_TRUE(a->toolTip().contains(QKeySequence(Qt::CTRL | Qt::ALT | key).toString())) << name;
  }
  for (const char* name : {"remove_selected", "add_operation", "generate_sequence"}) {
    ASSERT_NE(w->action(name), nullptr) << name;
    EXPECT_FALSE(w->action(name)->shortcut().isEmpty()) << name;
    EXPECT_FALSE(w->action(name)->toolTip().isEmpty()) << name;
  }

  // a part typed in mm and degrees: refused while the mass is negative, then added in SI
  AddObjectDialog d(w->document(), NewObjectKind::kPart, w.get());
  auto type = [&](const char* field, const QString& text) {
    QLineEdit* e = d.field(field);
    ASSERT_NE(e, nullptr) << field;
    e->selectAll();
    QTest::keyClick(e, Qt::Key_Backspace);
    QTest::keyClicks(e, text);
  };
  type("name", "cap");
  type("mass", "-0.02");
  type("x", "412.5");
  type("y", "-30");
  type("z", "12");
  type("yaw", "90");
  type("size_x", "24");
  type("size_y", "24");
  type("size_z", "10");
  type("unc_x", "1.5");
  d.combo("material")->setCurrentText("abs");
  d.show();
  QTest::mouseClick(d.findChild<QPushButton*>("ok"), Qt::LeftButton);
  EXPECT_TRUE(d.isVisible());
  EXPECT_TRUE(d.error().contains("part[cap]/@mass")) << d.error().toStdString();
  EXPECT_TRUE(d.field("mass")->styleSheet().contains("#ffe0e0"));
  EXPECT_EQ(w->document()->model()->FindPart("cap"), nullptr);
  {
    fs::create_directories(FC_GUI_ARTIFACT_DIR);
    const std::string path = std::string(FC_GUI_ARTIFACT_DIR) + "/add_part_refused.png";
    const QImage img = d.grab().toImage();
    ASSERT_TRUE(img.save(QString::fromStdString(path)));
    std::cout << "screenshot: " << path << "\n";
    EXPECT_GT(Colours(img, img.rect()), 20);
    EXPECT_TRUE(HasColour(img, img.rect(), QColor("#ffe0e0")));   // the refused field
  }
  type("x", "4x");
  QTest::mouseClick(d.findChild<QPushButton*>("ok"), Qt::LeftButton);
  EXPECT_TRUE(d.error().contains("x [mm]")) << d.error().toStdString();
  type("x", "412.5");
  type("mass", "0.02");
  QTest::mouseClick(d.findChild<QPushButton*>("ok"), Qt::LeftButton);
  ASSERT_FALSE(d.isVisible()) << d.error().toStdString();
  const PartSpec* p = w->document()->model()->FindPart("cap");
  ASSERT_NE(p, nullptr);
  EXPECT_NEAR((p->X_WP.translation() - Vector3(0.4125, -0.03, 0.012)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(RotationToRpy(p->X_WP.linear()).z(), M_PI / 2, 1e-12);
  ASSERT_EQ(p->shapes.size(), 1u);
  EXPECT_NEAR((p->shapes[0].size - Vector3(0.024, 0.024, 0.01)).norm(), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(p->uncertainty.xyz.x(), 0.0015);
  EXPECT_DOUBLE_EQ(p->mass, 0.02);

  // a material in N/mm is stored in N/m; a sensor's height in mm in m
  AddObjectDialog m(w->document(), NewObjectKind::kMaterial, w.get());
  m.field("name")->setText("rubber");
  m.field("stiffness")->setText("2.5");
  ASSERT_TRUE(m.Apply().ok) << m.error().toStdString();
  EXPECT_DOUBLE_EQ(w->document()->model()->Material("rubber").stiffness, 2500.0);
  AddObjectDialog sensor(w->document(), NewObjectKind::kSensor, w.get());
  sensor.field("name")->setText("wrist_ft");
  sensor.combo("mount")->setCurrentText("yumi/right");
  sensor.field("height")->setText("12");
  ASSERT_TRUE(sensor.Apply().ok) << sensor.error().toStdString();
  EXPECT_DOUBLE_EQ(w->document()->model()->FindSensor("wrist_ft")->height, 0.012);
  AddObjectDialog robot(w->document(), NewObjectKind::kRobot, w.get());
  robot.field("name")->setText("irb");
  robot.combo("urdf")->setCurrentText("resource:robots/irb120/irb120.urdf");
  robot.field("x")->setText("900");
  robot.field("yaw")->setText("180");
  ASSERT_TRUE(robot.Apply().ok) << robot.error().toStdString();
  EXPECT_DOUBLE_EQ(w->document()->spec().robots.back().X_WB.translation().x(), 0.9);
  EXPECT_EQ(w->document()->model()->robots.size(), 2u);
  // four edits, four undo steps back to the file
  for (int i = 0; i < 4; ++i) w->document()->undo_stack()->undo();
  EXPECT_FALSE(w->document()->dirty());

  // removing the selected object from the window: the sensor the pocket stands on is refused
  w->SelectItem({ItemKind::kSensor, "table_ft"});
  w->action("remove_selected")->trigger();
  EXPECT_TRUE(w->status_message().contains("fixture[box_pocket]/@mount")) << w->status_message().toStdString();
  EXPECT_NE(w->document()->model()->FindSensor("table_ft"), nullptr);
  w->SelectItem({ItemKind::kFixture, "box_tray"});
  w->action("remove_selected")->trigger();
  EXPECT_EQ(w->document()->model()->FindFixture("box_tray"), nullptr) << w->status_message().toStdString();
}

TEST_F(AssemblyDocksTest, SequenceDockSetsTheStepsSkillParameters) {
  SequencePanel* s = w->sequence();
  s->generate_action()->trigger();
  ASSERT_EQ(s->table()->rowCount(), 2) << s->status().toStdString();
  s->table()->setCurrentCell(1, 1);   // the snapfit
  QTableWidget* p = s->parameters();
  const SkillRecord rec = *w->document()->StepSkillRecord(1);
  ASSERT_EQ(p->rowCount(), static_cast<int>(rec.parameters.size()));
  int snap = -1;
  for (int i = 0; i < p->rowCount(); ++i)
    if (p->item(i, 0)->data(Qt::UserRole).toString() == "snap_force") snap = i;
  ASSERT_GE(snap, 0);
  EXPECT_EQ(p->item(snap, 1)->text(), "14");   // the library's default
  EXPECT_EQ(p->item(snap, 2)->text(), "N");
  EXPECT_EQ(p->item(snap, 3)->text(), "[5, 30]");
  EXPECT_FALSE(p->item(snap, 1)->font().bold());

  // typed into the value cell, as a user does
  p->setCurrentCell(snap, 1);
  p->editItem(p->item(snap, 1));
  QWidget* editor = QApplication::focusWidget();
  ASSERT_NE(editor, nullptr);
  QTest::keyClick(editor, Qt::Key_A, Qt::ControlModifier);
  QTest::keyClicks(editor, "18");
  QTest::keyClick(editor, Qt::Key_Return);
  QApplication::processEvents();
  const AssemblyOperationSpec* op = &w->document()->spec().assembly.operations[1];
  ASSERT_EQ(op->params.size(), 1u) << s->status().toStdString();
  EXPECT_EQ(op->params[0].name, "snap_force");
  EXPECT_EQ(op->params[0].value, "18");
  EXPECT_FALSE(w->document()->sequence().stale);   // replanned with it
  EXPECT_NE(w->document()->sequence().project_xml.find("snapfit_snapfit.xml"), std::string::npos);
  EXPECT_TRUE(p->item(snap, 1)->font().bold());
  EXPECT_EQ(p->item(snap, 1)->text(), "18");

  // out of range: refused with the planner's message, the cell shows 18 again
  const EditResult bad = s->SetParameter("snap_force", "45");
  EXPECT_FALSE(bad.ok);
  EXPECT_EQ(bad.field, "assembly/operation[snapfit]/skill/param[snap_force]/@value");
  EXPECT_TRUE(s->status().contains("45 is above max 30")) << s->status().toStdString();
  EXPECT_EQ(p->item(snap, 1)->text(), "18");
  EXPECT_EQ(w->document()->spec().assembly.operations[1].params[0].value, "18");

  // undo takes the default back; an empty cell does too
  w->document()->undo_stack()->undo();
  EXPECT_TRUE(w->document()->spec().assembly.operations[1].params.empty());
  EXPECT_EQ(p->item(snap, 1)->text(), "14");
  ASSERT_TRUE(s->SetParameter("snap_force", "20").ok);
  ASSERT_TRUE(s->SetParameter("snap_force", "").ok);
  EXPECT_TRUE(w->document()->spec().assembly.operations[1].params.empty());

  const fs::path out = FC_GUI_ARTIFACT_DIR;
  fs::create_directories(out);
  ASSERT_TRUE(s->SetParameter("snap_force", "18").ok);
  const std::string path = (out / "sequence_parameters.png").string();
  ASSERT_TRUE(s->grab().save(QString::fromStdString(path)));
  std::cout << "screenshot: " << path << "\n";
}

TEST_F(AssemblyDocksTest, AMeshIsImportedAsAPartWithItsMassAndMaterial) {
  // an STL in mm (a 30 x 20 x 12 mm block whose file origin is off its bottom centre)
  const fs::path stl = dir / "bracket.stl";
  WriteBinaryStl(stl.string(), Transform(MakeBox(Vector3(30, 20, 12)), Isometry3(Eigen::Translation3d(100, 50, 6))));
  ASSERT_NE(w->action("import_mesh"), nullptr);
  EXPECT_EQ(w->action("import_mesh")->shortcut(), QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_I));
  AddObjectDialog d(w->document(), NewObjectKind::kPart, w.get());
  d.field("name")->setText("bracket");
  d.field("mass")->setText("0.015");
  d.combo("material")->setCurrentText("abs");
  d.field("x")->setText("300");
  d.field("y")->setText("250");
  // a file that does not load: refused on the mesh field
  d.field("mesh")->setText((dir / "nosuch.stl").string().c_str());
  EXPECT_FALSE(d.Apply().ok);
  EXPECT_TRUE(d.error().contains("nosuch.stl")) << d.error().toStdString();
  EXPECT_TRUE(d.field("mesh")->styleSheet().contains("#ffe0e0"));
  d.field("mesh")->setText(QString::fromStdString(stl.string()));
  EXPECT_EQ(d.combo("mesh_units")->currentText(), "mm");
  EXPECT_EQ(d.combo("mesh_place")->currentText(), "bottom centre at the frame");
  const EditResult r = d.Apply();
  ASSERT_TRUE(r.ok) << r.message;
  const PartSpec* p = w->document()->model()->FindPart("bracket");
  ASSERT_NE(p, nullptr);
  ASSERT_EQ(p->shapes.size(), 1u);
  const ShapeSpec& g = p->shapes[0];
  EXPECT_EQ(g.kind, ShapeSpec::Kind::kMesh);
  EXPECT_DOUBLE_EQ(g.scale, 0.001);
  EXPECT_TRUE(g.size.isApprox(Vector3(0.03, 0.02, 0.012), 1e-9)) << g.size.transpose();
  // the bottom centre of its bounds at the part frame: the file's (100, 50, 0) mm moved to 0
  EXPECT_TRUE(g.X_BG.translation().isApprox(Vector3(-0.1, -0.05, 0.0), 1e-9)) << g.X_BG.translation().transpose();
  EXPECT_DOUBLE_EQ(p->mass, 0.015);
  EXPECT_EQ(p->material, "abs");
  // the simulated cell has it: its body weighs the mass; the viewport draws it
  const auto cell = SimCell::Create(*w->document()->model());
  const int body = mj_name2id(cell->mj(), mjOBJ_BODY, "part/bracket");
  ASSERT_GE(body, 0);
  EXPECT_NEAR(cell->mj()->body_mass[body], 0.015, 1e-12);
  w->SelectItem({ItemKind::kPart, "bracket"});
  w->viewport()->RenderNow();
  QApplication::processEvents();
  const fs::path out = FC_GUI_ARTIFACT_DIR;
  fs::create_directories(out);
  const std::string path = (out / "mesh_import.png").string();
  ASSERT_TRUE(w->grab().save(QString::fromStdString(path)));
  std::cout << "screenshot: " << path << "\n";
  // its vertices and face centres snap frames: the block's corners, bottom-centred
  const std::vector<Vector3> v = SnapPoints(w->document()->spec(), "bracket", SnapKind::kVertex);
  EXPECT_EQ(v.size(), 8u);
  bool corner = false;
  for (const Vector3& q : v) corner |= q.isApprox(Vector3(0.015, 0.01, 0.012), 1e-9);
  EXPECT_TRUE(corner);
  const std::vector<Vector3> c = SnapPoints(w->document()->spec(), "bracket", SnapKind::kFaceCentre);
  ASSERT_EQ(c.size(), 6u);   // its six planes (two triangles each)
  bool top = false;
  for (const Vector3& q : c) top |= q.isApprox(Vector3(0, 0, 0.012), 1e-9);
  EXPECT_TRUE(top);   // the top face's centre
  // undo removes it, as any add
  w->document()->undo_stack()->undo();
  EXPECT_EQ(w->document()->model()->FindPart("bracket"), nullptr);
}

TEST_F(AssemblyDocksTest, ScreenshotOfTheDocksIsNotBlank) {
  const fs::path out = FC_GUI_ARTIFACT_DIR;
  fs::create_directories(out);
  w->sequence()->generate_action()->trigger();
  ASSERT_EQ(w->sequence()->table()->rowCount(), 2);
  w->sequence()->table()->setCurrentCell(1, 1);
  ClickNode("fixed_box");
  QApplication::processEvents();
  const QImage img = w->grab().toImage();
  const std::string path = (out / "assembly_docks.png").string();
  ASSERT_TRUE(img.save(QString::fromStdString(path)));
  std::cout << "screenshot: " << path << "\n";
  AssemblyGraphPanel* g = w->assembly_graph();
  const QRect gr(g->view()->viewport()->mapTo(w.get(), QPoint(0, 0)), g->view()->viewport()->size());
  ASSERT_GT(gr.width(), 300);
  ASSERT_GT(gr.height(), 150);
  EXPECT_GT(Colours(img, gr), 40) << path;
  // each kind of node shows in its colour (assembly_graph_view.cpp's fills)
  for (const char* fill : {"#dce9f8", "#ececec", "#d4efd9"}) EXPECT_TRUE(HasColour(img, gr, QColor(fill))) << fill;
  // the selected subassembly is drawn selected (Qt's dashed outline); its fill still shows
  EXPECT_TRUE(HasColour(img, gr, QColor("#fcebc5")));
  SequencePanel* s = w->sequence();
  const QRect sr(s->table()->viewport()->mapTo(w.get(), QPoint(0, 0)), s->table()->viewport()->size());
  EXPECT_GT(Colours(img, sr), 10) << path;
  // the docks alone, at their size
  const std::string gpath = (out / "assembly_graph_dock.png").string();
  ASSERT_TRUE(g->grab().save(QString::fromStdString(gpath)));
  std::cout << "screenshot: " << gpath << "\n";
  const std::string spath = (out / "sequence_dock.png").string();
  ASSERT_TRUE(s->grab().save(QString::fromStdString(spath)));
  std::cout << "screenshot: " << spath << "\n";
}

}  // namespace
}  // namespace fc::studio
