// Benchmarks of forcecell-studio (issue 5): BM_OpenEstopProject: what a user waits for when
// opening projects/estop in the studio: the project and station files parsed and compiled,
// the cell's model built and settled (SimCell::Create, SimCellData::Start), the tree and the
// panels filled and the first viewport frame rendered at 1280x720 (target: <= 1 s).
// BM_HandleDragFrameEstop: one frame while the user drags the move handle of the yellow case
// in the estop station at 1280x720: the drag's pose from the mouse (app/gizmo.h), the scene
// copied with the case moved (mj_forward on the copy) and rendered without shadows, the
// handle painted over it (target: <= 30 ms, the viewport's frame budget).
// Runs under QT_QPA_PLATFORM=offscreen (set here when unset).

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QMouseEvent>
#include <cstdlib>
#include <memory>

#include "app/main_window.h"
#include "app/viewport.h"

namespace {

QApplication* App() {
  static int argc = 1;
  static char name[] = "studio_bench";
  static char* argv[] = {name, nullptr};
  static std::unique_ptr<QApplication> app;
  if (!app) {
    setenv("QT_QPA_PLATFORM", "offscreen", 0);
    app = std::make_unique<QApplication>(argc, argv);
  }
  return app.get();
}

void BM_OpenEstopProject(benchmark::State& state) {
  App();
  const QString project = QString::fromStdString(std::string(FC_SOURCE_DIR) + "/projects/estop");
  fc::studio::MainWindow w(/*use_settings=*/false, /*interactive=*/false);
  w.resize(1600, 1000);
  w.show();
  QApplication::processEvents();
  for (auto _ : state) {
    const fc::studio::EditResult r = w.OpenProject(project);
    if (!r.ok) {
      state.SkipWithError(r.message.c_str());
      break;
    }
    QApplication::processEvents();
    w.viewport()->RenderNow();
  }
  state.counters["target_ms"] = 1000;
}
BENCHMARK(BM_OpenEstopProject)->Unit(benchmark::kMillisecond)->Iterations(5);

void BM_HandleDragFrameEstop(benchmark::State& state) {
  App();
  fc::studio::MainWindow w(/*use_settings=*/false, /*interactive=*/false);
  const fc::studio::EditResult r = w.OpenProject(QString::fromStdString(std::string(FC_SOURCE_DIR) + "/projects/estop"));
  if (!r.ok) {
    state.SkipWithError(r.message.c_str());
    return;
  }
  w.show();
  fc::studio::Viewport* v = w.viewport();
  v->resize(1280, 720);
  w.SelectItem({fc::studio::ItemKind::kPart, "yellow_case"});
  QApplication::processEvents();
  v->RenderNow();
  const std::optional<fc::studio::Gizmo> g = v->gizmo();
  if (!g) {
    state.SkipWithError("no handle on the yellow case");
    return;
  }
  const fc::studio::PixelView pv = v->pixel_view();
  const fc::Vector3 o = g->X_WO.translation(), x = fc::Vector3::UnitX();
  const double L = g->Length(pv);
  const fc::studio::Vector2 from = *pv.Project(o + 0.6 * L * x);
  const QPoint press(static_cast<int>(from.x()), static_cast<int>(from.y()));
  QMouseEvent down(QEvent::MouseButtonPress, QPointF(press), v->mapToGlobal(QPointF(press)), Qt::LeftButton,
                   Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(v, &down);
  if (!v->dragging_handle()) {
    state.SkipWithError("the press missed the handle");
    return;
  }
  int k = 0;
  for (auto _ : state) {
    const QPoint p = press + QPoint(++k % 40, 0);   // the cursor moves every frame
    QMouseEvent move(QEvent::MouseMove, QPointF(p), v->mapToGlobal(QPointF(p)), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(v, &move);
    benchmark::DoNotOptimize(v->grab());   // render and paint the handle over it
  }
  state.counters["target_ms"] = 30;
}
BENCHMARK(BM_HandleDragFrameEstop)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
