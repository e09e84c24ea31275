#include "app/property_panel.h"

#include <cmath>

#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QVBoxLayout>

namespace fc::studio {

namespace {
constexpr double kDeg = M_PI / 180.0;
const char* kPoseNames[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
const char* kPoseLabels[6] = {"x [mm]", "y [mm]", "z [mm]", "roll [deg]", "pitch [deg]", "yaw [deg]"};
const char* kRedStyle = "QLineEdit { background: #ffe0e0; border: 1px solid #d03030; }";

QString Num(double v) {
  // enough digits that re-reading gives back the value to well below a micrometre
  QString s = QString::number(v, 'f', 4);
  while (s.contains('.') && (s.endsWith('0'))) s.chop(1);
  if (s.endsWith('.')) s.chop(1);
  if (s == "-0") s = "0";
  return s;
}
QString Q(const std::string& s) { return QString::fromStdString(s); }
}  // namespace

PropertyPanel::PropertyPanel(StudioDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* outer = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  form->setLabelAlignment(Qt::AlignRight);
  outer->addLayout(form);
  outer->addStretch(1);
  kind_ = new QLabel("-", this);
  form->addRow("Kind", kind_);
  auto make = [&](const char* name, const QString& label) {
    auto* e = new QLineEdit(this);
    e->setObjectName(name);
    form->addRow(label, e);
    connect(e, &QLineEdit::editingFinished, this, [this, e] { Apply(e); });
    return e;
  };
  name_ = make("name", "Name");
  attached_ = make("attached_to", "Attached to");
  pose_label_ = new QLabel(this);
  pose_label_->setStyleSheet("color: #555;");
  form->addRow("Pose", pose_label_);
  for (int i = 0; i < 6; ++i) pose_[i] = make(kPoseNames[i], kPoseLabels[i]);
  mass_ = make("mass", "Mass [kg]");
  connect(doc_, &StudioDocument::changed, this, &PropertyPanel::Refresh);
  Refresh();
}

PropertyPanel::~PropertyPanel() {
  // the fields outlive this part of the object and emit editingFinished when focus leaves
  for (QLineEdit* e : findChildren<QLineEdit*>()) e->disconnect(this);
}

QLineEdit* PropertyPanel::field(const QString& object_name) const {
  return findChild<QLineEdit*>(object_name);
}

void PropertyPanel::SetItem(const ItemRef& item) {
  item_ = item;
  last_error_.clear();
  Refresh();
}

bool PropertyPanel::PoseOf(const ItemRef& item, Isometry3* X, QString* label) const {
  const StationSpec& s = doc_->spec();
  switch (item.kind) {
    case ItemKind::kFrame:
      for (const FrameSpec& f : s.frames)
        if (f.name == item.name) {
          *X = f.X_AF;
          *label = "X_AF, in " + Q(f.attached_to);
          return true;
        }
      break;
    case ItemKind::kPart:
      for (const PartSpec& p : s.parts)
        if (p.name == item.name) {
          *X = p.X_WP;
          *label = "X_WP, nominal, in world";
          return true;
        }
      break;
    case ItemKind::kFixture:
      for (const FixtureSpec& f : s.fixtures)
        if (f.name == item.name) {
          *X = f.X_MF;
          *label = "X_MF, in " + Q(f.mount);
          return true;
        }
      break;
    case ItemKind::kRobot:
      for (const RobotPlacementSpec& r : s.robots)
        if (r.name == item.name) {
          *X = r.X_WB;
          *label = "X_WB, in world (read-only)";
          return true;
        }
      break;
    case ItemKind::kSensor:
      for (const SensorSpec& x : s.sensors)
        if (x.name == item.name) {
          *X = x.X_MS;
          *label = "X_MS, in " + Q(x.mount) + " (read-only)";
          return true;
        }
      break;
    case ItemKind::kTool:
      for (const ToolSpec& t : s.tools)
        if (t.name == item.name) {
          *X = t.X_ET;
          *label = "X_ET, on the flange (read-only)";
          return true;
        }
      break;
    default: break;
  }
  return false;
}

void PropertyPanel::Refresh() {
  const StationSpec& s = doc_->spec();
  const bool frame = item_.kind == ItemKind::kFrame, part = item_.kind == ItemKind::kPart,
             fixture = item_.kind == ItemKind::kFixture;
  for (QLineEdit* e : findChildren<QLineEdit*>()) e->setStyleSheet({});
  kind_->setText(item_.Valid() ? ItemKindName(item_.kind) : "nothing selected");
  name_->setText(item_.Valid() ? Q(item_.name) : QString());
  name_->setReadOnly(!frame);
  name_->setEnabled(item_.Valid());
  QString attached;
  if (frame)
    for (const FrameSpec& f : s.frames)
      if (f.name == item_.name) attached = Q(f.attached_to);
  if (fixture)
    for (const FixtureSpec& f : s.fixtures)
      if (f.name == item_.name) attached = Q(f.mount);
  if (part) attached = "world";
  attached_->setText(attached);
  attached_->setReadOnly(!frame);
  attached_->setEnabled(frame || part || fixture);
  Isometry3 X = Isometry3::Identity();
  QString label;
  const bool has_pose = PoseOf(item_, &X, &label);
  const bool editable = frame || part || fixture;
  pose_label_->setText(has_pose ? label : QString("-"));
  const Vector3 p = X.translation(), rpy = RotationToRpy(X.linear());
  for (int i = 0; i < 6; ++i) {
    exact_[i] = i < 3 ? p[i] : rpy[i - 3];
    shown_[i] = has_pose ? Num(i < 3 ? exact_[i] * 1000.0 : exact_[i] / kDeg) : QString();
    pose_[i]->setText(shown_[i]);
    pose_[i]->setEnabled(has_pose);
    pose_[i]->setReadOnly(!editable);
  }
  mass_->setEnabled(part);
  mass_->setText({});
  if (part)
    for (const PartSpec& x : s.parts)
      if (x.name == item_.name) mass_->setText(Num(x.mass));
}

void PropertyPanel::Refuse(QLineEdit* field, const QString& text) {
  last_error_ = text;
  field->setStyleSheet(kRedStyle);
  emit message(text, true);
}

void PropertyPanel::Accept(const QString& text) {
  last_error_.clear();
  emit message(text, false);
}

void PropertyPanel::Apply(QLineEdit* e) {
  if (!item_.Valid() || e->isReadOnly() || !e->isEnabled()) return;
  const std::string name = item_.name;
  EditResult r;
  if (e == name_) {
    const std::string to = e->text().trimmed().toStdString();
    if (to == name) return;
    r = doc_->RenameFrame(name, to);
    if (r.ok) {
      item_ = {ItemKind::kFrame, to};
      Refresh();
      Accept("renamed frame " + Q(name) + " to " + Q(to));
      emit renamed(Q(name), Q(to));
      return;
    }
  } else if (e == attached_) {
    const std::string to = e->text().trimmed().toStdString();
    const FrameSpec* f = nullptr;
    for (const FrameSpec& x : doc_->spec().frames)
      if (x.name == name) f = &x;
    if (f == nullptr || f->attached_to == to) return;
    r = doc_->SetFrameAttachment(name, to);
    if (r.ok) return Accept("frame " + Q(name) + " attached to " + Q(to));
  } else if (e == mass_) {
    bool ok = false;
    const double m = e->text().trimmed().toDouble(&ok);
    if (!ok) return Refuse(e, "Mass [kg]: '" + e->text() + "' is not a number");
    if (!(m > 0.0)) return Refuse(e, "Mass [kg]: " + e->text() + " kg: the mass must be positive");
    for (const PartSpec& p : doc_->spec().parts)
      if (p.name == name && p.mass == m) return;
    r = doc_->SetPartMass(name, m);
    if (r.ok) return Accept("mass of " + Q(name) + " set to " + Num(m) + " kg");
  } else {
    return ApplyPose(e);
  }
  Refuse(e, Q(r.message));
}

void PropertyPanel::ApplyPose(QLineEdit* edited) {
  double v[6];
  bool changed = false;
  for (int i = 0; i < 6; ++i) {
    const QString t = pose_[i]->text().trimmed();
    if (t == shown_[i]) {
      v[i] = exact_[i];
      continue;
    }
    bool ok = false;
    const double x = t.toDouble(&ok);
    if (!ok || !std::isfinite(x))
      return Refuse(pose_[i], QString(kPoseLabels[i]) + ": '" + pose_[i]->text() + "' is not a number");
    v[i] = i < 3 ? x / 1000.0 : x * kDeg;
    changed = true;
  }
  if (!changed) return;
  const Isometry3 X = XyzRpy(Vector3(v[0], v[1], v[2]), Vector3(v[3], v[4], v[5]));
  EditResult r;
  switch (item_.kind) {
    case ItemKind::kFrame: r = doc_->MoveFrame(item_.name, X); break;
    case ItemKind::kPart: r = doc_->SetPartPose(item_.name, X); break;
    case ItemKind::kFixture: r = doc_->SetFixturePose(item_.name, X); break;
    default: return;
  }
  if (!r.ok) return Refuse(edited, Q(r.message));
  Accept(QString(ItemKindName(item_.kind)) + " " + Q(item_.name) + " moved to (" + Num(v[0] * 1000) +
         ", " + Num(v[1] * 1000) + ", " + Num(v[2] * 1000) + ") mm");
}

}  // namespace fc::studio
