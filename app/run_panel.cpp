#include "app/run_panel.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <QAction>
#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QDesktopServices>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QProgressBar>
#include <QSpinBox>
#include <QSplitter>
#include <QStyle>
#include <QToolButton>
#include <QTreeWidget>
#include <QUrl>
#include <QVBoxLayout>
#include <QValueAxis>

#include "app/skill_composer_widget.h"
#include "app/viewport.h"
#include "backend/library/default_library.h"
#include "backend/service/project_source.h"
#include "station/errors.h"

namespace fc::studio {

namespace {
QString Q(const std::string& s) { return QString::fromStdString(s); }

enum Column { kColState, kColKind, kColStart, kColDuration, kColThreshold, kColArm, kColCount };

QLineSeries* MakeLine(QChart* chart, const QString& name, const QColor& colour, double width,
                      Qt::PenStyle style = Qt::SolidLine) {
  auto* s = new QLineSeries(chart);
  s->setName(name);
  s->setObjectName(name);   // the name shown may change (the threshold's value)
  QPen pen(colour, width, style);
  s->setPen(pen);
  return s;
}

QToolButton* Button(QAction* a, QWidget* parent) {
  auto* b = new QToolButton(parent);
  b->setDefaultAction(a);
  b->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  b->setAutoRaise(true);
  return b;
}
}  // namespace

RunPanel::RunPanel(StudioDocument* doc, Viewport* viewport, bool interactive, QWidget* parent)
    : QWidget(parent), doc_(doc), viewport_(viewport), interactive_(interactive) {
  controller_ = new RunController(this);
  QStyle* st = style();
  run_ = new QAction(st->standardIcon(QStyle::SP_MediaPlay), "&Run", this);
  run_->setObjectName("run_start");
  run_->setShortcut(QKeySequence(Qt::Key_F5));
  run_->setToolTip("Run the saved project in simulation with the seed (F5)");
  pause_ = new QAction(st->standardIcon(QStyle::SP_MediaPause), "&Pause", this);
  pause_->setObjectName("run_pause");
  pause_->setShortcut(QKeySequence(Qt::Key_F6));
  pause_->setToolTip("Pause the run, or resume it (F6)");
  step_ = new QAction(st->standardIcon(QStyle::SP_MediaSkipForward), "Step &state", this);
  step_->setObjectName("run_step");
  step_->setShortcut(QKeySequence(Qt::Key_F10));
  step_->setToolTip("Run until the next state begins, then pause (F10)");
  stop_ = new QAction(st->standardIcon(QStyle::SP_MediaStop), "S&top", this);
  stop_->setObjectName("run_stop");
  stop_->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_F5));
  stop_->setToolTip("Cancel the run (Shift+F5)");
  report_ = new QAction(st->standardIcon(QStyle::SP_FileDialogDetailedView), "Open &report", this);
  report_->setObjectName("run_report");
  report_->setToolTip("Write the finished run's report into the project's reports/ folder and open it");
  connect(run_, &QAction::triggered, this, [this] { Run(); });
  connect(pause_, &QAction::triggered, this, [this] { TogglePause(); });
  connect(step_, &QAction::triggered, this, [this] { StepOneState(); });
  connect(stop_, &QAction::triggered, this, [this] { Stop(); });
  connect(report_, &QAction::triggered, this, [this] { OpenReport(); });

  seed_ = new QSpinBox(this);
  seed_->setObjectName("run_seed");
  seed_->setRange(0, 2147483647);
  seed_->setValue(1);
  seed_->setToolTip("The run's seed: part poses drawn from their uncertainty, sensor noise");
  progress_ = new QProgressBar(this);
  progress_->setObjectName("run_progress");
  progress_->setRange(0, 1000);
  progress_->setValue(0);
  progress_->setTextVisible(true);
  progress_->setFormat("not run");
  progress_->setMinimumWidth(220);
  progress_->setToolTip("Simulated time; the bar fills against the end of this project's last run here");
  outcome_ = new QLabel("Run the project (F5): it is simulated on a worker thread.", this);
  outcome_->setObjectName("run_outcome");
  outcome_->setTextInteractionFlags(Qt::TextSelectableByMouse);

  auto* bar = new QHBoxLayout;
  bar->setContentsMargins(4, 2, 4, 2);
  bar->setSpacing(4);
  for (QAction* a : {run_, pause_, step_, stop_}) bar->addWidget(Button(a, this));
  bar->addSpacing(12);
  bar->addWidget(new QLabel("Seed", this));
  bar->addWidget(seed_);
  bar->addSpacing(12);
  bar->addWidget(progress_, 1);
  bar->addWidget(Button(report_, this));

  states_ = new QTreeWidget(this);
  states_->setObjectName("run_states");
  states_->setColumnCount(kColCount);
  states_->setHeaderLabels({"State", "Skill", "Start [s]", "Time [s]", "Thr. [N]", "Arm"});
  states_->headerItem()->setToolTip(kColThreshold, "The state's transition threshold [N]");
  states_->headerItem()->setToolTip(kColDuration, "How long the state lasted [s]");
  states_->setRootIsDecorated(false);
  states_->setUniformRowHeights(true);
  states_->setAlternatingRowColors(true);
  states_->header()->setStretchLastSection(true);
  for (int c = kColState; c < kColCount - 1; ++c) states_->header()->setSectionResizeMode(c, QHeaderView::ResizeToContents);
  states_->setMinimumWidth(300);

  chart_ = new QChart;
  chart_->setObjectName("run_chart");
  chart_->setTitle("F/T sensor force, in its frame");
  chart_->setMargins(QMargins(4, 4, 4, 4));
  chart_->legend()->setAlignment(Qt::AlignBottom);
  chart_->setAnimationOptions(QChart::NoAnimation);
  band_hi_ = new QLineSeries(chart_);
  band_lo_ = new QLineSeries(chart_);
  band_ = new QAreaSeries(band_hi_, band_lo_);
  band_->setName("state");
  band_->setColor(QColor(255, 200, 60, 70));
  band_->setBorderColor(QColor(230, 160, 30, 160));
  fx_ = MakeLine(chart_, "Fx", QColor("#d62728"), 1.2);
  fy_ = MakeLine(chart_, "Fy", QColor("#2ca02c"), 1.2);
  fz_ = MakeLine(chart_, "Fz", QColor("#1f77b4"), 1.2);
  fn_ = MakeLine(chart_, "|F|", QColor("#202020"), 2.0);
  threshold_ = MakeLine(chart_, "threshold", QColor("#9467bd"), 1.6, Qt::DashLine);
  axis_t_ = new QValueAxis(chart_);
  axis_t_->setTitleText("t [s]");
  axis_t_->setLabelFormat("%.1f");
  axis_f_ = new QValueAxis(chart_);
  axis_f_->setTitleText("F [N]");
  axis_f_->setLabelFormat("%.1f");
  chart_->addAxis(axis_t_, Qt::AlignBottom);
  chart_->addAxis(axis_f_, Qt::AlignLeft);
  for (QAbstractSeries* s : std::initializer_list<QAbstractSeries*>{band_, fx_, fy_, fz_, fn_, threshold_}) {
    chart_->addSeries(s);
    s->attachAxis(axis_t_);
    s->attachAxis(axis_f_);
  }
  chart_view_ = new QChartView(chart_, this);
  chart_view_->setObjectName("run_chart_view");
  chart_view_->setRenderHint(QPainter::Antialiasing);
  chart_view_->setMinimumSize(360, 220);

  machine_ = new StateMachineView(this);
  machine_->setObjectName("run_state_machine");
  machine_->setMinimumHeight(150);

  auto* row = new QSplitter(Qt::Horizontal, this);
  row->addWidget(states_);
  row->addWidget(chart_view_);
  row->setStretchFactor(0, 1);
  row->setStretchFactor(1, 1);
  row->setChildrenCollapsible(false);
  auto* split = new QSplitter(Qt::Vertical, this);
  split->setObjectName("run_split");
  split->addWidget(row);
  split->addWidget(machine_);
  split->setStretchFactor(0, 3);
  split->setStretchFactor(1, 2);
  split->setChildrenCollapsible(false);

  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(2, 2, 2, 2);
  lay->setSpacing(2);
  lay->addLayout(bar);
  lay->addWidget(split, 1);
  lay->addWidget(outcome_);

  // a finished run: the state clicked, shaded in the plot with its threshold and drawn in its
  // machine
  connect(states_, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
    if (item == nullptr || controller_->busy() || !controller_->has_result()) return;
    const RunResult& r = controller_->result();
    ShowActiveState(states_->indexOfTopLevelItem(item), r.samples.empty() ? 0.0 : r.samples.back().t, r.steps,
                    r.logged_sensor);
  });
  connect(controller_, &RunController::updated, this, &RunPanel::OnUpdate);
  connect(controller_, &RunController::phaseChanged, this, &RunPanel::UpdateActions);
  connect(controller_, &RunController::finished, this, &RunPanel::OnFinished);
  connect(doc_, &StudioDocument::changed, this, &RunPanel::UpdateActions);
  ClearPlots();
  UpdateActions();
}

