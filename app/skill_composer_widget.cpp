#include "app/skill_composer_widget.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

#include <QAction>
#include <QApplication>
#include <QBrush>
#include <QComboBox>
#include <QFileDialog>
#include <QFont>
#include <QFormLayout>
#include <QGraphicsEllipseItem>
#include <QGraphicsPathItem>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPainterPath>
#include <QPen>
#include <QSplitter>
#include <QStyle>
#include <QTabWidget>
#include <QTableView>
#include <QToolBar>
#include <QVBoxLayout>

#include "backend/library/default_library.h"
#include "backend/library/skill_library.h"
#include "backend/library/station_capabilities.h"
#include "station/errors.h"
#include "station/transforms.h"

namespace fc::studio {

namespace {

constexpr double kPi = std::numbers::pi;
const char* kDirNames[6] = {"x", "y", "z", "rx", "ry", "rz"};

QString Q(const std::string& s) { return QString::fromStdString(s); }
bool Rot(MotionDir d) { return static_cast<int>(d) >= 3; }

// A number for a cell: up to 12 significant digits, so 38.2 stays "38.2".
QString Num(double v) {
  if (std::abs(v) < 1e-12) v = 0.0;
  return QString::number(v, 'g', 12);
}

// Speeds and forces as the widgets show them: mm/s or deg/s, N or Nm.
double SpeedShown(MotionDir d, double v) { return Rot(d) ? v * 180.0 / kPi : v * 1000.0; }
double SpeedSi(MotionDir d, double shown) { return Rot(d) ? shown * kPi / 180.0 : shown / 1000.0; }
const char* SpeedUnit(MotionDir d) { return Rot(d) ? "deg/s" : "mm/s"; }
const char* ForceUnit(MotionDir d) { return Rot(d) ? "Nm" : "N"; }
QString ForceName(MotionDir d) { return QString(Rot(d) ? "M_" : "F_") + kDirNames[static_cast<int>(d)]; }

bool ParseNumber(const QVariant& value, double* out) {
  bool ok = false;
  const double v = value.toString().trimmed().toDouble(&ok);
  if (!ok || !std::isfinite(v)) return false;
  *out = v;
  return true;
}

QStringList Ids(const auto& items) {
  QStringList l;
  for (const auto& x : items) l << Q(x.id);
  return l;
}

QStringList DirChoices(bool signed_dirs) {
  QStringList l;
  for (MotionDir d : {MotionDir::kX, MotionDir::kY, MotionDir::kZ, MotionDir::kRx, MotionDir::kRy, MotionDir::kRz}) {
    if (signed_dirs) {
      l << SignedDirText(d, +1) << SignedDirText(d, -1);
    } else {
      l << ToString(d);
    }
  }
  return l;
}

bool ParseDir(const QString& text, MotionDir* d) {
  for (int i = 0; i < 6; ++i)
    if (text.trimmed() == kDirNames[i]) {
      *d = static_cast<MotionDir>(i);
      return true;
    }
  return false;
}

const QColor kErrorBg("#ffe0e0");

// The messages of the composer that concern action `row` (and column `col`, -1: any).
QStringList MessagesAt(const SkillComposer* c, int row, int col) {
  QStringList l;
  for (const ComposerMessage& m : c->messages()) {
    if (m.action != row) continue;
    if (col >= 0 && ActionTableModel::ColumnOfField(m.field) != col) continue;
    l << Q(m.field + ": " + m.message);
  }
  return l;
}

}  // namespace

QString SignedDirText(MotionDir d, int sign) { return QString(sign < 0 ? "-" : "+") + ToString(d); }

bool ParseSignedDir(const QString& text, MotionDir* d, int* sign) {
  const QString t = text.trimmed();
  if (t.size() < 2 || (t[0] != '+' && t[0] != '-')) return false;
  if (!ParseDir(t.mid(1), d)) return false;
  *sign = t[0] == '-' ? -1 : 1;
  return true;
}

// ---- actions --------------------------------------------------------------------------

ActionTableModel::ActionTableModel(SkillComposer* composer, QObject* parent)
    : QAbstractTableModel(parent), composer_(composer) {}

int ActionTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(composer_->spec().actions.size());
}
int ActionTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : kColumns; }

int ActionTableModel::ColumnOfField(const std::string& field) {
  const std::string id = ActionIdOfField(field);
  if (id.empty()) return -1;
  const std::string rest = field.substr(std::string("Action[").size() + id.size() + 1);
  auto has = [&](const char* s) { return rest.find(s) != std::string::npos; };
  if (has("Constraint")) return kForces;
  if (has("motionframe")) return kFrame;
  if (has("motiondir")) return kDirection;
  if (has("searchVelocity")) return kSpeed;
  if (has("threshold")) return kThreshold;
  if (has("timeout")) return kTimeout;
  if (has("@tool")) return kTool;
  return kId;
}

