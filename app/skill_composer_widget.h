#pragma once
// The skill composer (a dock of forcecell-studio): the actions of a guarded-motion skill in a
// table (id, tool, frame, search direction, speed in mm/s or deg/s, threshold in N or Nm,
// timeout), the force constraints of the selected action, the skill's frames, tools and
// impedance controllers, the state machine it generates (states as boxes in order, the
// transitions as labelled arrows) and the loader's validation messages, new on every edit.
// Every edit goes through the SkillComposer's undo stack; the models only translate
// between display units and SI.

#include <memory>
#include <set>
#include <string>
#include <vector>

#include <QAbstractTableModel>
#include <QGraphicsView>
#include <QStyledItemDelegate>
#include <QWidget>

#include "app/skill_composer.h"

class QAction;
class QGraphicsPathItem;
class QLabel;
class QLineEdit;
class QListWidget;
class QTableView;
class QTabWidget;

namespace fc::studio {

// Roles of the composer's models: the choices an editor offers (QStringList).
inline constexpr int kChoicesRole = Qt::UserRole + 1;

// "+x", "-z", "+rx": a search direction with its sign, and back (false: not one).
QString SignedDirText(MotionDir d, int sign);
bool ParseSignedDir(const QString& text, MotionDir* d, int* sign);

// The actions: one row each.
class ActionTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { kId, kTool, kFrame, kDirection, kSpeed, kThreshold, kUntil, kForces, kTimeout, kColumns };
  explicit ActionTableModel(SkillComposer* composer, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
  QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;

  // The column a loader field names ("Action[a]/Direction/threshold" -> kThreshold; -1).
  static int ColumnOfField(const std::string& field);
  // The message of the last refused edit ("" after a good one).
  const QString& last_error() const { return last_error_; }
  void Reset() { beginResetModel(); endResetModel(); }

 signals:
  // An edit was refused (not a number, a taken id): the message names the column.
  void refused(const QString& text);

 private:
  SkillComposer* composer_;
  QString last_error_;
};

// The force constraints of one action.
class ConstraintTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { kDir, kValue, kController, kColumns };
  explicit ConstraintTableModel(SkillComposer* composer, QObject* parent = nullptr);
  void SetAction(int action);
  int action() const { return action_; }

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
  QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;

 signals:
  void refused(const QString& text);

 private:
  const ActionSpec* Action() const;
  SkillComposer* composer_;
  int action_ = -1;
};

// The skill's frames and tools (position in mm, roll-pitch-yaw in degrees) and its
// impedance controllers (M [kg], D [N s/m]), one row each.
class DeclarationTableModel : public QAbstractTableModel {
  Q_OBJECT

 public:
  enum Column { kKind, kId, kX, kY, kZ, kRoll, kPitch, kYaw, kColumns };   // controllers: kX = M, kY = D
  explicit DeclarationTableModel(SkillComposer* composer, QObject* parent = nullptr);

  int rowCount(const QModelIndex& parent = {}) const override;
  int columnCount(const QModelIndex& parent = {}) const override;
  QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
  bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
  QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;
  Qt::ItemFlags flags(const QModelIndex& index) const override;

  // Row r is frames[r], then tools, then controllers. kind: 0 frame, 1 tool, 2 controller.
  int Kind(int row, int* index) const;
  void Reset() { beginResetModel(); endResetModel(); }

 signals:
  void refused(const QString& text);

 private:
  SkillComposer* composer_;
};

// A combo box for cells whose model offers kChoicesRole.
class ChoiceDelegate : public QStyledItemDelegate {
  Q_OBJECT

 public:
  using QStyledItemDelegate::QStyledItemDelegate;
  QWidget* createEditor(QWidget* parent, const QStyleOptionViewItem& o, const QModelIndex& index) const override;
  void setEditorData(QWidget* editor, const QModelIndex& index) const override;
  void setModelData(QWidget* editor, QAbstractItemModel* model, const QModelIndex& index) const override;
};

