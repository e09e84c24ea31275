// Benchmarks of the skill library (README: "Benchmarks"; backend/library/skill_library.h).
//   BM_LibrarySearchText10k: an FTS5 query matching 80 of 10,000 skills (target < 5 ms).
//   BM_LibraryRunnableOn10k: the skills a YuMi cell can run, out of 10,000.
//   BM_LibraryFindByName10k, BM_LibraryFindByPrefix10k: one name; every name with a prefix.
//   BM_LibraryExportBundle1k, BM_LibraryImportBundle1k, BM_LibraryExportFclib1k,
//     BM_LibraryImportFclib1k: 1,000 skills to a file and back into an empty library
//     (target < 1 s each).
// The libraries are built once per process, outside the timed loops.

#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "backend/library/skill_library.h"
#include "backend/library/skill_record.h"

namespace {

namespace fs = std::filesystem;

// Words of the generated names and descriptions. kMarker is in the description of every
// 125th skill only (80 of 10,000), the query of BM_LibrarySearchText10k.
constexpr const char* kVerbs[] = {"insert", "align",  "press", "screw", "snap",   "slide",
                                  "probe",  "lift",   "place", "twist", "push",   "guide",
                                  "seat",   "latch",  "mate",  "fit",   "locate"};
constexpr const char* kObjects[] = {"peg",     "box",    "cover",  "nut",    "shaft",  "case",
                                    "lid",     "clip",   "pin",    "bolt",   "gear",   "panel",
                                    "housing", "socket", "spring", "washer", "button", "plate",
                                    "bracket", "sleeve", "cap",    "hinge",  "frame"};
constexpr const char* kManners[] = {"gently",    "firmly",    "slowly",     "with compliance",
                                    "along z",   "against the wall",        "into the pocket",
                                    "until contact",         "under a light force",
                                    "with a spiral search",  "keeping the orientation"};
constexpr const char* kParameters[] = {"search_speed",   "contact_threshold", "press_force",
                                       "insert_depth",   "retract_distance",  "spiral_pitch",
                                       "wiggle_amplitude", "torque_limit",    "approach_height",
                                       "hold_time"};
constexpr const char* kMarker = "chamfered";
constexpr int kMarkerEvery = 125;

template <typename T, size_t N>
constexpr size_t Count(const T (&)[N]) {
  return N;
}

// A valid one-state forcecell skill searching down at `speed_mm_s` (as library_test_util.h).
std::string GuardedSpec(const std::string& name, double speed_mm_s) {
  return R"(<?xml version="1.0"?>
<skill version="1" name=")" + name + R"(" force_limit="30">
  <frame id="f1" xyz="0.4 0 0.05" rpy_deg="0 0 0"/>
  <tool id="tcp" xyz="0 0 0.1" rpy_deg="0 0 0"/>
  <state id="search" frame="f1" tool="tcp" timeout="5">
    <velocity dir="z" value=")" + fc::FormatDouble(speed_mm_s) + R"(" unit="mm/s"/>
    <transition to="done"><force dir="z" ge="3" unit="N"/></transition>
  </state>
</skill>
)";
}

// The i-th generated skill: distinct name, varied description, requirements and parameters.
fc::SkillRecord MakeRecord(int i) {
  const std::string verb = kVerbs[i % Count(kVerbs)];
  const std::string object = kObjects[(i / 3) % Count(kObjects)];
  fc::SkillRecord r;
  r.name = verb + "_" + object + "_" + std::to_string(i);
  r.version = 1;
  r.description = verb + " the " + object + " " + kManners[(i / 7) % Count(kManners)];
  if (i % kMarkerEvery == 0) r.description += ", a " + std::string(kMarker) + " one";
  r.format = fc::kFormatForcecellSkill;
  const double speed_mm_s = -1.0 - i % 49;
  r.specification = GuardedSpec(r.name, speed_mm_s);

  fc::DeviceRequirements& q = r.requirements;
  switch (i % 4) {
    case 0: break;  // any robot
    case 1: q.robot_kinds = {"yumi"}; break;
    case 2: q.robot_kinds = {"irb140"}; break;
    default: q.robot_kinds = {"yumi", "irb140"}; break;
  }
  q.arms = i % 5 == 0 ? 2 : 1;
  q.grippers = i % 3 == 0 ? std::vector<std::string>{"none"} : std::vector<std::string>{"parallel"};
  constexpr const char* kSensing[] = {"any", "ft_table", "ft_wrist", "estimated"};
  q.force_sensing = {kSensing[(i / 2) % Count(kSensing)]};
  q.fixture = i % 6 == 0;

  const int n_params = 1 + i % 3;
  for (int k = 0; k < n_params; ++k) {
    fc::SkillParameter p;
    p.name = kParameters[(i + 3 * k) % Count(kParameters)];
    p.unit = "mm/s";
    p.default_value = fc::FormatDouble(speed_mm_s);
    p.min = -50;
    p.max = 0;
    p.expert = k > 0;
    p.description = "generated parameter " + std::to_string(k);
    r.parameters.push_back(p);
  }
  r.provenance.author = "bench";
  r.provenance.created = "2020-01-01T00:00:00Z";
  return r;
}

std::vector<fc::SkillRecord> MakeRecords(int n) {
  std::vector<fc::SkillRecord> v;
  v.reserve(n);
  for (int i = 0; i < n; ++i) v.push_back(MakeRecord(i));
  return v;
}