QVariant ActionTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  const SkillSpec& s = composer_->spec();
  const ActionSpec& a = s.actions[index.row()];
  const DirectionSpec& d = a.direction;
  const int sign = d.search_velocity < 0 ? -1 : 1;
  if (role == Qt::BackgroundRole) {
    if (!MessagesAt(composer_, index.row(), index.column()).isEmpty()) return QBrush(kErrorBg);
    return {};
  }
  if (role == Qt::ToolTipRole) {
    const QStringList m = MessagesAt(composer_, index.row(), index.column());
    return m.isEmpty() ? QVariant() : QVariant(m.join("\n"));
  }
  if (role == kChoicesRole) {
    switch (index.column()) {
      case kTool: return Ids(s.tools);
      case kFrame: return Ids(s.frames);
      case kDirection: return DirChoices(true);
      default: return {};
    }
  }
  if (role == Qt::TextAlignmentRole) {
    const int c = index.column();
    if (c == kSpeed || c == kThreshold || c == kTimeout) return int(Qt::AlignRight | Qt::AlignVCenter);
    return {};
  }
  if (role != Qt::DisplayRole && role != Qt::EditRole) return {};
  const bool edit = role == Qt::EditRole;
  switch (index.column()) {
    case kId: return Q(a.id);
    case kTool: return Q(a.tool);
    case kFrame: return Q(d.motionframe);
    case kDirection: return SignedDirText(d.motiondir, sign);
    case kSpeed: {
      const QString v = Num(std::abs(SpeedShown(d.motiondir, d.search_velocity)));
      return edit ? v : v + " " + SpeedUnit(d.motiondir);
    }
    case kThreshold: {
      const QString v = Num(d.threshold);
      return edit ? v : v + " " + ForceUnit(d.motiondir);
    }
    case kUntil:
      return ForceName(d.motiondir) + (d.threshold > 0 ? " \u2265 " : " \u2264 ") + Num(d.threshold) + " " +
             ForceUnit(d.motiondir);
    case kForces: {
      QStringList l;
      for (const ConstraintSpec& c : a.constraints)
        l << ForceName(c.motiondir) + " = " + Num(c.value) + " " + ForceUnit(c.motiondir) + " (" + Q(c.controller_id) + ")";
      return l.isEmpty() ? QString("\u2014") : l.join(", ");
    }
    case kTimeout: {
      const QString v = Num(a.timeout_s);
      return edit ? v : v + " s";
    }
  }
  return {};
}

bool ActionTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (!index.isValid() || role != Qt::EditRole || index.row() >= rowCount()) return false;
  const int row = index.row();
  ActionSpec a = composer_->spec().actions[row];
  DirectionSpec& d = a.direction;
  const QString text = value.toString().trimmed();
  last_error_.clear();
  auto refuse = [&](const QString& why) {
    last_error_ = why;
    emit refused(why);
    return false;
  };
  double v = 0.0;
  switch (index.column()) {
    case kId:
      if (text.isEmpty()) return refuse("Id: an action needs an id");
      if (Q(a.id) != text && composer_->FreshActionId(text.toStdString()) != text.toStdString())
        return refuse("Id: '" + text + "' is the id of another action");
      a.id = text.toStdString();
      break;
    case kTool: a.tool = text.toStdString(); break;
    case kFrame: {
      // the force constraints are in the same frame as the search (one kinematic chain)
      for (ConstraintSpec& c : a.constraints)
        if (c.motionframe == d.motionframe) c.motionframe = text.toStdString();
      d.motionframe = text.toStdString();
      break;
    }
    case kDirection: {
      MotionDir dir;
      int sign = 1;
      if (!ParseSignedDir(text, &dir, &sign)) return refuse("Direction: '" + text + "' is not one of +x, -x, ... -rz");
      const EditResult r = composer_->SetSearch(row, dir, sign);
      if (!r.ok) return refuse(Q(r.message));
      return true;
    }
    case kSpeed:
      if (!ParseNumber(value, &v)) return refuse(QString("Speed [") + SpeedUnit(d.motiondir) + "]: '" + text + "' is not a number");
      if (v < 0) return refuse(QString("Speed [") + SpeedUnit(d.motiondir) + "]: give the magnitude; the direction has the sign");
      d.search_velocity = (d.search_velocity < 0 ? -1.0 : 1.0) * SpeedSi(d.motiondir, v);
      break;
    case kThreshold:
      if (!ParseNumber(value, &v)) return refuse(QString("Threshold [") + ForceUnit(d.motiondir) + "]: '" + text + "' is not a number");
      d.threshold = v;
      break;
    case kTimeout:
      if (!ParseNumber(value, &v)) return refuse("Timeout [s]: '" + text + "' is not a number");
      a.timeout_s = v;
      break;
    default:
      return false;
  }
  const EditResult r = composer_->SetAction(row, a);
  if (!r.ok) return refuse(Q(r.message));
  return true;
}

QVariant ActionTableModel::headerData(int section, Qt::Orientation o, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (o == Qt::Vertical) return section + 1;
  switch (section) {
    case kId: return "Action";
    case kTool: return "Tool";
    case kFrame: return "Frame";
    case kDirection: return "Search";
    case kSpeed: return "Speed";
    case kThreshold: return "Threshold";
    case kUntil: return "Until";
    case kForces: return "Force constraints";
    case kTimeout: return "Timeout";
  }
  return {};
}

Qt::ItemFlags ActionTableModel::flags(const QModelIndex& index) const {
  Qt::ItemFlags f = QAbstractTableModel::flags(index);
  if (index.isValid() && index.column() != kUntil && index.column() != kForces) f |= Qt::ItemIsEditable;
  return f;
}

// ---- constraints ------------------------------------------------------------------------

ConstraintTableModel::ConstraintTableModel(SkillComposer* composer, QObject* parent)
    : QAbstractTableModel(parent), composer_(composer) {}

void ConstraintTableModel::SetAction(int action) {
  beginResetModel();
  action_ = action;
  endResetModel();
}

const ActionSpec* ConstraintTableModel::Action() const {
  const auto& v = composer_->spec().actions;
  return action_ >= 0 && action_ < static_cast<int>(v.size()) ? &v[action_] : nullptr;
}

int ConstraintTableModel::rowCount(const QModelIndex& parent) const {
  const ActionSpec* a = Action();
  return parent.isValid() || a == nullptr ? 0 : static_cast<int>(a->constraints.size());
}
int ConstraintTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : kColumns; }

