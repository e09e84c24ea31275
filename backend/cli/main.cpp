// forcecell: the command-line front end of the backend.
//
// Exit codes: 0 success; 1 the run ran but the task failed; 2 bad input or usage (the
// message names file:line:field).

#include <CLI/CLI.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <mutex>
#include <sstream>
#include <thread>

#include "backend/codegen/generate.h"
#include "backend/library/assembly_planner.h"
#include "backend/library/default_library.h"
#include "backend/library/station_capabilities.h"
#include "backend/render/cell_scene.h"
#include "backend/service/project_source.h"
#include "backend/service/http_client.h"
#include "backend/service/jobs.h"
#include "backend/service/run_job.h"
#include "backend/service/server.h"
#include "backend/skills/executor.h"
#include "backend/skills/program.h"
#include "backend/skills/skill_spec.h"
#include "backend/skills/state_machine.h"
#include "station/xml_util.h"
#include "forcecell/version.h"
#include "station/errors.h"

namespace {

constexpr int kExitOk = 0;
constexpr int kExitTaskFailed = 1;
constexpr int kExitBadInput = 2;

namespace fs = std::filesystem;

// A one-line progress bar on stderr: "[#####.....] 12/20 trials".
class ProgressBar {
 public:
  explicit ProgressBar(int total) : total_(total) {}
  void Update(int done, const std::string& what) {
    std::lock_guard<std::mutex> lock(mutex_);
    const int width = 30;
    const int filled = total_ ? width * done / total_ : width;
    std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] "
              << done << "/" << total_ << " " << what << std::flush;
    if (done == total_) std::cerr << "\n";
  }

 private:
  int total_;
  std::mutex mutex_;
};

// The planned sequence of operations (thesis Fig. 6.5), one numbered line each.
void PrintSequence(const fc::AssemblyPlan& plan) {
  for (size_t i = 0; i < plan.steps.size(); ++i) std::cout << "  " << i + 1 << ". " << plan.steps[i] << "\n";
  for (const std::string& n : plan.notes) std::cout << "  " << n << "\n";
}

// A folder with a station.xml whose <assembly> plans the program and no project.xml is
// planned first (into OUT/planned, skills from the library).
std::string PlannedIfNeeded(const std::string& path, const std::string& out, fc::SkillLibrary& lib) {
  const fc::ProjectSource src = fc::PlanIfGraphOnly(path, lib, (fs::path(out) / "planned").string());
  if (src.planned) {
    std::cout << "planned from the assembly graph: " << src.path << "\n";
    for (size_t i = 0; i < src.sequence.size(); ++i) std::cout << "  " << i + 1 << ". " << src.sequence[i] << "\n";
    for (const std::string& n : src.notes) std::cout << "  " << n << "\n";
  }
  return src.path;
}

int RunCommand(const std::string& project_path, const std::string& out, uint64_t seed, int trials,
               int jobs, const std::string& learn_path, const std::string& library_path) {
  fc::SkillLibrary lib = fc::OpenLibrary(library_path);
  const fc::Project project = fc::LoadProject(PlannedIfNeeded(project_path, out, lib));
  fc::RunJobOptions o;
  o.seed = seed;
  o.trials = trials;
  o.jobs = jobs;
  o.learn_path = learn_path;
  o.log = &std::cout;
  ProgressBar bar(trials);
  if (trials > 0) o.trial_done = [&bar](int done, int) { bar.Update(done, "trials"); };
  // the library skills' provenance (runs, success rate, mean time) from these runs
  o.runs_done = [&](const std::vector<fc::RunResult>& runs) {
    try {
      for (const std::string& line : fc::RecordProvenance(lib, project, runs))
        std::cout << "library " << lib.path() << ": " << line << "\n";
    } catch (const std::exception& e) {  // the run stands; only its record is lost
      std::cerr << "warning: provenance not recorded: " << e.what() << "\n";
    }
  };
  return fc::RunJob(project, out, o).success ? kExitOk : kExitTaskFailed;
}

