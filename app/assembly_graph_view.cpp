#include "app/assembly_graph_view.h"

#include <algorithm>

#include <QAction>
#include <QBrush>
#include <QFontMetrics>
#include <QGraphicsPathItem>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsView>
#include <QTimer>
#include <QLabel>
#include <QLineEdit>
#include <QPainterPath>
#include <QPainter>
#include <QPen>
#include <QStyleOptionGraphicsItem>
#include <QStyle>
#include <QToolBar>
#include <QVBoxLayout>

#include "app/object_dialogs.h"

namespace fc::studio {

namespace {
QString Q(const std::string& s) { return QString::fromStdString(s); }

constexpr double kSlot = 235.0;     // horizontal distance of neighbouring leaves [px]
constexpr double kLevel = 118.0;    // vertical distance of tree levels [px]
constexpr int kOperationRole = 0;   // QGraphicsItem::data key: the node's operation id

struct Style {
  QColor fill, border;
  Qt::PenStyle pen;
  const char* kind;
};
Style StyleOf(AssemblyTreeNode::Kind k) {
  switch (k) {
    case AssemblyTreeNode::Kind::kPart: return {QColor("#dce9f8"), QColor("#2f63a0"), Qt::SolidLine, "part"};
    case AssemblyTreeNode::Kind::kFixture: return {QColor("#ececec"), QColor("#6b6b6b"), Qt::DashLine, "fixture"};
    case AssemblyTreeNode::Kind::kSubassembly:
      return {QColor("#fcebc5"), QColor("#b57d12"), Qt::SolidLine, "subassembly"};
    case AssemblyTreeNode::Kind::kProduct: return {QColor("#d4efd9"), QColor("#24844a"), Qt::SolidLine, "product"};
  }
  return {};
}
// A node: its rounded box, drawn with a blue halo when selected instead of Qt's dashed
// bounding rectangle.
class NodeItem : public QGraphicsPathItem {
 public:
  using QGraphicsPathItem::QGraphicsPathItem;
  void paint(QPainter* p, const QStyleOptionGraphicsItem* option, QWidget* widget) override {
    QStyleOptionGraphicsItem o(*option);
    if (isSelected()) {
      o.state &= ~QStyle::State_Selected;
      p->save();
      p->setPen(QPen(QColor(31, 111, 214, 150), 7.0));
      p->setBrush(Qt::NoBrush);
      p->drawPath(path());
      p->restore();
    }
    QGraphicsPathItem::paint(p, &o, widget);
  }
};
}  // namespace

AssemblyGraphPanel::AssemblyGraphPanel(StudioDocument* doc, bool interactive, QWidget* parent)
    : QWidget(parent), doc_(doc), interactive_(interactive) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  auto* bar = new QToolBar(this);
  bar->setObjectName("assembly_toolbar");
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  bar->setIconSize(QSize(16, 16));
  add_ = bar->addAction(style()->standardIcon(QStyle::SP_FileDialogNewFolder), "Add operation");
  add_->setObjectName("add_operation");
  add_->setToolTip("Add an assembly operation: a part onto a fixture, part or subassembly, and the relation "
                   "of two frames");
  edit_ = bar->addAction(style()->standardIcon(QStyle::SP_FileDialogDetailedView), "Edit");
  edit_->setObjectName("edit_operation");
  edit_->setToolTip("Edit the selected operation");
  remove_ = bar->addAction(style()->standardIcon(QStyle::SP_TrashIcon), "Remove");
  remove_->setObjectName("remove_operation");
  remove_->setToolTip("Remove the selected operation (refused while another builds on it)");
  layout->addWidget(bar);

  scene_ = new QGraphicsScene(this);
  view_ = new QGraphicsView(scene_, this);
  view_->setObjectName("assembly_view");
  view_->setRenderHint(QPainter::Antialiasing);
  view_->setRenderHint(QPainter::TextAntialiasing);
  view_->setBackgroundBrush(QColor("#fbfbfd"));
  view_->setDragMode(QGraphicsView::ScrollHandDrag);
  layout->addWidget(view_, 1);
  empty_ = new QLabel("No assembly operations yet: add one (a part, what it goes onto, two frames that "
                      "coincide).", this);
  empty_->setWordWrap(true);
  empty_->setStyleSheet("color: #666; padding: 6px;");
  layout->addWidget(empty_);