// The generated state machine: a start dot, the states as rounded boxes left to right (id,
// search, forces, timeout), arrows labelled with their conditions, "done" at the end;
// transitions other than to the next state (recovery loops back, skips ahead) as arcs over
// the row. The Run dock highlights the active state and tints the states already visited.
class StateMachineView : public QGraphicsView {
  Q_OBJECT

 public:
  explicit StateMachineView(QWidget* parent = nullptr);
  // nullptr: nothing to show (`note` says why).
  void SetMachine(const StateMachine* sm, const QString& note = {});
  int state_items() const { return state_items_; }
  int arrow_items() const { return arrow_items_; }
  // The labels of the arrows, in order ("F_z >= 3.00 N").
  const QStringList& arrow_labels() const { return arrow_labels_; }
  // The run's state: `active` drawn highlighted, `visited` tinted; an id not in the machine
  // highlights nothing.
  void Highlight(const std::string& active, const std::set<std::string>& visited = {});
  const std::string& active_state() const { return active_; }
  const std::string& machine_name() const { return machine_name_; }
  // The drawn box of state `id` (its fill shows the highlight); nullptr when there is none.
  const QGraphicsPathItem* box(const std::string& id) const;

 protected:
  void resizeEvent(QResizeEvent* e) override;

 private:
  void Fit();
  int state_items_ = 0, arrow_items_ = 0;
  QStringList arrow_labels_;
  std::vector<QGraphicsPathItem*> boxes_;   // the states' boxes, in the order of ids_
  std::vector<std::string> ids_;
  std::string active_, machine_name_;
};

class SkillComposerWidget : public QWidget {
  Q_OBJECT

 public:
  explicit SkillComposerWidget(QWidget* parent = nullptr);
  ~SkillComposerWidget() override;

  SkillComposer* composer() { return &composer_; }
  // The library "Add to library" writes into ("" : the user's default library).
  void SetLibrary(const std::string& path);
  // What "Add to library" declares the skill needs (default: one arm, any force sensing).
  void SetRequirements(const DeviceRequirements& r) { requirements_ = r; }
  // The station the skill is composed for: the requirements become one arm of its robot
  // kinds with its force sensing. false (requirements unchanged) when its robots cannot be
  // loaded.
  bool SetStation(const StationSpec& station);
  const DeviceRequirements& requirements() const { return requirements_; }
  // interactive: file dialogs and message boxes (off in tests).
  void SetInteractive(bool on) { interactive_ = on; }

  ActionTableModel* actions_model() { return actions_; }
  ConstraintTableModel* constraints_model() { return constraints_; }
  DeclarationTableModel* declarations_model() { return declarations_; }
  QTableView* actions_view() { return actions_view_; }
  StateMachineView* machine_view() { return machine_view_; }
  QListWidget* messages_view() { return messages_view_; }
  // The selected action (-1: none).
  int current_action() const;
  void SelectAction(int row);

  // The buttons' commands (tests call them).
  EditResult AddAction();
  EditResult RemoveAction();
  EditResult MoveUp();
  EditResult MoveDown();
  EditResult SaveXml(const std::string& path);
  // version gets the stored version.
  EditResult AddToLibrary(int* version = nullptr);
  QString status() const;

 signals:
  void message(const QString& text, bool error);
  // A skill went into the library (a browser may refresh).
  void addedToLibrary(const QString& name, int version);

 private:
  void Refresh();
  void Report(const EditResult& r, const QString& ok_text);
  void OnRefused(const QString& text);

  SkillComposer composer_;
  std::string library_path_;
  DeviceRequirements requirements_;
  bool interactive_ = true;
  ActionTableModel* actions_;
  ConstraintTableModel* constraints_;
  DeclarationTableModel* declarations_;
  QLineEdit* name_;
  QLineEdit* description_;
  QTableView* actions_view_;
  QTableView* constraints_view_;
  QTableView* declarations_view_;
  QTabWidget* tabs_;
  StateMachineView* machine_view_;
  QListWidget* messages_view_;
  QLabel* status_;
  QAction* undo_;
  QAction* redo_;
};

}  // namespace fc::studio