// `forcecell run --service URL`: the same run on a service (server.h): register the project,
// start the run, follow its progress, download its report files into `out`.
class ServiceClient {
 public:
  ServiceClient(const std::string& url, const std::string& token)
      : url_(fc::ParseHttpUrl(url, "--service")) {
    if (!token.empty()) headers_.emplace_back("Authorization", "Bearer " + token);
  }
  // The answer's body; a non-2xx answer throws its error message.
  fc::HttpResponse Call(const std::string& method, const std::string& path,
                        const nlohmann::json& body = nullptr) {
    fc::HttpResponse r =
        fc::HttpRequest(url_, method, path, body.is_null() ? "" : body.dump(), headers_);
    if (r.status < 200 || r.status > 299) {
      std::string message = r.body;
      try {
        message = nlohmann::json::parse(r.body).at("error").get<std::string>();
      } catch (const std::exception&) {
      }
      throw std::runtime_error(message + " (HTTP " + std::to_string(r.status) + " from " + method + " " + path + ")");
    }
    return r;
  }
  nlohmann::json Json(const std::string& method, const std::string& path,
                      const nlohmann::json& body = nullptr) {
    const fc::HttpResponse r = Call(method, path, body);
    try {
      return nlohmann::json::parse(r.body);
    } catch (const nlohmann::json::exception&) {
      throw std::runtime_error("the service answered " + method + " " + path + " with no JSON");
    }
  }

 private:
  fc::HttpUrl url_;
  fc::HttpHeaders headers_;
};

int RunOnServiceCommand(const std::string& service, const std::string& token,
                        const std::string& project_path, const std::string& out, uint64_t seed,
                        int trials) {
  ServiceClient client(service, token);
  const nlohmann::json project =
      client.Json("POST", "/projects", {{"path", fs::absolute(project_path).string()}});
  const nlohmann::json queued = client.Json(
      "POST", "/runs", {{"project", project.at("id")}, {"seed", seed}, {"trials", trials}});
  const std::string id = queued.at("id");
  std::cout << "service: run " << id << " of " << project.at("id").get<std::string>() << " on "
            << service << "\n" << std::flush;
  nlohmann::json run = queued;
  const int width = 30;
  for (;;) {
    const std::string status = run.at("status");
    const double p = run.value("progress", 0.0);
    const int filled = std::clamp(static_cast<int>(width * p), 0, width);
    std::cerr << "\r[" << std::string(filled, '#') << std::string(width - filled, '.') << "] "
              << std::setw(3) << static_cast<int>(p * 100.0 + 0.5) << " % " << std::left
              << std::setw(10) << status << std::right << std::flush;
    if (status != "queued" && status != "running") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
    run = client.Json("GET", "/runs/" + id);
  }
  std::cerr << "\n";
  const std::string status = run.at("status");
  const std::vector<std::string> files = run.value("files", std::vector<std::string>{});
  if (status == "cancelled" || files.empty())
    throw std::runtime_error("run " + id + " " + status + ": " + run.value("outcome", std::string()));
  fs::create_directories(out);
  for (const std::string& name : files) {
    const fc::HttpResponse f = client.Call("GET", "/runs/" + id + "/files/" + name);
    fc::WriteFileAtomically((fs::path(out) / name).string(), f.body);
  }
  const std::string name = project.value("name", std::string());
  if (trials > 0)
    std::cout << name << ": " << run.value("outcome", std::string()) << ", cycle time mean "
              << run.value("cycle_time_s", 0.0) << " s\n";
  else
    std::cout << name << " seed " << seed << ": " << run.value("outcome", std::string())
              << ", cycle time " << run.value("cycle_time_s", 0.0) << " s\n";
  std::cout << "report: " << (fs::path(out) / "report.html").string() << "\n";
  return status == "succeeded" ? kExitOk : kExitTaskFailed;
}

