#include "app/object_dialogs.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QLayout>
#include <QLineEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "station/errors.h"

namespace fc::studio {

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr double kMm = 1e-3;
const char* kRedStyle = "QLineEdit { background: #ffe0e0; border: 1px solid #d03030; }";
QString Q(const std::string& s) { return QString::fromStdString(s); }

QStringList Materials(const StationSpec& s) {
  QStringList l;
  for (const MaterialSpec& m : s.materials) l << Q(m.name);
  return l;
}
QStringList Arms(const StudioDocument& d) {
  QStringList l;
  const StationSpec& s = d.spec();
  for (size_t r = 0; r < s.robots.size() && r < d.model()->robots.size(); ++r)
    for (const ArmModel& a : d.model()->robots[r].arms) l << Q(s.robots[r].name + "/" + a.name);
  return l;
}
// "bla/part[p]/@mass" -> "mass"
QString AttributeOf(const std::string& field) {
  const size_t at = field.rfind("/@");
  return at == std::string::npos ? QString() : Q(field.substr(at + 2));
}
// The red message line under a dialog's fields and its OK / Cancel: OK accepts only when
// `apply` succeeds (a refused edit keeps the dialog open with its message).
QLabel* AddMessageAndButtons(QDialog* dialog, QBoxLayout* outer, std::function<bool()> apply) {
  auto* message = new QLabel(dialog);
  message->setObjectName("message");
  message->setWordWrap(true);
  message->setStyleSheet("color: #c01818;");
  outer->addWidget(message);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, dialog);
  buttons->button(QDialogButtonBox::Ok)->setObjectName("ok");
  outer->addWidget(buttons);
  QObject::connect(buttons, &QDialogButtonBox::accepted, dialog, [dialog, apply] {
    if (apply()) dialog->accept();
  });
  QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::reject);
  return message;
}
}  // namespace

const char* NewObjectKindName(NewObjectKind k) {
  switch (k) {
    case NewObjectKind::kRobot: return "robot";
    case NewObjectKind::kSensor: return "sensor";
    case NewObjectKind::kFixture: return "fixture";
    case NewObjectKind::kPart: return "part";
    case NewObjectKind::kTool: return "tool";
    case NewObjectKind::kMaterial: return "material";
    case NewObjectKind::kShape: return "shape";
  }
  return "object";
}