RunPanel::~RunPanel() {
  // no queued news for a panel that is going: cut the signals, then stop and join the worker
  disconnect(controller_, nullptr, this, nullptr);
  controller_->Stop();
  controller_->Wait(std::chrono::hours(1));
}

void RunPanel::SetSeed(uint64_t seed) { seed_->setValue(static_cast<int>(std::min<uint64_t>(seed, 2147483647))); }
uint64_t RunPanel::seed_value() const { return static_cast<uint64_t>(seed_->value()); }
QString RunPanel::outcome_text() const { return outcome_->text(); }

QLineSeries* RunPanel::series(const QString& name) const {
  for (QLineSeries* s : {fx_, fy_, fz_, fn_, threshold_})
    if (s->objectName() == name) return s;
  if (name == "state") return band_hi_;
  return nullptr;
}

EditResult RunPanel::Run() {
  if (controller_->busy()) return EditResult::Error("a run is going on: stop it first");
  const std::string folder = RunFolder();
  if (folder.empty()) {
    const QString m = "open a project (a folder with project.xml), or save a station with an assembly graph, to run it";
    emit message(m, true);
    return EditResult::Error(m.toStdString());
  }
  if (doc_->dirty()) emit message("the station has unsaved edits: running the saved project", false);
  Project project;
  try {
    // a station with an assembly graph and no project.xml is planned first (as forcecell run does)
    SkillLibrary library = OpenLibrary(doc_->library_path());
    const ProjectSource src = PlanIfGraphOnly(folder, library, (std::filesystem::path(folder) / ".planned").string());
    if (src.planned) emit message("planned from the assembly graph: " + Q(src.path), false);
    project = LoadProject(src.path);
  } catch (const InputError& e) {
    emit message(Q(e.what()), true);
    return EditResult::Error(e.what(), e.field());
  } catch (const std::exception& e) {
    emit message(Q(e.what()), true);
    return EditResult::Error(e.what());
  }
  ClearPlots();
  viewport_->ClearRunPose();   // the settled station until the run's first pose
  pose_refused_ = false;
  last_report_.clear();
  RunRequest r;
  r.seed = seed_value();
  if (const auto it = last_end_.find(folder); it != last_end_.end()) r.expected_time_s = it->second;
  const QString name = Q(project.name);
  if (!controller_->Start(std::move(project), r)) return EditResult::Error("a run is going on: stop it first");
  outcome_->setText(QString("running %1 with seed %2 ...").arg(name).arg(r.seed));
  emit message(QString("run %1, seed %2: started").arg(name).arg(r.seed), false);
  UpdateActions();
  return EditResult::Ok();
}

