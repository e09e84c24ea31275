#pragma once
// The Run dock: runs the open project in simulation on a worker (RunController) without
// freezing the window. Run (F5), Pause/Resume (F6), Step one state (F10), Stop (Shift+F5), the
// seed, a progress bar (simulated time / the end of the project's last run here), the states as they begin
// (the active one highlighted), live plots of the logged F/T sensor's force (Fx, Fy, Fz, |F|
// in N against t in s, the active state's interval shaded and its threshold dashed) and the
// viewport animated with the run's pose, the active skill's state machine drawn with the
// active state highlighted and the ones it went through tinted (a finished run: the state of
// the row clicked, in the plot too), all refreshed at RunController::kPublishPeriod.
// "Open report" writes the finished run's report into PROJECT/reports/seed-N/ and opens
// report.html. The slots only call the controller, the viewport and the chart.

#include <map>
#include <string>
#include <vector>

#include <QWidget>

#include "app/run_controller.h"
#include "app/studio_document.h"

class QAction;
class QAreaSeries;
class QChart;
class QChartView;
class QLabel;
class QLineSeries;
class QProgressBar;
class QSpinBox;
class QTreeWidget;
class QValueAxis;

namespace fc::studio {

class StateMachineView;
class Viewport;

class RunPanel : public QWidget {
  Q_OBJECT

 public:
  // interactive: Open report opens report.html in the desktop's browser (off in tests).
  RunPanel(StudioDocument* doc, Viewport* viewport, bool interactive, QWidget* parent = nullptr);
  ~RunPanel() override;

  // Loads the document's saved project (project.xml) and starts a run with the seed field's
  // seed. Refused without a project or while a run goes on.
  EditResult Run();
  void Stop();
  void TogglePause();
  void StepOneState();
  // Writes the report of the finished run into PROJECT/reports/seed-N/ and (interactive)
  // opens report.html; the html's path in last_report().
  EditResult OpenReport();

  void SetSeed(uint64_t seed);
  uint64_t seed_value() const;
  RunController* controller() { return controller_; }
  QChart* chart() { return chart_; }
  QTreeWidget* states() { return states_; }
  StateMachineView* machine_view() { return machine_; }
  QProgressBar* progress() { return progress_; }
  // Series by name: "Fx", "Fy", "Fz", "|F|", "state", "threshold".
  QLineSeries* series(const QString& name) const;
  QAreaSeries* state_band() { return band_; }
  const std::string& last_report() const { return last_report_; }
  QString outcome_text() const;

  QAction* run_action() { return run_; }
  QAction* stop_action() { return stop_; }
  QAction* pause_action() { return pause_; }
  QAction* step_action() { return step_; }
  QAction* report_action() { return report_; }

 signals:
  void message(const QString& text, bool error);

 private:
  void OnUpdate();
  void OnFinished();
  void UpdateActions();
  void ClearPlots();
  void ShowStates(double t, const std::vector<StepRecord>& steps, const std::string& sensor);
  void ShowActiveState(int active, double t, const std::vector<StepRecord>& steps, const std::string& sensor);
  void Rescale(double t_end);
  // The machine view for step `active` (a skill state: its machine, that state highlighted).
  void ShowMachine(int active, const std::vector<StepRecord>& steps);
  // The project folder Run runs: the document's, or a saved graph-only station's folder.
  std::string RunFolder() const;

  StudioDocument* doc_;
  Viewport* viewport_;
  bool interactive_;
  RunController* controller_;
  QAction *run_, *stop_, *pause_, *step_, *report_;
  QSpinBox* seed_;
  QProgressBar* progress_;
  QLabel* outcome_;
  QTreeWidget* states_;
  StateMachineView* machine_;
  const StateMachine* shown_machine_ = nullptr;
  int shown_native_ = -2;   // the native step whose note the machine view shows
  QChart* chart_;
  QChartView* chart_view_;
  QLineSeries *fx_, *fy_, *fz_, *fn_;
  QLineSeries *band_hi_, *band_lo_, *threshold_;
  QAreaSeries* band_;
  QValueAxis *axis_t_, *axis_f_;
  double f_min_ = 0.0, f_max_ = 0.0;
  double last_t_ = 0.0;
  int shown_rows_ = 0;
  bool pose_refused_ = false;
  std::string last_report_;
  std::map<std::string, double> last_end_;   // project folder -> its last run's end [s]
};

}  // namespace fc::studio