AddObjectDialog::AddObjectDialog(StudioDocument* doc, NewObjectKind kind, QWidget* parent)
    : QDialog(parent), doc_(doc), kind_(kind) {
  setObjectName(QString("add_%1_dialog").arg(NewObjectKindName(kind)));
  setWindowTitle(QString("Add %1").arg(NewObjectKindName(kind)));
  auto* outer = new QVBoxLayout(this);
  form_ = new QFormLayout;
  form_->setLabelAlignment(Qt::AlignRight);
  outer->addLayout(form_);
  const StationSpec& s = doc->spec();
  // a free default name: kind_1, kind_2, ...
  QString name;
  for (int i = 1;; ++i) {
    name = QString("%1_%2").arg(NewObjectKindName(kind)).arg(i);
    bool used = false;
    for (const FrameSpec& x : s.frames) used |= Q(x.name) == name;
    for (const PartSpec& x : s.parts) used |= Q(x.name) == name;
    for (const FixtureSpec& x : s.fixtures) used |= Q(x.name) == name;
    for (const SensorSpec& x : s.sensors) used |= Q(x.name) == name;
    for (const RobotPlacementSpec& x : s.robots) used |= Q(x.name) == name;
    for (const ToolSpec& x : s.tools) used |= Q(x.name) == name;
    for (const MaterialSpec& x : s.materials) used |= Q(x.name) == name;
    if (!used) break;
  }
  if (kind != NewObjectKind::kShape) AddField("name", "Name", name);
  switch (kind) {
    case NewObjectKind::kShape: {
      QStringList objects;
      for (const FixtureSpec& x : s.fixtures) objects << Q(x.name);
      for (const PartSpec& x : s.parts) objects << Q(x.name);
      AddCombo("object", "On", objects, false)->setToolTip("the part or fixture the shape is added to");
      AddField("size_x", "Box x [mm]", "10");
      AddField("size_y", "Box y [mm]", "10");
      AddField("size_z", "Box z [mm]", "10");
      AddField("rgba", "Colour (r g b a)", "0.55 0.58 0.62 1");
      AddMeshFields();
      break;
    }
    case NewObjectKind::kRobot:
      AddCombo("urdf", "URDF",
               {"resource:robots/yumi/yumi.urdf", "resource:robots/irb140/irb140.urdf",
                "resource:robots/irb120/irb120.urdf"},
               true)
          ->setToolTip("resource:robots/... or a URDF path (relative: to the station's folder)");
      break;
    case NewObjectKind::kSensor: {
      AddCombo("type", "Type", {"ft", "estimated"}, false)
          ->setToolTip("ft: a six-axis F/T sensor; estimated: the wrench from an arm's motor torques");
      AddCombo("mount", "Mount", QStringList{"world"} + Arms(*doc), true)
          ->setToolTip("world: a table sensor fixtures stand on; <robot>/<arm>: at the flange");
      AddField("force_noise", "Force noise [N]", "0");
      AddField("torque_noise", "Torque noise [Nm]", "0");
      AddField("height", "Height [mm]", "30");
      AddField("cutoff_hz", "Cut-off [Hz] (estimated)", "10");
      break;
    }
    case NewObjectKind::kFixture: {
      QStringList mounts{"world"};
      for (const SensorSpec& x : s.sensors)
        if (!x.IsWrist()) mounts << Q(x.name);
      AddCombo("mount", "Mount", mounts, true)->setToolTip("world, or a table sensor it stands on");
      AddCombo("material", "Material", Materials(s), true);
      AddField("size_x", "Box x [mm]", "100");
      AddField("size_y", "Box y [mm]", "100");
      AddField("size_z", "Box z [mm]", "8");
      AddMeshFields();
      break;
    }
    case NewObjectKind::kPart:
      AddField("mass", "Mass [kg]", "0.05");
      AddCombo("material", "Material", Materials(s), true);
      AddField("size_x", "Box x [mm]", "40");
      AddField("size_y", "Box y [mm]", "40");
      AddField("size_z", "Box z [mm]", "40");
      AddMeshFields();
      AddField("unc_x", "Uncertainty x [mm]", "0");
      AddField("unc_y", "Uncertainty y [mm]", "0");
      AddField("unc_yaw", "Uncertainty yaw [deg]", "0");
      break;
    case NewObjectKind::kTool:
      AddCombo("arm", "Arm", Arms(*doc), true)->setToolTip("the TCP is given in this arm's flange frame");
      break;
    case NewObjectKind::kMaterial:
      AddField("stiffness", "Stiffness [N/mm]", "100")->setToolTip("contact stiffness; 0 = rigid");
      AddField("damping", "Damping [N s/m]", "100");
      AddField("friction", "Friction [-]", "0.5");
      break;
  }
  if (kind != NewObjectKind::kMaterial) {
    const bool tool = kind == NewObjectKind::kTool;
    AddField("x", "x [mm]", "0");
    AddField("y", "y [mm]", "0");
    AddField("z", "z [mm]", tool ? "113.2" : "0");
    AddField("roll", "roll [deg]", "0");
    AddField("pitch", "pitch [deg]", "0");
    AddField("yaw", "yaw [deg]", "0");
  }
  message_ = AddMessageAndButtons(this, outer, [this] { return Apply().ok; });
  setMinimumWidth(420);
}

void AddObjectDialog::AddMeshFields() {
  AddField("mesh", "Mesh file", "")
      ->setToolTip("STL, OBJ, DAE, glTF, ... (assimp); empty: the box above. Collides as its convex hull "
                   "(MuJoCo): give a concave fixture as boxes");
  AddCombo("mesh_units", "Mesh units", {"mm", "m", "in"}, false)->setToolTip("the units the file's coordinates are in");
  AddCombo("mesh_place", "Mesh placed", {"bottom centre at the frame", "file origin at the frame"}, false);
}

QLineEdit* AddObjectDialog::AddField(const QString& name, const QString& label, const QString& value) {
  auto* e = new QLineEdit(value, this);
  e->setObjectName(name);
  form_->addRow(label, e);
  fields_[name] = e;
  labels_[name] = label;
  return e;
}

QComboBox* AddObjectDialog::AddCombo(const QString& name, const QString& label, const QStringList& items,
                                     bool editable) {
  auto* c = new QComboBox(this);
  c->setObjectName(name);
  c->setEditable(editable);
  c->addItems(items);
  form_->addRow(label, c);
  combos_[name] = c;
  labels_[name] = label;
  return c;
}

QLineEdit* AddObjectDialog::field(const QString& name) const {
  const auto it = fields_.find(name);
  return it == fields_.end() ? nullptr : it->second;
}
QComboBox* AddObjectDialog::combo(const QString& name) const {
  const auto it = combos_.find(name);
  return it == combos_.end() ? nullptr : it->second;
}
std::string AddObjectDialog::object_name() const {
  if (kind_ == NewObjectKind::kShape) return combo("object")->currentText().toStdString();
  return field("name")->text().trimmed().toStdString();
}

