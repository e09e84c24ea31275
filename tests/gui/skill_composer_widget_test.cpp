// The skill composer widget under Qt's offscreen platform: the three guarded motions of
// box-in-fixture typed into the action, constraint and declaration tables (display units:
// mm, mm/s, N), the state-machine view, live validation on a bad edit, undo and redo from
// the toolbar's stack, and screenshots (test artifacts, checked not blank).

#include "app/skill_composer_widget.h"

#include <filesystem>
#include <iostream>
#include <set>

#include <unistd.h>

#include <QComboBox>
#include <QGraphicsPathItem>
#include <QGraphicsScene>
#include <QPainter>
#include <QListWidget>
#include <QStyleOptionViewItem>
#include <QTableView>
#include <QTest>
#include <gtest/gtest.h>

#include "backend/library/skill_library.h"
#include "backend/library/station_capabilities.h"
#include "gui_test_env.h"

namespace fc::studio {
namespace {

namespace fs = std::filesystem;
const std::string kStockSkill = std::string(FC_SOURCE_DIR) + "/projects/box-in-fixture/skills/box_in_fixture.xml";

int Colours(const QImage& img) {
  std::set<QRgb> c;
  for (int y = 0; y < img.height(); y += 2)
    for (int x = 0; x < img.width(); x += 2) c.insert(img.pixel(x, y));
  return static_cast<int>(c.size());
}

QImage Screenshot(QWidget* w, const std::string& name) {
  QApplication::processEvents();
  const fs::path dir = FC_GUI_ARTIFACT_DIR;
  fs::create_directories(dir);
  const QImage img = w->grab().toImage();
  const std::string path = (dir / name).string();
  EXPECT_TRUE(img.save(QString::fromStdString(path))) << path;
  std::cout << "screenshot: " << path << "\n";
  return img;
}

class SkillComposerWidgetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::App();
    w = std::make_unique<SkillComposerWidget>();
    w->SetInteractive(false);
    w->resize(1280, 900);
    w->show();
    QApplication::processEvents();
  }
  // What typing `text` into a cell does (the delegate's editor commits through setData).
  bool Set(QAbstractItemModel* m, int row, int col, const QString& text) {
    return m->setData(m->index(row, col), text, Qt::EditRole);
  }
  QString Cell(QAbstractItemModel* m, int row, int col) { return m->data(m->index(row, col)).toString(); }
  std::unique_ptr<SkillComposerWidget> w;
};