QVariant ConstraintTableModel::data(const QModelIndex& index, int role) const {
  const ActionSpec* a = Action();
  if (!index.isValid() || a == nullptr || index.row() >= rowCount()) return {};
  const ConstraintSpec& c = a->constraints[index.row()];
  if (role == kChoicesRole) {
    if (index.column() == kDir) return DirChoices(false);
    if (index.column() == kController) return Ids(composer_->spec().controllers);
    return {};
  }
  if (role == Qt::BackgroundRole) {
    for (const ComposerMessage& m : composer_->messages())
      if (m.action == action_ && m.field.find("Constraint") != std::string::npos) {
        const bool col = (index.column() == kDir && m.field.find("motiondir") != std::string::npos) ||
                         (index.column() == kController && m.field.find("controllerId") != std::string::npos) ||
                         (index.column() == kValue && m.field.find("value") != std::string::npos);
        if (col) return QBrush(kErrorBg);
      }
    return {};
  }
  if (role != Qt::DisplayRole && role != Qt::EditRole) return {};
  switch (index.column()) {
    case kDir: return QString(ToString(c.motiondir));
    case kValue: return role == Qt::EditRole ? Num(c.value) : Num(c.value) + " " + ForceUnit(c.motiondir);
    case kController: return Q(c.controller_id);
  }
  return {};
}

bool ConstraintTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  const ActionSpec* cur = Action();
  if (!index.isValid() || role != Qt::EditRole || cur == nullptr || index.row() >= rowCount()) return false;
  ActionSpec a = *cur;
  ConstraintSpec& c = a.constraints[index.row()];
  const QString text = value.toString().trimmed();
  double v = 0.0;
  switch (index.column()) {
    case kDir:
      if (!ParseDir(text, &c.motiondir)) {
        emit refused("Direction: '" + text + "' is not one of x, y, z, rx, ry, rz");
        return false;
      }
      break;
    case kValue:
      if (!ParseNumber(value, &v)) {
        emit refused(QString("Force [") + ForceUnit(c.motiondir) + "]: '" + text + "' is not a number");
        return false;
      }
      c.value = v;
      break;
    case kController: c.controller_id = text.toStdString(); break;
    default: return false;
  }
  const EditResult r = composer_->SetAction(action_, a);
  if (!r.ok) emit refused(Q(r.message));
  return r.ok;
}

QVariant ConstraintTableModel::headerData(int section, Qt::Orientation o, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (o == Qt::Vertical) return section + 1;
  switch (section) {
    case kDir: return "Keep force along";
    case kValue: return "Force";
    case kController: return "Impedance controller";
  }
  return {};
}

Qt::ItemFlags ConstraintTableModel::flags(const QModelIndex& index) const {
  return QAbstractTableModel::flags(index) | (index.isValid() ? Qt::ItemIsEditable : Qt::NoItemFlags);
}

// ---- frames, tools, controllers --------------------------------------------------------------

DeclarationTableModel::DeclarationTableModel(SkillComposer* composer, QObject* parent)
    : QAbstractTableModel(parent), composer_(composer) {}

int DeclarationTableModel::Kind(int row, int* index) const {
  const SkillSpec& s = composer_->spec();
  const int nf = static_cast<int>(s.frames.size()), nt = static_cast<int>(s.tools.size());
  if (row < nf) {
    *index = row;
    return 0;
  }
  if (row < nf + nt) {
    *index = row - nf;
    return 1;
  }
  *index = row - nf - nt;
  return 2;
}

int DeclarationTableModel::rowCount(const QModelIndex& parent) const {
  const SkillSpec& s = composer_->spec();
  return parent.isValid() ? 0 : static_cast<int>(s.frames.size() + s.tools.size() + s.controllers.size());
}
int DeclarationTableModel::columnCount(const QModelIndex& parent) const { return parent.isValid() ? 0 : kColumns; }

QVariant DeclarationTableModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid() || index.row() >= rowCount()) return {};
  if (role != Qt::DisplayRole && role != Qt::EditRole) return {};
  const SkillSpec& s = composer_->spec();
  int i = 0;
  const int kind = Kind(index.row(), &i);
  const int col = index.column();
  if (col == kKind) return QString(kind == 0 ? "frame" : kind == 1 ? "tool" : "controller");
  if (kind == 2) {
    const ImpedanceParamsSpec& c = s.controllers[i];
    if (col == kId) return Q(c.id);
    if (col == kX) return Num(c.M);
    if (col == kY) return Num(c.D);
    return {};
  }
  const Isometry3& X = kind == 0 ? s.frames[i].X_RF : s.tools[i].X_ET;
  if (col == kId) return Q(kind == 0 ? s.frames[i].id : s.tools[i].id);
  if (col >= kX && col <= kZ) return Num(X.translation()[col - kX] * 1000.0);
  const Vector3 rpy = RotationToRpy(X.linear());
  return Num(rpy[col - kRoll] * 180.0 / kPi);
}