// `forcecell generate PROJECT --out DIR`: program.xml, SCXML, SkillSpecification and RAPID
// (backend/codegen, thesis 6.3-6.4).
int GenerateCommand(const std::string& project_path, const std::string& out, const std::string& library_path) {
  std::string path = project_path;
  if (fc::IsGraphOnlyFolder(project_path)) {
    fc::SkillLibrary lib = fc::OpenLibrary(library_path);
    path = PlannedIfNeeded(project_path, out, lib);
  }
  const fc::Project project = fc::LoadProject(path);
  const std::vector<fc::codegen::GeneratedFile> files = fc::codegen::GenerateCode(project);
  fc::codegen::WriteGeneratedFiles(files, out);
  for (const fc::codegen::GeneratedFile& f : files) std::cout << (fs::path(out) / f.path).string() << "\n";
  std::cout << project.name << ": " << files.size() << " files in " << out << " (see README.txt)\n";
  return kExitOk;
}

// `forcecell plan STATION --out DIR`: the station's assembly graph planned into a project
// folder (thesis 6.2): position-based picks, the library's sensor skills for the matings.
int PlanCommand(const std::string& station_path, const std::string& out, const std::string& name,
                const std::string& library_path) {
  const fc::StationModel station = fc::CompileStation(fc::LoadStationSpec(station_path));
  fc::SkillLibrary lib = fc::OpenLibrary(library_path);
  const std::string project_name =
      name.empty() ? fs::path(out).filename().string() : name;
  const fc::AssemblyPlan plan = fc::PlanAssembly(station, lib, project_name);
  const std::string dir = fc::WriteAssemblyPlan(plan, out);
  std::cout << project_name << ": " << plan.order.size()
            << (plan.order.size() == 1 ? " operation" : " operations") << " from the assembly graph of "
            << station_path << "\n";
  PrintSequence(plan);
  std::cout << "project: " << dir << " (forcecell run " << dir << " --out ...)\n";
  return kExitOk;
}

// `forcecell render PROJECT --out FILE.png`: the project's cell at its initial configuration,
// after the parts have settled (SimCellData::Start), rendered by OSMesa (backend/render).
int RenderCommand(const std::string& project_path, const std::string& out, const std::string& view,
                  int width, int height, const std::vector<std::string>& frames,
                  const std::string& highlight, const std::string& focus,
                  const std::vector<double>& at, uint64_t seed) {
  const fc::Project project = fc::LoadProject(project_path);
  fc::render::SnapshotOptions o;
  if (!fc::render::ParseNamedView(view, &o.view))
    throw fc::InputError("command line", 0, "--view", "expected iso, front, top or side");
  o.width = width;
  o.height = height;
  o.frames = frames;
  o.highlight = highlight;
  o.focus = focus;
  const auto cell = fc::SimCell::Create(project.station);
  fc::render::Renderer renderer(width, height);
  if (at.empty()) {
    fc::SimCellData data(cell, 1);
    data.Start();
    fc::render::WritePng(fc::render::RenderSnapshot(&renderer, &data, o), out);
    std::cout << project.name << ": " << view << " view, " << width << "x" << height << " -> " << out << "\n";
    return kExitOk;
  }
  // Snapshots of a run: the program runs with the seed and the cell is drawn as it is at
  // each time (one file, or OUT's stem + "_t<seconds>.png" for several).
  std::vector<double> times = at;
  std::sort(times.begin(), times.end());
  for (double t : times)
    if (!(t >= 0.0)) throw fc::InputError("command line", 0, "--at", "times must be >= 0 s");
  const fs::path out_path(out);
  auto file_for = [&](double t) {
    if (times.size() == 1) return out;
    std::ostringstream name;
    name << out_path.stem().string() << "_t" << std::fixed << std::setprecision(2) << t << ".png";
    return (out_path.parent_path() / name.str()).string();
  };
  size_t next = 0;
  fc::RunOptions ro;
  ro.seed = seed;
  ro.observer = [&](fc::SimCellData* data, const fc::RunResult&) {
    while (next < times.size() && data->time() >= times[next] - 1e-9) {
      fc::render::WritePng(fc::render::RenderSnapshot(&renderer, data, o), file_for(times[next]));
      std::cout << project.name << " at " << times[next] << " s -> " << file_for(times[next]) << "\n";
      ++next;
    }
  };
  const fc::RunResult r = fc::RunProject(project, cell, ro);
  if (next < times.size())
    std::cout << project.name << ": the run ended at " << r.cycle_time_s << " s (" << r.outcome
              << "); no snapshot after that\n";
  return kExitOk;
}

