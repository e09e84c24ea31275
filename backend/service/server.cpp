#include "backend/service/project_source.h"
#include "backend/service/server.h"

#include <QCoreApplication>
#include <QGuiApplication>
#include <QHostAddress>
#include <QHttpServer>
#include <QHttpServerRequest>
#include <QHttpServerResponder>
#include <QHttpServerResponse>
#include <QThread>
#include <QUrlQuery>

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "backend/codegen/generate.h"
#include "backend/library/default_library.h"
#include "backend/library/library_bundle.h"
#include "backend/library/skill_library.h"
#include "backend/library/station_capabilities.h"
#include "backend/service/jobs.h"
#include "backend/service/plot.h"
#include "backend/service/routes.h"
#include "backend/service/run_job.h"
#include "backend/skills/executor.h"
#include "backend/skills/program.h"
#include "forcecell/service_openapi.h"
#include "station/errors.h"

namespace fc {

namespace fs = std::filesystem;
using json = nlohmann::json;

const std::string& OpenApiDocument() {
  static const std::string doc(kServiceOpenApiJson);
  return doc;
}

std::string DefaultServiceDataDir() {
  return (fs::path(UserDataDir("--data DIR")) / "service").string();
}

std::string ReadTokenFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "--token-file", "cannot read the token file");
  std::stringstream s;
  s << in.rdbuf();
  std::string t = s.str();
  const size_t b = t.find_first_not_of(" \t\r\n");
  const size_t e = t.find_last_not_of(" \t\r\n");
  if (b == std::string::npos) throw InputError(path, 0, "--token-file", "the token file is empty");
  return t.substr(b, e - b + 1);
}

namespace {

// An HTTP error a handler throws: it becomes {"error": message, "field": field}.
struct HttpError {
  int status;
  std::string message;
  std::string field;
};

struct Reply {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;
};

Reply JsonReply(const json& j, int status = 200) {
  Reply r;
  r.status = status;
  r.body = j.dump(2) + "\n";
  return r;
}

Reply ErrorReply(int status, const std::string& message, const std::string& field) {
  return JsonReply({{"error", message}, {"field", field}}, status);
}

QHttpServerResponder::StatusCode Status(int status) {
  return static_cast<QHttpServerResponder::StatusCode>(status);
}

QHttpServerResponse ToResponse(const Reply& r) {
  QHttpServerResponse resp(QByteArray::fromStdString(r.content_type), QByteArray::fromStdString(r.body),
                           Status(r.status));
  for (const auto& [k, v] : r.headers) resp.addHeader(QByteArray::fromStdString(k), QByteArray::fromStdString(v));
  return resp;
}

QHttpServerRequest::Method ToMethod(const std::string& m) {
  if (m == "GET") return QHttpServerRequest::Method::Get;
  if (m == "POST") return QHttpServerRequest::Method::Post;
  if (m == "DELETE") return QHttpServerRequest::Method::Delete;
  if (m == "PUT") return QHttpServerRequest::Method::Put;
  FC_DEMAND(false);
  return QHttpServerRequest::Method::Unknown;
}

// "/runs/{id}/files/{name}" -> "/runs/<arg>/files/<arg>" (QHttpServer's placeholders).
QString QtPattern(const std::string& path, int* placeholders) {
  std::string out;
  *placeholders = 0;
  for (size_t i = 0; i < path.size(); ++i) {
    if (path[i] == '{') {
      i = path.find('}', i);
      out += "<arg>";
      ++*placeholders;
    } else {
      out += path[i];
    }
  }
  return QString::fromStdString(out);
}

std::vector<std::string> Segments(const std::string& path) {
  std::vector<std::string> out;
  std::stringstream s(path);
  std::string seg;
  while (std::getline(s, seg, '/'))
    if (!seg.empty()) out.push_back(seg);
  return out;
}

bool PathMatches(const std::string& tmpl, const std::string& path) {
  const auto a = Segments(tmpl), b = Segments(path);
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].front() != '{' && a[i] != b[i]) return false;
  return true;
}