TEST_F(SkillComposerWidgetTest, ComposeBoxInFixtureInTheTables) {
  ActionTableModel* a = w->actions_model();
  ConstraintTableModel* c = w->constraints_model();
  DeclarationTableModel* d = w->declarations_model();
  SkillComposer* comp = w->composer();
  // frames and tools in mm
  ASSERT_EQ(d->rowCount(), 2);   // f1, tool1
  ASSERT_TRUE(Set(d, 0, DeclarationTableModel::kX, "420"));
  ASSERT_TRUE(Set(d, 0, DeclarationTableModel::kY, "10"));
  ASSERT_TRUE(Set(d, 0, DeclarationTableModel::kZ, "38"));
  ASSERT_TRUE(Set(d, 1, DeclarationTableModel::kZ, "113.2"));
  EXPECT_NEAR(comp->spec().frames[0].X_RF.translation().x(), 0.420, 1e-15);
  EXPECT_NEAR(comp->spec().tools[0].X_ET.translation().z(), 0.1132, 1e-15);
  ASSERT_TRUE(comp->SetController({"z-controller", 10.0, 200.0, 0}).ok);
  ASSERT_TRUE(comp->SetController({"y-controller", 20.0, 600.0, 0}).ok);

  ASSERT_TRUE(w->AddAction().ok);
  ASSERT_TRUE(w->AddAction().ok);
  ASSERT_TRUE(w->AddAction().ok);
  ASSERT_EQ(a->rowCount(), 3);
  EXPECT_EQ(w->current_action(), 2);
  const char* ids[] = {"z-search", "y-search", "x-search"};
  const char* dirs[] = {"-z", "-y", "+x"};
  const char* speeds[] = {"30", "40", "40"};
  const char* thresholds[] = {"3", "3", "-6"};
  for (int r = 0; r < 3; ++r) {
    ASSERT_TRUE(Set(a, r, ActionTableModel::kId, ids[r])) << a->last_error().toStdString();
    ASSERT_TRUE(Set(a, r, ActionTableModel::kDirection, dirs[r]));
    ASSERT_TRUE(Set(a, r, ActionTableModel::kSpeed, speeds[r]));
    ASSERT_TRUE(Set(a, r, ActionTableModel::kThreshold, thresholds[r]));
  }
  EXPECT_EQ(Cell(a, 0, ActionTableModel::kSpeed), "30 mm/s");
  EXPECT_EQ(Cell(a, 2, ActionTableModel::kUntil), QString("F_x \u2264 -6 N"));
  // y-search keeps F_z = 3 N
  w->SelectAction(1);
  ASSERT_TRUE(comp->AddConstraint(1).ok);
  ASSERT_EQ(c->action(), 1);
  ASSERT_EQ(c->rowCount(), 1);
  ASSERT_TRUE(Set(c, 0, ConstraintTableModel::kValue, "3"));
  ASSERT_TRUE(Set(c, 0, ConstraintTableModel::kController, "z-controller"));
  // x-search keeps F_z = 2 N and F_y = 3 N
  w->SelectAction(2);
  ASSERT_TRUE(comp->AddConstraint(2).ok);
  ASSERT_TRUE(comp->AddConstraint(2).ok);
  ASSERT_EQ(c->rowCount(), 2);
  ASSERT_TRUE(Set(c, 0, ConstraintTableModel::kDir, "z"));
  ASSERT_TRUE(Set(c, 0, ConstraintTableModel::kValue, "2"));
  ASSERT_TRUE(Set(c, 1, ConstraintTableModel::kDir, "y"));
  ASSERT_TRUE(Set(c, 1, ConstraintTableModel::kValue, "3"));
  ASSERT_TRUE(Set(c, 1, ConstraintTableModel::kController, "y-controller"));
  EXPECT_EQ(Cell(a, 2, ActionTableModel::kForces), "F_z = 2 N (z-controller), F_y = 3 N (y-controller)");

  ASSERT_TRUE(comp->valid()) << comp->messages().front().text;
  // the skill loader reads the composed XML as the stock skill's machine
  const StateMachine stock = GenerateStateMachine(LoadSkillSpec(kStockSkill));
  const StateMachine got = GenerateStateMachine(*ParseSkillSpecString(comp->Xml(), "w.xml").spec);
  ASSERT_EQ(got.states.size(), stock.states.size());
  for (size_t i = 0; i < stock.states.size(); ++i) {
    for (int o = 0; o < 6; ++o) {
      EXPECT_EQ(got.states[i].outputs[o].kind, stock.states[i].outputs[o].kind) << i << " " << o;
      EXPECT_NEAR(got.states[i].outputs[o].value, stock.states[i].outputs[o].value, 1e-12) << i << " " << o;
      EXPECT_NEAR(got.states[i].outputs[o].M, stock.states[i].outputs[o].M, 1e-9);
    }
    EXPECT_NEAR(got.states[i].transitions[0].when.threshold, stock.states[i].transitions[0].when.threshold, 1e-12);
    EXPECT_EQ(got.states[i].transitions[0].target, stock.states[i].transitions[0].target);
    EXPECT_LT((got.states[i].X_RF1.matrix() - stock.states[i].X_RF1.matrix()).norm(), 1e-12);
  }
  // the state-machine view: three boxes, arrows labelled with the conditions, in order
  StateMachineView* v = w->machine_view();
  EXPECT_EQ(v->state_items(), 3);
  QStringList want;
  for (const SkillState& s : stock.states) want << QString::fromStdString(s.transitions[0].when.Describe());
  EXPECT_EQ(v->arrow_labels(), want);
  EXPECT_EQ(want.front(), "F_z >= 3.00 N");
  ASSERT_EQ(w->messages_view()->count(), 1);
  EXPECT_TRUE(w->messages_view()->item(0)->text().startsWith("Valid")) << w->messages_view()->item(0)->text().toStdString();

  const QImage img = Screenshot(w.get(), "skill_composer.png");
  EXPECT_GT(Colours(img), 150);
  // the state-machine view is drawn (not the window background)
  const QImage view = v->grab().toImage();
  EXPECT_GT(Colours(view), 40);

  // the direction, frame and controller cells edit with combo boxes of what there is
  {
    ChoiceDelegate delegate;
    QStyleOptionViewItem opt;
    std::unique_ptr<QWidget> e(delegate.createEditor(w.get(), opt, a->index(0, ActionTableModel::kDirection)));
    auto* box = qobject_cast<QComboBox*>(e.get());
    ASSERT_NE(box, nullptr);
    EXPECT_EQ(box->count(), 12);
    delegate.setEditorData(box, a->index(0, ActionTableModel::kDirection));
    EXPECT_EQ(box->currentText(), "-z");
    std::unique_ptr<QWidget> f(delegate.createEditor(w.get(), opt, c->index(1, ConstraintTableModel::kController)));
    ASSERT_NE(qobject_cast<QComboBox*>(f.get()), nullptr);
    EXPECT_EQ(qobject_cast<QComboBox*>(f.get())->count(), 2);
    std::unique_ptr<QWidget> g(delegate.createEditor(w.get(), opt, a->index(0, ActionTableModel::kSpeed)));
    EXPECT_EQ(qobject_cast<QComboBox*>(g.get()), nullptr);
  }
  // renaming a frame or a controller follows every reference
  ASSERT_TRUE(Set(d, 0, DeclarationTableModel::kId, "corner"));
  ASSERT_TRUE(Set(d, 2, DeclarationTableModel::kId, "press-z"));
  EXPECT_TRUE(comp->valid()) << comp->messages().front().text;
  EXPECT_EQ(comp->spec().actions[2].direction.motionframe, "corner");
  EXPECT_EQ(comp->spec().actions[2].constraints[1].motionframe, "corner");
  EXPECT_EQ(comp->spec().actions[1].constraints[0].controller_id, "press-z");
  comp->undo_stack()->undo();
  comp->undo_stack()->undo();
  EXPECT_EQ(comp->spec().actions[2].direction.motionframe, "f1");

  // move up and down through the toolbar commands
  w->SelectAction(2);
  ASSERT_TRUE(w->MoveUp().ok);
  EXPECT_EQ(comp->spec().actions[1].id, "x-search");
  EXPECT_EQ(w->current_action(), 1);
  ASSERT_TRUE(w->MoveDown().ok);
  EXPECT_EQ(comp->spec().actions[2].id, "x-search");
  w->SelectAction(0);
  EXPECT_FALSE(w->MoveUp().ok);
}

