// forcecell-studio's main window under Qt's offscreen platform: the station tree, editing in
// the property panel by key clicks (undo, redo, refusals), picking in the viewport and
// screenshots (written as test artifacts, checked not blank).

#include "app/main_window.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <set>

#include <unistd.h>

#include <QFileInfo>
#include <QLineEdit>
#include <QMenu>
#include <QMouseEvent>
#include <QWheelEvent>
#include <QTest>
#include <QSettings>
#include <QTimer>
#include <QTreeView>
#include <gtest/gtest.h>

#include "app/property_panel.h"
#include "app/viewport.h"
#include "gui_test_env.h"

namespace fc::studio {
namespace {
namespace fs = std::filesystem;

const QString kBox = QString(FC_SOURCE_DIR) + "/projects/box-in-fixture";

const FrameSpec& Frame(StudioDocument* d, const std::string& name) {
  for (const FrameSpec& f : d->spec().frames)
    if (f.name == name) return f;
  throw std::runtime_error("no frame " + name);
}

class MainWindowTest : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::App();
    w = std::make_unique<MainWindow>(/*use_settings=*/false, /*interactive=*/false);
    w->resize(1600, 1000);
    const EditResult r = w->OpenProject(kBox);
    ASSERT_TRUE(r.ok) << r.message;
    w->show();
    QApplication::processEvents();
  }
  void Type(const QString& field, const QString& text) {
    QLineEdit* e = w->properties()->field(field);
    ASSERT_NE(e, nullptr) << field.toStdString();
    e->setFocus();
    e->selectAll();
    QTest::keyClick(e, Qt::Key_Backspace);
    QTest::keyClicks(e, text);
    QTest::keyClick(e, Qt::Key_Return);
  }
  std::unique_ptr<MainWindow> w;
};

TEST_F(MainWindowTest, TreeShowsTheStation) {
  StationTreeModel* m = w->tree_model();
  auto names = [&](ItemKind k) {
    std::set<std::string> s;
    for (const ItemRef& r : m->Items(k)) s.insert(r.name);
    return s;
  };
  EXPECT_EQ(names(ItemKind::kPart), std::set<std::string>{"gray_box"});
  EXPECT_EQ(names(ItemKind::kFixture), (std::set<std::string>{"corner_fixture", "tray"}));
  EXPECT_EQ(names(ItemKind::kFrame),
            (std::set<std::string>{"fixture_corner", "box_corner", "box_grasp", "box_above", "fixture_approach",
                                   "fixture_above", "fixture_retract"}));
  EXPECT_EQ(names(ItemKind::kRobot), std::set<std::string>{"yumi"});
  EXPECT_EQ(names(ItemKind::kArm), (std::set<std::string>{"yumi/left", "yumi/right"}));
  EXPECT_EQ(names(ItemKind::kSensor), std::set<std::string>{"table_ft"});
  EXPECT_EQ(names(ItemKind::kTool), std::set<std::string>{"gripper_left"});
  // frames hang under what they are attached to
  const QModelIndex grasp = m->IndexOf({ItemKind::kFrame, "box_grasp"});
  ASSERT_TRUE(grasp.isValid());
  EXPECT_EQ(m->RefAt(grasp.parent()), (ItemRef{ItemKind::kPart, "gray_box"}));
  const QModelIndex approach = m->IndexOf({ItemKind::kFrame, "fixture_approach"});
  EXPECT_EQ(m->RefAt(approach.parent()), (ItemRef{ItemKind::kFrame, "fixture_corner"}));
  EXPECT_EQ(m->RefAt(approach.parent().parent()), (ItemRef{ItemKind::kFixture, "corner_fixture"}));
  EXPECT_EQ(m->data(m->index(0, 0)).toString(), "Robots");
  EXPECT_TRUE(w->windowTitle().startsWith("box-in-fixture")) << w->windowTitle().toStdString();
}

