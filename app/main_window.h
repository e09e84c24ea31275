#pragma once
// forcecell-studio's main window (RobotStudio's layout): the 3D viewport in the middle, the
// station tree docked left, the property form right, messages at the bottom; menus File
// (New, Open, Save, Save As, Quit), Edit (Undo, Redo, Add/Remove frame), View (front, top,
// iso, side: keys 1-4); the status bar shows the units and the world point under the cursor.
// The slots only call the document, the models and the viewport.

#include <QMainWindow>

#include "app/station_tree_model.h"
#include "app/studio_document.h"
#include "backend/render/renderer.h"

class QAction;
class QLabel;
class QPlainTextEdit;
class QTreeView;

namespace fc::studio {

class PropertyPanel;
class Viewport;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  // use_settings: remember geometry and the last project in QSettings (off in tests);
  // interactive: ask before discarding unsaved edits (off in tests and --screenshot).
  explicit MainWindow(bool use_settings = true, bool interactive = true, QWidget* parent = nullptr);
  ~MainWindow() override;

  EditResult OpenProject(const QString& path);
  EditResult SaveProject();
  EditResult SaveProjectAs(const QString& folder);
  void SetView(render::NamedView view);
  // Selects the item in the tree (and so in the panel and the viewport).
  void SelectItem(const ItemRef& item);
  ItemRef selected() const { return selected_; }
  void OpenLastProject();

  StudioDocument* document() { return &doc_; }
  StationTreeModel* tree_model() { return tree_model_; }
  QTreeView* tree() { return tree_; }
  PropertyPanel* properties() { return props_; }
  Viewport* viewport() { return viewport_; }
  QString status_message() const;
  QString cursor_text() const;

  void Log(const QString& text, bool error = false);

 protected:
  void closeEvent(QCloseEvent* e) override;

 private:
  void BuildActions();
  void BuildDocks();
  void UpdateTitle();
  void FitTreeColumns();
  bool MaybeDiscard();
  void ShowMessage(const QString& text, bool error);
  void OnTreeSelection();
  void AddFrame();
  void RemoveFrame();

  bool use_settings_, interactive_;
  StudioDocument doc_;
  StationTreeModel* tree_model_;
  QTreeView* tree_;
  PropertyPanel* props_;
  Viewport* viewport_;
  QPlainTextEdit* log_;
  QLabel* message_;
  QLabel* cursor_;
  QLabel* units_;
  ItemRef selected_;
  QAction* view_actions_[4] = {};   // indexed by render::NamedView
  bool resetting_ = false;
};

}  // namespace fc::studio
