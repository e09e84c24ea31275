#pragma once
// The "Jog" dock: moves a robot arm of the station and teaches positions. An arm and its TCP
// (a station tool on it, or the flange); one spin box per joint (deg, within its limits:
// editing one is a document command, undoable); Cartesian jog buttons X-/X+, Y, Z (a step in
// mm) and Rx, Ry, Rz (a step in deg) in world or tool axes, solved by the IK of app/jog.h;
// the TCP pose readout (mm, deg); "Teach frame" adds a world frame at the TCP (a target for
// movej/movel). The viewport shows the arm as it is jogged (the station's configuration).

#include <vector>

#include <QWidget>

#include "app/jog.h"
#include "app/studio_document.h"

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;

namespace fc::studio {

class JogPanel : public QWidget {
  Q_OBJECT

 public:
  explicit JogPanel(StudioDocument* doc, QWidget* parent = nullptr);

  // What the controls do (tests call them too): each is a document command.
  EditResult SetJoint(int joint, double deg);
  // axis 0..5 = x, y, z, rx, ry, rz; sign +1 or -1: one step (step_mm / step_deg).
  EditResult JogStep(int axis, int sign);
  EditResult TeachFrame(const std::string& name);

  QComboBox* arm_combo() const { return arm_; }
  QComboBox* tool_combo() const { return tool_; }
  QComboBox* axes_combo() const { return axes_; }      // "world" | "tool"
  QDoubleSpinBox* step_mm() const { return step_mm_; }
  QDoubleSpinBox* step_deg() const { return step_deg_; }
  QDoubleSpinBox* joint_box(int i) const { return i < static_cast<int>(joints_.size()) ? joints_[i] : nullptr; }
  QPushButton* jog_button(int axis, int sign) const { return buttons_[axis][sign > 0 ? 1 : 0]; }
  QString tcp_text() const;
  QString status() const;
  JogArm current() const;

 signals:
  void message(const QString& text, bool error);

 private:
  void RebuildArms();
  // The arm's tools; a new arm gets its first tool (over the flange), the same arm keeps the pick.
  void RebuildTools(bool arm_changed);
  void RebuildJoints();
  void ShowPose();
  void Show(const EditResult& r, const QString& ok_text);

  StudioDocument* doc_;
  QComboBox *arm_, *tool_, *axes_;
  QDoubleSpinBox *step_mm_, *step_deg_;
  QFormLayout* joint_form_;
  QWidget* joint_box_;
  std::vector<QDoubleSpinBox*> joints_;
  QPushButton* buttons_[6][2] = {};
  QLabel *tcp_, *status_;
  QLineEdit* frame_name_;
  bool rebuilding_ = false;
};

}  // namespace fc::studio