std::string RunPanel::RunFolder() const {
  if (!doc_->project_folder().empty()) return doc_->project_folder();
  // a saved station with an assembly graph: its folder, planned when run
  if (!doc_->station_path().empty() && !doc_->spec().assembly.Empty() &&
      IsGraphOnlyFolder(std::filesystem::path(doc_->station_path()).parent_path().string()))
    return std::filesystem::path(doc_->station_path()).parent_path().string();
  return "";
}

void RunPanel::Stop() {
  if (!controller_->busy()) return;
  controller_->Stop();
  outcome_->setText("stopping: the run ends at its next progress report (every simulated second)");
}

void RunPanel::TogglePause() {
  if (!controller_->busy()) return;
  if (controller_->phase() == RunPhase::kPaused) controller_->Resume();
  else controller_->Pause();
}

void RunPanel::StepOneState() { controller_->StepOneState(); }

EditResult RunPanel::OpenReport() {
  if (controller_->busy() || !controller_->has_result())
    return EditResult::Error("no finished run: run the project first");
  const std::string folder = RunFolder().empty() ? controller_->project().folder : RunFolder();
  const std::string dir =
      (std::filesystem::path(folder) / "reports" / ("seed-" + std::to_string(controller_->seed()))).string();
  try {
    const ReportFiles f = controller_->WriteReport(dir);
    last_report_ = f.html;
  } catch (const std::exception& e) {
    const QString m = QString("report: ") + e.what();
    emit message(m, true);
    return EditResult::Error(m.toStdString());
  }
  emit message("report: " + Q(last_report_), false);
  if (interactive_) QDesktopServices::openUrl(QUrl::fromLocalFile(Q(last_report_)));
  return EditResult::Ok();
}