int ValidateCommand(const std::string& file) {
  if (fs::exists(file) && fc::xmlio::ReadFile(file).find("<skill ") != std::string::npos) {
    // forcecell's state-machine format: the first problem is an InputError (main reports it).
    const fc::StateMachine sm = fc::LoadStateMachineSkill(file);
    size_t transitions = 0;
    for (const fc::SkillState& st : sm.states) transitions += st.transitions.size();
    std::cout << file << ": ok (" << sm.states.size() << " states, " << transitions
              << " transitions)\n";
    return kExitOk;
  }
  const fc::SkillParseResult r = fc::ParseSkillSpecFile(file);
  if (r.diagnostics.empty()) {
    std::cout << file << ": ok (" << r.spec->actions.size() << " actions, "
              << r.spec->frames.size() << " frames, " << r.spec->controllers.size()
              << " controllers)\n";
    return kExitOk;
  }
  for (const fc::SkillDiagnostic& d : r.diagnostics) std::cerr << d.ToString() << "\n";
  std::cerr << r.diagnostics.size() << " problem(s) in " << file << "\n";
  return kExitBadInput;
}


// `forcecell library ...`: the skill library (backend/library).
struct LibraryArgs {
  std::string path;                 // --library; "" : the default library
  std::string text, station, file, name, description, on_conflict = "fail";
  std::string prefix, parameter;    // library search --prefix, --parameter
  std::vector<std::string> names, requires_;
  int version = 0;
  bool all_versions = false;
};

std::string Percent(const fc::SkillRecord& r) {
  if (r.provenance.runs == 0) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(0) << r.success_rate() * 100.0 << " %";
  return s.str();
}

void PrintTable(const std::vector<fc::SkillRecord>& records) {
  std::cout << std::left << std::setw(20) << "NAME" << std::setw(9) << "VERSION" << std::setw(6)
            << "ARMS" << std::setw(22) << "SENSING" << std::setw(6) << "RUNS" << "SUCCESS\n";
  for (const fc::SkillRecord& r : records)
    std::cout << std::left << std::setw(20) << r.name << std::setw(9) << r.version << std::setw(6)
              << r.requirements.arms << std::setw(22) << fc::JoinWords(r.requirements.force_sensing)
              << std::setw(6) << r.provenance.runs << Percent(r) << "\n";
}

void PrintRecord(const fc::SkillRecord& r, const std::vector<int>& versions) {
  const fc::DeviceRequirements& q = r.requirements;
  std::cout << r.name << " version " << r.version << " (versions:";
  for (int v : versions) std::cout << " " << v;
  std::cout << ")\n  " << r.description << "\n"
            << "  requires: robots " << (q.robot_kinds.empty() ? "any" : fc::JoinWords(q.robot_kinds))
            << ", " << q.arms << (q.arms == 1 ? " arm" : " arms") << ", gripper "
            << (q.grippers.empty() ? "none" : fc::JoinWords(q.grippers)) << ", force sensing "
            << fc::JoinWords(q.force_sensing) << (q.fixture ? ", fixture" : "") << "\n"
            << "  matings: " << (r.matings.empty() ? "none (not an assembly skill)" : fc::JoinWords(r.matings)) << "\n"
            << "  format: " << r.format << ", hash " << r.content_hash << "\n"
            << "  provenance: " << (r.provenance.author.empty() ? "-" : r.provenance.author)
            << ", created " << r.provenance.created << ", " << r.provenance.runs << " runs, "
            << r.provenance.successes << " succeeded";
  if (r.provenance.successes) std::cout << ", mean cycle time " << r.provenance.mean_cycle_time_s << " s";
  if (!r.provenance.last_run.empty()) std::cout << ", last run " << r.provenance.last_run;
  std::cout << "\n";
  if (!r.parameters.empty()) std::cout << "  parameters:\n";
  for (const fc::SkillParameter& p : r.parameters) {
    std::cout << "    " << std::left << std::setw(20) << p.name << std::setw(8) << fc::ToString(p.type)
              << p.default_value << (p.unit.empty() ? "" : " " + p.unit);
    if (p.min || p.max)
      std::cout << " [" << (p.min ? fc::FormatDouble(*p.min) : "") << ", "
                << (p.max ? fc::FormatDouble(*p.max) : "") << "]";
    std::cout << (p.expert ? " (expert)" : "") << (p.description.empty() ? "" : "  " + p.description)
              << "\n      at " << (p.at.empty() ? "- (set by the project's frame binding)" : p.at) << "\n";
  }
}