bool DeclarationTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (!index.isValid() || role != Qt::EditRole || index.row() >= rowCount()) return false;
  int i = 0;
  const int kind = Kind(index.row(), &i);
  const int col = index.column();
  ComposedSkill after = composer_->skill();
  SkillSpec& s = after.spec;
  const QString text = value.toString().trimmed();
  if (col == kId) {
    const std::string id = text.toStdString();
    if (id.empty()) {
      emit refused("Id: empty");
      return false;
    }
    // renaming follows every reference
    if (kind == 0) {
      const std::string old = s.frames[i].id;
      s.frames[i].id = id;
      for (ActionSpec& a : s.actions) {
        if (a.direction.motionframe == old) a.direction.motionframe = id;
        for (ConstraintSpec& c : a.constraints)
          if (c.motionframe == old) c.motionframe = id;
      }
    } else if (kind == 1) {
      const std::string old = s.tools[i].id;
      s.tools[i].id = id;
      for (ActionSpec& a : s.actions)
        if (a.tool == old) a.tool = id;
    } else {
      const std::string old = s.controllers[i].id;
      s.controllers[i].id = id;
      for (ActionSpec& a : s.actions)
        for (ConstraintSpec& c : a.constraints)
          if (c.controller_id == old) c.controller_id = id;
    }
    return composer_->Edit("Rename " + data(this->index(index.row(), kKind)).toString() + " to " + text,
                           std::move(after)).ok;
  }
  double v = 0.0;
  if (!ParseNumber(value, &v)) {
    emit refused(headerData(col, Qt::Horizontal).toString() + ": '" + text + "' is not a number");
    return false;
  }
  if (kind == 2) {
    if (col == kX) s.controllers[i].M = v;
    else if (col == kY) s.controllers[i].D = v;
    else return false;
    const QString what = "Set controller " + Q(s.controllers[i].id);
    return composer_->Edit(what, std::move(after)).ok;
  }
  Isometry3& X = kind == 0 ? s.frames[i].X_RF : s.tools[i].X_ET;
  if (col >= kX && col <= kZ) {
    X.translation()[col - kX] = v / 1000.0;
  } else {
    Vector3 rpy = RotationToRpy(X.linear());
    rpy[col - kRoll] = v * kPi / 180.0;
    X = XyzRpy(X.translation(), rpy);
  }
  const QString what = QString("Move ") + (kind == 0 ? "frame " : "tool ") + Q(kind == 0 ? s.frames[i].id : s.tools[i].id);
  return composer_->Edit(what, std::move(after)).ok;
}

QVariant DeclarationTableModel::headerData(int section, Qt::Orientation o, int role) const {
  if (role != Qt::DisplayRole) return {};
  if (o == Qt::Vertical) return section + 1;
  switch (section) {
    case kKind: return "Kind";
    case kId: return "Id";
    case kX: return "x [mm] | M [kg]";
    case kY: return "y [mm] | D [N s/m]";
    case kZ: return "z [mm]";
    case kRoll: return "roll [\u00b0]";
    case kPitch: return "pitch [\u00b0]";
    case kYaw: return "yaw [\u00b0]";
  }
  return {};
}

Qt::ItemFlags DeclarationTableModel::flags(const QModelIndex& index) const {
  Qt::ItemFlags f = QAbstractTableModel::flags(index);
  if (!index.isValid() || index.column() == kKind) return f;
  int i = 0;
  if (Kind(index.row(), &i) == 2 && index.column() > kY) return f;
  return f | Qt::ItemIsEditable;
}

// ---- combo editor -----------------------------------------------------------------------------

QWidget* ChoiceDelegate::createEditor(QWidget* parent, const QStyleOptionViewItem& o, const QModelIndex& index) const {
  const QStringList choices = index.data(kChoicesRole).toStringList();
  if (choices.isEmpty()) return QStyledItemDelegate::createEditor(parent, o, index);
  auto* box = new QComboBox(parent);
  box->addItems(choices);
  return box;
}

void ChoiceDelegate::setEditorData(QWidget* editor, const QModelIndex& index) const {
  if (auto* box = qobject_cast<QComboBox*>(editor)) {
    box->setCurrentText(index.data(Qt::EditRole).toString());
    return;
  }
  QStyledItemDelegate::setEditorData(editor, index);
}

void ChoiceDelegate::setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const {
  if (auto* box = qobject_cast<QComboBox*>(editor)) {
    model->setData(index, box->currentText());
    return;
  }
  QStyledItemDelegate::setModelData(editor, model, index);
}

// ---- state machine view ---------------------------------------------------------------------

StateMachineView::StateMachineView(QWidget* parent) : QGraphicsView(parent) {
  setScene(new QGraphicsScene(this));
  setRenderHint(QPainter::Antialiasing);
  setRenderHint(QPainter::TextAntialiasing);
  setBackgroundBrush(QColor("#fbfbfd"));
  setMinimumHeight(200);
  setAlignment(Qt::AlignCenter);
}

namespace {

QGraphicsSimpleTextItem* Text(QGraphicsScene* s, const QString& t, const QPointF& centre, const QFont& f,
                              const QColor& c = QColor("#1f2a36")) {
  auto* item = s->addSimpleText(t, f);
  item->setBrush(c);
  const QRectF r = item->boundingRect();
  item->setPos(centre.x() - r.width() / 2, centre.y() - r.height() / 2);
  return item;
}

void Arrow(QGraphicsScene* s, const QPointF& a, const QPointF& b, const QPen& pen) {
  s->addLine(QLineF(a, b), pen);
  const QPointF d = (b - a) / std::max(1e-9, QLineF(a, b).length());
  const QPointF n(-d.y(), d.x());
  QPolygonF head;
  head << b << b - 10 * d + 5 * n << b - 10 * d - 5 * n;
  s->addPolygon(head, pen, QBrush(pen.color()));
}

}  // namespace

