#pragma once
// The "Assembly graph" dock: the station's assembly graph drawn as the tree of thesis
// Fig. 6.2 (assembly_tree.h: part leaves, fixture leaves, subassembly nodes, the product on
// top; the edge from the moved part labelled with the operation and its relation, each
// operation's node naming the fixture it is done in), with Add / Edit / Remove operation
// buttons. Clicking a node selects its operation. The buttons call the document.

#include <string>

#include <QWidget>

#include "app/assembly_tree.h"
#include "app/studio_document.h"

class QAction;
class QGraphicsScene;
class QGraphicsView;
class QLabel;

namespace fc::studio {

class AssemblyGraphPanel : public QWidget {
  Q_OBJECT

 public:
  // interactive: the Add/Edit buttons open dialogs (off in tests, which call the document)
  AssemblyGraphPanel(StudioDocument* doc, bool interactive, QWidget* parent = nullptr);
  ~AssemblyGraphPanel() override;

  const AssemblyTree& tree() const { return tree_; }
  QGraphicsScene* scene() const { return scene_; }
  QGraphicsView* view() const { return view_; }
  // The operation of the selected node ("" : none).
  std::string selected_operation() const;
  void SelectOperation(const std::string& id);
  // Removes the selected operation through the document; the result.
  EditResult RemoveSelected();
  QAction* add_action() const { return add_; }
  QAction* edit_action() const { return edit_; }
  QAction* remove_action() const { return remove_; }

 signals:
  void message(const QString& text, bool error);

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  void Rebuild();
  void FitView();
  void UpdateActions();

  StudioDocument* doc_;
  bool interactive_;
  AssemblyTree tree_;
  QGraphicsScene* scene_;
  QGraphicsView* view_;
  QLabel* empty_;
  QAction* add_;
  QAction* edit_;
  QAction* remove_;
};

}  // namespace fc::studio