  connect(add_, &QAction::triggered, this, [this] {
    if (!interactive_) return;
    OperationDialog d(doc_, {}, this);
    if (d.exec() == QDialog::Accepted) emit message("added operation " + d.field("id")->text(), false);
  });
  connect(edit_, &QAction::triggered, this, [this] {
    const std::string id = selected_operation();
    if (!interactive_ || id.empty()) return;
    OperationDialog d(doc_, id, this);
    if (d.exec() == QDialog::Accepted) emit message("edited operation " + Q(id), false);
  });
  connect(remove_, &QAction::triggered, this, [this] { RemoveSelected(); });
  connect(scene_, &QGraphicsScene::selectionChanged, this, [this] { UpdateActions(); });
  connect(doc_, &StudioDocument::changed, this, [this] { Rebuild(); });
  Rebuild();
}

AssemblyGraphPanel::~AssemblyGraphPanel() {
  // the scene dies after the toolbar's actions and deselects its items as it goes
  scene_->disconnect(this);
}

std::string AssemblyGraphPanel::selected_operation() const {
  for (QGraphicsItem* i : scene_->selectedItems()) {
    const QString op = i->data(kOperationRole).toString();
    if (!op.isEmpty()) return op.toStdString();
  }
  return {};
}

void AssemblyGraphPanel::SelectOperation(const std::string& id) {
  scene_->clearSelection();
  for (QGraphicsItem* i : scene_->items())
    if ((i->flags() & QGraphicsItem::ItemIsSelectable) && i->data(kOperationRole).toString() == Q(id))
      i->setSelected(true);
}

EditResult AssemblyGraphPanel::RemoveSelected() {
  const std::string id = selected_operation();
  if (id.empty()) {
    emit message("select an operation's node to remove it", true);
    return EditResult::Error("no operation selected");
  }
  const EditResult r = doc_->RemoveOperation(id);
  emit message(r.ok ? "removed operation " + Q(id) : Q(r.message), !r.ok);
  return r;
}

void AssemblyGraphPanel::FitView() {
  // the whole tree in view, never magnified (the text stays at its size where it fits)
  view_->resetTransform();
  const QRectF r = scene_->sceneRect();
  const QSize v = view_->viewport()->size();
  if (r.isEmpty() || v.isEmpty()) return;
  const double k = std::min({1.0, v.width() / r.width(), v.height() / r.height()});
  view_->scale(k, k);
  view_->centerOn(r.center());
}

void AssemblyGraphPanel::resizeEvent(QResizeEvent* e) {
  QWidget::resizeEvent(e);
  FitView();
  // the view's own viewport gets its size after this panel's layout has run
  QTimer::singleShot(0, this, [this] { FitView(); });
}

void AssemblyGraphPanel::UpdateActions() {
  const bool op = !selected_operation().empty();
  edit_->setEnabled(op);
  remove_->setEnabled(op);
}