void StateMachineView::SetMachine(const StateMachine* sm, const QString& note) {
  QGraphicsScene* s = scene();
  s->clear();
  state_items_ = arrow_items_ = 0;
  arrow_labels_.clear();
  boxes_.clear();
  ids_.clear();
  active_.clear();
  machine_name_ = sm ? sm->name : "";
  QFont title = font();
  title.setBold(true);
  title.setPointSizeF(font().pointSizeF() + 1);
  QFont body = font();
  QFont small = font();
  small.setPointSizeF(font().pointSizeF() - 0.5);
  if (sm == nullptr || sm->states.empty()) {
    Text(s, note.isEmpty() ? QString("No state machine yet: add an action.") : note, {0, 0}, body, QColor("#7a4a00"));
    s->setSceneRect(s->itemsBoundingRect().adjusted(-20, -20, 20, 20));
    Fit();
    return;
  }
  const double W = 200, H = 104, gap = 150, y0 = 0;
  const QPen box_pen(QColor("#3a6ea5"), 1.6);
  const QPen arrow_pen(QColor("#2b3a4a"), 1.4);
  QPen fail_pen(QColor("#b84a4a"), 1.0, Qt::DashLine);
  // start dot
  const double x_start = -70;
  s->addEllipse(x_start - 8, y0 + H / 2 - 8, 16, 16, QPen(Qt::NoPen), QBrush(QColor("#2b3a4a")));
  Arrow(s, {x_start + 8, y0 + H / 2}, {-2, y0 + H / 2}, arrow_pen);
  const int n = static_cast<int>(sm->states.size());
  for (int i = 0; i < n; ++i) {
    const SkillState& st = sm->states[i];
    const double x = i * (W + gap);
    QPainterPath path;
    path.addRoundedRect(QRectF(x, y0, W, H), 12, 12);
    boxes_.push_back(s->addPath(path, box_pen, QBrush(QColor("#e7f0fb"))));
    ids_.push_back(st.name);
    ++state_items_;
    Text(s, Q(st.name), {x + W / 2, y0 + 16}, title);
    s->addLine(QLineF(x + 10, y0 + 30, x + W - 10, y0 + 30), QPen(QColor("#a9c1de"), 1));
    QStringList lines;
    for (int o = 0; o < 6; ++o) {
      const OutputSpec& out = st.outputs[o];
      const MotionDir d = static_cast<MotionDir>(o);
      if (out.kind == OutputSpec::Kind::kVelocity)
        lines.prepend(QString("search %1%2 at %3 %4")
                          .arg(out.value < 0 ? "-" : "+", kDirNames[o], Num(std::abs(SpeedShown(d, out.value))), SpeedUnit(d)));
      else if (out.kind == OutputSpec::Kind::kForce)
        lines << QString("keep %1 = %2 %3").arg(ForceName(d), Num(out.value), ForceUnit(d));
    }
    lines << QString("in %1, tool %2").arg(Q(st.motionframe), Q(st.tool));
    for (int k = 0; k < lines.size(); ++k) Text(s, lines[k], {x + W / 2, y0 + 44 + 15 * k}, k == 0 ? body : small);
    // transitions: straight to the next box (or to done from the last one); others (a
    // recovery loop back, a skip ahead, done from the middle) as arcs over the row
    int arcs = 0;
    for (const Transition& t : st.transitions) {
      const int target = t.target == "done" ? n : sm->FindState(t.target);
      const QString label = Q(t.when.Describe());
      arrow_labels_ << label;
      ++arrow_items_;
      const double xa = x + W, ya = y0 + H / 2;
      if (t.target == "fail") {   // an explicit failure: down to the fail box, like the supervision
        const QPointF fail(((n - 1) * (W + gap) + W) / 2, y0 + H + 90);
        const QPointF a(x + 0.75 * W, y0 + H + 2), b = fail - QPointF((fail.x() - a.x()) * 0.15, 16);
        Arrow(s, a, b, QPen(QColor("#b84a4a"), 1.3));
        Text(s, label, a + (b - a) * 0.45 + QPointF(0, -6), small, QColor("#9a3b3b"));
        continue;
      }
      if (target == i + 1 || target < 0) {
        const double xb = target == n ? n * (W + gap) - 2 : target >= 0 ? target * (W + gap) - 2 : xa + gap - 2;
        Arrow(s, {xa + 2, ya}, {xb, ya}, arrow_pen);
        Text(s, label, {(xa + xb) / 2, ya - 14}, small, QColor("#1d5a2e"));
        continue;
      }
      const bool back = target <= i;
      const double tx = target == n ? n * (W + gap) + 26 : target * (W + gap) + (back ? 0.72 * W : 0.28 * W);
      const QPointF a(x + (back ? 0.28 * W : 0.72 * W), y0 - 2), b(tx, target == n ? y0 + H / 2 - 26 : y0 - 2);
      const double apex = y0 - 34 - 22 * std::abs(target - i) - 16 * arcs++;
      QPainterPath arc(a);
      arc.cubicTo(QPointF(a.x(), apex), QPointF(b.x(), apex), b);
      QPen pen = arrow_pen;
      if (back) pen.setColor(QColor("#8a5a00"));
      s->addPath(arc, pen);
      QPolygonF head;   // pointing down into the target
      head << b << b + QPointF(-5, -10) << b + QPointF(5, -10);
      s->addPolygon(head, pen, QBrush(pen.color()));
      Text(s, (back ? QString::fromUtf8("\u21ba ") : QString()) + label, {(a.x() + b.x()) / 2, 0.75 * apex + 0.25 * a.y() - 8},
           small, back ? QColor("#7a4a00") : QColor("#1d5a2e"));
    }
    // the always-on supervision: timeout and force limit end the skill failed
    const QPointF fail(((n - 1) * (W + gap) + W) / 2, y0 + H + 90);
    s->addLine(QLineF(QPointF(x + W / 2, y0 + H + 2), fail - QPointF(0, 16)), fail_pen);
    Text(s, QString("t > %1 s").arg(Num(st.timeout_s)), {x + W / 2 + (fail.x() - x - W / 2) * 0.25 + 28, y0 + H + 22},
         small, QColor("#9a3b3b"));
  }
  // done
  const QPointF done(n * (W + gap) + 26, y0 + H / 2);
  s->addEllipse(done.x() - 24, done.y() - 24, 48, 48, QPen(QColor("#2e7d32"), 2.2), QBrush(QColor("#e6f4e7")));
  s->addEllipse(done.x() - 19, done.y() - 19, 38, 38, QPen(QColor("#2e7d32"), 1.2));
  Text(s, "done", done, body, QColor("#1b5e20"));
  // fail
  const QPointF fail(((n - 1) * (W + gap) + W) / 2, y0 + H + 90);
  QPainterPath fp;
  fp.addRoundedRect(QRectF(fail.x() - 150, fail.y() - 16, 300, 32), 16, 16);
  s->addPath(fp, QPen(QColor("#b84a4a"), 1.4), QBrush(QColor("#fbeaea")));
  Text(s, QString("fail: timeout or |F| \u2265 %1 N").arg(Num(sm->force_limit)), fail, body, QColor("#8a2c2c"));
  s->setSceneRect(s->itemsBoundingRect().adjusted(-16, -16, 16, 16));
  Fit();
}