// The estop's nut screwing (thesis Fig. 3.14): recovery loops back to put-on and the counter's
// fail exit. Every transition is drawn and labelled; the picture is a test artifact.
TEST(StateMachineViewTest, RecoveryLoopsAndFailExitsAreDrawn) {
  testing::App();
  const StateMachine sm = LoadSkillFile(std::string(FC_SOURCE_DIR) + "/projects/estop/skills/screw_nut.xml");
  StateMachineView v;
  v.resize(1500, 420);
  v.show();
  v.SetMachine(&sm);
  size_t transitions = 0;
  for (const SkillState& st : sm.states) transitions += st.transitions.size();
  EXPECT_EQ(v.state_items(), static_cast<int>(sm.states.size()));
  EXPECT_EQ(v.arrow_items(), static_cast<int>(transitions));
  ASSERT_GE(sm.FindState("shift-x+"), 0);
  v.Highlight("shift-x+", {"put-on", "back-off"});
  EXPECT_EQ(v.active_state(), "shift-x+");
  EXPECT_EQ(v.box("shift-x+")->brush().color(), QColor(255, 214, 102));
  EXPECT_EQ(v.box("put-on")->brush().color(), QColor("#dcefdc"));
  v.Highlight("no-such-state");
  EXPECT_EQ(v.active_state(), "");
  v.Highlight("shift-x+", {"put-on", "back-off"});
  const fs::path dir = FC_GUI_ARTIFACT_DIR;
  fs::create_directories(dir);
  QImage img(v.scene()->sceneRect().size().toSize(), QImage::Format_ARGB32);
  img.fill(Qt::white);
  QPainter p(&img);
  p.setRenderHint(QPainter::Antialiasing);
  v.scene()->render(&p);
  p.end();
  ASSERT_TRUE(img.save(QString::fromStdString((dir / "state_machine_screw_nut.png").string())));
  // the first states at full size (the recovery loop)
  ASSERT_TRUE(img.copy(0, 0, std::min(img.width(), 1800), img.height())
                  .save(QString::fromStdString((dir / "state_machine_screw_nut_recovery.png").string())));
}