// --requires KEY=VALUE: robots=yumi,irb140 arms=2 grippers=parallel sensing=ft_table fixture=yes
fc::DeviceRequirements ParseRequires(const std::vector<std::string>& items) {
  fc::DeviceRequirements q;
  q.force_sensing = {"any"};
  for (const std::string& item : items) {
    const size_t eq = item.find('=');
    const std::string key = item.substr(0, eq);
    std::string value = eq == std::string::npos ? "" : item.substr(eq + 1);
    std::replace(value.begin(), value.end(), ',', ' ');
    if (key == "robots") q.robot_kinds = fc::SplitWords(value);
    else if (key == "arms" && (value == "1" || value == "2")) q.arms = std::stoi(value);
    else if (key == "grippers" || key == "gripper") q.grippers = fc::SplitWords(value);
    else if (key == "sensing" || key == "force_sensing") q.force_sensing = fc::SplitWords(value);
    else if (key == "fixture" && (value == "yes" || value == "no" || value == "true" || value == "false"))
      q.fixture = value == "yes" || value == "true";
    else
      throw fc::InputError("command line", 0, "--requires", "\"" + item + "\": expected robots=A,B arms=1|2 "
                           "grippers=parallel|vacuum|none sensing=ft_table|ft_wrist|estimated|any "
                           "fixture=yes|no");
  }
  return q;
}

