#pragma once
// forcecell-studio's main window (RobotStudio's layout): the 3D viewport in the middle, the
// station tree docked left, the property form and the skill library right, the assembly
// graph, the operation sequence, the skill composer, the Run dock and the messages at the
// bottom; menus File (New, Open, Save, Save As, Quit), Run (Run F5, Pause F6, Step state F10,
// Stop Shift+F5, Open report), Edit
// (Undo, Redo, Add frame, Remove selected), Station (Add robot, sensor, fixture, part, tool,
// material: dialogs in mm and degrees), Assembly (Add operation, Generate sequence), View
// (front, top, iso, side: keys 1-4; the selection's move/rotate handle: W, E, L for local
// axes); the status bar shows the units and the world point
// under the cursor. The slots only call the document, the models and the viewport.

#include <chrono>
#include <optional>

#include <QMainWindow>

#include "app/gizmo.h"
#include "app/object_dialogs.h"
#include "app/station_tree_model.h"
#include "app/studio_document.h"
#include "backend/render/renderer.h"

class QAction;
class QLabel;
class QMenu;
class QPlainTextEdit;
class QTimer;
class QTreeView;

namespace fc::studio {

class AssemblyGraphPanel;
class JogPanel;
class LibraryBrowser;
class PropertyPanel;
class RunPanel;
class SkillComposerWidget;
class SequencePanel;
class Viewport;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  // Unsaved edits are autosaved this often (StudioDocument::Autosave).
  static constexpr std::chrono::milliseconds kAutosavePeriod{30000};

  // use_settings: remember in QSettings (off in tests) the window's geometry and docks, the
  // last and the recent projects (File > Open Recent), the view and the handle's mode;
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
  // The selection's handle in the viewport (View menu, W / E / L), remembered.
  void SetHandle(GizmoMode mode, GizmoSpace space);
  // Projects opened or saved, most recent first (at most kRecentProjects).
  static constexpr int kRecentProjects = 8;
  QStringList recent_projects() const { return recent_; }

  StudioDocument* document() { return &doc_; }
  StationTreeModel* tree_model() { return tree_model_; }
  QTreeView* tree() { return tree_; }
  PropertyPanel* properties() { return props_; }
  Viewport* viewport() { return viewport_; }
  AssemblyGraphPanel* assembly_graph() { return assembly_; }
  SequencePanel* sequence() { return sequence_; }
  SkillComposerWidget* composer() { return composer_; }
  LibraryBrowser* library() { return library_; }
  RunPanel* run_panel() { return run_panel_; }
  JogPanel* jog() { return jog_; }
  // The menu and toolbar actions by object name ("add_robot", "add_sensor", "add_fixture",
  // "add_part", "add_tool", "add_material", "remove_selected", "add_operation",
  // "generate_sequence", ...); nullptr when there is none.
  QAction* action(const QString& object_name) const;
  // Adds an object through its dialog (interactive), or reports that there is none to show.
  // The add dialog of `kind`; a part or fixture with `mesh_file` filled in (Import Mesh).
  void AddObject(NewObjectKind kind, const QString& mesh_file = {});
  // Removes the selected station object through the document.
  EditResult RemoveSelected();
  // Assembly > Define Relation by Placement (thesis Fig. 6.4): starts placing the part that
  // `part_frame` is on (the viewport's placement), for operation `operation` ("" : a new
  // one) onto `base`; DefineRelationHere then makes the relation where the part was placed
  // (StudioDocument::DefineRelationByPlacement) and selects the new target frame.
  EditResult BeginRelationByPlacement(const std::string& part_frame, const std::string& base,
                                      const std::string& operation = {});
  EditResult DefineRelationHere();
  // Edit > Snap Frame to Vertex / Face Centre on the selected frame.
  EditResult SnapSelectedFrame(bool to_face_centre);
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
  // After an Open: offers the autosaved edits of a crashed session (asks when interactive).
  void OfferRecovery();
  EditResult RecoverAutosave();
  void ShowMessage(const QString& text, bool error);
  void OnTreeSelection();
  void AddFrame();
  void OnPanelMessage(const QString& text, bool error);
  void RememberProject(const QString& path);
  void UpdateRecentMenu();

  bool use_settings_, interactive_;
  StudioDocument doc_;
  StationTreeModel* tree_model_;
  QTreeView* tree_;
  PropertyPanel* props_;
  Viewport* viewport_;
  AssemblyGraphPanel* assembly_;
  SequencePanel* sequence_;
  SkillComposerWidget* composer_;
  LibraryBrowser* library_;
  RunPanel* run_panel_;
  JogPanel* jog_;
  QPlainTextEdit* log_;
  QLabel* message_;
  QLabel* cursor_;
  QLabel* units_;
  ItemRef selected_;
  QAction* view_actions_[4] = {};   // indexed by render::NamedView
  render::NamedView view_ = render::NamedView::kIso;   // the view a project opens in
  QAction* handle_actions_[3] = {};   // move, rotate, local axes
  QMenu* recent_menu_ = nullptr;
  QStringList recent_;
  std::optional<StudioDocument::RelationByPlacement> pending_relation_;   // while placing
  bool resetting_ = false;
  QTimer* autosave_timer_ = nullptr;   // StudioDocument::Autosave every kAutosavePeriod
};

}  // namespace fc::studio