TEST_F(SkillComposerWidgetTest, LiveValidationAndUndo) {
  ASSERT_TRUE(w->composer()->Open(kStockSkill).ok);
  ActionTableModel* a = w->actions_model();
  ASSERT_EQ(a->rowCount(), 3);
  const std::string before = w->composer()->Xml();
  // a bad threshold: kept, the message names the field, the cell turns red
  ASSERT_TRUE(a->setData(a->index(1, ActionTableModel::kThreshold), "0"));
  ASSERT_EQ(w->messages_view()->count(), 1);
  const QString m = w->messages_view()->item(0)->text();
  EXPECT_TRUE(m.contains("Action[y-search]/Direction/threshold")) << m.toStdString();
  EXPECT_EQ(a->data(a->index(1, ActionTableModel::kThreshold), Qt::BackgroundRole).value<QBrush>().color(), QColor("#ffe0e0"));
  EXPECT_FALSE(a->data(a->index(0, ActionTableModel::kThreshold), Qt::BackgroundRole).isValid());
  EXPECT_EQ(w->machine_view()->state_items(), 0);
  // an unknown frame: more messages, on the frame column (the action's force constraints
  // follow its frame: one kinematic chain)
  ASSERT_TRUE(a->setData(a->index(2, ActionTableModel::kFrame), "f9"));
  ASSERT_EQ(w->messages_view()->count(), 4);
  EXPECT_TRUE(w->messages_view()->item(3)->text().contains("Action[x-search]/Constraint/motionframe"));
  EXPECT_TRUE(w->messages_view()->item(1)->text().contains("Action[x-search]/Direction/motionframe"));
  EXPECT_TRUE(w->messages_view()->item(1)->text().contains("unknown frame 'f9'"));
  EXPECT_EQ(a->data(a->index(2, ActionTableModel::kFrame), Qt::BackgroundRole).value<QBrush>().color(), QColor("#ffe0e0"));
  // not a number is refused at the table, naming the column and its unit
  EXPECT_FALSE(a->setData(a->index(0, ActionTableModel::kSpeed), "fast"));
  EXPECT_TRUE(w->status().contains("Speed [mm/s]")) << w->status().toStdString();
  EXPECT_FALSE(a->setData(a->index(0, ActionTableModel::kId), "y-search"));   // taken
  w->SelectAction(1);
  const QImage img = Screenshot(w.get(), "skill_composer_invalid.png");
  EXPECT_GT(Colours(img), 150);
  EXPECT_FALSE(w->SaveXml((fs::temp_directory_path() / ("fc_gui_never_" + std::to_string(::getpid()) + ".xml")).string()).ok);
  EXPECT_TRUE(w->status().contains("not saved")) << w->status().toStdString();

  QUndoStack* u = w->composer()->undo_stack();
  EXPECT_EQ(u->count(), 2);
  u->undo();
  u->undo();
  EXPECT_EQ(w->composer()->Xml(), before);
  EXPECT_EQ(w->messages_view()->count(), 1);
  EXPECT_EQ(w->machine_view()->state_items(), 3);
  EXPECT_EQ(Cell(a, 1, ActionTableModel::kThreshold), "3 N");
  u->redo();
  EXPECT_EQ(Cell(a, 1, ActionTableModel::kThreshold), "0 N");
  EXPECT_EQ(w->machine_view()->state_items(), 0);
  // a rotational search shows deg/s and Nm
  u->undo();
  ASSERT_TRUE(a->setData(a->index(0, ActionTableModel::kDirection), "+rz"));
  EXPECT_EQ(Cell(a, 0, ActionTableModel::kSpeed), "5 deg/s");
  EXPECT_TRUE(Cell(a, 0, ActionTableModel::kThreshold).endsWith(" Nm"));
}

TEST_F(SkillComposerWidgetTest, AddToLibraryFromTheWidget) {
  const fs::path dir = fs::temp_directory_path() / ("fc_gui_composer_widget_lib_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "lib.db").string();
  w->SetLibrary(path);
  // composed for box-in-fixture's station: it needs one arm of a YuMi and its table sensor
  const StationSpec station = LoadStationSpec(std::string(FC_SOURCE_DIR) + "/projects/box-in-fixture/station.xml");
  ASSERT_TRUE(w->SetStation(station));
  EXPECT_EQ(w->requirements().robot_kinds, std::vector<std::string>{"yumi"});
  EXPECT_EQ(w->requirements().arms, 1);
  EXPECT_EQ(w->requirements().force_sensing, std::vector<std::string>{"ft_table"});
  ASSERT_TRUE(w->composer()->Open(kStockSkill).ok);
  ASSERT_TRUE(w->composer()->SetName("box_in_fixture").ok == true);
  int v = 0;
  ASSERT_TRUE(w->AddToLibrary(&v).ok) << w->status().toStdString();
  // the new library was seeded with the default one, whose box_in_fixture is the stock file
  EXPECT_GE(v, 1);
  EXPECT_TRUE(w->status().contains("box_in_fixture version")) << w->status().toStdString();
  ActionTableModel* a = w->actions_model();
  ASSERT_TRUE(a->setData(a->index(0, ActionTableModel::kSpeed), "25"));
  int v2 = 0;
  ASSERT_TRUE(w->AddToLibrary(&v2).ok);
  EXPECT_EQ(v2, v + 1);
  {
    SkillLibrary lib(path);
    const SkillRecord r = lib.Show("box_in_fixture", v2);
    EXPECT_EQ(r.requirements, w->requirements());
    EXPECT_TRUE(CanRun(DeriveCapabilities(station), r.requirements));
    EXPECT_NEAR(ParseSkillSpecString(r.specification, "lib").spec->actions[0].direction.search_velocity, -0.025, 1e-12);
  }
  // saved as XML too
  const std::string xml = (dir / "box.xml").string();
  ASSERT_TRUE(w->SaveXml(xml).ok);
  EXPECT_NEAR(LoadSkillSpec(xml).actions[0].direction.search_velocity, -0.025, 1e-12);
}

}  // namespace
}  // namespace fc::studio