void RunPanel::UpdateActions() {
  const bool busy = controller_->busy();
  const RunPhase p = controller_->phase();
  run_->setEnabled(!busy && !RunFolder().empty());
  stop_->setEnabled(busy);
  pause_->setEnabled(busy);
  pause_->setText(p == RunPhase::kPaused ? "Resume" : "Pause");
  pause_->setIcon(style()->standardIcon(p == RunPhase::kPaused ? QStyle::SP_MediaPlay : QStyle::SP_MediaPause));
  step_->setEnabled(busy);
  report_->setEnabled(!busy && controller_->has_result());
  seed_->setEnabled(!busy);
}

void RunPanel::ClearPlots() {
  for (QLineSeries* s : {fx_, fy_, fz_, fn_, threshold_, band_hi_, band_lo_}) s->clear();
  states_->clear();
  shown_rows_ = 0;
  machine_->SetMachine(nullptr, "The active skill's state machine is drawn here during a run.");
  shown_machine_ = nullptr;
  shown_native_ = -2;
  f_min_ = -1.0;
  f_max_ = 1.0;
  last_t_ = 0.0;
  axis_t_->setRange(0.0, 1.0);
  axis_f_->setRange(f_min_, f_max_);
  progress_->setValue(0);
  progress_->setFormat("not run");
  chart_->setTitle("F/T sensor force, in its frame");
}

void RunPanel::Rescale(double t_end) {
  const double pad = 0.08 * std::max(1.0, f_max_ - f_min_);
  axis_f_->setRange(f_min_ - pad, f_max_ + pad);
  axis_f_->applyNiceNumbers();
  axis_t_->setRange(0.0, std::max(1.0, t_end));
  axis_t_->applyNiceNumbers();
}

void RunPanel::ShowStates(double t, const std::vector<StepRecord>& steps, const std::string& sensor) {
  const int n = static_cast<int>(steps.size());
  for (int i = shown_rows_; i < n; ++i) {
    const StepRecord& s = steps[i];
    auto* item = new QTreeWidgetItem(states_);
    item->setText(kColState, Q(s.name));
    item->setText(kColKind, s.kind == "skill" ? Q(s.skill) : Q(s.kind));
    item->setText(kColArm, Q(s.arm));
    item->setText(kColStart, QString::number(s.t_start, 'f', 3));
    item->setText(kColThreshold, s.kind == "skill" ? QString::number(s.threshold, 'f', 2) : QString("-"));
    for (int c : {kColStart, kColDuration, kColThreshold}) item->setTextAlignment(c, Qt::AlignRight | Qt::AlignVCenter);
  }
  shown_rows_ = std::max(shown_rows_, n);
  // durations of the states that have ended by t
  for (int i = 0; i < std::min(shown_rows_, n); ++i) {
    const StepRecord& s = steps[i];
    QTreeWidgetItem* item = states_->topLevelItem(i);
    item->setText(kColDuration, s.t_end <= t ? QString::number(s.t_end - s.t_start, 'f', 3) : QString("..."));
  }
  ShowActiveState(n - 1, t, steps, sensor);
}

