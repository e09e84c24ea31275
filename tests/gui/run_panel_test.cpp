// The Run dock (app/run_panel.*) and its core (app/run_controller.*): a run on the worker
// thread gives what a direct RunProject with the seed gives, Stop cancels a long run, pause
// and "step one state" move by one state, the chart gets the run's samples, the report is
// written, and a screenshot of the window after a run (test artifact, checked not blank).

#include "app/run_panel.h"
#include "app/skill_composer_widget.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <limits>
#include <set>

#include <unistd.h>

#include <QAreaSeries>
#include <QChart>
#include <QDockWidget>
#include <QGraphicsPathItem>
#include <QLineSeries>
#include <QProgressBar>
#include <QTest>
#include <QTreeWidget>
#include <gtest/gtest.h>

#include "app/main_window.h"
#include "app/viewport.h"
#include "gui_test_env.h"

namespace fc::studio {
namespace {
namespace fs = std::filesystem;
using namespace std::chrono_literals;

const std::string kBox = std::string(FC_SOURCE_DIR) + "/projects/box-in-fixture";
const std::string kEstop = std::string(FC_SOURCE_DIR) + "/projects/estop";

// Waits (processing events) until `done` holds or `timeout` passes.
template <class F>
bool WaitFor(F done, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    std::this_thread::sleep_for(2ms);
  }
  return true;
}

TEST(RunControllerTest, RunEqualsADirectRunWithTheSeed) {
  testing::App();
  const Project project = LoadProject(kBox);
  RunController c;
  RunRequest r;
  r.seed = 3;
  ASSERT_TRUE(c.Start(project, r)) << c.error();
  EXPECT_FALSE(c.Start(project, r));   // one run at a time
  ASSERT_TRUE(c.Wait(240s));
  ASSERT_TRUE(c.error().empty()) << c.error();
  ASSERT_TRUE(c.has_result());
  const RunResult& got = c.result();
  RunOptions o;
  o.seed = 3;
  const RunResult want = RunProject(project, SimCell::Create(project.station), o);
  EXPECT_TRUE(want.success) << want.outcome;
  EXPECT_EQ(got.success, want.success);
  EXPECT_EQ(got.outcome, want.outcome);
  EXPECT_EQ(got.seed, 3u);
  EXPECT_EQ(got.cycle_time_s, want.cycle_time_s);
  ASSERT_EQ(got.steps.size(), want.steps.size());
  for (size_t i = 0; i < want.steps.size(); ++i) {
    EXPECT_EQ(got.steps[i].name, want.steps[i].name) << i;
    EXPECT_EQ(got.steps[i].t_start, want.steps[i].t_start) << i;
    EXPECT_EQ(got.steps[i].t_end, want.steps[i].t_end) << i;
  }
  ASSERT_EQ(got.samples.size(), want.samples.size());
  EXPECT_EQ(got.samples.back().F_S_S, want.samples.back().F_S_S);
  EXPECT_EQ(got.peak_contact_force, want.peak_contact_force);
  EXPECT_EQ(c.begun(), static_cast<int>(want.steps.size()));
  // the published steps are the run's, every one ended
  const std::vector<StepRecord> shown = c.steps();
  ASSERT_EQ(shown.size(), want.steps.size());
  for (size_t i = 0; i < shown.size(); ++i) {
    EXPECT_EQ(shown[i].t_end, want.steps[i].t_end) << i;
    EXPECT_EQ(shown[i].fired_by, want.steps[i].fired_by) << i;
  }
  EXPECT_EQ(c.logged_sensor(), want.logged_sensor);
  EXPECT_EQ(c.phase(), RunPhase::kFinished);

  // the news: every plotted sample once, in order, and the pose at the last sample
  const RunUpdate u = c.TakeUpdate();
  EXPECT_EQ(u.phase, RunPhase::kFinished);
  ASSERT_TRUE(u.pose.has_value());
  EXPECT_EQ(u.pose->t, want.samples.back().t);
  EXPECT_EQ(static_cast<int>(u.pose->qpos.size()), u.pose->nq);

  // the report files of the run
  const fs::path dir = fs::temp_directory_path() / ("fc_run_report_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const ReportFiles f = c.WriteReport(dir.string());
  for (const std::string& p : {f.html, f.json, f.csv, f.png, f.states_png}) {
    EXPECT_TRUE(fs::exists(p)) << p;
    EXPECT_GT(fs::file_size(p), 100u) << p;
  }
  fs::remove_all(dir);
}

TEST(RunControllerTest, PlottedForcesAreTheRunsSamples) {
  testing::App();
  RunController c;
  ASSERT_TRUE(c.Start(LoadProject(kBox), RunRequest{}));
  std::vector<RunForceSample> forces;
  // taken while it runs and once after: together every kForceDecimation-th sample
  ASSERT_TRUE(WaitFor([&] {
    RunUpdate u = c.TakeUpdate();
    forces.insert(forces.end(), u.forces.begin(), u.forces.end());
    return !c.busy();
  }, 240s));
  ASSERT_TRUE(c.Wait(1s));
  RunUpdate last = c.TakeUpdate();
  forces.insert(forces.end(), last.forces.begin(), last.forces.end());
  const RunResult& r = c.result();
  ASSERT_TRUE(r.success) << r.outcome;
  const size_t n = (r.samples.size() + RunController::kForceDecimation - 1) / RunController::kForceDecimation;
  ASSERT_EQ(forces.size(), n);
  for (size_t i = 0; i < n; i += 97) {
    const RunSample& s = r.samples[i * RunController::kForceDecimation];
    EXPECT_EQ(forces[i].t, s.t) << i;
    EXPECT_EQ(forces[i].f_S, s.F_S_S.head<3>()) << i;
  }
}

TEST(RunControllerTest, StopCancelsALongRun) {
  testing::App();
  RunController c;
  ASSERT_TRUE(c.Start(LoadProject(kEstop), RunRequest{}));
  // let it simulate a little (either pass), then stop
  ASSERT_TRUE(WaitFor([&] { return c.sim_time() > 1.5; }, 240s));
  const auto t0 = std::chrono::steady_clock::now();
  c.Stop();
  ASSERT_TRUE(c.Wait(60s)) << "Stop did not end the run";   // generous: one simulated second
  std::cout << "stopped after " << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
            << " s wall time\n";
  ASSERT_TRUE(c.error().empty()) << c.error();
  ASSERT_TRUE(c.has_result());
  EXPECT_FALSE(c.result().success);
  EXPECT_EQ(c.result().outcome, "cancelled");
  EXPECT_LT(c.result().samples.back().t, 20.0);
}

TEST(RunControllerTest, StopWhilePausedDoesNotHang) {
  testing::App();
  RunController c;
  RunRequest r;
  r.pause_at_start = true;
  ASSERT_TRUE(c.Start(LoadProject(kBox), r));
  ASSERT_TRUE(WaitFor([&] { return c.phase() == RunPhase::kPaused; }, 240s));
  c.Stop();
  ASSERT_TRUE(c.Wait(60s));
  EXPECT_EQ(c.result().outcome, "cancelled");
}

TEST(RunControllerTest, PauseThenStepAdvancesByOneState) {
  testing::App();
  const Project project = LoadProject(kBox);
  RunController c;
  RunRequest r;
  r.seed = 2;
  r.pause_at_start = true;
  RunOptions o;
  o.seed = 2;
  const RunResult want = RunProject(project, SimCell::Create(project.station), o);
  const std::vector<StepRecord>& steps = want.steps;
  ASSERT_GE(steps.size(), 4u);
  ASSERT_TRUE(c.Start(project, r));
  ASSERT_TRUE(WaitFor([&] { return c.phase() == RunPhase::kPaused; }, 240s));
  // paused at the first sample: the first step has begun, nothing else
  EXPECT_EQ(c.begun(), 1);
  ASSERT_EQ(c.steps().size(), 1u);
  EXPECT_EQ(c.steps()[0].name, steps[0].name);
  EXPECT_TRUE(c.steps()[0].fired_by.empty());   // it runs
  EXPECT_EQ(c.steps()[0].t_end, std::numeric_limits<double>::infinity());
  const double t_paused = c.sim_time();
  // paused means paused: the time stands
  QTest::qWait(100);
  EXPECT_EQ(c.sim_time(), t_paused);
  EXPECT_EQ(c.phase(), RunPhase::kPaused);
  for (int k = 2; k <= 4; ++k) {
    c.StepOneState();
    ASSERT_TRUE(WaitFor([&] { return c.phase() == RunPhase::kPaused && c.begun() >= k; }, 240s)) << k;
    EXPECT_EQ(c.begun(), k);
    // at the first sample of step k-1: after its start, within one sample of it
    const double t = c.sim_time();
    const double dt = SimCell::Create(project.station)->sample_time();
    EXPECT_GT(t, steps[k - 1].t_start) << k;
    EXPECT_LE(t, steps[k - 1].t_start + dt + 1e-9) << k;
    // the steps shown: the run's first k, the one before ended as in the run, the last running
    const std::vector<StepRecord> shown = c.steps();
    ASSERT_EQ(shown.size(), static_cast<size_t>(k));
    EXPECT_EQ(shown[k - 2].t_end, steps[k - 2].t_end) << k;
    EXPECT_EQ(shown[k - 2].fired_by, steps[k - 2].fired_by) << k;
    EXPECT_EQ(shown[k - 1].name, steps[k - 1].name) << k;
    EXPECT_TRUE(shown[k - 1].fired_by.empty()) << k;
  }
  c.Resume();
  ASSERT_TRUE(c.Wait(240s));
  // pausing changed nothing in the run
  EXPECT_EQ(c.result().cycle_time_s, want.cycle_time_s);
  EXPECT_EQ(c.result().steps.size(), want.steps.size());
  EXPECT_EQ(c.result().outcome, want.outcome);
}

class RunPanelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    testing::App();
    // a copy of the project: the report goes into PROJECT/reports/
    dir = fs::temp_directory_path() / ("fc_run_panel_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::copy(kBox, dir, fs::copy_options::recursive);
    fs::remove_all(dir / "reports");
    w = std::make_unique<MainWindow>(/*use_settings=*/false, /*interactive=*/false);
    w->resize(1600, 1000);
    const EditResult r = w->OpenProject(QString::fromStdString(dir.string()));
    ASSERT_TRUE(r.ok) << r.message;
    w->show();
    QApplication::processEvents();
  }
  void TearDown() override {
    w.reset();
    fs::remove_all(dir);
  }
  fs::path dir;
  std::unique_ptr<MainWindow> w;
};

int Colours(const QImage& img, const QRect& r) {
  std::set<QRgb> c;
  for (int y = r.top(); y <= r.bottom(); y += 2)
    for (int x = r.left(); x <= r.right(); x += 2) c.insert(img.pixel(x, y));
  return static_cast<int>(c.size());
}

TEST_F(RunPanelTest, RunFromTheDockPlotsAnimatesAndReports) {
  RunPanel* p = w->run_panel();
  ASSERT_NE(p, nullptr);
  auto* dock = w->findChild<QDockWidget*>("dock_run");
  ASSERT_NE(dock, nullptr);
  ASSERT_NE(w->findChild<QDockWidget*>("dock_sequence"), nullptr);
  EXPECT_TRUE(w->tabifiedDockWidgets(dock).contains(w->findChild<QDockWidget*>("dock_sequence")));
  EXPECT_EQ(w->action("run_start"), p->run_action());
  EXPECT_EQ(p->run_action()->shortcut(), QKeySequence(Qt::Key_F5));
  EXPECT_FALSE(p->report_action()->isEnabled());
  EXPECT_FALSE(p->OpenReport().ok);   // nothing run yet

  p->SetSeed(1);
  const int renders = w->viewport()->render_count();
  p->run_action()->trigger();   // F5: starts and raises the dock
  EXPECT_TRUE(p->controller()->busy());
  EXPECT_FALSE(p->run_action()->isEnabled());
  EXPECT_TRUE(p->stop_action()->isEnabled());
  ASSERT_TRUE(WaitFor([&] { return !p->controller()->busy() && p->report_action()->isEnabled(); }, 240s));
  QApplication::processEvents();
  const RunResult& r = p->controller()->result();
  ASSERT_TRUE(r.success) << r.outcome;

  // the chart: every series of the force has the run's samples; the band and threshold show
  for (const char* name : {"Fx", "Fy", "Fz", "|F|"}) {
    QLineSeries* s = p->series(name);
    ASSERT_NE(s, nullptr) << name;
    EXPECT_EQ(s->count(), static_cast<int>((r.samples.size() + 1) / 2)) << name;
  }
  EXPECT_NEAR(p->series("|F|")->at(10).y(), r.samples[20].F_S_S.head<3>().norm(), 1e-12);
  EXPECT_EQ(p->series("state")->count(), 2);
  EXPECT_EQ(p->chart()->series().size(), 6);
  // the state list: every step, the last highlighted
  ASSERT_EQ(p->states()->topLevelItemCount(), static_cast<int>(r.steps.size()));
  EXPECT_EQ(p->states()->topLevelItem(0)->text(0).toStdString(), r.steps[0].name);
  EXPECT_TRUE(p->states()->topLevelItem(static_cast<int>(r.steps.size()) - 1)->font(0).bold());
  EXPECT_FALSE(p->states()->topLevelItem(0)->font(0).bold());
  // clicking a row of the finished run shows that step in the machine view: a native step
  // has none, a skill state its machine with the state highlighted
  int first_skill = -1;
  for (size_t i = 0; i < r.steps.size() && first_skill < 0; ++i)
    if (r.steps[i].kind == "skill") first_skill = static_cast<int>(i);
  ASSERT_GE(first_skill, 1);
  p->states()->setCurrentItem(p->states()->topLevelItem(0));
  EXPECT_EQ(p->machine_view()->state_items(), 0);
  p->states()->setCurrentItem(p->states()->topLevelItem(first_skill));
  EXPECT_EQ(p->machine_view()->machine_name(), r.steps[first_skill].skill);
  EXPECT_EQ(p->machine_view()->active_state(), r.steps[first_skill].name);
  EXPECT_GT(p->machine_view()->state_items(), 0);
  // and in the plot: its interval shaded, its threshold dashed, its name in the title
  ASSERT_EQ(p->series("state")->count(), 2);
  EXPECT_EQ(p->series("state")->at(0).x(), r.steps[first_skill].t_start);
  EXPECT_EQ(p->series("state")->at(1).x(), r.steps[first_skill].t_end);
  ASSERT_EQ(p->series("threshold")->count(), 2);
  EXPECT_EQ(p->series("threshold")->at(0).y(), r.steps[first_skill].threshold);
  EXPECT_TRUE(p->chart()->title().contains(QString::fromStdString(r.steps[first_skill].name)));
  // back to the last step, as the run ended
  p->states()->setCurrentItem(p->states()->topLevelItem(static_cast<int>(r.steps.size()) - 1));
  EXPECT_EQ(p->progress()->value(), 1000);
  EXPECT_TRUE(p->outcome_text().contains("succeeded")) << p->outcome_text().toStdString();
  EXPECT_TRUE(p->outcome_text().contains(QString::number(r.cycle_time_s, 'f', 3)));

  // the viewport shows the run's last pose
  EXPECT_TRUE(w->viewport()->showing_run_pose());
  EXPECT_EQ(w->viewport()->run_pose_time(), r.samples.back().t);
  w->viewport()->RenderNow();
  EXPECT_GT(w->viewport()->render_count(), renders);

  // the report under the project
  ASSERT_TRUE(p->OpenReport().ok);
  EXPECT_EQ(fs::path(p->last_report()), dir / "reports" / "seed-1" / "report.html");
  for (const char* f : {"report.html", "report.json", "signals.csv", "forces.png", "states.png"})
    EXPECT_TRUE(fs::exists(dir / "reports" / "seed-1" / f)) << f;

  // a screenshot with the dock raised
  dock->raise();
  QApplication::processEvents();
  const QImage img = w->grab().toImage();
  const fs::path art = FC_GUI_ARTIFACT_DIR;
  fs::create_directories(art);
  const std::string path = (art / "run_panel.png").string();
  ASSERT_TRUE(img.save(QString::fromStdString(path)));
  std::cout << "screenshot: " << path << "\n";
  EXPECT_GT(Colours(img, img.rect()), 200) << path;
  const QRect pr(p->mapTo(w.get(), QPoint(0, 0)), p->size());
  ASSERT_TRUE(p->isVisible());
  EXPECT_GT(pr.height(), 150);
  EXPECT_GT(Colours(img, pr), 60) << path;
  // the chart's curves: the |F| pen's near-black among the chart's pixels
  const QWidget* cv = p->findChild<QWidget*>("run_chart_view");
  ASSERT_NE(cv, nullptr);
  const QRect cr(cv->mapTo(w.get(), QPoint(0, 0)), cv->size());
  int dark = 0;
  for (int y = cr.top(); y <= cr.bottom(); ++y)
    for (int x = cr.left(); x <= cr.right(); ++x) dark += qGray(img.pixel(x, y)) < 60;
  EXPECT_GT(dark, 200) << path;

  // a second run: the progress is against the first one's end
  const double t_end = r.samples.back().t;
  ASSERT_TRUE(p->Run().ok);
  p->TogglePause();
  ASSERT_TRUE(WaitFor([&] { return p->controller()->phase() == RunPhase::kPaused && p->progress()->format().contains("paused"); }, 240s));
  EXPECT_TRUE(p->progress()->format().contains(QString("/ ~%1 s").arg(t_end, 0, 'f', 1)))
      << p->progress()->format().toStdString();
  p->Stop();
  ASSERT_TRUE(WaitFor([&] { return !p->controller()->busy(); }, 120s));
}

TEST_F(RunPanelTest, PausedRunShowsTheActiveState) {
  RunPanel* p = w->run_panel();
  w->findChild<QDockWidget*>("dock_run")->raise();
  ASSERT_TRUE(p->Run().ok);
  p->TogglePause();   // pauses at the shown pass's first sample
  ASSERT_TRUE(WaitFor([&] { return p->controller()->phase() == RunPhase::kPaused; }, 240s));
  // the steps of the same run, from a direct run with the seed
  const Project project = LoadProject(dir.string());
  RunOptions o;
  o.seed = p->seed_value();
  const std::vector<StepRecord> steps = RunProject(project, SimCell::Create(project.station), o).steps;
  int skill = -1;   // the second skill state: one with a threshold, after some contact
  for (size_t i = 0, n = 0; i < steps.size() && skill < 0; ++i)
    if (steps[i].kind == "skill" && ++n == 2) skill = static_cast<int>(i);
  ASSERT_GE(skill, 1);
  while (p->controller()->begun() < skill + 1) {
    const int before = p->controller()->begun();
    p->StepOneState();
    ASSERT_TRUE(WaitFor([&] { return p->controller()->phase() == RunPhase::kPaused && p->controller()->begun() > before; },
                        240s));
  }
  ASSERT_EQ(p->controller()->begun(), skill + 1);
  // the panel shows it once the queued news arrive
  ASSERT_TRUE(WaitFor([&] { return p->states()->topLevelItemCount() == skill + 1 && p->progress()->format().contains("paused"); },
                      10s));
  EXPECT_TRUE(p->states()->topLevelItem(skill)->font(0).bold());
  EXPECT_EQ(p->states()->topLevelItem(skill)->text(0).toStdString(), steps[skill].name);
  EXPECT_EQ(p->states()->topLevelItem(skill)->text(3), "...");   // not ended yet
  ASSERT_NE(p->series("threshold"), nullptr);
  ASSERT_EQ(p->series("threshold")->count(), 2);
  EXPECT_TRUE(p->chart()->title().contains(QString::number(steps[skill].threshold, 'f', 2) + " N"))
      << p->chart()->title().toStdString();
  EXPECT_EQ(p->series("threshold")->at(0).y(), steps[skill].threshold);
  EXPECT_EQ(p->series("state")->at(0).x(), steps[skill].t_start);
  EXPECT_GT(p->series("|F|")->count(), 10);
  EXPECT_TRUE(w->viewport()->showing_run_pose());
  EXPECT_EQ(w->viewport()->run_pose_time(), p->controller()->sim_time());
  EXPECT_TRUE(p->outcome_text().contains(QString::fromStdString(steps[skill].name))) << p->outcome_text().toStdString();
  // the state machine view: the skill's machine, the active state highlighted, the one
  // before it in the same skill tinted as visited
  StateMachineView* mv = p->machine_view();
  ASSERT_NE(mv, nullptr);
  EXPECT_EQ(mv->machine_name(), steps[skill].skill);
  EXPECT_EQ(mv->active_state(), steps[skill].name);
  const StateMachine* sm = nullptr;
  for (const Instruction& in : project.program)
    if (in.kind == Instruction::Kind::kSkill && in.skill->name == steps[skill].skill) sm = in.skill.get();
  ASSERT_NE(sm, nullptr);
  EXPECT_EQ(mv->state_items(), static_cast<int>(sm->states.size()));
  ASSERT_NE(mv->box(steps[skill].name), nullptr);
  EXPECT_EQ(mv->box(steps[skill].name)->brush().color(), QColor(255, 214, 102));
  ASSERT_EQ(steps[skill - 1].skill, steps[skill].skill);   // the same skill's previous state
  EXPECT_EQ(mv->box(steps[skill - 1].name)->brush().color(), QColor("#dcefdc"));
  for (const SkillState& st : sm->states) {
    if (st.name == steps[skill].name || st.name == steps[skill - 1].name) continue;
    EXPECT_EQ(mv->box(st.name)->brush().color(), QColor("#e7f0fb")) << st.name;
  }
  QApplication::processEvents();
  const QImage img = w->grab().toImage();
  const fs::path art = FC_GUI_ARTIFACT_DIR;
  fs::create_directories(art);
  const std::string path = (art / "run_panel_paused.png").string();
  ASSERT_TRUE(img.save(QString::fromStdString(path)));
  std::cout << "screenshot: " << path << "\n";
  EXPECT_GT(Colours(img, img.rect()), 200) << path;
  p->Stop();
  ASSERT_TRUE(WaitFor([&] { return !p->controller()->busy(); }, 120s));
  EXPECT_EQ(p->controller()->result().outcome, "cancelled");
}

TEST_F(RunPanelTest, StopFromTheDock) {
  RunPanel* p = w->run_panel();
  ASSERT_TRUE(p->Run().ok);
  EXPECT_FALSE(p->Run().ok);   // one at a time
  p->Stop();
  ASSERT_TRUE(WaitFor([&] { return !p->controller()->busy() && p->run_action()->isEnabled(); }, 120s));
  QApplication::processEvents();
  EXPECT_EQ(p->controller()->result().outcome, "cancelled");
  EXPECT_TRUE(p->outcome_text().contains("cancelled")) << p->outcome_text().toStdString();
}

TEST_F(RunPanelTest, RunWithoutAProjectIsRefused) {
  w->document()->New();
  QApplication::processEvents();
  EXPECT_FALSE(w->run_panel()->run_action()->isEnabled());
  const EditResult r = w->run_panel()->Run();
  EXPECT_FALSE(r.ok);
  EXPECT_TRUE(w->status_message().contains("open a project")) << w->status_message().toStdString();
}

TEST(RunPanelGraphTest, ASavedStationWithAnAssemblyGraphIsPlannedAndRun) {
  // authored in the studio: a station with an assembly graph and no project.xml (the stock
  // snapfit-graph-yumi): Run plans it with the library, as forcecell run does, and runs it
  testing::App();
  const fs::path dir = fs::temp_directory_path() / ("fc_run_graph_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::copy(std::string(FC_SOURCE_DIR) + "/projects/snapfit-graph-yumi", dir, fs::copy_options::recursive);
  ASSERT_FALSE(fs::exists(dir / "project.xml"));
  MainWindow w(/*use_settings=*/false, /*interactive=*/false);
  w.document()->SetLibraryPath((dir / "library.db").string());
  ASSERT_TRUE(w.OpenProject(QString::fromStdString((dir / "station.xml").string())).ok);
  RunPanel* p = w.run_panel();
  EXPECT_TRUE(p->run_action()->isEnabled());
  QStringList messages;
  QObject::connect(p, &RunPanel::message, [&](const QString& m, bool) { messages << m; });
  ASSERT_TRUE(p->Run().ok) << messages.join("; ").toStdString();
  EXPECT_TRUE(messages.join("\n").contains("planned from the assembly graph")) << messages.join("; ").toStdString();
  EXPECT_TRUE(fs::exists(dir / ".planned" / "project.xml"));
  ASSERT_TRUE(WaitFor([&] { return !p->controller()->busy(); }, 600s));
  const RunResult& r = p->controller()->result();
  EXPECT_TRUE(r.success) << r.outcome;
  int snaps = 0;
  for (const StepRecord& s : r.steps) snaps += s.name == "snap";
  EXPECT_EQ(snaps, 1);   // the planned snapfit ran through its snap
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fc::studio