const QGraphicsPathItem* StateMachineView::box(const std::string& id) const {
  const auto it = std::find(ids_.begin(), ids_.end(), id);
  return it == ids_.end() ? nullptr : boxes_[it - ids_.begin()];
}

void StateMachineView::Highlight(const std::string& active, const std::set<std::string>& visited) {
  active_ = std::find(ids_.begin(), ids_.end(), active) != ids_.end() ? active : "";
  for (size_t i = 0; i < boxes_.size(); ++i) {
    const bool on = ids_[i] == active_, been = visited.count(ids_[i]) > 0;
    boxes_[i]->setBrush(on ? QColor(255, 214, 102) : been ? QColor("#dcefdc") : QColor("#e7f0fb"));
    boxes_[i]->setPen(on ? QPen(QColor("#c77800"), 3.2) : QPen(been ? QColor("#4f8f4f") : QColor("#3a6ea5"), 1.6));
    boxes_[i]->setZValue(on ? -1 : -2);
  }
  if (!active_.empty() && isVisible()) {
    const auto it = std::find(ids_.begin(), ids_.end(), active_);
    ensureVisible(boxes_[it - ids_.begin()], 40, 20);
  }
}

void StateMachineView::Fit() {
  const QRectF r = sceneRect();
  if (r.isEmpty() || viewport()->width() < 10) return;
  const double k = std::min({1.0, viewport()->width() / r.width(), viewport()->height() / r.height()});
  resetTransform();
  scale(std::max(k, 0.55), std::max(k, 0.55));
  centerOn(r.center());
}

void StateMachineView::resizeEvent(QResizeEvent* e) {
  QGraphicsView::resizeEvent(e);
  Fit();
}

// ---- the composer widget ---------------------------------------------------------------