// A folder under the temporary directory, removed at exit.
class TempDir {
 public:
  explicit TempDir(const std::string& tag)
      : path_(fs::temp_directory_path() /
              ("fc-bench-" + tag + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

// A library of n generated skills, imported in one transaction; built on first use.
struct BuiltLibrary {
  explicit BuiltLibrary(int n) : dir("library-" + std::to_string(n)), lib(dir / "library.db") {
    lib.Import(MakeRecords(n));
  }
  TempDir dir;
  fc::SkillLibrary lib;
};

fc::SkillLibrary& Library10k() {
  static BuiltLibrary built(10000);
  return built.lib;
}
fc::SkillLibrary& Library1k() {
  static BuiltLibrary built(1000);
  return built.lib;
}

// Target < 5 ms: the GUI searches as the user types.
void BM_LibrarySearchText10k(benchmark::State& state) {
  fc::SkillLibrary& lib = Library10k();
  size_t matches = 0;
  for (auto _ : state) {
    const std::vector<fc::SkillRecord> found = lib.SearchText(kMarker);
    matches = found.size();
    benchmark::DoNotOptimize(found.data());
  }
  state.counters["matches"] = static_cast<double>(matches);
  state.counters["target_ms"] = 5.0;
}
BENCHMARK(BM_LibrarySearchText10k)->Unit(benchmark::kMillisecond);

void BM_LibraryRunnableOn10k(benchmark::State& state) {
  fc::SkillLibrary& lib = Library10k();
  fc::StationCapabilities yumi;
  yumi.robot_kinds = {"yumi"};
  yumi.arms = 2;
  yumi.grippers = {"parallel"};
  yumi.force_sensing = {"ft_table"};
  yumi.fixture = true;
  size_t matches = 0;
  for (auto _ : state) {
    const std::vector<fc::SkillRecord> found = lib.RunnableOn(yumi);
    matches = found.size();
    benchmark::DoNotOptimize(found.data());
  }
  state.counters["matches"] = static_cast<double>(matches);
}
BENCHMARK(BM_LibraryRunnableOn10k)->Unit(benchmark::kMillisecond);

void BM_LibraryFindByName10k(benchmark::State& state) {
  fc::SkillLibrary& lib = Library10k();
  const std::string name = MakeRecord(4321).name;
  size_t matches = 0;
  for (auto _ : state) {
    const std::vector<fc::SkillRecord> found = lib.FindByName(name, false);
    matches = found.size();
    benchmark::DoNotOptimize(found.data());
  }
  state.counters["matches"] = static_cast<double>(matches);
}
BENCHMARK(BM_LibraryFindByName10k)->Unit(benchmark::kMicrosecond);

// A prefix of a few dozen names (verb_object_i); a full scan: substr, not an index.
void BM_LibraryFindByPrefix10k(benchmark::State& state) {
  fc::SkillLibrary& lib = Library10k();
  size_t matches = 0;
  for (auto _ : state) {
    const std::vector<fc::SkillRecord> found = lib.FindByName("insert_peg_", true);
    matches = found.size();
    benchmark::DoNotOptimize(found.data());
  }
  state.counters["matches"] = static_cast<double>(matches);
}
BENCHMARK(BM_LibraryFindByPrefix10k)->Unit(benchmark::kMicrosecond);

// Export of 1,000 skills to `file` (.xml bundle or .fclib by extension); target < 1 s.
void ExportBench(benchmark::State& state, const std::string& file) {
  fc::SkillLibrary& lib = Library1k();
  TempDir dir("export");
  const std::string path = dir / file;
  for (auto _ : state) lib.ExportFile(path);
  state.counters["bytes"] = static_cast<double>(fs::file_size(path));
  state.counters["target_ms"] = 1000.0;
}
void BM_LibraryExportBundle1k(benchmark::State& state) { ExportBench(state, "bundle.xml"); }
BENCHMARK(BM_LibraryExportBundle1k)->Unit(benchmark::kMillisecond);
void BM_LibraryExportFclib1k(benchmark::State& state) { ExportBench(state, "bundle.fclib"); }
BENCHMARK(BM_LibraryExportFclib1k)->Unit(benchmark::kMillisecond);

// Import of an exported file of 1,000 skills into a new empty library (opened outside the
// timing); target < 1 s.
void ImportBench(benchmark::State& state, const std::string& file) {
  TempDir dir("import");
  const std::string source = dir / file;
  Library1k().ExportFile(source);
  size_t imported = 0;
  int round = 0;
  for (auto _ : state) {
    state.PauseTiming();
    const std::string target = dir / ("target-" + std::to_string(round++) + ".db");
    auto lib = std::make_unique<fc::SkillLibrary>(target);
    state.ResumeTiming();
    imported = lib->ImportFile(source).skills.size();
    state.PauseTiming();
    lib.reset();
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(target + suffix);
    state.ResumeTiming();
  }
  state.counters["skills"] = static_cast<double>(imported);
  state.counters["target_ms"] = 1000.0;
}
void BM_LibraryImportBundle1k(benchmark::State& state) { ImportBench(state, "bundle.xml"); }
BENCHMARK(BM_LibraryImportBundle1k)->Unit(benchmark::kMillisecond);
void BM_LibraryImportFclib1k(benchmark::State& state) { ImportBench(state, "bundle.fclib"); }
BENCHMARK(BM_LibraryImportFclib1k)->Unit(benchmark::kMillisecond);

}  // namespace