void RunPanel::ShowActiveState(int active, double t, const std::vector<StepRecord>& steps, const std::string& sensor) {
  const QBrush none, hi(QColor(255, 214, 102));
  for (int i = 0; i < states_->topLevelItemCount(); ++i) {
    QTreeWidgetItem* item = states_->topLevelItem(i);
    QFont f = item->font(0);
    f.setBold(i == active);
    for (int c = 0; c < kColCount; ++c) {
      item->setBackground(c, i == active ? hi : none);
      item->setFont(c, f);
    }
  }
  band_hi_->clear();
  band_lo_->clear();
  threshold_->clear();
  ShowMachine(active, steps);
  if (active < 0 || active >= static_cast<int>(steps.size())) return;
  if (QTreeWidgetItem* item = states_->topLevelItem(active)) states_->scrollToItem(item);
  const StepRecord& s = steps[active];
  const double t1 = std::min(s.t_end, t);
  // the band spans the force axis as it is scaled now (Rescale runs first)
  band_hi_->append({QPointF(s.t_start, axis_f_->max()), QPointF(t1, axis_f_->max())});
  band_lo_->append({QPointF(s.t_start, axis_f_->min()), QPointF(t1, axis_f_->min())});
  QString title = QString("F/T %1 (in S)  |  %2")
                      .arg(Q(sensor.empty() ? std::string("-") : sensor), Q(s.name));
  if (s.kind == "skill" && std::isfinite(s.threshold)) {
    // across the whole time axis: readable from the state's first sample on
    threshold_->append({QPointF(axis_t_->min(), s.threshold), QPointF(axis_t_->max(), s.threshold)});
    title += QString("  |  threshold %1 N").arg(s.threshold, 0, 'f', 2);
  }
  chart_->setTitle(title);
}

namespace {
// The state machine a skill step ran in: the program's skill (in parallel branches too) of
// that name having that state.
const StateMachine* MachineOfStep(const std::vector<Instruction>& program, const StepRecord& s) {
  for (const Instruction& in : program) {
    if (in.kind == Instruction::Kind::kSkill && in.skill && in.skill->name == s.skill && in.skill->FindState(s.name) >= 0)
      return in.skill.get();
    for (const std::vector<Instruction>& branch : in.branches)
      if (const StateMachine* sm = MachineOfStep(branch, s)) return sm;
  }
  return nullptr;
}
}  // namespace

void RunPanel::ShowMachine(int active, const std::vector<StepRecord>& steps) {
  if (active < 0 || active >= static_cast<int>(steps.size())) {
    if (shown_native_ != -1) machine_->SetMachine(nullptr, "not run");
    shown_machine_ = nullptr;
    shown_native_ = -1;
    return;
  }
  const StepRecord& s = steps[active];
  const StateMachine* sm = s.kind == "skill" ? MachineOfStep(controller_->project().program, s) : nullptr;
  if (sm == nullptr) {
    if (shown_native_ != active)
      machine_->SetMachine(nullptr, QString("%1: a position-controlled step on %2 (no state machine)")
                                        .arg(Q(s.name), Q(s.arm)));
    shown_machine_ = nullptr;
    shown_native_ = active;
    return;
  }
  shown_native_ = -2;
  if (sm != shown_machine_) {
    machine_->SetMachine(sm);
    shown_machine_ = sm;
  }
  // the states this invocation of the skill went through on its arm before this one
  std::set<std::string> visited;
  for (int j = active - 1; j >= 0; --j) {
    if (steps[j].arm != s.arm) continue;
    if (steps[j].kind != "skill" || steps[j].skill != s.skill) break;
    visited.insert(steps[j].name);
  }
  machine_->Highlight(s.name, visited);
}