SkillComposerWidget::SkillComposerWidget(QWidget* parent) : QWidget(parent) {
  requirements_.arms = 1;
  requirements_.force_sensing = {"any"};
  actions_ = new ActionTableModel(&composer_, this);
  constraints_ = new ConstraintTableModel(&composer_, this);
  declarations_ = new DeclarationTableModel(&composer_, this);

  auto* root = new QVBoxLayout(this);
  root->setContentsMargins(6, 6, 6, 6);
  QStyle* st = style();
  auto* bar = new QToolBar(this);
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  bar->setIconSize(QSize(16, 16));
  QAction* open = bar->addAction(st->standardIcon(QStyle::SP_DialogOpenButton), "Open\u2026");
  QAction* save = bar->addAction(st->standardIcon(QStyle::SP_DialogSaveButton), "Save XML\u2026");
  QAction* lib = bar->addAction(st->standardIcon(QStyle::SP_DriveHDIcon), "Add to library");
  bar->addSeparator();
  QAction* add = bar->addAction(st->standardIcon(QStyle::SP_FileDialogNewFolder), "Add action");
  QAction* remove = bar->addAction(st->standardIcon(QStyle::SP_TrashIcon), "Remove");
  QAction* up = bar->addAction(st->standardIcon(QStyle::SP_ArrowUp), "Up");
  QAction* down = bar->addAction(st->standardIcon(QStyle::SP_ArrowDown), "Down");
  bar->addSeparator();
  QAction* undo = composer_.undo_stack()->createUndoAction(this, "Undo");
  QAction* redo = composer_.undo_stack()->createRedoAction(this, "Redo");
  undo->setIcon(st->standardIcon(QStyle::SP_ArrowBack));
  redo->setIcon(st->standardIcon(QStyle::SP_ArrowForward));
  undo->setShortcut(QKeySequence::Undo);
  redo->setShortcut(QKeySequence::Redo);
  bar->addAction(undo);
  bar->addAction(redo);
  undo_ = undo;
  redo_ = redo;
  root->addWidget(bar);

  auto* meta = new QHBoxLayout;
  name_ = new QLineEdit(this);
  name_->setObjectName("name");
  description_ = new QLineEdit(this);
  description_->setObjectName("description");
  description_->setPlaceholderText("What the skill does (shown in the library)");
  meta->addWidget(new QLabel("Skill", this));
  meta->addWidget(name_, 1);
  meta->addWidget(new QLabel("Description", this));
  meta->addWidget(description_, 3);
  root->addLayout(meta);

  auto* delegate = new ChoiceDelegate(this);
  auto make_view = [&](QAbstractItemModel* m) {
    auto* v = new QTableView(this);
    v->setModel(m);
    v->setItemDelegate(delegate);
    v->setSelectionBehavior(QAbstractItemView::SelectRows);
    v->setSelectionMode(QAbstractItemView::SingleSelection);
    v->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                       QAbstractItemView::SelectedClicked);
    v->setAlternatingRowColors(true);
    v->verticalHeader()->setDefaultSectionSize(24);
    v->horizontalHeader()->setHighlightSections(false);
    return v;
  };
  actions_view_ = make_view(actions_);
  actions_view_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  actions_view_->horizontalHeader()->setSectionResizeMode(ActionTableModel::kForces, QHeaderView::Stretch);
  constraints_view_ = make_view(constraints_);
  constraints_view_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
  declarations_view_ = make_view(declarations_);
  declarations_view_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);

  auto tab_with_bar = [&](QTableView* view, const std::vector<std::pair<QString, std::function<void()>>>& buttons) {
    auto* w = new QWidget(this);
    auto* l = new QVBoxLayout(w);
    l->setContentsMargins(2, 2, 2, 2);
    auto* b = new QToolBar(w);
    b->setToolButtonStyle(Qt::ToolButtonTextOnly);
    for (const auto& [text, fn] : buttons) connect(b->addAction(text), &QAction::triggered, this, fn);
    l->addWidget(b);
    l->addWidget(view);
    return w;
  };
  tabs_ = new QTabWidget(this);
  tabs_->addTab(tab_with_bar(constraints_view_,
                             {{"Add force constraint", [this] { Report(composer_.AddConstraint(current_action()), {}); }},
                              {"Remove force constraint",
                               [this] {
                                 const QModelIndex i = constraints_view_->currentIndex();
                                 Report(composer_.RemoveConstraint(current_action(), i.isValid() ? i.row() : -1), {});
                               }}}),
                "Force constraints of the action");
  auto fresh = [this](const char* stem, const auto& items) {
    for (int k = 1;; ++k) {
      const std::string id = stem + std::to_string(k);
      if (std::none_of(items.begin(), items.end(), [&](const auto& x) { return x.id == id; })) return id;
    }
  };
  tabs_->addTab(
      tab_with_bar(declarations_view_,
                   {{"Add frame", [this, fresh] { Report(composer_.SetFrame({fresh("f", composer_.spec().frames), Isometry3::Identity(), 0}), {}); }},
                    {"Add tool", [this, fresh] { Report(composer_.SetTool({fresh("tool", composer_.spec().tools), Isometry3::Identity(), 0}), {}); }},
                    {"Add controller",
                     [this, fresh] { Report(composer_.SetController({fresh("controller", composer_.spec().controllers), 10.0, 200.0, 0}), {}); }},
                    {"Remove",
                     [this] {
                       const QModelIndex i = declarations_view_->currentIndex();
                       if (!i.isValid()) return;
                       int k = 0;
                       const int kind = declarations_->Kind(i.row(), &k);
                       const SkillSpec& s = composer_.spec();
                       Report(kind == 0   ? composer_.RemoveFrame(s.frames[k].id)
                              : kind == 1 ? composer_.RemoveTool(s.tools[k].id)
                                          : composer_.RemoveController(s.controllers[k].id),
                              {});
                     }}}),
      "Frames, tools, controllers");

  machine_view_ = new StateMachineView(this);
  messages_view_ = new QListWidget(this);
  messages_view_->setAlternatingRowColors(true);
  messages_view_->setWordWrap(true);
  status_ = new QLabel(this);
  status_->setWordWrap(true);

  auto* top = new QSplitter(Qt::Vertical, this);
  top->addWidget(actions_view_);
  top->addWidget(tabs_);
  auto* machine_box = new QWidget(this);
  auto* ml = new QVBoxLayout(machine_box);
  ml->setContentsMargins(0, 0, 0, 0);
  auto* mt = new QLabel("<b>State machine</b> (what the executor runs)", this);
  ml->addWidget(mt);
  ml->addWidget(machine_view_);
  top->addWidget(machine_box);
  auto* msg_box = new QWidget(this);
  auto* vl = new QVBoxLayout(msg_box);
  vl->setContentsMargins(0, 0, 0, 0);
  vl->addWidget(new QLabel("<b>Validation</b> (the skill loader's messages, as <tt>forcecell skill validate</tt>)", this));
  vl->addWidget(messages_view_);
  top->addWidget(msg_box);
  top->setStretchFactor(0, 3);
  top->setStretchFactor(1, 2);
  top->setStretchFactor(2, 4);
  top->setStretchFactor(3, 2);
  root->addWidget(top, 1);
  root->addWidget(status_);

  connect(&composer_, &SkillComposer::changed, this, &SkillComposerWidget::Refresh);
  connect(actions_view_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& i) { constraints_->SetAction(i.isValid() ? i.row() : -1); });
  connect(actions_, &ActionTableModel::refused, this, &SkillComposerWidget::OnRefused);
  connect(constraints_, &ConstraintTableModel::refused, this, &SkillComposerWidget::OnRefused);
  connect(declarations_, &DeclarationTableModel::refused, this, &SkillComposerWidget::OnRefused);
  connect(name_, &QLineEdit::editingFinished, this, [this] { Report(composer_.SetName(name_->text().trimmed().toStdString()), {}); });
  connect(description_, &QLineEdit::editingFinished, this,
          [this] { Report(composer_.SetDescription(description_->text().trimmed().toStdString()), {}); });
  connect(messages_view_, &QListWidget::itemActivated, this, [this](QListWidgetItem* item) {
    const int a = item->data(Qt::UserRole).toInt();
    if (a >= 0) SelectAction(a);
  });
  connect(add, &QAction::triggered, this, [this] { AddAction(); });
  connect(remove, &QAction::triggered, this, [this] { RemoveAction(); });
  connect(up, &QAction::triggered, this, [this] { MoveUp(); });
  connect(down, &QAction::triggered, this, [this] { MoveDown(); });
  connect(open, &QAction::triggered, this, [this] {
    const QString f = QFileDialog::getOpenFileName(this, "Open skill", {}, "Skill XML (*.xml)");
    if (!f.isEmpty()) Report(composer_.Open(f.toStdString()), "Opened " + f);
  });
  connect(save, &QAction::triggered, this, [this] {
    std::string path = composer_.path();
    if (interactive_) {
      const QString f = QFileDialog::getSaveFileName(this, "Save skill XML", Q(path.empty() ? composer_.skill().name + ".xml" : path),
                                                     "Skill XML (*.xml)");
      if (f.isEmpty()) return;
      path = f.toStdString();
    }
    SaveXml(path);
  });
  connect(lib, &QAction::triggered, this, [this] { AddToLibrary(); });
  Refresh();
  resize(1100, 820);
}

