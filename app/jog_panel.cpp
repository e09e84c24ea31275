#include "app/jog_panel.h"

#include <cmath>
#include <numbers>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "app/studio_document.h"
#include "station/errors.h"

namespace fc::studio {
namespace {
QString Q(const std::string& s) { return QString::fromStdString(s); }
constexpr double kDeg = std::numbers::pi / 180.0;
const char* kAxisNames[6] = {"X", "Y", "Z", "Rx", "Ry", "Rz"};
}  // namespace

JogPanel::JogPanel(StudioDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* outer = new QHBoxLayout(this);
  outer->setContentsMargins(4, 4, 4, 4);

  auto* left = new QVBoxLayout;
  auto* pick = new QFormLayout;
  arm_ = new QComboBox(this);
  arm_->setObjectName("jog_arm");
  arm_->setToolTip("The arm to jog (robot/arm)");
  tool_ = new QComboBox(this);
  tool_->setObjectName("jog_tool");
  tool_->setToolTip("The TCP: a station tool on the arm, or the flange");
  pick->addRow("Arm", arm_);
  pick->addRow("TCP", tool_);
  left->addLayout(pick);
  auto* joints = new QGroupBox("Joints [deg]", this);
  joint_box_ = joints;
  joint_form_ = new QFormLayout(joints);
  left->addWidget(joints, 1);
  outer->addLayout(left, 1);

  auto* right = new QVBoxLayout;
  auto* cart = new QGroupBox("Cartesian", this);
  auto* grid = new QGridLayout(cart);
  axes_ = new QComboBox(this);
  axes_->setObjectName("jog_axes");
  axes_->addItems({"world", "tool"});
  axes_->setToolTip("world: along the world axes; tool: along the TCP's own axes, rotating about the TCP");
  step_mm_ = new QDoubleSpinBox(this);
  step_mm_->setObjectName("jog_step_mm");
  step_mm_->setRange(0.01, 100.0);
  step_mm_->setDecimals(2);
  step_mm_->setValue(5.0);
  step_mm_->setSuffix(" mm");
  step_deg_ = new QDoubleSpinBox(this);
  step_deg_->setObjectName("jog_step_deg");
  step_deg_->setRange(0.01, 45.0);
  step_deg_->setDecimals(2);
  step_deg_->setValue(5.0);
  step_deg_->setSuffix(" deg");
  grid->addWidget(new QLabel("Axes"), 0, 0);
  grid->addWidget(axes_, 0, 1, 1, 3);
  grid->addWidget(new QLabel("Step"), 1, 0);
  grid->addWidget(step_mm_, 1, 1);
  grid->addWidget(step_deg_, 1, 2, 1, 2);
  for (int a = 0; a < 6; ++a) {
    for (int s = 0; s < 2; ++s) {
      auto* b = new QPushButton(QString("%1%2").arg(kAxisNames[a], s ? "+" : "-"), this);
      b->setObjectName(QString("jog_%1%2").arg(QString(kAxisNames[a]).toLower(), s ? "p" : "m"));
      b->setToolTip(QString("One step %1 along %2").arg(s ? "+" : "-", kAxisNames[a]));
      b->setAutoRepeat(true);   // held: steps on
      b->setAutoRepeatDelay(400);
      b->setAutoRepeatInterval(150);
      connect(b, &QPushButton::clicked, this, [this, a, s] { JogStep(a, s ? +1 : -1); });
      buttons_[a][s] = b;
      grid->addWidget(b, 2 + a % 3, (a / 3) * 2 + s);   // X Y Z in columns 0-1, Rx Ry Rz in 2-3
    }
  }
  right->addWidget(cart);
  tcp_ = new QLabel(this);
  tcp_->setObjectName("jog_tcp");
  tcp_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  right->addWidget(tcp_);
  auto* teach = new QHBoxLayout;
  frame_name_ = new QLineEdit("taught_1", this);
  frame_name_->setObjectName("jog_frame_name");
  auto* teach_b = new QPushButton("Teach frame", this);
  teach_b->setObjectName("jog_teach");
  teach_b->setToolTip("Add a world frame at the TCP (a movej/movel target)");
  connect(teach_b, &QPushButton::clicked, this, [this] { TeachFrame(frame_name_->text().trimmed().toStdString()); });
  teach->addWidget(frame_name_, 1);
  teach->addWidget(teach_b);
  right->addLayout(teach);
  status_ = new QLabel(this);
  status_->setObjectName("jog_status");
  status_->setWordWrap(true);
  right->addWidget(status_);
  right->addStretch(1);
  outer->addLayout(right, 1);

  connect(arm_, &QComboBox::currentIndexChanged, this, [this] {
    if (rebuilding_) return;
    RebuildTools(/*arm_changed=*/true);
    RebuildJoints();
  });
  connect(tool_, &QComboBox::currentIndexChanged, this, [this] {
    if (!rebuilding_) ShowPose();
  });
  connect(doc_, &StudioDocument::changed, this, [this] {
    RebuildArms();
    RebuildJoints();
  });
  RebuildArms();
  RebuildJoints();
}

JogArm JogPanel::current() const {
  JogArm a;
  const QString arm = arm_->currentText();
  const int slash = arm.indexOf('/');
  if (slash < 0) return a;
  a.robot = arm.left(slash).toStdString();
  a.arm = arm.mid(slash + 1).toStdString();
  a.tool = tool_->currentText() == "flange" ? "" : tool_->currentText().toStdString();
  return a;
}

QString JogPanel::tcp_text() const { return tcp_->text(); }
QString JogPanel::status() const { return status_->text(); }

void JogPanel::RebuildArms() {
  rebuilding_ = true;
  const QString keep = arm_->currentText();
  arm_->clear();
  const StationModel& st = *doc_->model();
  for (size_t r = 0; r < st.robots.size(); ++r)
    for (const ArmModel& a : st.robots[r].arms) arm_->addItem(Q(st.spec.robots[r].name + "/" + a.name));
  const bool same = arm_->findText(keep) >= 0;
  if (same) arm_->setCurrentText(keep);
  rebuilding_ = false;
  RebuildTools(!same);
}

void JogPanel::RebuildTools(bool arm_changed) {
  rebuilding_ = true;
  const QString keep_tool = tool_->currentText();
  const StationModel& st = *doc_->model();
  tool_->clear();
  tool_->addItem("flange");
  const JogArm a = current();
  for (const ToolSpec& t : st.spec.tools)
    if (t.robot == a.robot && t.arm == a.arm) tool_->addItem(Q(t.name));
  if (!arm_changed && tool_->findText(keep_tool) >= 0) tool_->setCurrentText(keep_tool);
  else if (tool_->count() > 1) tool_->setCurrentIndex(1);   // the arm's tool over its flange
  rebuilding_ = false;
}

void JogPanel::RebuildJoints() {
  rebuilding_ = true;
  const JogArm a = current();
  const StationModel& st = *doc_->model();
  const int r = st.FindRobot(a.robot);
  const bool have = r >= 0 && !a.arm.empty();
  std::vector<int> joint_ids;
  if (have) joint_ids = st.robots[r].Arm(a.arm).joints;
  if (joint_ids.size() != joints_.size()) {
    while (joint_form_->rowCount() > 0) joint_form_->removeRow(0);
    joints_.clear();
    for (size_t i = 0; i < joint_ids.size(); ++i) {
      auto* box = new QDoubleSpinBox(joint_box_);
      box->setObjectName(QString("jog_joint_%1").arg(i + 1));
      box->setDecimals(2);
      box->setSingleStep(1.0);
      box->setKeyboardTracking(false);   // one command per entered value, not per digit
      connect(box, &QDoubleSpinBox::valueChanged, this, [this, i](double deg) {
        if (!rebuilding_) SetJoint(static_cast<int>(i), deg);
      });
      joint_form_->addRow(QString("J%1").arg(i + 1), box);
      joints_.push_back(box);
    }
  }
  if (have) {
    const ArmVector q = ArmConfiguration(st, a);
    for (size_t i = 0; i < joint_ids.size(); ++i) {
      const JointModel& j = st.robots[r].joints[joint_ids[i]];
      joints_[i]->setRange(j.lower / kDeg, j.upper / kDeg);
      joints_[i]->setValue(q[static_cast<int>(i)] / kDeg);
      joints_[i]->setToolTip(QString("%1: [%2, %3] deg").arg(Q(j.name)).arg(j.lower / kDeg, 0, 'f', 1).arg(j.upper / kDeg, 0, 'f', 1));
      if (auto* label = qobject_cast<QLabel*>(joint_form_->labelForField(joints_[i]))) label->setText(Q(j.name));
    }
  }
  for (auto& row : buttons_)
    for (QPushButton* b : row) b->setEnabled(have);
  rebuilding_ = false;
  ShowPose();
}

void JogPanel::ShowPose() {
  const JogArm a = current();
  if (a.robot.empty()) {
    tcp_->setText("no robot to jog");
    return;
  }
  try {
    const Isometry3 X = TcpPose(*doc_->model(), a, ArmConfiguration(*doc_->model(), a));
    const Vector3 p = X.translation() * 1000.0, rpy = RotationToRpy(X.linear()) / kDeg;
    tcp_->setText(QString("TCP in world: x %1  y %2  z %3 mm   roll %4  pitch %5  yaw %6 deg")
                      .arg(p.x(), 0, 'f', 2).arg(p.y(), 0, 'f', 2).arg(p.z(), 0, 'f', 2)
                      .arg(rpy.x(), 0, 'f', 2).arg(rpy.y(), 0, 'f', 2).arg(rpy.z(), 0, 'f', 2));
  } catch (const InputError& e) {
    tcp_->setText(Q(e.what()));
  }
}

void JogPanel::Show(const EditResult& r, const QString& ok_text) {
  status_->setText(r.ok ? ok_text : Q(r.message));
  status_->setStyleSheet(r.ok ? "color: #24844a;" : "color: #c01818;");
  emit message(r.ok ? ok_text : Q(r.message), !r.ok);
  if (!r.ok) RebuildJoints();   // the boxes show the configuration the station has
}

EditResult JogPanel::SetJoint(int joint, double deg) {
  const JogArm a = current();
  EditResult r;
  try {
    ArmVector q = ArmConfiguration(*doc_->model(), a);
    if (joint < 0 || joint >= q.size()) return EditResult::Error("no joint " + std::to_string(joint + 1));
    q[joint] = deg * kDeg;
    r = doc_->SetArmConfiguration(a.robot, a.arm, q);
  } catch (const InputError& e) {
    r = EditResult::Error(e.what(), e.field());
  }
  Show(r, QString("J%1 = %2 deg").arg(joint + 1).arg(deg, 0, 'f', 2));
  return r;
}

EditResult JogPanel::JogStep(int axis, int sign) {
  const JogArm a = current();
  EditResult r;
  try {
    const ArmVector q = ArmConfiguration(*doc_->model(), a);
    Vector3 p = Vector3::Zero(), rot = Vector3::Zero();
    if (axis < 3) p[axis] = sign * step_mm_->value() / 1000.0;
    else rot[axis - 3] = sign * step_deg_->value() * kDeg;
    const ArmVector q2 = JogCartesian(*doc_->model(), a, q, p, rot, axes_->currentText() == "tool");
    r = doc_->SetArmConfiguration(a.robot, a.arm, q2);
  } catch (const InputError& e) {
    r = EditResult::Error(e.what(), e.field());
  }
  Show(r, QString("jogged %1%2 in %3 axes").arg(kAxisNames[axis], sign > 0 ? "+" : "-", axes_->currentText()));
  return r;
}

EditResult JogPanel::TeachFrame(const std::string& name) {
  const JogArm a = current();
  EditResult r;
  try {
    FrameSpec f;
    f.name = name;
    f.attached_to = "world";
    f.X_AF = TcpPose(*doc_->model(), a, ArmConfiguration(*doc_->model(), a));
    r = doc_->AddFrame(f);
  } catch (const InputError& e) {
    r = EditResult::Error(e.what(), e.field());
  }
  Show(r, "taught frame " + Q(name) + " at the TCP");
  if (r.ok) {
    // the next free name
    int k = 1;
    while (doc_->model()->FindFrame("taught_" + std::to_string(k)) != nullptr) ++k;
    frame_name_->setText(QString("taught_%1").arg(k));
  }
  return r;
}

}  // namespace fc::studio
