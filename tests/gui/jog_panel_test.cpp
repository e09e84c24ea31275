// The Jog dock (app/jog_panel.*) and its core (app/jog.*): Cartesian steps move the TCP by
// the step in world or tool axes (checked by forward kinematics, independently of the IK),
// joints are set within their limits, every jog is an undoable document edit, an unreachable
// step or a value beyond a limit is refused naming the arm or joint, and a taught frame lies
// at the TCP. A screenshot of the dock is saved and checked not blank.

#include "app/jog_panel.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <set>

#include <QApplication>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QTest>
#include <gtest/gtest.h>

#include "app/main_window.h"
#include "gui_test_env.h"

namespace fc::studio {
namespace {
namespace fs = std::filesystem;
constexpr double kDeg = std::numbers::pi / 180.0;

class JogPanelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::App();
    w = std::make_unique<MainWindow>(/*use_settings=*/false, /*interactive=*/false);
    w->resize(1600, 1000);
    ASSERT_TRUE(w->OpenProject(QString(FC_SOURCE_DIR) + "/projects/box-in-fixture").ok);
    w->show();
    QApplication::processEvents();
    j = w->jog();
    ASSERT_NE(j, nullptr);
    j->arm_combo()->setCurrentText("yumi/left");
  }
  Isometry3 Tcp() const { return TcpPose(*w->document()->model(), j->current(), ArmConfiguration(*w->document()->model(), j->current())); }
  std::unique_ptr<MainWindow> w;
  JogPanel* j = nullptr;
};

TEST_F(JogPanelTest, CartesianStepsMoveTheTcpByTheStepInWorldAndToolAxes) {
  EXPECT_GE(j->arm_combo()->findText("yumi/right"), 0);
  EXPECT_EQ(j->tool_combo()->currentText(), "gripper_left");   // the arm's tool over its flange
  const Isometry3 X0 = Tcp();
  // +X in world, 5 mm, by the button as a user clicks it
  j->axes_combo()->setCurrentText("world");
  j->step_mm()->setValue(5.0);
  QTest::mouseClick(j->jog_button(0, +1), Qt::LeftButton);
  const Isometry3 X1 = Tcp();
  EXPECT_NEAR((X1.translation() - X0.translation() - Vector3(0.005, 0, 0)).norm(), 0.0, 1e-5);
  EXPECT_NEAR(Eigen::AngleAxisd(X1.linear() * X0.linear().transpose()).angle(), 0.0, 1e-4);
  EXPECT_TRUE(w->document()->dirty());
  EXPECT_TRUE(j->tcp_text().contains(QString::number(X1.translation().x() * 1000.0, 'f', 2))) << j->tcp_text().toStdString();
  // undo: the arm back where it was
  w->document()->undo_stack()->undo();
  EXPECT_NEAR((Tcp().translation() - X0.translation()).norm(), 0.0, 1e-12);

  // +Z in tool axes: along the TCP's own z
  j->axes_combo()->setCurrentText("tool");
  ASSERT_TRUE(j->JogStep(2, +1).ok) << j->status().toStdString();
  const Isometry3 X2 = Tcp();
  EXPECT_NEAR((X2.translation() - X0.translation() - X0.linear() * Vector3(0, 0, 0.005)).norm(), 0.0, 1e-5);
  // Rz- 5 deg in tool axes: turned about its own z, in place
  j->step_deg()->setValue(5.0);
  ASSERT_TRUE(j->JogStep(5, -1).ok) << j->status().toStdString();
  const Isometry3 X3 = Tcp();
  EXPECT_NEAR((X3.translation() - X2.translation()).norm(), 0.0, 1e-5);
  const Matrix3 want = X2.linear() * Eigen::AngleAxisd(-5.0 * kDeg, Vector3::UnitZ()).toRotationMatrix();
  EXPECT_NEAR(Eigen::AngleAxisd(X3.linear() * want.transpose()).angle(), 0.0, 1e-4);
  EXPECT_EQ(w->document()->undo_stack()->count(), 2);   // the undone step was replaced
}

TEST_F(JogPanelTest, JointsAreSetWithinTheirLimitsAndAnUnreachableStepIsRefused) {
  QDoubleSpinBox* j1 = j->joint_box(0);
  ASSERT_NE(j1, nullptr);
  ASSERT_NE(j->joint_box(6), nullptr);   // seven joints
  EXPECT_EQ(j->joint_box(7), nullptr);
  const double before = ArmConfiguration(*w->document()->model(), j->current())[0];
  const double typed = std::round((before / kDeg + 10.0) * 100.0) / 100.0;   // the box shows 0.01 deg
  EXPECT_NEAR(j1->value(), std::round(before / kDeg * 100.0) / 100.0, 1e-9);
  j1->setValue(typed);   // typed into the box
  EXPECT_NEAR(ArmConfiguration(*w->document()->model(), j->current())[0], typed * kDeg, 1e-12);
  // beyond the limit: refused naming the joint, nothing changes
  const EditResult r = j->SetJoint(0, 999.0);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.field.find("robot[yumi]/initial_q[left]/"), std::string::npos) << r.field;
  EXPECT_NE(r.message.find("outside the joint's limits"), std::string::npos) << r.message;
  EXPECT_NEAR(ArmConfiguration(*w->document()->model(), j->current())[0], typed * kDeg, 1e-12);
  EXPECT_NEAR(j1->value(), typed, 1e-9);
  // up and up in 100 mm steps: the workspace ends, the step is refused and the arm stays
  j->axes_combo()->setCurrentText("world");
  j->step_mm()->setValue(100.0);
  EditResult last;
  int steps = 0;
  for (; steps < 20; ++steps) {
    last = j->JogStep(2, +1);
    if (!last.ok) break;
  }
  ASSERT_FALSE(last.ok) << "20 steps of 100 mm up all reached";
  EXPECT_NE(last.message.find("cannot jog there"), std::string::npos) << last.message;
  EXPECT_TRUE(j->status().contains("cannot jog there"));
}

TEST_F(JogPanelTest, ATaughtFrameIsAtTheTcp) {
  ASSERT_TRUE(j->JogStep(1, -1).ok);
  const Isometry3 X = Tcp();
  ASSERT_TRUE(j->TeachFrame("taught_pick").ok) << j->status().toStdString();
  const FrameSpec* f = w->document()->model()->FindFrame("taught_pick");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->attached_to, "world");
  EXPECT_TRUE(f->X_AF.isApprox(X, 1e-12));
  EXPECT_FALSE(j->TeachFrame("taught_pick").ok);   // the name is taken

  auto* dock = w->findChild<QDockWidget*>("dock_jog");
  ASSERT_NE(dock, nullptr);
  dock->raise();
  QApplication::processEvents();
  const fs::path out = FC_GUI_ARTIFACT_DIR;
  fs::create_directories(out);
  const std::string path = (out / "jog_panel.png").string();
  const QImage img = w->grab().toImage();
  ASSERT_TRUE(img.save(QString::fromStdString(path)));
  std::cout << "screenshot: " << path << "\n";
  std::set<QRgb> colours;
  const QRect r(j->mapTo(w.get(), QPoint(0, 0)), j->size());
  for (int y = r.top(); y < r.bottom(); y += 2)
    for (int x = r.left(); x < r.right(); x += 2) colours.insert(img.pixel(x, y));
  EXPECT_GT(colours.size(), 20u);
}

}  // namespace
}  // namespace fc::studio