SkillComposerWidget::~SkillComposerWidget() {
  // the views and models read composer_, a member that dies before QWidget deletes them
  disconnect(&composer_, nullptr, this, nullptr);
  qDeleteAll(children());
}

void SkillComposerWidget::SetLibrary(const std::string& path) { library_path_ = path; }

bool SkillComposerWidget::SetStation(const StationSpec& station) {
  try {
    const StationCapabilities caps = DeriveCapabilities(station);
    DeviceRequirements r;
    r.robot_kinds = caps.robot_kinds;
    r.arms = 1;
    r.force_sensing = caps.force_sensing.empty() ? std::vector<std::string>{"any"} : caps.force_sensing;
    requirements_ = r;
    return true;
  } catch (const std::exception& e) {
    Report(EditResult::Error(std::string("station: ") + e.what()), {});
    return false;
  }
}

int SkillComposerWidget::current_action() const {
  const QModelIndex i = actions_view_->currentIndex();
  return i.isValid() ? i.row() : -1;
}

void SkillComposerWidget::SelectAction(int row) {
  if (row < 0 || row >= actions_->rowCount()) return;
  actions_view_->setCurrentIndex(actions_->index(row, 0));
  constraints_->SetAction(row);
}

void SkillComposerWidget::Refresh() {
  const int row = current_action();
  actions_->Reset();
  declarations_->Reset();
  const int n = actions_->rowCount();
  if (n > 0) SelectAction(std::clamp(row < 0 ? 0 : row, 0, n - 1));
  else constraints_->SetAction(-1);
  const ComposedSkill& s = composer_.skill();
  if (!name_->hasFocus()) name_->setText(Q(s.name));
  if (!description_->hasFocus()) description_->setText(Q(s.description));

  messages_view_->clear();
  QStyle* st = style();
  if (composer_.valid()) {
    auto* item = new QListWidgetItem(st->standardIcon(QStyle::SP_DialogApplyButton),
                                     QString("Valid: %1 action(s), %2 state(s); the skill loader accepts it.")
                                         .arg(s.spec.actions.size())
                                         .arg(composer_.machine() ? composer_.machine()->states.size() : 0));
    item->setForeground(QColor("#1b5e20"));
    item->setData(Qt::UserRole, -1);
    messages_view_->addItem(item);
  } else {
    for (const ComposerMessage& m : composer_.messages()) {
      auto* item = new QListWidgetItem(st->standardIcon(QStyle::SP_MessageBoxWarning), Q(m.field + ": " + m.message));
      item->setToolTip(Q(m.text));
      item->setForeground(QColor("#8a1c1c"));
      item->setData(Qt::UserRole, m.action);
      messages_view_->addItem(item);
    }
  }
  if (composer_.machine()) {
    machine_view_->SetMachine(&*composer_.machine());
  } else {
    machine_view_->SetMachine(nullptr, s.spec.actions.empty() ? QString()
                                                              : QString("The state machine shows once the %1 problem(s) below are fixed.")
                                                                    .arg(composer_.messages().size()));
  }
}

void SkillComposerWidget::Report(const EditResult& r, const QString& ok_text) {
  if (r.ok) {
    if (!ok_text.isEmpty()) {
      status_->setStyleSheet("color: #1b5e20;");
      status_->setText(ok_text);
      emit message(ok_text, false);
    }
    return;
  }
  status_->setStyleSheet("color: #8a1c1c;");
  status_->setText(Q(r.message));
  emit message(Q(r.message), true);
}

void SkillComposerWidget::OnRefused(const QString& text) { Report(EditResult::Error(text.toStdString()), {}); }

EditResult SkillComposerWidget::AddAction() {
  const int row = current_action();
  const int at = row < 0 ? -1 : row + 1;
  const EditResult r = composer_.AddAction({}, at);
  Report(r, {});
  if (r.ok) SelectAction(at < 0 ? actions_->rowCount() - 1 : at);
  return r;
}

EditResult SkillComposerWidget::RemoveAction() {
  const EditResult r = composer_.RemoveAction(current_action());
  Report(r, {});
  return r;
}

EditResult SkillComposerWidget::MoveUp() {
  const int row = current_action();
  const EditResult r = composer_.MoveAction(row, row - 1);
  Report(r, {});
  if (r.ok) SelectAction(row - 1);
  return r;
}

EditResult SkillComposerWidget::MoveDown() {
  const int row = current_action();
  const EditResult r = composer_.MoveAction(row, row + 1);
  Report(r, {});
  if (r.ok) SelectAction(row + 1);
  return r;
}

EditResult SkillComposerWidget::SaveXml(const std::string& path) {
  const EditResult r = path.empty() ? EditResult::Error("Save XML: no file chosen") : composer_.SaveXml(path);
  Report(r, "Saved " + Q(path));
  return r;
}

EditResult SkillComposerWidget::AddToLibrary(int* version) {
  int v = 0;
  EditResult r;
  std::string where;
  try {
    SkillLibrary lib = OpenLibrary(library_path_);
    where = lib.path();
    r = composer_.AddToLibrary(&lib, requirements_, &v);
  } catch (const InputError& e) {
    r = EditResult::Error(e.what(), e.field());
  } catch (const std::exception& e) {
    r = EditResult::Error(std::string("skill library: ") + e.what());
  }
  Report(r, QString("Added %1 version %2 to %3").arg(Q(composer_.skill().name)).arg(v).arg(Q(where)));
  if (r.ok) {
    if (version) *version = v;
    emit addedToLibrary(Q(composer_.skill().name), v);
  }
  return r;
}

QString SkillComposerWidget::status() const { return status_->text(); }

}  // namespace fc::studio
