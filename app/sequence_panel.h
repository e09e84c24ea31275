#pragma once
// The "Sequence" dock: the operation sequence the document holds (StudioDocument::sequence,
// planned by backend/library/assembly_planner), one row per step: number, operation, what it
// moves onto what, the mating skill (a combo of the library skills the station can run) and
// the planner's description. Generate plans the current station; Up / Down reorder the steps
// (refused where the assembly graph orders them); a pick in a combo chooses the skill. A
// skill dragged from the library browser onto a row picks it too. Below, the selected step's
// skill parameters (the library record's typed parameters: value, unit, range, default; set
// ones bold, expert ones marked) take a new value by editing its cell, an empty cell the
// default again. Each one is a document command; refusals show in the panel's status line.

#include <QWidget>

#include "app/studio_document.h"

class QAction;
class QComboBox;
class QLabel;
class QTableWidget;

namespace fc::studio {

class SequencePanel : public QWidget {
  Q_OBJECT

 public:
  explicit SequencePanel(StudioDocument* doc, QWidget* parent = nullptr);

  QTableWidget* table() const { return table_; }
  QTableWidget* parameters() const { return params_; }
  QComboBox* skill_combo(int row) const;
  QAction* generate_action() const { return generate_; }
  QAction* up_action() const { return up_; }
  QAction* down_action() const { return down_; }
  QString status() const;
  int current_step() const;

  // What the buttons do (tests call them too): each runs the document command.
  EditResult Generate();
  EditResult MoveCurrent(int delta);
  EditResult PickSkill(int row, const QString& skill, int version = 0);
  // Sets parameter `name` of the current step's skill ("" : its default).
  EditResult SetParameter(const QString& name, const QString& value);

 signals:
  void message(const QString& text, bool error);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void Rebuild();
  void ShowResult(const EditResult& r, const QString& ok_text);
  void UpdateActions();
  void ShowParameters();

  StudioDocument* doc_;
  QTableWidget* table_;
  QLabel* params_title_;
  QTableWidget* params_;
  QLabel* status_;
  QAction* generate_;
  QAction* up_;
  QAction* down_;
  QString error_;       // the last refusal, shown until the next change
  bool rebuilding_ = false;
};

}  // namespace fc::studio