TEST_F(MainWindowTest, EditFrameXInThePanelUndoRedo) {
  w->SelectItem({ItemKind::kFrame, "fixture_corner"});
  QLineEdit* x = w->properties()->field("x");
  EXPECT_EQ(x->text(), "40");   // 0.04 m, shown in mm
  EXPECT_FALSE(w->isWindowModified());
  Type("x", "55.5");
  EXPECT_DOUBLE_EQ(Frame(w->document(), "fixture_corner").X_AF.translation().x(), 0.0555);
  EXPECT_DOUBLE_EQ(Frame(w->document(), "fixture_corner").X_AF.translation().y(), -0.04);
  EXPECT_TRUE(w->isWindowModified());
  EXPECT_EQ(w->selected(), (ItemRef{ItemKind::kFrame, "fixture_corner"}));  // kept across the rebuild
  w->document()->undo_stack()->undo();
  EXPECT_DOUBLE_EQ(Frame(w->document(), "fixture_corner").X_AF.translation().x(), 0.04);
  EXPECT_EQ(x->text(), "40");
  EXPECT_FALSE(w->isWindowModified());
  w->document()->undo_stack()->redo();
  EXPECT_DOUBLE_EQ(Frame(w->document(), "fixture_corner").X_AF.translation().x(), 0.0555);
  EXPECT_EQ(x->text(), "55.5");
  // degrees in the panel, radians inside
  Type("yaw", "90");
  EXPECT_NEAR(RotationToRpy(Frame(w->document(), "fixture_corner").X_AF.linear()).z(), M_PI / 2, 1e-12);
  EXPECT_DOUBLE_EQ(Frame(w->document(), "fixture_corner").X_AF.translation().x(), 0.0555);
}

TEST_F(MainWindowTest, RenameInThePanelKeepsTheSelection) {
  w->SelectItem({ItemKind::kFrame, "box_above"});
  Type("name", "box_high");
  EXPECT_NO_THROW(Frame(w->document(), "box_high"));
  EXPECT_EQ(w->selected(), (ItemRef{ItemKind::kFrame, "box_high"}));
  EXPECT_EQ(w->properties()->field("name")->text(), "box_high");
}

TEST_F(MainWindowTest, BadInputIsRefusedNamingTheField) {
  const std::string before = WriteStationSpec(w->document()->spec());
  w->SelectItem({ItemKind::kFrame, "fixture_corner"});
  Type("x", "abc");
  EXPECT_TRUE(w->properties()->last_error().contains("x [mm]")) << w->properties()->last_error().toStdString();
  EXPECT_TRUE(w->status_message().contains("x [mm]")) << w->status_message().toStdString();
  EXPECT_TRUE(w->properties()->field("x")->styleSheet().contains("#ffe0e0"));
  EXPECT_EQ(WriteStationSpec(w->document()->spec()), before);

  Type("attached_to", "nowhere");
  EXPECT_TRUE(w->status_message().contains("attached_to")) << w->status_message().toStdString();
  EXPECT_EQ(WriteStationSpec(w->document()->spec()), before);

  w->SelectItem({ItemKind::kPart, "gray_box"});
  EXPECT_EQ(w->properties()->field("mass")->text(), "0.06");
  Type("mass", "-2");
  EXPECT_TRUE(w->status_message().contains("Mass [kg]")) << w->status_message().toStdString();
  EXPECT_TRUE(w->properties()->field("mass")->styleSheet().contains("#ffe0e0"));
  Type("mass", "heavy");
  EXPECT_TRUE(w->status_message().contains("Mass [kg]"));
  {
    const fs::path dir = FC_GUI_ARTIFACT_DIR;
    fs::create_directories(dir);
    const std::string path = (dir / "main_window_refused.png").string();
    ASSERT_TRUE(w->grab().save(QString::fromStdString(path)));
    std::cout << "screenshot: " << path << "\n";
  }
  EXPECT_EQ(WriteStationSpec(w->document()->spec()), before);
  EXPECT_FALSE(w->isWindowModified());
  EXPECT_EQ(w->document()->undo_stack()->count(), 0);

  Type("mass", "0.5");   // a good value clears the error
  EXPECT_DOUBLE_EQ(w->document()->spec().parts[0].mass, 0.5);
  EXPECT_TRUE(w->properties()->last_error().isEmpty());
}