void RunPanel::OnUpdate() {
  RunUpdate u = controller_->TakeUpdate();
  if (u.pose && !viewport_->ShowRunPose(*u.pose) && !pose_refused_) {
    pose_refused_ = true;
    emit message("viewport: the station differs from the run's (edited since?): the run is not animated", true);
  }
  if (u.phase == RunPhase::kFinished || u.phase == RunPhase::kIdle) return;  // OnFinished shows the result
  if (!u.forces.empty()) {
    QList<QPointF> x, y, z, n;
    for (const RunForceSample& s : u.forces) {
      x.append({s.t, s.f_S.x()});
      y.append({s.t, s.f_S.y()});
      z.append({s.t, s.f_S.z()});
      n.append({s.t, s.f_S.norm()});
      f_min_ = std::min(f_min_, s.f_S.minCoeff());
      f_max_ = std::max(f_max_, s.f_S.norm());
    }
    fx_->append(x);
    fy_->append(y);
    fz_->append(z);
    fn_->append(n);
  }
  const std::vector<StepRecord> steps = controller_->steps();
  for (const StepRecord& s : steps)
    if (s.kind == "skill" && std::isfinite(s.threshold)) {
      f_min_ = std::min(f_min_, s.threshold);
      f_max_ = std::max(f_max_, s.threshold);
    }
  last_t_ = u.sim_time_s;
  // the time axis: to the last run's end when known, else growing in 10 s pieces
  Rescale(u.expected_time_s > u.sim_time_s ? u.expected_time_s : 10.0 * std::ceil(u.sim_time_s / 10.0 + 1e-9));
  ShowStates(u.sim_time_s, steps, controller_->logged_sensor());
  const QString paused = u.phase == RunPhase::kPaused ? "paused  " : "";
  if (u.expected_time_s > 0.0) {
    const double frac = std::clamp(u.sim_time_s / u.expected_time_s, 0.0, 0.999);
    progress_->setValue(static_cast<int>(std::lround(1000.0 * frac)));
    progress_->setFormat(QString("%1t = %2 / ~%3 s")
                             .arg(paused)
                             .arg(u.sim_time_s, 0, 'f', 2)
                             .arg(u.expected_time_s, 0, 'f', 1));
  } else {
    // the first run of the project here: its length is not known, the bar shows time only
    progress_->setValue(0);
    progress_->setFormat(QString("%1t = %2 s").arg(paused).arg(u.sim_time_s, 0, 'f', 2));
  }
  if (u.phase == RunPhase::kPaused) {
    const int active = static_cast<int>(steps.size()) - 1;
    outcome_->setText(active >= 0
                          ? QString("paused at t = %1 s in %2 (step %3)")
                                .arg(u.sim_time_s, 0, 'f', 3)
                                .arg(Q(steps[active].name))
                                .arg(active + 1)
                          : QString("paused at t = %1 s").arg(u.sim_time_s, 0, 'f', 3));
  } else if (u.phase == RunPhase::kRunning) {
    outcome_->setText(QString("running: t = %1 s").arg(u.sim_time_s, 0, 'f', 2));
  }
  UpdateActions();
}

void RunPanel::OnFinished() {
  controller_->Wait(std::chrono::hours(1));   // the worker has ended: joins it
  OnUpdate();  // the pose at the run's last sample
  UpdateActions();
  if (!controller_->error().empty()) {
    outcome_->setText("error: " + Q(controller_->error()));
    progress_->setFormat("error");
    emit message("run: " + Q(controller_->error()), true);
    return;
  }
  const RunResult& r = controller_->result();
  // the plots from the run's own samples (the same samples as shown, every one of them)
  for (QLineSeries* s : {fx_, fy_, fz_, fn_}) s->clear();
  QList<QPointF> x, y, z, n;
  f_min_ = -1.0;
  f_max_ = 1.0;
  for (size_t i = 0; i < r.samples.size(); i += RunController::kForceDecimation) {
    const RunSample& s = r.samples[i];
    const Vector3 f = s.F_S_S.head<3>();
    x.append({s.t, f.x()});
    y.append({s.t, f.y()});
    z.append({s.t, f.z()});
    n.append({s.t, f.norm()});
    f_min_ = std::min(f_min_, f.minCoeff());
    f_max_ = std::max(f_max_, f.norm());
  }
  for (const StepRecord& s : r.steps)
    if (s.kind == "skill" && std::isfinite(s.threshold)) {
      f_min_ = std::min(f_min_, s.threshold);
      f_max_ = std::max(f_max_, s.threshold);
    }
  fx_->replace(x);
  fy_->replace(y);
  fz_->replace(z);
  fn_->replace(n);
  const double t_end = r.samples.empty() ? 0.0 : r.samples.back().t;
  Rescale(t_end);
  // every step in the table; the state the run ended in stays shaded
  ShowStates(t_end, r.steps, r.logged_sensor);
  if (r.outcome != "cancelled" && t_end > 0.0) last_end_[RunFolder()] = t_end;
  const bool cancelled = r.outcome == "cancelled";
  progress_->setValue(cancelled ? progress_->value() : 1000);
  progress_->setFormat(QString("%1: t = %2 s").arg(cancelled ? "cancelled" : r.success ? "done" : "failed").arg(t_end, 0, 'f', 2));
  QString text = QString("%1 (seed %2): %3").arg(Q(controller_->project().name)).arg(r.seed).arg(Q(r.outcome));
  if (!cancelled)
    text += QString("   cycle time %1 s   peak |F| %2 N   %3 steps")
                .arg(r.cycle_time_s, 0, 'f', 3)
                .arg(r.peak_contact_force, 0, 'f', 2)
                .arg(r.steps.size());
  outcome_->setText(text);
  outcome_->setStyleSheet(r.success || cancelled ? "" : "color: #c01818; font-weight: bold;");
  emit message("run " + text, !r.success && !cancelled);
}

}  // namespace fc::studio