void AssemblyGraphPanel::Rebuild() {
  const std::string keep = selected_operation();
  scene_->clear();
  tree_ = BuildAssemblyTree(doc_->spec());
  empty_->setVisible(tree_.nodes.empty());
  QFont bold = font();
  bold.setBold(true);
  bold.setPointSizeF(font().pointSizeF() + 0.5);
  QFont small = font();
  small.setPointSizeF(std::max(7.0, font().pointSizeF() - 1.0));
  const QFontMetrics fm_bold(bold), fm_small(small);

  // centres of the nodes: the root on top
  std::vector<QPointF> centre(tree_.nodes.size());
  std::vector<QRectF> box(tree_.nodes.size());
  for (size_t i = 0; i < tree_.nodes.size(); ++i) {
    const AssemblyTreeNode& n = tree_.nodes[i];
    centre[i] = QPointF(n.x * kSlot, n.depth * kLevel);
    QStringList lines{StyleOf(n.kind).kind};
    if (!n.fixture.empty()) lines << "in " + Q(n.fixture);
    double w = fm_bold.horizontalAdvance(Q(n.name));
    for (const QString& l : lines) w = std::max<double>(w, fm_small.horizontalAdvance(l));
    const double h = fm_bold.height() + fm_small.height() * lines.size() + 12;
    box[i] = QRectF(centre[i].x() - w / 2 - 12, centre[i].y() - h / 2, w + 24, h);
  }
  // edges under the nodes: from the child's top to the parent's bottom
  for (const AssemblyTreeEdge& e : tree_.edges) {
    const QPointF a(centre[e.child].x(), box[e.child].top());
    const QPointF b(centre[e.parent].x(), box[e.parent].bottom());
    QPainterPath path(a);
    const double my = (a.y() + b.y()) / 2;
    path.cubicTo(QPointF(a.x(), my), QPointF(b.x(), my), b);
    auto* item = scene_->addPath(path, QPen(e.moved ? QColor("#2f63a0") : QColor("#8a8a8a"), e.moved ? 2.0 : 1.4,
                                            e.moved ? Qt::SolidLine : Qt::DashLine));
    item->setZValue(0);
    if (e.label.empty()) continue;
    // the label: operation id, then the relation (and tolerance)
    const std::string& l = e.label;
    const size_t colon = l.find(": ");
    const QString op = Q(l.substr(0, colon)), rel = Q(colon == std::string::npos ? "" : l.substr(colon + 2));
    auto* t_op = new QGraphicsSimpleTextItem(op);
    t_op->setFont(bold);
    t_op->setBrush(QColor("#1d3f6b"));
    auto* t_rel = new QGraphicsSimpleTextItem(rel);
    t_rel->setFont(small);
    t_rel->setBrush(QColor("#333333"));
    const QPointF mid = path.pointAtPercent(0.5);
    const double w = std::max(t_op->boundingRect().width(), t_rel->boundingRect().width()) + 10;
    const double h = t_op->boundingRect().height() + t_rel->boundingRect().height() + 6;
    QRectF r(mid.x() - w / 2, mid.y() - h / 2, w, h);
    auto* bg = scene_->addRect(r, QPen(QColor("#b9c8dc"), 1.0), QBrush(QColor(255, 255, 255, 235)));
    bg->setZValue(1);
    t_op->setParentItem(bg);
    t_rel->setParentItem(bg);
    t_op->setPos(r.left() + (w - t_op->boundingRect().width()) / 2, r.top() + 3);
    t_rel->setPos(r.left() + (w - t_rel->boundingRect().width()) / 2, r.top() + 3 + t_op->boundingRect().height());
    bg->setToolTip("operation " + op + ": " + rel);
  }
  for (size_t i = 0; i < tree_.nodes.size(); ++i) {
    const AssemblyTreeNode& n = tree_.nodes[i];
    const Style st = StyleOf(n.kind);
    QPainterPath p;
    p.addRoundedRect(box[i], 7, 7);
    const bool product = n.kind == AssemblyTreeNode::Kind::kProduct;
    auto* item = new NodeItem(p);
    item->setPen(QPen(st.border, product ? 2.5 : 1.5, st.pen));
    item->setBrush(st.fill);
    scene_->addItem(item);
    item->setZValue(2);
    if (!n.operation.empty()) {
      item->setFlag(QGraphicsItem::ItemIsSelectable);
      item->setData(kOperationRole, Q(n.operation));
      item->setToolTip(QString("%1 %2, made by operation %3%4")
                           .arg(st.kind, Q(n.name), Q(n.operation),
                                n.fixture.empty() ? QString() : " in fixture " + Q(n.fixture)));
    } else {
      item->setToolTip(QString("%1 %2").arg(st.kind, Q(n.name)));
    }
    double y = box[i].top() + 5;
    auto text = [&](const QString& s, const QFont& f, const QColor& c) {
      auto* t = new QGraphicsSimpleTextItem(s, item);
      t->setFont(f);
      t->setBrush(c);
      t->setPos(centre[i].x() - t->boundingRect().width() / 2, y);
      y += t->boundingRect().height();
    };
    text(st.kind, small, st.border);
    text(Q(n.name), bold, QColor("#1a1a1a"));
    if (!n.fixture.empty()) text("in " + Q(n.fixture), small, QColor("#555555"));
  }
  scene_->setSceneRect(scene_->itemsBoundingRect().adjusted(-12, -12, 12, 12));
  FitView();
  if (!keep.empty()) SelectOperation(keep);
  UpdateActions();
}

}  // namespace fc::studio