TEST_F(MainWindowTest, PickingAPartSelectsItInTheTree) {
  Viewport* v = w->viewport();
  v->RenderNow();
  ASSERT_NE(v->data(), nullptr) << v->scene_error();
  for (const std::string name : {"gray_box", "corner_fixture"}) {
    const SimCell& cell = v->data()->cell();
    const bool part = name == "gray_box";
    const int body = part ? cell.FindPartBody(name) : cell.FindFixtureBody(name);
    ASSERT_GE(body, 0);
    const mjData* d = v->data()->mj();
    Vector3 p_W(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
    if (!part) p_W += Vector3(0.0, 0.0, 0.008);   // the top of its plate
    double x = 0, y = 0;
    ASSERT_TRUE(v->renderer()->Project(p_W, &x, &y));
    ASSERT_GT(x, 0);
    ASSERT_LT(x, v->width());
    ASSERT_GT(y, 0);
    ASSERT_LT(y, v->height());
    QTest::mouseClick(v, Qt::LeftButton, {}, QPoint(static_cast<int>(x), static_cast<int>(y)));
    const ItemRef want{part ? ItemKind::kPart : ItemKind::kFixture, name};
    EXPECT_EQ(w->selected(), want) << name;
    EXPECT_EQ(w->tree_model()->RefAt(w->tree()->currentIndex()), want) << name;
    EXPECT_EQ(w->properties()->item(), want);
    // the point under the cursor lies on that body, and projects back to the pixel
    int hit = -1;
    const std::optional<Vector3> q = v->PointAt(static_cast<int>(x), static_cast<int>(y), &hit);
    ASSERT_TRUE(q.has_value());
    EXPECT_EQ(ItemOfBody(cell, v->data()->mj_model(), hit), want);
    EXPECT_LT((*q - p_W).norm(), 0.04);
    double qx = 0, qy = 0;
    ASSERT_TRUE(v->renderer()->Project(*q, &qx, &qy));
    EXPECT_NEAR(qx, std::floor(x) + 0.5, 0.05);
    EXPECT_NEAR(qy, std::floor(y) + 0.5, 0.05);
  }
  // a click on the background clears the selection
  QTest::mouseClick(v, Qt::LeftButton, {}, QPoint(5, v->height() - 5));
  EXPECT_FALSE(w->selected().Valid());
}

TEST_F(MainWindowTest, RendersOnlyOnChange) {
  Viewport* v = w->viewport();
  v->RenderNow();
  const int n = v->render_count();
  v->RenderNow();
  QApplication::processEvents();
  EXPECT_EQ(v->render_count(), n);
  w->SelectItem({ItemKind::kPart, "gray_box"});
  v->RenderNow();
  EXPECT_EQ(v->render_count(), n + 1);
  w->SetView(render::NamedView::kTop);
  v->RenderNow();
  EXPECT_EQ(v->render_count(), n + 2);
  ASSERT_TRUE(w->document()->SetPartMass("gray_box", 0.2).ok);
  v->RenderNow();
  EXPECT_EQ(v->render_count(), n + 3);
  v->RenderNow();
  EXPECT_EQ(v->render_count(), n + 3);
}

TEST_F(MainWindowTest, MouseAndKeysMoveTheCamera) {
  Viewport* v = w->viewport();
  const render::OrbitCamera c0 = v->camera();
  const QPoint mid(v->width() / 2, v->height() / 2);
  QTest::mousePress(v, Qt::LeftButton, {}, mid);
  QMouseEvent move(QEvent::MouseMove, QPointF(mid + QPoint(80, 0)), v->mapToGlobal(QPointF(mid + QPoint(80, 0))),
                   Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(v, &move);
  QTest::mouseRelease(v, Qt::LeftButton, {}, mid + QPoint(80, 0));
  EXPECT_NE(v->camera().azimuth_deg, c0.azimuth_deg);        // orbit
  EXPECT_FALSE(w->selected().Valid());                      // a drag is no pick
  {
    // frames during a drag are drawn without shadows, the one after it with them: they differ
    QTest::mousePress(v, Qt::LeftButton, {}, mid);
    QMouseEvent drag(QEvent::MouseMove, QPointF(mid + QPoint(10, 0)),
                     v->mapToGlobal(QPointF(mid + QPoint(10, 0))), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(v, &drag);
    const QImage during = v->RenderNow().copy();
    QTest::mouseRelease(v, Qt::LeftButton, {}, mid + QPoint(10, 0));
    const QImage after = v->RenderNow().copy();
    ASSERT_EQ(during.size(), after.size());
    EXPECT_NE(during, after);
  }
  const render::OrbitCamera c1 = v->camera();
  QTest::mousePress(v, Qt::RightButton, {}, mid);
  QMouseEvent pan(QEvent::MouseMove, QPointF(mid + QPoint(0, 50)), v->mapToGlobal(QPointF(mid + QPoint(0, 50))),
                  Qt::NoButton, Qt::RightButton, Qt::NoModifier);
  QApplication::sendEvent(v, &pan);
  QTest::mouseRelease(v, Qt::RightButton, {}, mid + QPoint(0, 50));
  EXPECT_GT((v->camera().lookat - c1.lookat).norm(), 1e-3);  // pan
  EXPECT_DOUBLE_EQ(v->camera().azimuth_deg, c1.azimuth_deg);
  QWheelEvent wheel(QPointF(mid), v->mapToGlobal(QPointF(mid)), {}, QPoint(0, 120), Qt::NoButton, Qt::NoModifier,
                    Qt::NoScrollPhase, false);
  QApplication::sendEvent(v, &wheel);
  EXPECT_LT(v->camera().distance, c1.distance);              // zoom in
  QTest::keyClick(v, Qt::Key_2);
  EXPECT_LT(v->camera().elevation_deg, -80.0);               // top view
  QTest::keyClick(v, Qt::Key_1);
  EXPECT_GT(v->camera().elevation_deg, -30.0);               // front view
  // the cursor read-out
  v->ReportCursor(mid.x(), mid.y());
  EXPECT_TRUE(w->cursor_text().contains(" mm")) << w->cursor_text().toStdString();
}

const PartSpec& Part(StudioDocument* d, const std::string& name) {
  for (const PartSpec& p : d->spec().parts)
    if (p.name == name) return p;
  throw std::runtime_error("no part " + name);
}

// A left-button drag in the viewport from `from` to `to` (pixels), with a move half-way.
void Drag(Viewport* v, const Vector2& from, const Vector2& to, Qt::KeyboardModifiers mods = Qt::NoModifier,
          QImage* during = nullptr) {
  const QPoint a(static_cast<int>(std::floor(from.x())), static_cast<int>(std::floor(from.y())));
  const QPoint b(static_cast<int>(std::floor(to.x())), static_cast<int>(std::floor(to.y())));
  QTest::mousePress(v, Qt::LeftButton, mods, a);
  for (const QPoint p : {(a + b) / 2, b}) {
    QMouseEvent move(QEvent::MouseMove, QPointF(p), v->mapToGlobal(QPointF(p)), Qt::NoButton, Qt::LeftButton, mods);
    QApplication::sendEvent(v, &move);
  }
  if (during) *during = v->RenderNow().copy();
  QTest::mouseRelease(v, Qt::LeftButton, mods, b);
}

TEST_F(MainWindowTest, DraggingTheHandleMovesAndTurnsTheSelectionAsOneUndoableEdit) {
  Viewport* v = w->viewport();
  w->SetView(render::NamedView::kTop);
  w->SelectItem({ItemKind::kPart, "gray_box"});
  const QImage before = v->RenderNow().copy();
  std::optional<Gizmo> g = v->gizmo();
  ASSERT_TRUE(g.has_value());
  PixelView pv = v->pixel_view();
  const Isometry3 X_WP0 = Part(w->document(), "gray_box").X_WP;
  const double L = g->Length(pv), mpp = pv.MetresPerPixel(g->X_WO.translation());
  Vector3 o = g->X_WO.translation();
  const Vector3 x = Vector3::UnitX(), y = Vector3::UnitY(), z = Vector3::UnitZ();
  // press on the x arrow at 60 % of its length, let go 80 mm back along it (out of its tray
  // onto the free table)
  QImage during;
  Drag(v, *pv.Project(o + 0.6 * L * x), *pv.Project(o + (0.6 * L - 0.08) * x), Qt::NoModifier, &during);
  EXPECT_NE(during, before);   // the box followed the drag
  const Isometry3 X_WP1 = Part(w->document(), "gray_box").X_WP;
  const Vector3 dp = X_WP1.translation() - X_WP0.translation();
  EXPECT_NEAR(dp.x(), -0.08, 1.5 * mpp);   // the drag's end pixel is the target's, rounded
  EXPECT_NEAR(dp.y(), 0.0, 1e-9);
  EXPECT_NEAR(dp.z(), 0.0, 1e-9);
  EXPECT_TRUE(X_WP1.linear().isApprox(X_WP0.linear(), 1e-9));
  EXPECT_EQ(w->selected(), (ItemRef{ItemKind::kPart, "gray_box"}));   // a handle drag is no pick
  EXPECT_FALSE(v->dragging_handle());
  // the settled scene has the box there now: the handle moved with it
  v->RenderNow();
  ASSERT_TRUE(v->gizmo().has_value());
  EXPECT_NEAR(v->gizmo()->X_WO.translation().x() - o.x(), dp.x(), 1e-3);
  w->document()->undo_stack()->undo();
  EXPECT_TRUE(Part(w->document(), "gray_box").X_WP.isApprox(X_WP0, 1e-12));
  w->document()->undo_stack()->redo();
  EXPECT_TRUE(Part(w->document(), "gray_box").X_WP.isApprox(X_WP1, 1e-12));
  w->document()->undo_stack()->undo();

  // rotate about z by the ring, Ctrl: in 15 degree steps
  w->SetHandle(GizmoMode::kRotate, GizmoSpace::kWorld);
  EXPECT_TRUE(w->action("view_handle_rotate")->isChecked());
  v->RenderNow();
  g = v->gizmo();
  ASSERT_TRUE(g.has_value());
  pv = v->pixel_view();
  o = g->X_WO.translation();
  const double r = g->Length(pv);
  const double a0 = 20.0 * M_PI / 180.0, a1 = 67.0 * M_PI / 180.0;
  Drag(v, *pv.Project(o + r * (std::cos(a0) * x + std::sin(a0) * y)),
       *pv.Project(o + r * (std::cos(a1) * x + std::sin(a1) * y)), Qt::ControlModifier);
  const Isometry3 X_WP2 = Part(w->document(), "gray_box").X_WP;
  const Matrix3 dR = X_WP2.linear() * X_WP0.linear().transpose();
  EXPECT_NEAR(std::atan2(dR(1, 0), dR(0, 0)), 45.0 * M_PI / 180.0, 1e-9);   // 47 rounded to 45
  EXPECT_NEAR(dR(2, 2), 1.0, 1e-9);
  w->document()->undo_stack()->undo();
  EXPECT_TRUE(Part(w->document(), "gray_box").X_WP.isApprox(X_WP0, 1e-12));

  // a frame on the box, lifted 20 mm along world z seen from the front: its X_AF takes it
  w->SetHandle(GizmoMode::kMove, GizmoSpace::kWorld);
  w->SetView(render::NamedView::kFront);
  w->SelectItem({ItemKind::kFrame, "box_above"});
  v->RenderNow();
  g = v->gizmo();
  ASSERT_TRUE(g.has_value());
  pv = v->pixel_view();
  const Isometry3 X_WF0 = g->X_WO;
  const Isometry3 X_AF0 = Frame(w->document(), "box_above").X_AF;
  const double Lf = g->Length(pv);
  Drag(v, *pv.Project(X_WF0.translation() + 0.7 * Lf * z), *pv.Project(X_WF0.translation() + (0.7 * Lf + 0.02) * z));
  const Isometry3 X_AF1 = Frame(w->document(), "box_above").X_AF;
  // back in world axes (R_WA = R_WF R_AF^T): straight up
  const Vector3 lift_W = X_WF0.linear() * X_AF0.linear().transpose() * (X_AF1.translation() - X_AF0.translation());
  EXPECT_NEAR(lift_W.z(), 0.02, 1.5 * pv.MetresPerPixel(X_WF0.translation()));
  EXPECT_NEAR(lift_W.head<2>().norm(), 0.0, 1e-6);
  EXPECT_TRUE(X_AF1.linear().isApprox(X_AF0.linear(), 1e-9));
  v->RenderNow();
  EXPECT_NEAR(v->gizmo()->X_WO.translation().z() - X_WF0.translation().z(), lift_W.z(), 1e-4);

  // Esc cancels a drag: nothing changes
  const int undo_count = w->document()->undo_stack()->count();
  g = v->gizmo();
  const Vector2 p0 = *pv.Project(g->X_WO.translation() + 0.7 * Lf * z);
  QTest::mousePress(v, Qt::LeftButton, {}, QPoint(static_cast<int>(p0.x()), static_cast<int>(p0.y())));
  QMouseEvent move(QEvent::MouseMove, QPointF(p0.x(), p0.y() - 30), v->mapToGlobal(QPointF(p0.x(), p0.y() - 30)),
                   Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(v, &move);
  EXPECT_TRUE(v->dragging_handle());
  QTest::keyClick(v, Qt::Key_Escape);
  EXPECT_FALSE(v->dragging_handle());
  QTest::mouseRelease(v, Qt::LeftButton, {}, QPoint(static_cast<int>(p0.x()), static_cast<int>(p0.y() - 30)));
  EXPECT_EQ(w->document()->undo_stack()->count(), undo_count);

  // the screenshot of the handles (a test artifact)
  const fs::path dir = FC_GUI_ARTIFACT_DIR;
  fs::create_directories(dir);
  w->SetView(render::NamedView::kIso);
  w->SelectItem({ItemKind::kPart, "gray_box"});
  ASSERT_TRUE(w->grab().save(QString::fromStdString((dir / "main_window_move_handle.png").string())));
  w->SetHandle(GizmoMode::kRotate, GizmoSpace::kLocal);
  ASSERT_TRUE(w->grab().save(QString::fromStdString((dir / "main_window_rotate_handle.png").string())));
}

// Thesis Fig. 6.4 the way a user does it: the box's corner frame selected, Define Relation
// by Placement, the box dragged by its handles onto the fixture's corner (top view for x and
// y, front view for z), Ctrl+Return. The target frame lands where the placed box's corner
// was, within the drags' pixel rounding of fixture_corner; the box stays in its tray.
TEST_F(MainWindowTest, ARelationIsDefinedByDraggingThePartIntoItsAssembledPlace) {
  Viewport* v = w->viewport();
  StudioDocument* d = w->document();
  const Isometry3 X_WP0 = Part(d, "gray_box").X_WP;
  const Isometry3 X_PC = Frame(d, "box_corner").X_AF;
  const Vector3 goal = d->model()->NominalFramePose("fixture_corner").translation();
  ASSERT_FALSE(w->action("relation_here")->isEnabled());
  ASSERT_TRUE(w->BeginRelationByPlacement("box_corner", "corner_fixture", "box_into_fixture").ok);
  EXPECT_TRUE(v->placing());
  EXPECT_TRUE(w->action("relation_here")->isEnabled());
  EXPECT_EQ(w->selected(), (ItemRef{ItemKind::kPart, "gray_box"}));
  // one drag along world axis i, by what is left to the goal
  auto drag_axis = [&](int i, render::NamedView view) {
    w->SetView(view);
    v->RenderNow();
    const std::optional<Gizmo> g = v->gizmo();
    ASSERT_TRUE(g.has_value());
    const PixelView pv = v->pixel_view();
    const Vector3 corner = (*v->placement() * X_PC).translation();
    const double left = goal[i] - corner[i];
    const Vector3 a = Vector3::Unit(i), o = g->X_WO.translation();
    const double L = g->Length(pv);
    Drag(v, *pv.Project(o + 0.6 * L * a), *pv.Project(o + (0.6 * L + left) * a));
  };
  drag_axis(0, render::NamedView::kTop);
  drag_axis(1, render::NamedView::kTop);
  drag_axis(2, render::NamedView::kFront);
  ASSERT_TRUE(v->placing());
  const Isometry3 X_WP_placed = *v->placement();
  const Vector3 placed_corner = (X_WP_placed * X_PC).translation();
  EXPECT_LT((placed_corner - goal).norm(), 0.004) << (placed_corner - goal).transpose();
  EXPECT_TRUE(Part(d, "gray_box").X_WP.isApprox(X_WP0, 0.0));   // placing edits nothing
  const int undo0 = d->undo_stack()->count();
  QImage placing = w->grab().toImage();
  const fs::path dir = FC_GUI_ARTIFACT_DIR;
  fs::create_directories(dir);
  ASSERT_TRUE(placing.save(QString::fromStdString((dir / "main_window_relation_by_placement.png").string())));
  w->action("relation_here")->trigger();
  EXPECT_FALSE(v->placing());
  EXPECT_EQ(d->undo_stack()->count(), undo0 + 1);
  const FrameSpec& t = Frame(d, "corner_fixture_box_corner");
  EXPECT_EQ(t.attached_to, "corner_fixture");
  EXPECT_TRUE(d->model()->NominalFramePose(t.name).isApprox(X_WP_placed * X_PC, 1e-9));
  EXPECT_EQ(d->spec().assembly.operations.at(0).target_frame, "corner_fixture_box_corner");
  EXPECT_TRUE(Part(d, "gray_box").X_WP.isApprox(X_WP0, 0.0));
  EXPECT_EQ(w->selected(), (ItemRef{ItemKind::kFrame, "corner_fixture_box_corner"}));
  // Esc ends a placement without an edit
  ASSERT_TRUE(w->BeginRelationByPlacement("box_corner", "corner_fixture").ok);
  QTest::keyClick(v, Qt::Key_Escape);
  EXPECT_FALSE(v->placing());
  EXPECT_FALSE(w->DefineRelationHere().ok);
  EXPECT_EQ(d->undo_stack()->count(), undo0 + 1);
  // a frame not on a part is refused
  EXPECT_FALSE(w->BeginRelationByPlacement("fixture_corner", "corner_fixture").ok);
}

TEST(MainWindowSettingsTest, RecentProjectsTheViewAndTheHandleAreRemembered) {
  testing::App();
  const fs::path cfg = fs::temp_directory_path() / ("fc_studio_settings_" + std::to_string(getpid()));
  fs::remove_all(cfg);
  QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, QString::fromStdString(cfg.string()));
  const QString org = QCoreApplication::organizationName(), app = QCoreApplication::applicationName();
  QCoreApplication::setOrganizationName("forcecell-test");
  QCoreApplication::setApplicationName("studio-settings");
  const QString shieldcan = QString(FC_SOURCE_DIR) + "/projects/shieldcan";
  {
    MainWindow m(/*use_settings=*/true, /*interactive=*/false);
    ASSERT_TRUE(m.OpenProject(kBox).ok);
    ASSERT_TRUE(m.OpenProject(shieldcan).ok);
    ASSERT_TRUE(m.OpenProject(kBox).ok);   // again: moves to the top, not listed twice
    m.SetView(render::NamedView::kTop);
    m.SetHandle(GizmoMode::kRotate, GizmoSpace::kLocal);
    ASSERT_EQ(m.recent_projects().size(), 2);
    EXPECT_EQ(m.recent_projects()[0], QFileInfo(kBox).absoluteFilePath());
    m.close();
  }
  {
    MainWindow m(/*use_settings=*/true, /*interactive=*/false);
    EXPECT_EQ(m.recent_projects(), QStringList({QFileInfo(kBox).absoluteFilePath(), QFileInfo(shieldcan).absoluteFilePath()}));
    QMenu* recent = m.findChild<QMenu*>("file_recent");
    ASSERT_NE(recent, nullptr);
    ASSERT_EQ(recent->actions().size(), 2);
    EXPECT_TRUE(recent->actions()[1]->text().contains("shieldcan"));
    EXPECT_EQ(m.viewport()->gizmo_mode(), GizmoMode::kRotate);
    EXPECT_EQ(m.viewport()->gizmo_space(), GizmoSpace::kLocal);
    EXPECT_TRUE(m.action("view_handle_local")->isChecked());
    recent->actions()[1]->trigger();   // File > Open Recent > shieldcan, in the remembered view
    EXPECT_TRUE(QString::fromStdString(m.document()->project_folder()).endsWith("shieldcan"))
        << m.document()->project_folder();
    EXPECT_LT(m.viewport()->camera().elevation_deg, -80.0);
  }
  QCoreApplication::setOrganizationName(org);
  QCoreApplication::setApplicationName(app);
  fs::remove_all(cfg);
}

// Distinct colours in a region of an image.
int Colours(const QImage& img, const QRect& r) {
  std::set<QRgb> c;
  for (int y = r.top(); y <= r.bottom(); y += 2)
    for (int x = r.left(); x <= r.right(); x += 2) c.insert(img.pixel(x, y));
  return static_cast<int>(c.size());
}

TEST_F(MainWindowTest, ScreenshotsAreNotBlank) {
  const fs::path dir = FC_GUI_ARTIFACT_DIR;
  fs::create_directories(dir);
  w->SelectItem({ItemKind::kPart, "gray_box"});
  const QColor bg = w->palette().color(QPalette::Window);
  for (const auto& [view, name] : {std::pair{render::NamedView::kIso, "iso"}, std::pair{render::NamedView::kFront, "front"},
                                   std::pair{render::NamedView::kTop, "top"}, std::pair{render::NamedView::kSide, "side"}}) {
    w->SetView(view);
    const QImage img = w->grab().toImage();
    const std::string path = (dir / (std::string("main_window_") + name + ".png")).string();
    ASSERT_TRUE(img.save(QString::fromStdString(path)));
    std::cout << "screenshot: " << path << "\n";
    ASSERT_EQ(img.width(), w->width());
    EXPECT_GT(Colours(img, img.rect()), 200) << path;
    const QRect vr(w->viewport()->mapTo(w.get(), QPoint(0, 0)), w->viewport()->size());
    EXPECT_GT(Colours(img, vr), 100) << path;
    // the viewport's pixels are mostly not the window background
    int same = 0, total = 0;
    for (int y = vr.top(); y <= vr.bottom(); y += 4)
      for (int x = vr.left(); x <= vr.right(); x += 4, ++total) same += img.pixelColor(x, y) == bg;
    EXPECT_LT(same, total / 10) << path;
  }
}

TEST_F(MainWindowTest, SaveAsFromTheWindow) {
  const fs::path dir = fs::temp_directory_path() / ("fc_gui_window_save_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  w->SelectItem({ItemKind::kFrame, "box_corner"});
  Type("z", "-19");
  ASSERT_TRUE(w->isWindowModified());
  ASSERT_TRUE(w->SaveProjectAs(QString::fromStdString(dir.string())).ok);
  EXPECT_FALSE(w->isWindowModified());
  MainWindow again(false, false);
  ASSERT_TRUE(again.OpenProject(QString::fromStdString(dir.string())).ok);
  EXPECT_EQ(WriteStationSpec(again.document()->spec()), WriteStationSpec(w->document()->spec()));
  EXPECT_DOUBLE_EQ(Frame(again.document(), "box_corner").X_AF.translation().z(), -0.019);
  fs::remove_all(dir);
}

TEST_F(MainWindowTest, AutosavesOnATimerAndOffersTheRecoveryOnOpen) {
  const fs::path dir = fs::temp_directory_path() / ("fc_gui_window_recover_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  ASSERT_TRUE(w->SaveProjectAs(QString::fromStdString(dir.string())).ok);
  auto* timer = w->findChild<QTimer*>("autosave_timer");
  ASSERT_NE(timer, nullptr);
  EXPECT_TRUE(timer->isActive());
  EXPECT_EQ(std::chrono::milliseconds(timer->interval()), MainWindow::kAutosavePeriod);
  const double saved_z = Frame(w->document(), "box_corner").X_AF.translation().z();
  w->SelectItem({ItemKind::kFrame, "box_corner"});
  Type("z", "-17");
  ASSERT_NE(saved_z, -0.017);
  // the period passes (shortened here: no 30 s wait)
  const fs::path autosave = dir / ".station.xml.autosave";
  EXPECT_FALSE(fs::exists(autosave));
  timer->setInterval(5);
  for (int i = 0; i < 200 && !fs::exists(autosave); ++i) QTest::qWait(10);
  ASSERT_TRUE(fs::exists(autosave));
  timer->setInterval(MainWindow::kAutosavePeriod);
  // another window opens it as after a crash: recovery offered, then taken from the menu
  MainWindow again(false, false);
  ASSERT_TRUE(again.OpenProject(QString::fromStdString(dir.string())).ok);
  QAction* recover = again.action("file_recover");
  ASSERT_NE(recover, nullptr);
  EXPECT_TRUE(recover->isEnabled());
  EXPECT_DOUBLE_EQ(Frame(again.document(), "box_corner").X_AF.translation().z(), saved_z);   // not yet
  recover->trigger();
  EXPECT_DOUBLE_EQ(Frame(again.document(), "box_corner").X_AF.translation().z(), -0.017);
  EXPECT_TRUE(again.isWindowModified());
  EXPECT_FALSE(recover->isEnabled());
  fs::remove_all(dir);
}

TEST_F(MainWindowTest, FramesSnapToTheVerticesAndFaceCentresOfTheirObject) {
  StudioDocument* d = w->document();
  // box_corner on the 40 mm gray box, moved off its corner, snaps back to it
  Isometry3 X = Frame(d, "box_corner").X_AF;
  X.translation() = Vector3(0.018, -0.017, -0.015);
  ASSERT_TRUE(d->MoveFrame("box_corner", X).ok);
  w->SelectItem({ItemKind::kFrame, "box_corner"});
  ASSERT_NE(w->action("snap_vertex"), nullptr);
  w->action("snap_vertex")->trigger();
  EXPECT_TRUE(Frame(d, "box_corner").X_AF.translation().isApprox(Vector3(0.02, -0.02, -0.02), 1e-15));
  EXPECT_TRUE(Frame(d, "box_corner").X_AF.linear().isApprox(X.linear(), 1e-15));   // orientation kept
  // to the nearest face centre: the top of the box
  X.translation() = Vector3(0.005, 0.003, 0.018);
  ASSERT_TRUE(d->MoveFrame("box_corner", X).ok);
  w->action("snap_face")->trigger();
  EXPECT_TRUE(Frame(d, "box_corner").X_AF.translation().isApprox(Vector3(0, 0, 0.02), 1e-15));
  d->undo_stack()->undo();   // one undoable move
  EXPECT_TRUE(Frame(d, "box_corner").X_AF.translation().isApprox(Vector3(0.005, 0.003, 0.018), 1e-15));
  // a frame on a frame on the fixture: snapped to the fixture's plate corner (50, 50, 8) mm,
  // its parent kept: where it ends up in the world is the fixture's pose times that point
  const Isometry3 X_FC = Frame(d, "fixture_corner").X_AF;   // on corner_fixture
  Isometry3 Y = Frame(d, "fixture_approach").X_AF;
  Y.translation() = X_FC.inverse() * Vector3(0.047, 0.046, 0.012);
  ASSERT_TRUE(d->MoveFrame("fixture_approach", Y).ok);
  Vector3 p;
  ASSERT_TRUE(d->SnapFrame("fixture_approach", false, &p).ok);
  EXPECT_TRUE(p.isApprox(Vector3(0.05, 0.05, 0.008), 1e-12)) << p.transpose();
  EXPECT_TRUE((X_FC * Frame(d, "fixture_approach").X_AF.translation()).isApprox(Vector3(0.05, 0.05, 0.008), 1e-12));
  EXPECT_EQ(Frame(d, "fixture_approach").attached_to, "fixture_corner");
  // a world frame has nothing to snap to: refused naming the field
  FrameSpec f;
  f.name = "free";
  f.attached_to = "world";
  ASSERT_TRUE(d->AddFrame(f).ok);
  const EditResult r = d->SnapFrame("free", false);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.field, "frame[free]/@attached_to");
}

}  // namespace
}  // namespace fc::studio
