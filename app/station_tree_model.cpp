#include "app/station_tree_model.h"

#include <functional>
#include <map>

#include <QApplication>
#include <QFont>
#include <QStyle>

#include "app/studio_document.h"

namespace fc::studio {

const char* ItemKindName(ItemKind k) {
  switch (k) {
    case ItemKind::kNone: return "";
    case ItemKind::kGroup: return "";
    case ItemKind::kRobot: return "robot";
    case ItemKind::kArm: return "arm";
    case ItemKind::kSensor: return "sensor";
    case ItemKind::kFixture: return "fixture";
    case ItemKind::kPart: return "part";
    case ItemKind::kFrame: return "frame";
    case ItemKind::kTool: return "tool";
  }
  return "";
}

std::string ToString(const ItemRef& ref) {
  if (ref.kind == ItemKind::kNone) return "(nothing)";
  return std::string(ref.kind == ItemKind::kGroup ? "group" : ItemKindName(ref.kind)) + " " + ref.name;
}

struct StationTreeModel::Node {
  ItemRef ref;
  QString label, detail;
  Node* parent = nullptr;
  std::vector<std::unique_ptr<Node>> children;
  int row = 0;
  Node* Add(ItemKind kind, const std::string& name, const QString& label, const QString& detail = {}) {
    auto n = std::make_unique<Node>();
    n->ref = {kind, name};
    n->label = label;
    n->detail = detail;
    n->parent = this;
    n->row = static_cast<int>(children.size());
    children.push_back(std::move(n));
    return children.back().get();
  }
};

StationTreeModel::StationTreeModel(StudioDocument* doc, QObject* parent)
    : QAbstractItemModel(parent), doc_(doc), root_(std::make_unique<Node>()) {
  connect(doc_, &StudioDocument::changed, this, &StationTreeModel::Rebuild);
  Rebuild();
}

StationTreeModel::~StationTreeModel() = default;

void StationTreeModel::Rebuild() {
  beginResetModel();
  root_ = std::make_unique<Node>();
  const StationSpec& s = doc_->spec();
  auto Q = [](const std::string& x) { return QString::fromStdString(x); };
  // the attachment points frames can hang under, by name
  std::map<std::string, Node*> anchors;
  Node* robots = root_->Add(ItemKind::kGroup, "robots", "Robots");
  std::shared_ptr<const StationModel> model = doc_->model();
  for (size_t i = 0; i < s.robots.size(); ++i) {
    Node* r = robots->Add(ItemKind::kRobot, s.robots[i].name, Q(s.robots[i].name));
    anchors[s.robots[i].name] = r;
    if (model && i < model->robots.size())
      for (const ArmModel& a : model->robots[i].arms)
        anchors[s.robots[i].name + "/" + a.name] =
            r->Add(ItemKind::kArm, s.robots[i].name + "/" + a.name, Q(a.name));
  }
  Node* sensors = root_->Add(ItemKind::kGroup, "sensors", "Sensors");
  for (const SensorSpec& x : s.sensors)
    anchors[x.name] = sensors->Add(ItemKind::kSensor, x.name, Q(x.name), Q("on " + x.mount));
  for (const ForceEstimatorSpec& x : s.force_estimators)
    sensors->Add(ItemKind::kSensor, x.name, Q(x.name), Q("estimated, " + x.mount));
  Node* fixtures = root_->Add(ItemKind::kGroup, "fixtures", "Fixtures");
  for (const FixtureSpec& x : s.fixtures)
    anchors[x.name] = fixtures->Add(ItemKind::kFixture, x.name, Q(x.name), Q("on " + x.mount));
  Node* parts = root_->Add(ItemKind::kGroup, "parts", "Parts");
  for (const PartSpec& x : s.parts) anchors[x.name] = parts->Add(ItemKind::kPart, x.name, Q(x.name));
  Node* world = root_->Add(ItemKind::kGroup, "frames", "World frames");
  anchors["world"] = world;
  // frames in dependency order: a frame on a frame goes under it once that one is placed
  std::vector<const FrameSpec*> pending;
  for (const FrameSpec& f : s.frames) pending.push_back(&f);
  bool progress = true;
  while (!pending.empty() && progress) {
    progress = false;
    for (auto it = pending.begin(); it != pending.end();) {
      const FrameSpec* f = *it;
      Node* under = nullptr;
      if (auto a = anchors.find(f->attached_to); a != anchors.end()) under = a->second;
      else if (auto slash = f->attached_to.find('/'); slash != std::string::npos &&
                                                     anchors.count(f->attached_to.substr(0, slash)))
        under = anchors[f->attached_to.substr(0, slash)];  // a robot link: under its robot
      if (under == nullptr) {
        ++it;
        continue;
      }
      anchors[f->name] = under->Add(ItemKind::kFrame, f->name, Q(f->name), Q("on " + f->attached_to));
      it = pending.erase(it);
      progress = true;
    }
  }
  for (const FrameSpec* f : pending)  // dangling (cannot compile, but show it)
    world->Add(ItemKind::kFrame, f->name, Q(f->name), Q("on " + f->attached_to + " (missing)"));
  Node* tools = root_->Add(ItemKind::kGroup, "tools", "Tools");
  for (const ToolSpec& t : s.tools)
    tools->Add(ItemKind::kTool, t.name, Q(t.name), Q("on " + t.robot + "/" + t.arm));
  endResetModel();
}

StationTreeModel::Node* StationTreeModel::NodeAt(const QModelIndex& index) const {
  return index.isValid() ? static_cast<Node*>(index.internalPointer()) : root_.get();
}

QModelIndex StationTreeModel::index(int row, int column, const QModelIndex& parent) const {
  const Node* p = NodeAt(parent);
  if (row < 0 || column < 0 || column >= 2 || row >= static_cast<int>(p->children.size())) return {};
  return createIndex(row, column, p->children[row].get());
}

QModelIndex StationTreeModel::parent(const QModelIndex& child) const {
  if (!child.isValid()) return {};
  const Node* n = NodeAt(child);
  if (n->parent == nullptr || n->parent == root_.get()) return {};
  return createIndex(n->parent->row, 0, n->parent);
}

int StationTreeModel::rowCount(const QModelIndex& parent) const {
  if (parent.column() > 0) return 0;
  return static_cast<int>(NodeAt(parent)->children.size());
}

int StationTreeModel::columnCount(const QModelIndex&) const { return 2; }

QVariant StationTreeModel::data(const QModelIndex& index, int role) const {
  if (!index.isValid()) return {};
  const Node* n = NodeAt(index);
  if (role == Qt::DisplayRole) {
    if (index.column() == 0) return n->label;
    if (n->ref.kind == ItemKind::kGroup) return QString::number(n->children.size());
    return n->detail.isEmpty() ? QString(ItemKindName(n->ref.kind))
                               : QString(ItemKindName(n->ref.kind)) + ", " + n->detail;
  }
  if (role == Qt::FontRole && n->ref.kind == ItemKind::kGroup) {
    QFont f;
    f.setBold(true);
    return f;
  }
  if (role == Qt::DecorationRole && index.column() == 0) {
    QStyle* st = QApplication::style();
    switch (n->ref.kind) {
      case ItemKind::kGroup: return st->standardIcon(QStyle::SP_DirIcon);
      case ItemKind::kRobot: return st->standardIcon(QStyle::SP_ComputerIcon);
      case ItemKind::kArm: return st->standardIcon(QStyle::SP_ArrowRight);
      case ItemKind::kSensor: return st->standardIcon(QStyle::SP_DriveHDIcon);
      case ItemKind::kFixture: return st->standardIcon(QStyle::SP_DesktopIcon);
      case ItemKind::kPart: return st->standardIcon(QStyle::SP_FileIcon);
      case ItemKind::kFrame: return st->standardIcon(QStyle::SP_FileDialogDetailedView);
      case ItemKind::kTool: return st->standardIcon(QStyle::SP_DialogApplyButton);
      case ItemKind::kNone: break;
    }
  }
  return {};
}

QVariant StationTreeModel::headerData(int section, Qt::Orientation o, int role) const {
  if (o != Qt::Horizontal || role != Qt::DisplayRole) return {};
  return section == 0 ? QString("Item") : QString("Kind");
}

ItemRef StationTreeModel::RefAt(const QModelIndex& index) const {
  if (!index.isValid()) return {};
  return NodeAt(index)->ref;
}

QModelIndex StationTreeModel::IndexOfNode(const Node* n) const {
  if (n == nullptr || n == root_.get()) return {};
  return createIndex(n->row, 0, const_cast<Node*>(n));
}

QModelIndex StationTreeModel::IndexOf(const ItemRef& ref) const {
  std::function<const Node*(const Node*)> find = [&](const Node* n) -> const Node* {
    if (n->ref == ref) return n;
    for (const auto& c : n->children)
      if (const Node* f = find(c.get())) return f;
    return nullptr;
  };
  return IndexOfNode(find(root_.get()));
}

std::vector<ItemRef> StationTreeModel::Items(ItemKind kind) const {
  std::vector<ItemRef> out;
  std::function<void(const Node*)> walk = [&](const Node* n) {
    if (n->ref.kind == kind) out.push_back(n->ref);
    for (const auto& c : n->children) walk(c.get());
  };
  walk(root_.get());
  return out;
}

}  // namespace fc::studio