int LibraryCommand(CLI::App* sub, const LibraryArgs& a) {
  const std::string name = sub->get_name();
  fc::SkillLibrary lib = fc::OpenLibrary(a.path);
  if (name == "list") {
    PrintTable(lib.List(a.all_versions));
    return kExitOk;
  }
  if (name == "search") {
    // one search key (TEXT, --name, --prefix, --parameter); --runnable-on filters any of them
    const std::pair<const char*, std::string> keys[] = {
        {"TEXT", a.text}, {"--name", a.name}, {"--prefix", a.prefix}, {"--parameter", a.parameter}};
    std::string key;
    for (const auto& [k, v] : keys) {
      if (v.empty()) continue;
      if (!key.empty())
        throw fc::InputError("command line", 0, k, "give one of TEXT, --name, --prefix, --parameter (got " +
                                                       key + " and " + k + ")");
      key = k;
    }
    std::optional<fc::StationCapabilities> caps;
    if (!a.station.empty()) {
      caps = fc::LoadStationCapabilities(a.station);
      std::cout << "station " << a.station << ": " << fc::Describe(*caps) << "\n";
    }
    std::vector<fc::SkillRecord> hits;
    if (key == "TEXT") hits = lib.SearchText(a.text);
    else if (key == "--name" || key == "--prefix") hits = lib.FindByName(key == "--name" ? a.name : a.prefix, key == "--prefix");
    else if (key == "--parameter") hits = lib.WithParameter(a.parameter);
    else hits = caps ? lib.RunnableOn(*caps) : lib.List();
    if (caps && !key.empty())
      std::erase_if(hits, [&](const fc::SkillRecord& r) { return !fc::CanRun(*caps, r.requirements); });
    if (hits.empty()) {
      std::cout << "no skills match\n";
      return kExitOk;
    }
    PrintTable(hits);
    return kExitOk;
  }
  if (name == "show") {
    PrintRecord(lib.Show(a.name, a.version), lib.Versions(a.name));
    return kExitOk;
  }
  if (name == "import") {
    fc::ImportOptions o;
    if (!fc::ParseConflictPolicy(a.on_conflict, &o.on_conflict))
      throw fc::InputError("command line", 0, "--on-conflict", "expected fail, rename or overwrite");
    const fc::ImportReport rep = lib.ImportFile(a.file, o);
    for (const fc::ImportedSkill& s : rep.skills)
      std::cout << "  " << s.name << " " << s.version_in << ": " << fc::ToString(s.action)
                << (s.action == fc::ImportedSkill::Action::kRenamed ? " to version " + std::to_string(s.version) : "")
                << "\n";
    std::cout << "imported " << a.file << " into " << lib.path() << ": "
              << rep.Count(fc::ImportedSkill::Action::kAdded) << " added, "
              << rep.Count(fc::ImportedSkill::Action::kIdentical) << " identical, "
              << rep.Count(fc::ImportedSkill::Action::kRenamed) << " renamed, "
              << rep.Count(fc::ImportedSkill::Action::kOverwritten) << " overwritten\n";
    return kExitOk;
  }
  if (name == "export") {
    std::vector<fc::SkillSelector> sel;
    for (const std::string& n : a.names) sel.push_back(fc::ParseSkillSelector(n));
    const size_t n = lib.Select(sel).size();
    lib.ExportFile(a.file, sel);
    std::cout << "exported " << n << " skill record(s) to " << a.file << "\n";
    return kExitOk;
  }
  if (name == "add") {
    fc::SkillRecord r;
    r.name = a.name;
    r.description = a.description;
    r.requirements = ParseRequires(a.requires_);
    r.specification = fc::xmlio::ReadFile(a.file);
    r.format = fc::DetectSpecificationFormat(r.specification);
    if (r.format.empty())
      throw fc::InputError(a.file, 0, "", "neither a <SkillSpecification> nor a <skill> file");
    fc::ValidateSpecification(r.format, r.specification, a.file);  // errors name the skill file
    const char* user = std::getenv("USER");
    r.provenance.author = user ? user : "";
    const std::vector<int> before = lib.Versions(a.name);
    const int v = lib.Add(r);
    std::cout << a.name << " version " << v
              << (!before.empty() && v == before.back() ? " (unchanged: same content)" : " added")
              << " to " << lib.path() << "\n";
    return kExitOk;
  }
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"forcecell: force-controlled robotic assembly on simulated ABB robots"};
  app.set_version_flag("--version", std::string("forcecell ") + fc::kVersion);
  app.require_subcommand(1);

  std::string project, out;
  uint64_t seed = 1;
  int trials = 0;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  CLI::App* run = app.add_subcommand("run", "Run a project headless on the simulated cell and write a report");
  run->add_option("PROJECT", project, "Project folder (or its project.xml)")->required();
  run->add_option("--out", out, "Report folder")->required();
  run->add_option("--seed", seed, "Seed of the run (the first trial's with --trials)")->default_val(1);
  run->add_option("--trials", trials, "Run N seeded trials and report the success rate")
      ->check(CLI::PositiveNumber);
  run->add_option("--jobs", jobs, "Trials run in parallel")->check(CLI::PositiveNumber);
  std::string learn_path, run_library;
  run->add_option("--library", run_library,
                  "Skill library: plans a graph-only folder, records the skills' runs "
                  "(default: $XDG_DATA_HOME/forcecell/library.db)");
  run->add_option("--learn", learn_path,
                  "Learned search speeds (thesis 4.3): read from FILE when it exists, updated "
                  "with every run's contacts and written back; trials run in order");

  std::string service_url, service_token, service_token_file;
  run->add_option("--service", service_url,
                  "Run on a forcecell service (http://HOST:PORT) and download the report into --out");
  CLI::Option* run_token = run->add_option("--token", service_token, "Bearer token for --service");
  run->add_option("--token-file", service_token_file, "File holding the bearer token for --service")
      ->excludes(run_token);

  fc::ServerOptions so;
  so.workers = jobs;
  std::string serve_token_file;
  CLI::App* serve = app.add_subcommand("serve", "HTTP JSON API over the backend (runs as jobs on a worker pool)");
  serve->add_option("--listen", so.listen, "HOST:PORT (port 0: any free port); a non-loopback HOST needs a token")
      ->default_val("127.0.0.1:8765");
  serve->add_option("--library", so.library_path, "Library file (default: $XDG_DATA_HOME/forcecell/library.db)");
  serve->add_option("--workers", so.workers, "Runs at once (default: one per core)")->check(CLI::PositiveNumber);
  serve->add_option("--queue-limit", so.queue_limit, "Queued runs at most; more are refused with 429")
      ->check(CLI::PositiveNumber)
      ->default_val(16);
  serve->add_option("--data", so.data_dir, "Jobs and their reports (default: $XDG_DATA_HOME/forcecell/service)");
  CLI::Option* serve_token = serve->add_option("--token", so.token, "Bearer token every request must carry");
  serve->add_option("--token-file", serve_token_file, "File holding the bearer token")->excludes(serve_token);

  std::string gen_project, gen_out, gen_library;
  CLI::App* generate = app.add_subcommand(
      "generate", "Generate program.xml, SCXML and SkillSpecification skills and RAPID modules");
  generate->add_option("PROJECT", gen_project, "Project folder (or its project.xml)")->required();
  generate->add_option("--out", gen_out, "Output folder")->required();
  generate->add_option("--library", gen_library, "Skill library for planning a graph-only folder");

  std::string plan_station, plan_out, plan_name, plan_library;
  CLI::App* plan = app.add_subcommand(
      "plan", "Plan a station's assembly graph into a runnable project (skills from the library)");
  plan->add_option("STATION", plan_station, "station.xml with an <assembly>")->required();
  plan->add_option("--out", plan_out, "Project folder to write")->required();
  plan->add_option("--name", plan_name, "Project name (default: the folder's name)");
  plan->add_option("--library", plan_library, "Skill library (default: the user's library)");

  std::string render_project, render_out, render_view = "iso", render_highlight;
  std::vector<double> render_at;
  std::string render_focus;
  uint64_t render_seed = 1;
  int render_width = 1280, render_height = 720;
  std::vector<std::string> render_frames;
  CLI::App* render = app.add_subcommand(
      "render", "Render the project's cell at its initial configuration to a PNG (OSMesa)");
  render->add_option("PROJECT", render_project, "Project folder (or its project.xml)")->required();
  render->add_option("--out", render_out, "PNG file to write")->required();
  render->add_option("--view", render_view, "iso | front | top | side")
      ->check(CLI::IsMember({"iso", "front", "top", "side"}));
  render->add_option("--width", render_width, "Image width [px]")->check(CLI::Range(16, 8192));
  render->add_option("--height", render_height, "Image height [px]")->check(CLI::Range(16, 8192));
  render->add_option("--frames", render_frames, "Station frames drawn as RGB = xyz axes (f1,f2; world)")
      ->delimiter(',');
  render->add_option("--highlight", render_highlight, "A part, fixture or robot link drawn highlighted");
  render->add_option("--at", render_at, "Run the program (with --seed) and draw the cell at these times [s]")
      ->delimiter(',');
  render->add_option("--seed", render_seed, "Seed of the run for --at");
  render->add_option("--focus", render_focus, "Fit the view to a part, fixture or robot link (where it is then)");

  std::string skill_file;
  CLI::App* skill = app.add_subcommand("skill", "Skill specification tools");
  skill->require_subcommand(1);
  CLI::App* validate = skill->add_subcommand("validate", "Check a SkillSpecification XML file and report every problem");
  validate->add_option("FILE", skill_file, "Skill XML file")->required();

  LibraryArgs la;
  CLI::App* library = app.add_subcommand("library", "The skill library (SQLite): list, search, show, import, export, add");
  library->require_subcommand(1);
  library->add_option("--library", la.path, "Library file (default: $XDG_DATA_HOME/forcecell/library.db)");
  CLI::App* lib_list = library->add_subcommand("list", "Table of the skills (latest versions)");
  lib_list->add_flag("--all", la.all_versions, "Every version");
  CLI::App* lib_search = library->add_subcommand(
      "search", "Search by full text, exact name, name prefix or parameter name (one of them)");
  lib_search->add_option("TEXT", la.text, "FTS5 query (words, \"phrase\", prefix*, AND/OR/NOT)");
  lib_search->add_option("--name", la.name, "The skill of exactly this name");
  lib_search->add_option("--prefix", la.prefix, "Skills whose name starts with this");
  lib_search->add_option("--parameter", la.parameter, "Skills with a parameter of this name");
  lib_search->add_option("--runnable-on", la.station, "Only skills this station.xml can run");
  CLI::App* lib_show = library->add_subcommand("show", "One skill record");
  lib_show->add_option("NAME", la.name, "Skill name")->required();
  lib_show->add_option("--version", la.version, "Pinned version (default: latest)")->check(CLI::PositiveNumber);
  CLI::App* lib_import = library->add_subcommand("import", "Import a .fclib or .xml bundle (one transaction)");
  lib_import->add_option("FILE", la.file, "Library file")->required();
  lib_import->add_option("--on-conflict", la.on_conflict, "fail | rename | overwrite")
      ->check(CLI::IsMember({"fail", "rename", "overwrite"}));
  CLI::App* lib_export = library->add_subcommand("export", "Export to FILE.fclib or FILE.xml");
  lib_export->add_option("FILE", la.file, "Output file")->required();
  lib_export->add_option("NAME", la.names, "Skills to export (NAME or NAME@VERSION; default all)");
  CLI::App* lib_add = library->add_subcommand("add", "Add a skill file as a new version");
  lib_add->add_option("SKILL", la.file, "Skill XML file")->required()->check(CLI::ExistingFile);
  lib_add->add_option("--name", la.name, "Skill name")->required();
  lib_add->add_option("--description", la.description, "Description")->required();
  lib_add->add_option("--requires", la.requires_,
                      "robots=yumi,irb140 arms=1|2 grippers=parallel,vacuum|none "
                      "sensing=ft_table,ft_wrist,estimated|any fixture=yes|no");
  for (CLI::App* s : {lib_list, lib_search, lib_show, lib_import, lib_export, lib_add})
    s->add_option("--library", la.path, "Library file (default: $XDG_DATA_HOME/forcecell/library.db)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? kExitOk : kExitBadInput;
  }
  try {
    if (run->parsed() && !service_url.empty()) {
      if (!learn_path.empty())
        throw fc::InputError("command line", 0, "--learn", "not supported with --service");
      const std::string token = service_token_file.empty() ? service_token : fc::ReadTokenFile(service_token_file);
      return RunOnServiceCommand(service_url, token, project, out, seed, trials);
    }
    if (run->parsed()) return RunCommand(project, out, seed, trials, jobs, learn_path, run_library);
    if (serve->parsed()) {
      if (!serve_token_file.empty()) so.token = fc::ReadTokenFile(serve_token_file);
      return fc::ServeUntilSignal(so, std::cout);
    }
    if (generate->parsed()) return GenerateCommand(gen_project, gen_out, gen_library);
    if (plan->parsed()) return PlanCommand(plan_station, plan_out, plan_name, plan_library);
    if (validate->parsed()) return ValidateCommand(skill_file);
    if (render->parsed())
      return RenderCommand(render_project, render_out, render_view, render_width, render_height,
                           render_frames, render_highlight, render_focus, render_at, render_seed);
    for (CLI::App* s : {lib_list, lib_search, lib_show, lib_import, lib_export, lib_add})
      if (s->parsed()) return LibraryCommand(s, la);
  } catch (const fc::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  return kExitBadInput;
}