// Compares without stopping at the first difference (the length may leak, the token not).
bool EqualConstantTime(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

// ---- request bodies ------------------------------------------------------------------------

json Body(const QHttpServerRequest& req) {
  const QByteArray b = req.body();
  if (b.trimmed().isEmpty()) throw HttpError{400, "body: expected a JSON object", "body"};
  json j;
  try {
    j = json::parse(b.begin(), b.end());
  } catch (const json::parse_error& e) {
    throw HttpError{400, std::string("body: invalid JSON: ") + e.what(), "body"};
  }
  if (!j.is_object()) throw HttpError{400, "body: expected a JSON object", "body"};
  return j;
}

std::string RequiredString(const json& j, const char* key) {
  if (!j.contains(key)) throw HttpError{400, std::string(key) + ": required (a string)", key};
  if (!j[key].is_string() || j[key].get<std::string>().empty())
    throw HttpError{400, std::string(key) + ": expected a non-empty string", key};
  return j[key].get<std::string>();
}

std::string OptionalString(const json& j, const char* key) {
  if (!j.contains(key) || j[key].is_null()) return "";
  if (!j[key].is_string()) throw HttpError{400, std::string(key) + ": expected a string", key};
  return j[key].get<std::string>();
}

int64_t OptionalInt(const json& j, const char* key, int64_t fallback, int64_t min, int64_t max) {
  if (!j.contains(key) || j[key].is_null()) return fallback;
  if (!j[key].is_number_integer())
    throw HttpError{400, std::string(key) + ": expected an integer", key};
  const int64_t v = j[key].get<int64_t>();
  if (v < min || v > max)
    throw HttpError{400, std::string(key) + ": " + std::to_string(v) + " is outside [" +
                             std::to_string(min) + ", " + std::to_string(max) + "]",
                    key};
  return v;
}

// A word list given as a JSON array of strings or as one space/comma separated string.
std::vector<std::string> Words(const json& j, const std::string& field) {
  if (j.is_string()) {
    std::string s = j.get<std::string>();
    std::replace(s.begin(), s.end(), ',', ' ');
    return SplitWords(s);
  }
  if (j.is_array()) {
    std::vector<std::string> out;
    for (const json& w : j) {
      if (!w.is_string()) throw HttpError{400, field + ": expected strings", field};
      out.push_back(w.get<std::string>());
    }
    return out;
  }
  throw HttpError{400, field + ": expected a list of words", field};
}

json ToJson(const DeviceRequirements& q) {
  return {{"robots", q.robot_kinds}, {"arms", q.arms}, {"grippers", q.grippers},
          {"force_sensing", q.force_sensing}, {"fixture", q.fixture}};
}

json ToJson(const SkillRecord& r, bool with_specification) {
  json params = json::array();
  for (const SkillParameter& p : r.parameters) {
    json jp = {{"name", p.name}, {"type", ToString(p.type)}, {"unit", p.unit},
               {"default", p.default_value}, {"expert", p.expert}, {"description", p.description}};
    if (p.min) jp["min"] = *p.min;
    if (p.max) jp["max"] = *p.max;
    params.push_back(jp);
  }
  json j = {{"name", r.name},
            {"version", r.version},
            {"description", r.description},
            {"requires", ToJson(r.requirements)},
            {"parameters", params},
            {"format", r.format},
            {"hash", r.content_hash},
            {"provenance",
             {{"author", r.provenance.author},
              {"created", r.provenance.created},
              {"runs", r.provenance.runs},
              {"successes", r.provenance.successes},
              {"mean_cycle_time_s", r.provenance.mean_cycle_time_s},
              {"last_run", r.provenance.last_run}}}};
  if (with_specification) j["specification"] = r.specification;
  return j;
}

std::string ContentType(const std::string& name) {
  const std::string ext = fs::path(name).extension().string();
  if (ext == ".json") return "application/json";
  if (ext == ".csv") return "text/csv; charset=utf-8";
  if (ext == ".png") return "image/png";
  if (ext == ".html") return "text/html; charset=utf-8";
  return "application/octet-stream";
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A registered project folder.
struct ProjectEntry {
  std::string id, path, name, description;
  double last_cycle_time_s = 0.0;  // of the latest successful run; 0: none yet
  json ToJson() const {
    return {{"id", id}, {"path", path}, {"name", name}, {"description", description},
            {"last_cycle_time_s", last_cycle_time_s}};
  }
};

std::string Slug(const std::string& s) {
  std::string out;
  for (char c : s) {
    const char l = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if ((l >= 'a' && l <= 'z') || (l >= '0' && l <= '9') || l == '-' || l == '_') out += l;
    else if (!out.empty() && out.back() != '-') out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out.empty() ? "project" : out;
}

}  // namespace

// ---- the server ----------------------------------------------------------------------------

class Server::Impl {
 public:
  explicit Impl(ServerOptions o) : o_(std::move(o)) {}

  uint16_t Start();
  void Stop();

  ServerOptions o_;
  QHostAddress address_;
  uint16_t port_ = 0;
  std::unique_ptr<SkillLibrary> library_;  // used on the HTTP thread only
  std::unique_ptr<JobQueue> jobs_;
  std::mutex projects_mutex_;
  std::vector<ProjectEntry> projects_;
  QThread thread_;
  QObject* context_ = nullptr;  // lives in thread_
  QHttpServer* http_ = nullptr;  // lives in thread_
  std::vector<std::pair<std::string, std::string>> registered_;
  bool started_ = false;

 private:
  void RegisterRoutes();
  Reply Handle(const Route& route, const std::vector<std::string>& args, const QHttpServerRequest& req);
  Reply Dispatch(const Route& route, const std::vector<std::string>& args, const QHttpServerRequest& req);
  std::optional<Reply> CheckAuth(const QHttpServerRequest& req) const;
  void Missing(const QHttpServerRequest& req, QHttpServerResponder&& responder);

  // Handlers.
  Reply AddProject(const QHttpServerRequest& req);
  Reply StartRun(const QHttpServerRequest& req);
  Reply Generate(const QHttpServerRequest& req);
  Reply GetRun(const std::string& id);
  Reply CancelRun(const std::string& id);
  Reply RunFile(const std::string& id, const std::string& name);
  Reply ListSkills(const QHttpServerRequest& req);
  Reply GetSkill(const std::string& name, const QHttpServerRequest& req);
  Reply AddSkill(const QHttpServerRequest& req);
  Reply ExportLibrary(const QHttpServerRequest& req);

  JobRecord RequireJob(const std::string& id) const;
  void LoadProjects();
  void SaveProjectsLocked() const;
  std::string ProjectsFile() const { return (fs::path(o_.data_dir) / "projects.json").string(); }
  void RunJobOnWorker(JobRecord* job, const JobContext& ctx) const;
  // `path`, or a graph-only folder planned into `dir` with the HTTP thread's library.
  std::string PlannedProject(const std::string& path, const std::string& dir) {
    return PlanIfGraphOnly(path, *library_, dir).path;
  }
  void JobFinished(const JobRecord& job);
};

std::optional<Reply> Server::Impl::CheckAuth(const QHttpServerRequest& req) const {
  if (o_.token.empty()) return std::nullopt;
  const std::string got = req.value("Authorization").toStdString();
  if (EqualConstantTime(got, "Bearer " + o_.token)) return std::nullopt;
  Reply r = ErrorReply(401, got.empty() ? "authorization: a bearer token is required"
                                        : "authorization: the token is not valid",
                       "Authorization");
  r.headers.emplace_back("WWW-Authenticate", "Bearer");
  return r;
}

Reply Server::Impl::Handle(const Route& route, const std::vector<std::string>& args,
                           const QHttpServerRequest& req) {
  if (auto denied = CheckAuth(req)) return *denied;
  try {
    return Dispatch(route, args, req);
  } catch (const HttpError& e) {
    return ErrorReply(e.status, e.message, e.field);
  } catch (const InputError& e) {
    return ErrorReply(400, e.what(), e.field());
  } catch (const std::exception& e) {
    return ErrorReply(500, std::string("internal error: ") + e.what(), "");
  }
}

void Server::Impl::Missing(const QHttpServerRequest& req, QHttpServerResponder&& responder) {
  Reply r;
  if (auto denied = CheckAuth(req)) {
    r = *denied;
  } else {
    const std::string path = req.url().path().toStdString();
    std::string allow;
    for (const Route& route : kRoutes)
      if (PathMatches(route.path, path)) allow += (allow.empty() ? "" : ", ") + std::string(route.method);
    if (allow.empty()) {
      r = ErrorReply(404, "no resource at " + path, "path");
    } else {
      r = ErrorReply(405, "method not allowed on " + path + " (allowed: " + allow + ")", "method");
      r.headers.emplace_back("Allow", allow);
    }
  }
  responder.writeStatusLine(Status(r.status));
  responder.writeHeader("Content-Type", QByteArray::fromStdString(r.content_type));
  responder.writeHeader("Content-Length", QByteArray::number(static_cast<qsizetype>(r.body.size())));
  for (const auto& [k, v] : r.headers)
    responder.writeHeader(QByteArray::fromStdString(k), QByteArray::fromStdString(v));
  responder.writeBody(QByteArray::fromStdString(r.body));
}

void Server::Impl::RegisterRoutes() {
  for (const Route& route : kRoutes) {
    int n = 0;
    const QString pattern = QtPattern(route.path, &n);
    const QHttpServerRequest::Method method = ToMethod(route.method);
    bool ok = false;
    if (n == 0) {
      ok = http_->route(pattern, method, [this, &route](const QHttpServerRequest& req) {
        return ToResponse(Handle(route, {}, req));
      });
    } else if (n == 1) {
      ok = http_->route(pattern, method, [this, &route](const QString& a, const QHttpServerRequest& req) {
        return ToResponse(Handle(route, {a.toStdString()}, req));
      });
    } else {
      FC_DEMAND(n == 2);
      ok = http_->route(pattern, method,
                        [this, &route](const QString& a, const QString& b, const QHttpServerRequest& req) {
                          return ToResponse(Handle(route, {a.toStdString(), b.toStdString()}, req));
                        });
    }
    FC_DEMAND(ok);
    registered_.emplace_back(route.method, route.path);
  }
  http_->setMissingHandler([this](const QHttpServerRequest& req, QHttpServerResponder&& responder) {
    Missing(req, std::move(responder));
  });
}

Reply Server::Impl::Dispatch(const Route& route, const std::vector<std::string>& args,
                             const QHttpServerRequest& req) {
  switch (route.id) {
    case RouteId::kOpenApi: {
      Reply r;
      r.body = OpenApiDocument();
      return r;
    }
    case RouteId::kListProjects: {
      std::lock_guard<std::mutex> lock(projects_mutex_);
      json list = json::array();
      for (const ProjectEntry& p : projects_) list.push_back(p.ToJson());
      return JsonReply({{"projects", list}});
    }
    case RouteId::kAddProject:
      return AddProject(req);
    case RouteId::kGetProject: {
      std::lock_guard<std::mutex> lock(projects_mutex_);
      for (const ProjectEntry& p : projects_)
        if (p.id == args[0]) return JsonReply(p.ToJson());
      throw HttpError{404, "no project \"" + args[0] + "\"", "id"};
    }
    case RouteId::kListRuns: {
      json list = json::array();
      for (const JobRecord& j : jobs_->List()) list.push_back(j.ToJson());
      return JsonReply({{"runs", list}});
    }
    case RouteId::kStartRun:
      return StartRun(req);
    case RouteId::kGetRun:
      return GetRun(args[0]);
    case RouteId::kCancelRun:
      return CancelRun(args[0]);
    case RouteId::kRunReport:
      return RunFile(args[0], "report.json");
    case RouteId::kRunFile:
      return RunFile(args[0], args[1]);
    case RouteId::kListSkills:
      return ListSkills(req);
    case RouteId::kGetSkill:
      return GetSkill(args[0], req);
    case RouteId::kAddSkill:
      return AddSkill(req);
    case RouteId::kExportLibrary:
      return ExportLibrary(req);
    case RouteId::kGenerate:
      return Generate(req);
  }
  FC_DEMAND(false);
  return {};
}

// ---- projects ------------------------------------------------------------------------------

void Server::Impl::LoadProjects() {
  const std::string file = ProjectsFile();
  if (!fs::exists(file)) return;
  json j;
  try {
    j = json::parse(ReadFile(file));
  } catch (const json::parse_error& e) {
    throw InputError(file, 0, "", std::string("invalid JSON: ") + e.what());
  }
  for (const json& p : j.value("projects", json::array())) {
    ProjectEntry e;
    e.id = p.value("id", "");
    e.path = p.value("path", "");
    e.name = p.value("name", "");
    e.description = p.value("description", "");
    e.last_cycle_time_s = p.value("last_cycle_time_s", 0.0);
    if (!e.id.empty() && !e.path.empty()) projects_.push_back(e);
  }
}

void Server::Impl::SaveProjectsLocked() const {
  json list = json::array();
  for (const ProjectEntry& p : projects_) list.push_back(p.ToJson());
  WriteFileAtomically(ProjectsFile(), json{{"projects", list}}.dump(2) + "\n");
}

Reply Server::Impl::AddProject(const QHttpServerRequest& req) {
  const json body = Body(req);
  const std::string given = RequiredString(body, "path");
  std::error_code ec;
  const std::string path = fs::weakly_canonical(fs::absolute(given), ec).string();
  // Validates the whole project (station, skills, program; a graph-only folder is planned);
  // its InputError names file and field.
  const Project project = LoadProject(PlannedProject(ec ? given : path, (fs::path(o_.data_dir) / "planned" /
                                                                         Slug(fs::path(path).filename().string())).string()));
  std::lock_guard<std::mutex> lock(projects_mutex_);
  for (ProjectEntry& p : projects_)
    if (p.path == path) {
      p.name = project.name;
      p.description = project.description;
      SaveProjectsLocked();
      return JsonReply(p.ToJson(), 200);
    }
  ProjectEntry e;
  const std::string base = Slug(fs::path(path).filename() == "project.xml"
                                    ? fs::path(path).parent_path().filename().string()
                                    : fs::path(path).filename().string());
  e.id = base;
  for (int k = 2; std::any_of(projects_.begin(), projects_.end(), [&](const ProjectEntry& p) { return p.id == e.id; }); ++k)
    e.id = base + "-" + std::to_string(k);
  e.path = path;
  e.name = project.name;
  e.description = project.description;
  projects_.push_back(e);
  SaveProjectsLocked();
  Reply r = JsonReply(e.ToJson(), 201);
  r.headers.emplace_back("Location", "/projects/" + e.id);
  return r;
}

// ---- runs ----------------------------------------------------------------------------------

JobRecord Server::Impl::RequireJob(const std::string& id) const {
  const std::optional<JobRecord> j = jobs_->Get(id);
  if (!j) throw HttpError{404, "no run \"" + id + "\"", "id"};
  return *j;
}

// POST /generate {"project": id}: the generated files of `forcecell generate` (program.xml,
// SCXML, SkillSpecification, RAPID), as {"project", "files": {path: text}}.
Reply Server::Impl::Generate(const QHttpServerRequest& req) {
  const json body = Body(req);
  const std::string project_id = RequiredString(body, "project");
  std::string path;
  {
    std::lock_guard<std::mutex> lock(projects_mutex_);
    const auto it = std::find_if(projects_.begin(), projects_.end(),
                                 [&](const ProjectEntry& p) { return p.id == project_id; });
    if (it == projects_.end())
      throw HttpError{400, "project: no project \"" + project_id + "\" (register it with POST /projects)", "project"};
    path = it->path;
  }
  json files = json::object();
  const std::string planned = (fs::path(o_.data_dir) / "planned" / project_id).string();
  for (const codegen::GeneratedFile& f : codegen::GenerateCode(LoadProject(PlannedProject(path, planned))))
    files[f.path] = f.content;
  return JsonReply({{"project", project_id}, {"files", files}});
}

Reply Server::Impl::StartRun(const QHttpServerRequest& req) {
  const json body = Body(req);
  const std::string project_id = RequiredString(body, "project");
  JobRecord job;
  job.seed = static_cast<uint64_t>(OptionalInt(body, "seed", 1, 0, INT64_MAX));
  job.trials = static_cast<int>(OptionalInt(body, "trials", 0, 0, 10000));
  double expected = RunOptions().max_time;
  {
    std::lock_guard<std::mutex> lock(projects_mutex_);
    const auto it = std::find_if(projects_.begin(), projects_.end(),
                                 [&](const ProjectEntry& p) { return p.id == project_id; });
    if (it == projects_.end())
      throw HttpError{400, "project: no project \"" + project_id + "\" (register it with POST /projects)", "project"};
    job.project_id = it->id;
    job.project_path = it->path;
    job.project_name = it->name;
    if (it->last_cycle_time_s > 0.0) expected = it->last_cycle_time_s;
  }
  job.expected_time_s = expected * std::max(1, job.trials);
  const std::optional<JobRecord> queued = jobs_->Submit(job);
  if (!queued) {
    Reply r = ErrorReply(429, "the run queue is full (" + std::to_string(o_.queue_limit) +
                                  " queued): try again later", "");
    r.headers.emplace_back("Retry-After", "5");
    return r;
  }
  Reply r = JsonReply(queued->ToJson(), 202);
  r.headers.emplace_back("Location", "/runs/" + queued->id);
  return r;
}

Reply Server::Impl::GetRun(const std::string& id) { return JsonReply(RequireJob(id).ToJson()); }

Reply Server::Impl::CancelRun(const std::string& id) {
  const std::optional<JobRecord> j = jobs_->Cancel(id);
  if (!j) throw HttpError{404, "no run \"" + id + "\"", "id"};
  json body = j->ToJson();
  // A running job stops at its next progress report (within a simulated second): 202.
  body["cancel_requested"] = !j->done();
  return JsonReply(body, j->done() ? 200 : 202);
}

Reply Server::Impl::RunFile(const std::string& id, const std::string& name) {
  const JobRecord job = RequireJob(id);
  if (std::find(job.files.begin(), job.files.end(), name) == job.files.end()) {
    if (!job.done())
      throw HttpError{404, "run " + id + " has no " + name + " yet (" + ToString(job.status) + ")", "name"};
    throw HttpError{404, "run " + id + " has no file \"" + name + "\"", "name"};
  }
  const fs::path file = fs::path(jobs_->JobDir(id)) / name;
  if (!fs::exists(file)) throw HttpError{404, "run " + id + ": " + name + " is missing on disk", "name"};
  Reply r;
  r.content_type = ContentType(name);
  r.body = ReadFile(file.string());
  return r;
}

void Server::Impl::RunJobOnWorker(JobRecord* job, const JobContext& ctx) const {
  // the worker's own connection to the library (the HTTP thread has one; WAL lets both in)
  SkillLibrary library = OpenLibrary(o_.library_path);
  const Project project =
      LoadProject(PlanIfGraphOnly(job->project_path, library, (fs::path(ctx.dir) / "planned").string()).path);
  RunJobOptions o;
  o.seed = job->seed;
  o.trials = job->trials;
  o.jobs = 1;  // the pool runs jobs in parallel; a job's trials run in order
  int trial = 0;
  double base = 0.0, last = 0.0;
  o.progress = [&](int i, double t) {
    if (i != trial) {
      base += last;
      trial = i;
    }
    last = t;
    return ctx.progress(base + t);
  };
  o.runs_done = [&](const std::vector<RunResult>& runs) {
    try {
      RecordProvenance(library, project, runs);
    } catch (const std::exception&) {
      // the run stands; only the skills' record of it is lost
    }
  };
  const RunJobResult r = RunJob(project, ctx.dir, o);
  job->outcome = r.outcome;
  job->success = r.success;
  job->cycle_time_s = r.cycle_time_s;
  job->files = r.files;
  if (r.cancelled) job->status = JobStatus::kCancelled;
}

void Server::Impl::JobFinished(const JobRecord& job) {
  // The next run of the project expects as much simulated time as its last success took.
  if (job.status != JobStatus::kSucceeded || job.cycle_time_s <= 0.0) return;
  std::lock_guard<std::mutex> lock(projects_mutex_);
  for (ProjectEntry& p : projects_)
    if (p.id == job.project_id) p.last_cycle_time_s = job.cycle_time_s;
  try {
    SaveProjectsLocked();
  } catch (const std::exception&) {
    // only the progress estimate of later runs is lost
  }
}

// ---- library -------------------------------------------------------------------------------

// GET /library/skills: everything (all=true: every version), or one search: q (full text),
// name (exact), prefix, parameter (has one of that name), runnable_on (a project's station).
Reply Server::Impl::ListSkills(const QHttpServerRequest& req) {
  const QUrlQuery q = req.query();
  const std::string text = q.queryItemValue("q", QUrl::FullyDecoded).toStdString();
  const bool all = q.queryItemValue("all") == "true";
  // the one search key given; an empty q is no search (as before), an empty other key a 400
  std::string key, value;
  for (const char* k : {"q", "name", "prefix", "parameter", "runnable_on"}) {
    if (!q.hasQueryItem(k)) continue;
    const std::string v = q.queryItemValue(k, QUrl::FullyDecoded).toStdString();
    if (v.empty()) {
      if (std::string(k) == "q") continue;
      throw HttpError{400, std::string(k) + ": must not be empty", k};
    }
    if (!key.empty())
      throw HttpError{400, std::string(k) + ": give one of q, name, prefix, parameter, runnable_on (got " +
                               key + " and " + k + ")", k};
    key = k;
    value = v;
  }
  std::vector<SkillRecord> records;
  if (key.empty()) {
    records = library_->List(all);
  } else if (key == "q") {
    try {
      records = library_->SearchText(text);
    } catch (const InputError& e) {
      throw HttpError{400, std::string("q: ") + e.what(), "q"};
    }
  } else if (key == "name" || key == "prefix") {
    records = library_->FindByName(value, key == "prefix");
  } else if (key == "parameter") {
    records = library_->WithParameter(value);
  } else {
    std::string path;
    {
      std::lock_guard<std::mutex> lock(projects_mutex_);
      const auto it = std::find_if(projects_.begin(), projects_.end(),
                                   [&](const ProjectEntry& p) { return p.id == value; });
      if (it == projects_.end())
        throw HttpError{400, "runnable_on: no project \"" + value + "\" (register it with POST /projects)",
                        "runnable_on"};
      path = it->path;
    }
    // a graph-only folder has no project.xml to load, only its station
    const StationSpec station = IsGraphOnlyFolder(path)
                                    ? LoadStationSpec((fs::path(path) / "station.xml").string())
                                    : LoadProject(path).station.spec;
    records = library_->RunnableOn(DeriveCapabilities(station));
  }
  json list = json::array();
  for (const SkillRecord& r : records) list.push_back(ToJson(r, false));
  return JsonReply({{"skills", list}});
}

Reply Server::Impl::GetSkill(const std::string& name, const QHttpServerRequest& req) {
  const QString v = req.query().queryItemValue("version");
  int version = 0;
  if (!v.isEmpty()) {
    bool ok = false;
    version = v.toInt(&ok);
    if (!ok || version <= 0) throw HttpError{400, "version: expected a positive integer", "version"};
  }
  const std::optional<SkillRecord> r = library_->Find(name, version);
  if (!r)
    throw HttpError{404, "no skill \"" + name + "\"" + (version ? " version " + std::to_string(version) : ""), "name"};
  json j = ToJson(*r, true);
  j["versions"] = library_->Versions(name);
  return JsonReply(j);
}

Reply Server::Impl::AddSkill(const QHttpServerRequest& req) {
  const json body = Body(req);
  SkillRecord r;
  r.name = RequiredString(body, "name");
  r.description = RequiredString(body, "description");
  r.specification = RequiredString(body, "specification");
  r.provenance.author = OptionalString(body, "author");
  r.requirements.force_sensing = {"any"};
  if (body.contains("requires")) {
    const json& q = body["requires"];
    if (!q.is_object()) throw HttpError{400, "requires: expected an object", "requires"};
    if (q.contains("robots")) r.requirements.robot_kinds = Words(q["robots"], "requires.robots");
    if (q.contains("arms")) {
      if (!q["arms"].is_number_integer() || (q["arms"] != 1 && q["arms"] != 2))
        throw HttpError{400, "requires.arms: expected 1 or 2", "requires.arms"};
      r.requirements.arms = q["arms"].get<int>();
    }
    if (q.contains("grippers")) r.requirements.grippers = Words(q["grippers"], "requires.grippers");
    if (q.contains("force_sensing"))
      r.requirements.force_sensing = Words(q["force_sensing"], "requires.force_sensing");
    if (q.contains("fixture")) {
      if (!q["fixture"].is_boolean()) throw HttpError{400, "requires.fixture: expected true or false", "requires.fixture"};
      r.requirements.fixture = q["fixture"].get<bool>();
    }
  }
  r.format = DetectSpecificationFormat(r.specification);
  if (r.format.empty())
    throw HttpError{400, "specification: neither a <SkillSpecification> nor a <skill> document", "specification"};
  try {
    ValidateSpecification(r.format, r.specification, "specification");
  } catch (const InputError& e) {
    throw HttpError{400, e.what(), "specification"};
  }
  const std::vector<int> before = library_->Versions(r.name);
  const int v = library_->Add(r);  // ValidateRecord: InputError with the field
  const bool unchanged = !before.empty() && v == before.back();
  json j = ToJson(library_->Show(r.name, v), false);
  j["added"] = !unchanged;
  Reply reply = JsonReply(j, unchanged ? 200 : 201);
  reply.headers.emplace_back("Location", "/library/skills/" + r.name + "?version=" + std::to_string(v));
  return reply;
}

Reply Server::Impl::ExportLibrary(const QHttpServerRequest& req) {
  std::vector<SkillSelector> sel;
  const std::string names = req.query().queryItemValue("names", QUrl::FullyDecoded).toStdString();
  std::string n;
  std::stringstream s(names);
  while (std::getline(s, n, ',')) {
    if (n.empty()) continue;
    try {
      sel.push_back(ParseSkillSelector(n));
    } catch (const InputError& e) {
      throw HttpError{400, std::string("names: ") + e.what(), "names"};
    }
  }
  std::vector<SkillRecord> records;
  try {
    records = library_->Select(sel);
  } catch (const InputError& e) {
    throw HttpError{404, std::string("names: ") + e.what(), "names"};
  }
  Reply r;
  r.content_type = "application/xml; charset=utf-8";
  r.body = WriteBundle(records);
  r.headers.emplace_back("Content-Disposition", "attachment; filename=\"library.xml\"");
  return r;
}

// ---- lifecycle -----------------------------------------------------------------------------

uint16_t Server::Impl::Start() {
  FC_DEMAND(!started_);
  EnsureGuiApplication();  // the report plots paint text
  // --listen HOST:PORT
  const size_t colon = o_.listen.rfind(':');
  if (colon == std::string::npos)
    throw InputError("command line", 0, "--listen", "\"" + o_.listen + "\": expected HOST:PORT");
  std::string host = o_.listen.substr(0, colon);
  const std::string port_text = o_.listen.substr(colon + 1);
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  bool port_ok = !port_text.empty() && port_text.size() <= 5 &&
                 std::all_of(port_text.begin(), port_text.end(), [](char c) { return c >= '0' && c <= '9'; });
  const int port = port_ok ? std::stoi(port_text) : -1;
  if (!port_ok || port > 65535)
    throw InputError("command line", 0, "--listen", "\"" + o_.listen + "\": bad port");
  if (host.empty() || host == "localhost") host = "127.0.0.1";
  address_ = QHostAddress(QString::fromStdString(host));
  if (address_.isNull())
    throw InputError("command line", 0, "--listen", "\"" + host + "\" is not an IP address");
  if (!address_.isLoopback() && o_.token.empty())
    throw InputError("command line", 0, "--token",
                     "listening on " + host + " (not loopback) needs --token or --token-file");
  if (o_.workers < 1) throw InputError("command line", 0, "--workers", "needs at least 1 worker");
  if (o_.data_dir.empty()) o_.data_dir = DefaultServiceDataDir();
  std::error_code ec;
  fs::create_directories(o_.data_dir, ec);
  if (ec) throw InputError(o_.data_dir, 0, "--data", "cannot create the data folder: " + ec.message());
  LoadProjects();
  library_ = std::make_unique<SkillLibrary>(OpenLibrary(o_.library_path));

  JobQueueOptions jo;
  jo.data_dir = o_.data_dir;
  jo.workers = o_.workers;
  jo.queue_limit = o_.queue_limit;
  jo.runner = [this](JobRecord* job, const JobContext& ctx) { RunJobOnWorker(job, ctx); };
  jo.before_run = o_.before_run;
  jo.after_run = [this](const JobRecord& job) { JobFinished(job); };
  jobs_ = std::make_unique<JobQueue>(std::move(jo));

  thread_.start();
  context_ = new QObject;
  context_->moveToThread(&thread_);
  started_ = true;
  QMetaObject::invokeMethod(
      context_,
      [this, port] {
        http_ = new QHttpServer;
        RegisterRoutes();
        port_ = http_->listen(address_, static_cast<quint16>(port));
        if (port_ == 0) {
          delete http_;
          http_ = nullptr;
        }
      },
      Qt::BlockingQueuedConnection);
  if (port_ == 0) {
    Stop();
    throw InputError("command line", 0, "--listen", "cannot listen on " + o_.listen + " (address in use?)");
  }
  return port_;
}

void Server::Impl::Stop() {
  if (!started_) return;
  started_ = false;
  if (http_ != nullptr)
    QMetaObject::invokeMethod(
        context_,
        [this] {
          delete http_;
          http_ = nullptr;
        },
        Qt::BlockingQueuedConnection);
  thread_.quit();
  thread_.wait();
  delete context_;
  context_ = nullptr;
  jobs_.reset();
  library_.reset();
}

Server::Server(ServerOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {}
Server::~Server() { Stop(); }
uint16_t Server::Start() { return impl_->Start(); }
void Server::Stop() { impl_->Stop(); }
uint16_t Server::port() const { return impl_->port_; }

std::string Server::url() const {
  const QString host = impl_->address_.protocol() == QAbstractSocket::IPv6Protocol
                           ? "[" + impl_->address_.toString() + "]"
                           : impl_->address_.toString();
  return "http://" + host.toStdString() + ":" + std::to_string(impl_->port_);
}

std::vector<std::pair<std::string, std::string>> Server::registered_routes() const {
  return impl_->registered_;
}

int ServeUntilSignal(const ServerOptions& options, std::ostream& log) {
  // Blocked before any thread starts, so every thread inherits the mask and only sigwait
  // below receives them.
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  Server server(options);
  server.Start();
  log << "forcecell serve: listening on " << server.url() << " (" << options.workers << " worker"
      << (options.workers == 1 ? "" : "s") << ", data "
      << (options.data_dir.empty() ? DefaultServiceDataDir() : options.data_dir) << ")" << std::endl;
  int sig = 0;
  sigwait(&set, &sig);
  log << "forcecell serve: stopping (" << (sig == SIGINT ? "SIGINT" : "SIGTERM") << ")" << std::endl;
  server.Stop();
  return 0;
}

}  // namespace fc
