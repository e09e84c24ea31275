// Benchmarks of the renderer (README: "Rendering"): BM_RenderEstop1280x720: one frame of the
// estop-red-button cell at 1280x720 after the first (which compiles the shaders), with and
// without shadows (issue 5's viewport target: <= 30 ms a frame).

#include <benchmark/benchmark.h>

#include "backend/render/renderer.h"
#include "backend/sim/sim_cell.h"
#include "backend/skills/program.h"

namespace {

void RenderEstop(benchmark::State& state, bool shadows) {
  const fc::Project p = fc::LoadProject(std::string(FC_SOURCE_DIR) + "/projects/estop-red-button");
  const auto cell = fc::SimCell::Create(p.station);
  fc::SimCellData d(cell, 1);
  d.Start();
  fc::render::Renderer r(1280, 720);
  fc::render::SceneOptions o;
  o.shadows = shadows;
  const fc::render::OrbitCamera cam =
      fc::render::ViewOfModel(cell->mj(), d.mj(), fc::render::NamedView::kIso, 1280.0 / 720.0);
  r.Render(cell->mj(), d.mutable_mj(), cam, o);  // the first frame compiles the shaders
  for (auto _ : state) {
    const fc::render::Image img = r.Render(cell->mj(), d.mutable_mj(), cam, o);
    benchmark::DoNotOptimize(img.rgba.data());
  }
  state.counters["target_ms"] = 30;
}
void BM_RenderEstop1280x720(benchmark::State& state) { RenderEstop(state, true); }
BENCHMARK(BM_RenderEstop1280x720)->Unit(benchmark::kMillisecond)->MinTime(2.0);
void BM_RenderEstop1280x720NoShadows(benchmark::State& state) { RenderEstop(state, false); }
BENCHMARK(BM_RenderEstop1280x720NoShadows)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace
