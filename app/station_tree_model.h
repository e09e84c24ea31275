#pragma once
// The station tree (RobotStudio's "Layout" browser): a read-only QAbstractItemModel over a
// StudioDocument. Groups: Robots (arms under each robot; frames on robot links under the
// robot), Sensors, Fixtures, Parts, Frames (world frames; every other frame sits under what
// it is attached to), Tools. Two columns: name, kind. Rebuilt whenever the document changes.

#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include <QAbstractItemModel>

namespace fc::studio {

class StudioDocument;

enum class ItemKind { kNone, kGroup, kRobot, kArm, kSensor, kFixture, kPart, kFrame, kTool };
const char* ItemKindName(ItemKind k);

// What a tree row stands for: a kind and its station name ("yumi/left" for an arm).
struct ItemRef {
  ItemKind kind = ItemKind::kNone;
  std::string name;
  bool operator==(const ItemRef& o) const { return kind == o.kind && name == o.name; }
  bool Valid() const { return kind != ItemKind::kNone && kind != ItemKind::kGroup; }
};
// "part gray_box" (logs, test failures).
std::string ToString(const ItemRef& ref);
inline void PrintTo(const ItemRef& ref, std::ostream* os) { *os << ToString(ref); }

class StationTreeModel : public QAbstractItemModel {
  Q_OBJECT

 public:
  explicit StationTreeModel(StudioDocument* doc, QObject* parent = nullptr);
  ~StationTreeModel() override;

  QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
  QModelIndex parent(const QModelIndex& child) const override;
  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;

  ItemRef RefAt(const QModelIndex& index) const;
  // Column 0 index of the item, invalid when the station has no such item.
  QModelIndex IndexOf(const ItemRef& ref) const;
  // Every item of a kind, in tree order (tests, look-ups).
  std::vector<ItemRef> Items(ItemKind kind) const;

  void Rebuild();

 private:
  struct Node;
  Node* NodeAt(const QModelIndex& index) const;
  QModelIndex IndexOfNode(const Node* n) const;

  StudioDocument* doc_;
  std::unique_ptr<Node> root_;
};

}  // namespace fc::studio