void AddObjectDialog::Refuse(const QString& text, const QString& field_name) {
  error_ = text;
  message_->setText(text);
  if (QLineEdit* e = field(field_name)) e->setStyleSheet(kRedStyle);
  layout()->activate();
  adjustSize();   // room for the wrapped message
}

bool AddObjectDialog::Number(const QString& name, double* v) {
  bool ok = false;
  const double x = field(name)->text().trimmed().toDouble(&ok);
  if (!ok || !std::isfinite(x)) {
    Refuse(QString("%1: '%2' is not a number").arg(labels_[name], field(name)->text()), name);
    return false;
  }
  *v = x;
  return true;
}

bool AddObjectDialog::Pose(Isometry3* X) {
  double p[6];
  const char* names[6] = {"x", "y", "z", "roll", "pitch", "yaw"};
  for (int i = 0; i < 6; ++i)
    if (!Number(names[i], &p[i])) return false;
  *X = XyzRpy(Vector3(p[0], p[1], p[2]) * kMm, Vector3(p[3], p[4], p[5]) * kDeg);
  return true;
}

EditResult AddObjectDialog::Apply() {
  error_.clear();
  message_->clear();
  for (auto& [n, e] : fields_) e->setStyleSheet("");
  const std::string name = object_name();
  auto text = [&](const char* c) { return combo(c)->currentText().trimmed().toStdString(); };
  Isometry3 X = Isometry3::Identity();
  if (kind_ != NewObjectKind::kMaterial && !Pose(&X)) return EditResult::Error(error_.toStdString());
  // the object's one shape: the mesh file when one is given, else the box
  auto box = [&](ShapeSpec* g, const char* rgba) {
    if (const std::string file = field("mesh")->text().trimmed().toStdString(); !file.empty()) {
      const std::string units = text("mesh_units");
      const double scale = units == "mm" ? 0.001 : units == "in" ? 0.0254 : 1.0;
      try {
        const std::string base = doc_->station_path().empty()
                                     ? std::filesystem::current_path().string()
                                     : std::filesystem::path(doc_->station_path()).parent_path().string();
        *g = MeshShape(ResolvePath(file, base), scale, text("mesh_place") == "bottom centre at the frame");
      } catch (const InputError& e) {
        Refuse(Q(e.what()), "mesh");
        return false;
      }
      g->rgba = rgba;
      return true;
    }
    double sx = 0, sy = 0, sz = 0;
    if (!Number("size_x", &sx) || !Number("size_y", &sy) || !Number("size_z", &sz)) return false;
    if (!(sx > 0 && sy > 0 && sz > 0)) {
      Refuse("Box [mm]: the sizes must be > 0", sx > 0 ? (sy > 0 ? "size_z" : "size_y") : "size_x");
      return false;
    }
    g->kind = ShapeSpec::Kind::kBox;
    g->size = Vector3(sx, sy, sz) * kMm;
    g->rgba = rgba;
    return true;
  };
  EditResult r;
  switch (kind_) {
    case NewObjectKind::kRobot: {
      RobotPlacementSpec x;
      x.name = name;
      x.urdf = text("urdf");
      x.X_WB = X;
      r = doc_->AddRobot(x);
      break;
    }
    case NewObjectKind::kSensor: {
      if (text("type") == "estimated") {
        ForceEstimatorSpec x;
        x.name = name;
        x.mount = text("mount");
        x.X_MS = X;
        if (!Number("cutoff_hz", &x.cutoff_hz)) return EditResult::Error(error_.toStdString());
        r = doc_->AddSensor(x);
      } else {
        SensorSpec x;
        x.name = name;
        x.mount = text("mount");
        x.X_MS = X;
        double h = 0;
        if (!Number("force_noise", &x.force_noise) || !Number("torque_noise", &x.torque_noise) ||
            !Number("height", &h))
          return EditResult::Error(error_.toStdString());
        x.height = h * kMm;
        r = doc_->AddSensor(x);
      }
      break;
    }
    case NewObjectKind::kFixture: {
      FixtureSpec x;
      x.name = name;
      x.mount = text("mount");
      x.material = text("material");
      x.X_MF = X;
      ShapeSpec g;
      if (!box(&g, "0.7 0.72 0.75 1")) return EditResult::Error(error_.toStdString());
      if (g.kind == ShapeSpec::Kind::kBox) g.X_BG.translation() = Vector3(0, 0, g.size.z() / 2);   // standing on the frame
      x.shapes = {g};
      r = doc_->AddFixture(x);
      break;
    }
    case NewObjectKind::kPart: {
      PartSpec x;
      x.name = name;
      x.material = text("material");
      x.X_WP = X;
      ShapeSpec g;
      double ux = 0, uy = 0, uyaw = 0;
      if (!Number("mass", &x.mass) || !box(&g, "0.5 0.5 0.52 1") || !Number("unc_x", &ux) ||
          !Number("unc_y", &uy) || !Number("unc_yaw", &uyaw))
        return EditResult::Error(error_.toStdString());
      x.shapes = {g};
      x.uncertainty.xyz = Vector3(ux, uy, 0) * kMm;
      x.uncertainty.rpy = Vector3(0, 0, uyaw) * kDeg;
      r = doc_->AddPart(x);
      break;
    }
    case NewObjectKind::kTool: {
      ToolSpec x;
      x.name = name;
      const std::string arm = text("arm");
      const size_t slash = arm.find('/');
      x.robot = arm.substr(0, slash);
      x.arm = slash == std::string::npos ? "" : arm.substr(slash + 1);
      x.X_ET = X;
      r = doc_->AddTool(x);
      break;
    }
    case NewObjectKind::kShape: {
      ShapeSpec g;
      if (!box(&g, "0.55 0.58 0.62 1")) return EditResult::Error(error_.toStdString());
      g.rgba = field("rgba")->text().trimmed().toStdString();
      g.X_BG = X * g.X_BG;   // the shape's pose on the object (a mesh's placement within it)
      r = doc_->AddShape(name, g);
      break;
    }
    case NewObjectKind::kMaterial: {
      MaterialSpec x;
      x.name = name;
      double k = 0;
      if (!Number("stiffness", &k) || !Number("damping", &x.damping) || !Number("friction", &x.friction))
        return EditResult::Error(error_.toStdString());
      x.stiffness = k * 1000.0;   // N/mm -> N/m
      r = doc_->AddMaterial(x);
      break;
    }
  }
  if (!r.ok) {
    QString f = AttributeOf(r.field);
    if (f == "xyz" || f == "rpy_deg") f = f == "xyz" ? "x" : "roll";
    Refuse(Q(r.message), field(f) ? f : QString());
  }
  return r;
}

