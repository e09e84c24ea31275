// Benchmarks of forcecell-studio (issue 5): BM_OpenEstopProject: what a user waits for when
// opening projects/estop in the studio: the project and station files parsed and compiled,
// the cell's model built and settled (SimCell::Create, SimCellData::Start), the tree and the
// panels filled and the first viewport frame rendered at 1280x720 (target: <= 1 s).
// Runs under QT_QPA_PLATFORM=offscreen (set here when unset).

#include <benchmark/benchmark.h>

#include <QApplication>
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

}  // namespace
