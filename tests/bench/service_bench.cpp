// Benchmarks of the HTTP service (README: "Benchmarks"; backend/service/server.h).
//   BM_ServiceStatusRequest: one GET /runs/{id} round trip on loopback (a new connection per
//     request, as http_client.h makes them) for a finished box-in-fixture run (target < 2 ms).
// The server runs in-process on an ephemeral port; the project is registered and the run
// finishes before the timed loop.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <thread>

#include "backend/service/http_client.h"
#include "backend/service/server.h"

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// A server with one finished run of projects/box-in-fixture; built on first use.
struct FinishedRun {
  FinishedRun()
      : dir(fs::temp_directory_path() / ("fc-bench-service-" + std::to_string(::getpid()))),
        server(Options(dir)) {
    url.port = server.Start();
    const fc::HttpResponse p =
        fc::HttpRequest(url, "POST", "/projects",
                        json{{"path", std::string(FC_SOURCE_DIR) + "/projects/box-in-fixture"}}.dump());
    if (p.status != 200 && p.status != 201) throw std::runtime_error("POST /projects: " + p.body);
    const fc::HttpResponse r = fc::HttpRequest(
        url, "POST", "/runs", json{{"project", json::parse(p.body).at("id")}, {"seed", 1}}.dump());
    if (r.status != 202) throw std::runtime_error("POST /runs: " + r.body);
    run_id = json::parse(r.body).at("id").get<std::string>();
    // Bounded only so a broken service cannot hang the benchmark.
    for (int i = 0; i < 6000; ++i) {
      status = json::parse(fc::HttpRequest(url, "GET", "/runs/" + run_id).body).value("status", "");
      if (status == "succeeded" || status == "failed" || status == "cancelled") return;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    throw std::runtime_error("run " + run_id + " did not finish");
  }
  ~FinishedRun() {
    server.Stop();
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  static fc::ServerOptions Options(const fs::path& dir) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    fc::ServerOptions o;
    o.listen = "127.0.0.1:0";
    o.library_path = (dir / "library.db").string();
    o.data_dir = (dir / "data").string();
    o.workers = 1;
    return o;
  }

  fs::path dir;
  fc::Server server;
  fc::HttpUrl url;
  std::string run_id;
  std::string status;
};

// Target < 2 ms: `forcecell run --service` and the GUI poll it while a run goes on.
void BM_ServiceStatusRequest(benchmark::State& state) {
  static FinishedRun run;
  if (run.status != "succeeded") {
    state.SkipWithError(("the run ended " + run.status).c_str());
    return;
  }
  const std::string path = "/runs/" + run.run_id;
  size_t bytes = 0;
  for (auto _ : state) {
    const fc::HttpResponse r = fc::HttpRequest(run.url, "GET", path);
    if (r.status != 200) {
      state.SkipWithError(("GET " + path + ": " + std::to_string(r.status)).c_str());
      break;
    }
    bytes = r.body.size();
    benchmark::DoNotOptimize(r.body.data());
  }
  state.counters["body_bytes"] = static_cast<double>(bytes);
  state.counters["target_ms"] = 2.0;
}
BENCHMARK(BM_ServiceStatusRequest)->Unit(benchmark::kMicrosecond);

}  // namespace