// ---- OperationDialog ---------------------------------------------------------------------

OperationDialog::OperationDialog(StudioDocument* doc, const std::string& id, QWidget* parent)
    : QDialog(parent), doc_(doc), id_(id) {
  setObjectName("operation_dialog");
  setWindowTitle(id.empty() ? "Add assembly operation" : "Edit operation " + Q(id));
  const StationSpec& s = doc->spec();
  AssemblyOperationSpec op;
  for (const AssemblyOperationSpec& o : s.assembly.operations)
    if (o.id == id) op = o;
  auto* outer = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  form->setLabelAlignment(Qt::AlignRight);
  outer->addLayout(form);
  auto add_field = [&](const QString& n, const QString& label, const QString& v) {
    auto* e = new QLineEdit(v, this);
    e->setObjectName(n);
    form->addRow(label, e);
    fields_[n] = e;
  };
  auto add_combo = [&](const QString& n, const QString& label, QStringList items, const std::string& current) {
    auto* c = new QComboBox(this);
    c->setObjectName(n);
    c->setEditable(true);
    if (!current.empty() && !items.contains(Q(current))) items.prepend(Q(current));
    c->addItems(items);
    if (!current.empty()) c->setCurrentText(Q(current));
    form->addRow(label, c);
    combos_[n] = c;
  };
  QStringList parts, bases, frames, sensors, tools, skills{""};
  for (const PartSpec& p : s.parts) parts << Q(p.name);
  for (const FixtureSpec& f : s.fixtures) bases << Q(f.name);
  bases << parts;
  for (const AssemblyOperationSpec& o : s.assembly.operations)
    if (o.id != id) bases << Q(o.result);
  for (const FrameSpec& f : s.frames) frames << Q(f.name);
  for (const SensorSpec& x : s.sensors) sensors << Q(x.name);
  for (const ForceEstimatorSpec& x : s.force_estimators) sensors << Q(x.name);
  for (const ToolSpec& t : s.tools) tools << Q(t.name);
  for (const std::string& k : doc->RunnableSkills()) skills << Q(k);
  int n = 1;
  while (std::any_of(s.assembly.operations.begin(), s.assembly.operations.end(),
                     [&](const AssemblyOperationSpec& o) { return o.id == "op_" + std::to_string(n); }))
    ++n;
  add_field("id", "Operation id", id.empty() ? QString("op_%1").arg(n) : Q(id));
  add_combo("moved", "Moved part", parts, op.moved);
  add_combo("base", "Onto (fixture, part, result)", bases, op.base);
  add_combo("part_frame", "Relation: frame on the part", frames, op.part_frame);
  add_combo("target_frame", "Relation: target frame", frames, op.target_frame);
  add_field("tolerance", "Tolerance [mm]", QString::number(op.tolerance * 1000.0));
  add_combo("skill", "Sensor skill", skills, op.skill);
  add_combo("sensor", "Sensor", sensors, op.sensor);
  add_field("start_offset", "Skill start: relation shifted [mm]",
            QString("%1 %2 %3").arg(op.start_offset.x() * 1000.0).arg(op.start_offset.y() * 1000.0).arg(op.start_offset.z() * 1000.0));
  fields_["start_offset"]->setToolTip("x y z in the target frame's axes: where the skill starts, clear of the walls");
  const AssemblyGraspSpec* g = nullptr;
  for (const AssemblyGraspSpec& x : s.assembly.grasps)
    if (x.part == (op.moved.empty() ? (parts.isEmpty() ? std::string() : parts[0].toStdString()) : op.moved)) g = &x;
  add_combo("grasp_frame", "Grasp: TCP frame on the part", frames, g ? g->frame : "");
  add_combo("tool", "Grasp: gripper tool", tools, g ? g->tool : "");
  add_field("approach", "Grasp: approach [mm]", QString::number((g ? g->approach : 0.05) * 1000.0));
  message_ = AddMessageAndButtons(this, outer, [this] { return Apply().ok; });
  setMinimumWidth(460);
}

QLineEdit* OperationDialog::field(const QString& name) const {
  const auto it = fields_.find(name);
  return it == fields_.end() ? nullptr : it->second;
}
QComboBox* OperationDialog::combo(const QString& name) const {
  const auto it = combos_.find(name);
  return it == combos_.end() ? nullptr : it->second;
}

EditResult OperationDialog::Apply() {
  auto text = [&](const char* c) { return combo(c)->currentText().trimmed().toStdString(); };
  auto refuse = [&](const QString& m) {
    error_ = m;
    message_->setText(m);
    layout()->activate();
    adjustSize();
    return EditResult::Error(m.toStdString());
  };
  AssemblyOperationSpec op;
  for (const AssemblyOperationSpec& o : doc_->spec().assembly.operations)
    if (o.id == id_) op = o;   // keeps what the dialog does not show (binds, start, retract)
  op.id = field("id")->text().trimmed().toStdString();
  if (op.result == id_ || id_.empty()) op.result.clear();   // follows the id
  op.moved = text("moved");
  op.base = text("base");
  op.part_frame = text("part_frame");
  op.target_frame = text("target_frame");
  bool ok = false;
  const double tol_mm = field("tolerance")->text().trimmed().toDouble(&ok);
  if (!ok) return refuse("Tolerance [mm]: '" + field("tolerance")->text() + "' is not a number");
  op.tolerance = tol_mm * 1e-3;
  if (op.skill != text("skill")) op.binds.clear();   // another skill: the planner binds it
  op.skill = text("skill");
  op.skill_version = 0;
  op.sensor = text("sensor");
  {
    const QStringList w = field("start_offset")->text().simplified().split(' ');
    double v[3] = {};
    for (int i = 0; i < 3; ++i) {
      bool num = w.size() == 3;
      if (num) v[i] = w[i].toDouble(&num);
      if (!num) return refuse("Skill start [mm]: '" + field("start_offset")->text() + "' is not three numbers");
    }
    op.start_offset = Vector3(v[0], v[1], v[2]) * 1e-3;
  }
  AssemblyGraspSpec g;
  g.part = op.moved;
  g.frame = text("grasp_frame");
  g.tool = text("tool");
  const double approach_mm = field("approach")->text().trimmed().toDouble(&ok);
  if (!ok) return refuse("Grasp: approach [mm]: '" + field("approach")->text() + "' is not a number");
  g.approach = approach_mm * 1e-3;
  const EditResult r = id_.empty() ? doc_->AddOperation(op, &g) : doc_->EditOperation(id_, op, &g);
  if (!r.ok) {
    refuse(Q(r.message));
    return r;
  }
  error_.clear();
  message_->clear();
  return r;
}

}  // namespace fc::studio
