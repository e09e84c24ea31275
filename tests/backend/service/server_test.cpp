// The service (backend/service/server.h) over real HTTP on loopback, on an ephemeral port:
// projects, runs as jobs (queue, cancel, restart), errors, the token, the skill library and
// the OpenAPI document against the routes the server registers.

#include "backend/service/server.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>

#include "backend/library/skill_record.h"
#include "backend/library/station_capabilities.h"
#include "backend/service/http_client.h"
#include "tests/support/http_json.h"
#include "backend/service/jobs.h"
#include "backend/service/routes.h"
#include "backend/skills/program.h"
#include "station/errors.h"

namespace fc {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

const std::string kBoxInFixture = std::string(FC_SOURCE_DIR) + "/projects/box-in-fixture";

class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() /
            ("fc-server-" + std::to_string(::getpid()) + "-" + info->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() { fs::remove_all(path_); }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

ServerOptions Options(const TempDir& dir) {
  ServerOptions o;
  o.listen = "127.0.0.1:0";
  o.library_path = dir / "library.db";
  o.data_dir = dir / "data";
  o.workers = 1;
  return o;
}

HttpResponse Call(const Server& s, const std::string& method, const std::string& path,
                  const std::string& body = "", const HttpHeaders& headers = {}) {
  HttpUrl url;
  url.host = "127.0.0.1";
  url.port = s.port();
  return HttpRequest(url, method, path, body, headers);
}

using fc::test::Json;

// An error answer: status, JSON {"error", "field"} with the field named.
void ExpectError(const HttpResponse& r, int status, const std::string& field,
                 const std::string& message_part = "") {
  EXPECT_EQ(r.status, status) << r.body;
  EXPECT_EQ(r.Header("Content-Type"), "application/json");
  const json j = Json(r);
  ASSERT_TRUE(j.contains("error") && j["error"].is_string()) << r.body;
  ASSERT_TRUE(j.contains("field") && j["field"].is_string()) << r.body;
  EXPECT_EQ(j["field"], field) << r.body;
  if (!message_part.empty()) {
    EXPECT_NE(j["error"].get<std::string>().find(message_part), std::string::npos) << r.body;
  }
}

std::string Register(const Server& s, const std::string& path = kBoxInFixture) {
  const HttpResponse r = Call(s, "POST", "/projects", json{{"path", path}}.dump());
  EXPECT_TRUE(r.status == 201 || r.status == 200) << r.body;
  return Json(r).value("id", "");
}

std::string StartRun(const Server& s, const std::string& project, int expect_status = 202) {
  const HttpResponse r = Call(s, "POST", "/runs", json{{"project", project}, {"seed", 1}}.dump());
  EXPECT_EQ(r.status, expect_status) << r.body;
  return Json(r).value("id", "");
}

bool Done(const std::string& status) {
  return status == "succeeded" || status == "failed" || status == "cancelled";
}

// Polls until the run has finished. The bound only keeps a broken service from hanging the
// suite; nothing is asserted about how long a run takes.
json WaitDone(const Server& s, const std::string& id) {
  for (int i = 0; i < 20000; ++i) {
    const json j = Json(Call(s, "GET", "/runs/" + id));
    if (Done(j.value("status", ""))) return j;
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }
  ADD_FAILURE() << "run " << id << " did not finish";
  return json::object();
}

// Holds jobs in the server's before_run hook until opened.
class Gate {
 public:
  void Enter(const std::string& id) {
    std::unique_lock<std::mutex> lock(m_);
    entered_.insert(id);
    cv_.notify_all();
    cv_.wait(lock, [this] { return open_; });
  }
  void WaitEntered(const std::string& id) {
    std::unique_lock<std::mutex> lock(m_);
    cv_.wait(lock, [&] { return entered_.count(id) > 0; });
  }
  void Open() {
    std::lock_guard<std::mutex> lock(m_);
    open_ = true;
    cv_.notify_all();
  }

 private:
  std::mutex m_;
  std::condition_variable cv_;
  std::set<std::string> entered_;
  bool open_ = false;
};

TEST(ServerTest, RunsTheStockProjectAndServesItsReport) {
  TempDir dir;
  Server s(Options(dir));
  ASSERT_NE(s.Start(), 0);

  const HttpResponse added = Call(s, "POST", "/projects", json{{"path", kBoxInFixture}}.dump());
  ASSERT_EQ(added.status, 201) << added.body;
  const std::string project = Json(added)["id"];
  EXPECT_EQ(project, "box-in-fixture");
  EXPECT_EQ(Register(s), project);  // the same folder again: the same project
  const json list = Json(Call(s, "GET", "/projects"));
  ASSERT_EQ(list["projects"].size(), 1u);
  EXPECT_EQ(Json(Call(s, "GET", "/projects/" + project))["path"], fs::canonical(kBoxInFixture).string());

  const HttpResponse started = Call(s, "POST", "/runs", json{{"project", project}, {"seed", 1}}.dump());
  ASSERT_EQ(started.status, 202) << started.body;
  const json queued = Json(started);
  const std::string id = queued["id"];
  EXPECT_EQ(started.Header("Location"), "/runs/" + id);
  EXPECT_TRUE(queued["status"] == "queued" || queued["status"] == "running") << started.body;
  EXPECT_DOUBLE_EQ(queued["expected_time_s"].get<double>(), 120.0);  // no earlier run: max_time

  // the code generation of the same project, inline (forcecell generate's files)
  const HttpResponse gen = Call(s, "POST", "/generate", json{{"project", project}}.dump());
  ASSERT_EQ(gen.status, 200) << gen.body;
  const json generated = Json(gen)["files"];
  ASSERT_TRUE(generated.contains("program.xml")) << gen.body.substr(0, 300);
  EXPECT_NE(generated["program.xml"].get<std::string>().find("box_in_fixture"), std::string::npos);
  bool scxml = false, rapid = false;
  for (const auto& [path, text] : generated.items()) {
    scxml |= path.find(".scxml") != std::string::npos &&
             text.get<std::string>().find("<scxml") != std::string::npos;
    rapid |= path.find(".mod") != std::string::npos &&
             text.get<std::string>().find("MODULE") != std::string::npos;
  }
  EXPECT_TRUE(scxml);
  EXPECT_TRUE(rapid);

  const json run = WaitDone(s, id);
  EXPECT_EQ(run["status"], "succeeded") << run.dump();
  EXPECT_EQ(run["outcome"], "succeeded");
  EXPECT_EQ(run["progress"], 1.0);
  EXPECT_GT(run["sim_time_s"].get<double>(), 0.0);
  EXPECT_GT(run["cycle_time_s"].get<double>(), 0.0);

  const HttpResponse report = Call(s, "GET", "/runs/" + id + "/report");
  ASSERT_EQ(report.status, 200) << report.body;
  EXPECT_EQ(report.Header("Content-Type"), "application/json");
  const json rj = Json(report);
  EXPECT_EQ(rj["outcome"], "succeeded");
  EXPECT_EQ(rj["success"], true);
  EXPECT_EQ(rj["seed"], 1);

  const std::pair<const char*, const char*> files[] = {
      {"report.json", "application/json"}, {"signals.csv", "text/csv; charset=utf-8"},
      {"forces.png", "image/png"}, {"states.png", "image/png"},
      {"report.html", "text/html; charset=utf-8"}};
  for (const auto& [name, type] : files) {
    const HttpResponse f = Call(s, "GET", "/runs/" + id + "/files/" + name);
    EXPECT_EQ(f.status, 200) << name;
    EXPECT_EQ(f.Header("Content-Type"), type) << name;
    EXPECT_FALSE(f.body.empty()) << name;
    std::ifstream in(dir / ("data/jobs/" + id + "/" + name), std::ios::binary);
    const std::string on_disk((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(f.body, on_disk) << name;  // byte for byte, binaries included
  }
  EXPECT_EQ(Call(s, "GET", "/runs/" + id + "/files/forces.png").body.substr(1, 3), "PNG");
  ExpectError(Call(s, "GET", "/runs/" + id + "/files/job.json"), 404, "name");
  const HttpResponse escaped = Call(s, "GET", "/runs/" + id + "/files/..%2F..%2Fprojects.json");
  EXPECT_EQ(escaped.status, 404) << escaped.body;  // no way out of the job folder

  // The next run of the project expects the cycle time of this one.
  const json p = Json(Call(s, "GET", "/projects/" + project));
  EXPECT_DOUBLE_EQ(p["last_cycle_time_s"].get<double>(), run["cycle_time_s"].get<double>());
  const json runs = Json(Call(s, "GET", "/runs"));
  ASSERT_EQ(runs["runs"].size(), 1u);
  EXPECT_EQ(runs["runs"][0]["id"], id);
}

TEST(ServerTest, ErrorsAreJsonNamingTheirField) {
  TempDir dir;
  Server s(Options(dir));
  ASSERT_NE(s.Start(), 0);
  ExpectError(Call(s, "GET", "/nothing/here"), 404, "path");
  ExpectError(Call(s, "GET", "/runs/r999"), 404, "id", "r999");
  ExpectError(Call(s, "GET", "/projects/nope"), 404, "id");
  const HttpResponse wrong = Call(s, "DELETE", "/projects");
  ExpectError(wrong, 405, "method");
  EXPECT_EQ(wrong.Header("Allow"), "GET, POST");
  ExpectError(Call(s, "PUT", "/runs/r1"), 405, "method");
  ExpectError(Call(s, "GET", "/generate"), 405, "method");
  ExpectError(Call(s, "POST", "/generate", "{}"), 400, "project");
  ExpectError(Call(s, "POST", "/generate", json{{"project", "nope"}}.dump()), 400, "project");

  ExpectError(Call(s, "POST", "/runs", "{not json"), 400, "body", "invalid JSON");
  ExpectError(Call(s, "POST", "/runs", "[1, 2]"), 400, "body");
  ExpectError(Call(s, "POST", "/runs", ""), 400, "body");
  ExpectError(Call(s, "POST", "/runs", "{}"), 400, "project", "project");
  ExpectError(Call(s, "POST", "/runs", R"({"project": "nope"})"), 400, "project", "nope");
  ExpectError(Call(s, "POST", "/projects", R"({"pth": "x"})"), 400, "path", "path");
  ExpectError(Call(s, "POST", "/projects", R"({"path": 3})"), 400, "path");

  const std::string project = Register(s);
  ExpectError(Call(s, "POST", "/runs", json{{"project", project}, {"seed", "one"}}.dump()), 400, "seed");
  ExpectError(Call(s, "POST", "/runs", json{{"project", project}, {"trials", -1}}.dump()), 400, "trials");

  // LoadProject's InputError: its message (file:line: field: ...) and field.
  const fs::path broken = fs::path(dir / "broken");
  fs::copy(kBoxInFixture, broken, fs::copy_options::recursive);
  {
    std::ifstream in(broken / "project.xml");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t at = text.find("<program");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 8, "<progrum");
    text.replace(text.find("</program>"), 10, "</progrum>");
    std::ofstream(broken / "project.xml") << text;
  }
  try {
    LoadProject(broken.string());
    ADD_FAILURE() << "the broken project loads";
  } catch (const InputError& e) {
    const HttpResponse r = Call(s, "POST", "/projects", json{{"path", broken.string()}}.dump());
    ExpectError(r, 400, e.field(), "project.xml");
    EXPECT_EQ(Json(r)["error"], e.what());
  }
  const HttpResponse missing = Call(s, "POST", "/projects", json{{"path", dir / "missing"}}.dump());
  EXPECT_EQ(missing.status, 400) << missing.body;
  EXPECT_NE(Json(missing)["error"].get<std::string>().find("missing"), std::string::npos) << missing.body;
  EXPECT_EQ(Json(Call(s, "GET", "/projects"))["projects"].size(), 1u);  // nothing registered
}

TEST(ServerTest, FullQueueAnswers429AndRunsCancel) {
  TempDir dir;
  ServerOptions o = Options(dir);
  o.queue_limit = 1;
  Gate gate;
  o.before_run = [&gate](const std::string& id) { gate.Enter(id); };
  Server s(o);
  ASSERT_NE(s.Start(), 0);
  const std::string project = Register(s);

  const std::string a = StartRun(s, project);
  gate.WaitEntered(a);  // the only worker holds a
  EXPECT_EQ(Json(Call(s, "GET", "/runs/" + a))["status"], "running");
  const std::string b = StartRun(s, project);
  EXPECT_EQ(Json(Call(s, "GET", "/runs/" + b))["status"], "queued");
  const HttpResponse full = Call(s, "POST", "/runs", json{{"project", project}}.dump());
  ExpectError(full, 429, "", "queue");
  EXPECT_EQ(full.Header("Retry-After"), "5");

  // Queued: dropped at once, and its place in the queue is free again.
  const HttpResponse cb = Call(s, "DELETE", "/runs/" + b);
  EXPECT_EQ(cb.status, 200) << cb.body;
  EXPECT_EQ(Json(cb)["status"], "cancelled");
  EXPECT_EQ(Json(Call(s, "GET", "/runs/" + b))["status"], "cancelled");
  const std::string c = StartRun(s, project);
  EXPECT_EQ(Json(Call(s, "DELETE", "/runs/" + c))["status"], "cancelled");

  // Running: stops at its next progress report (the executor's progress callback).
  const HttpResponse ca = Call(s, "DELETE", "/runs/" + a);
  EXPECT_EQ(ca.status, 202) << ca.body;
  EXPECT_EQ(Json(ca)["cancel_requested"], true);
  gate.Open();
  const json ra = WaitDone(s, a);
  EXPECT_EQ(ra["status"], "cancelled") << ra.dump();
  EXPECT_EQ(ra["outcome"], "cancelled");
  EXPECT_GT(ra["sim_time_s"].get<double>(), 0.0);  // it did start simulating
  EXPECT_LT(ra["sim_time_s"].get<double>(), 2.0);  // and stopped at the first report (1 s)
  ExpectError(Call(s, "GET", "/runs/" + a + "/report"), 404, "name");
  // Cancelling a finished run changes nothing.
  const HttpResponse again = Call(s, "DELETE", "/runs/" + a);
  EXPECT_EQ(again.status, 200);
  EXPECT_EQ(Json(again)["status"], "cancelled");
}

TEST(ServerTest, TokenIsCheckedOnEveryRequest) {
  TempDir dir;
  ServerOptions o = Options(dir);
  o.listen = "0.0.0.0:0";
  try {
    Server open(o);
    open.Start();
    ADD_FAILURE() << "a non-loopback address without a token starts";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--token");
  }
  o.listen = "127.0.0.1:0";
  o.token = "s3cret-token";
  Server s(o);
  ASSERT_NE(s.Start(), 0);
  for (const char* path : {"/projects", "/openapi.json", "/no/such/thing"}) {
    ExpectError(Call(s, "GET", path), 401, "Authorization");
    ExpectError(Call(s, "GET", path, "", {{"Authorization", "Bearer wrong"}}), 401, "Authorization");
    ExpectError(Call(s, "GET", path, "", {{"Authorization", "s3cret-token"}}), 401, "Authorization");
  }
  ExpectError(Call(s, "DELETE", "/projects"), 401, "Authorization");  // before 405
  const HttpHeaders auth = {{"Authorization", "Bearer s3cret-token"}};
  EXPECT_EQ(Call(s, "GET", "/projects", "", auth).status, 200);
  EXPECT_EQ(Call(s, "GET", "/openapi.json", "", auth).status, 200);
  ExpectError(Call(s, "GET", "/no/such/thing", "", auth), 404, "path");
  ExpectError(Call(s, "DELETE", "/projects", "", auth), 405, "method");
}

TEST(ServerTest, FinishedRunsSurviveARestart) {
  TempDir dir;
  std::string id, project;
  json before;
  {
    Server a(Options(dir));
    ASSERT_NE(a.Start(), 0);
    project = Register(a);
    id = StartRun(a, project);
    before = WaitDone(a, id);
    ASSERT_EQ(before["status"], "succeeded") << before.dump();
  }
  // A job the previous process was running when it died.
  const fs::path dead = fs::path(dir / "data/jobs/r7");
  fs::create_directories(dead);
  JobRecord r;
  r.id = "r7";
  r.project_id = project;
  r.status = JobStatus::kRunning;
  std::ofstream(dead / "job.json") << r.ToJson().dump();

  Server b(Options(dir));
  ASSERT_NE(b.Start(), 0);
  const json after = Json(Call(b, "GET", "/runs/" + id));
  EXPECT_EQ(after["status"], "succeeded");
  EXPECT_EQ(after["cycle_time_s"], before["cycle_time_s"]);
  EXPECT_EQ(after["files"], before["files"]);
  const HttpResponse report = Call(b, "GET", "/runs/" + id + "/report");
  ASSERT_EQ(report.status, 200) << report.body;
  EXPECT_EQ(Json(report)["outcome"], "succeeded");
  const json interrupted = Json(Call(b, "GET", "/runs/r7"));
  EXPECT_EQ(interrupted["status"], "failed");
  EXPECT_EQ(interrupted["outcome"], "interrupted");
  const json runs = Json(Call(b, "GET", "/runs"));
  ASSERT_EQ(runs["runs"].size(), 2u);
  EXPECT_EQ(runs["runs"][0]["id"], id);
  EXPECT_EQ(runs["runs"][1]["id"], "r7");
  // Projects are kept too, and new ids do not reuse old ones.
  EXPECT_EQ(Json(Call(b, "GET", "/projects/" + project))["last_cycle_time_s"], before["cycle_time_s"]);
  const std::string next = StartRun(b, project);
  EXPECT_EQ(next, "r8");
  Call(b, "DELETE", "/runs/" + next);
}

TEST(ServerTest, SkillLibrary) {
  TempDir dir;
  Server s(Options(dir));
  ASSERT_NE(s.Start(), 0);
  const json all = Json(Call(s, "GET", "/library/skills"));
  ASSERT_FALSE(all["skills"].empty());
  std::set<std::string> names;
  for (const json& k : all["skills"]) names.insert(k["name"]);
  EXPECT_TRUE(names.count("snapfit")) << all.dump();
  const json hits = Json(Call(s, "GET", "/library/skills?q=snap*"));
  ASSERT_FALSE(hits["skills"].empty());
  EXPECT_EQ(hits["skills"][0]["name"], "snapfit");
  ExpectError(Call(s, "GET", "/library/skills?q=%22oops"), 400, "q");

  const json snapfit = Json(Call(s, "GET", "/library/skills/snapfit"));
  EXPECT_FALSE(snapfit["specification"].get<std::string>().empty());
  EXPECT_FALSE(snapfit["versions"].empty());
  ExpectError(Call(s, "GET", "/library/skills/nope"), 404, "name");
  ExpectError(Call(s, "GET", "/library/skills/snapfit?version=x"), 400, "version");

  const std::string spec = R"(<?xml version="1.0"?>
<skill version="1" name="press" force_limit="30">
  <frame id="f1" xyz="0.4 0 0.05" rpy_deg="0 0 0"/>
  <tool id="tcp" xyz="0 0 0.1" rpy_deg="0 0 0"/>
  <state id="search" frame="f1" tool="tcp" timeout="5">
    <velocity dir="z" value="-10" unit="mm/s"/>
    <transition to="done"><force dir="z" ge="3" unit="N"/></transition>
  </state>
</skill>
)";
  const json add = {{"name", "press"}, {"description", "press down until contact"},
                    {"specification", spec}, {"requires", {{"arms", 1}, {"force_sensing", "ft_table"}}}};
  const HttpResponse added = Call(s, "POST", "/library/skills", add.dump());
  ASSERT_EQ(added.status, 201) << added.body;
  EXPECT_EQ(Json(added)["version"], 1);
  EXPECT_EQ(Json(added)["requires"]["force_sensing"], json::array({"ft_table"}));
  const HttpResponse same = Call(s, "POST", "/library/skills", add.dump());
  EXPECT_EQ(same.status, 200);
  EXPECT_EQ(Json(same)["added"], false);
  json no_desc = add;
  no_desc.erase("description");
  ExpectError(Call(s, "POST", "/library/skills", no_desc.dump()), 400, "description");
  json bad = add;
  bad["specification"] = "<nothing/>";
  ExpectError(Call(s, "POST", "/library/skills", bad.dump()), 400, "specification");
  bad["specification"] = spec.substr(0, spec.find("<state"));  // a <skill> without states
  ExpectError(Call(s, "POST", "/library/skills", bad.dump()), 400, "specification");
  bad = add;
  bad["requires"]["arms"] = 3;
  ExpectError(Call(s, "POST", "/library/skills", bad.dump()), 400, "requires.arms");

  const HttpResponse xml = Call(s, "GET", "/library/export?names=press");
  ASSERT_EQ(xml.status, 200) << xml.body;
  EXPECT_EQ(xml.Header("Content-Type"), "application/xml; charset=utf-8");
  EXPECT_NE(xml.body.find("<skill_library"), std::string::npos);
  EXPECT_NE(xml.body.find("name=\"press\""), std::string::npos);
  EXPECT_EQ(xml.body.find("name=\"snapfit\""), std::string::npos);
  ExpectError(Call(s, "GET", "/library/export?names=nope"), 404, "names");
}

// Names of a GET /library/skills answer, in its order.
std::vector<std::string> SkillNames(const HttpResponse& r) {
  EXPECT_EQ(r.status, 200) << r.body;
  const json j = Json(r);
  std::vector<std::string> names;
  for (const json& k : j["skills"]) names.push_back(k["name"]);
  return names;
}

TEST(ServerTest, LibrarySearchByNamePrefixParameterAndProjectStation) {
  TempDir dir;
  Server s(Options(dir));
  ASSERT_NE(s.Start(), 0);
  using Names = std::vector<std::string>;
  EXPECT_EQ(SkillNames(Call(s, "GET", "/library/skills?name=snapfit")), Names{"snapfit"});
  EXPECT_EQ(SkillNames(Call(s, "GET", "/library/skills?name=snap")), Names{});  // exact only
  EXPECT_EQ(SkillNames(Call(s, "GET", "/library/skills?prefix=snap")), (Names{"snapfit", "snapfit_irb140"}));

  // parameter: exactly the skills of the whole list that have one of that name
  const json all = Json(Call(s, "GET", "/library/skills"));
  Names with_threshold;
  for (const json& k : all["skills"])
    for (const json& p : k["parameters"])
      if (p["name"] == "contact_threshold") with_threshold.push_back(k["name"]);
  const Names got = SkillNames(Call(s, "GET", "/library/skills?parameter=contact_threshold"));
  EXPECT_EQ(got, with_threshold);
  for (const char* expected : {"box_in_fixture", "guarded_motion"})
    EXPECT_NE(std::find(got.begin(), got.end(), expected), got.end()) << expected;
  EXPECT_EQ(SkillNames(Call(s, "GET", "/library/skills?parameter=no_such_parameter")), Names{});

  // runnable_on: the whole list filtered by CanRun with the station file's capabilities
  // (LoadStationCapabilities on the file; the service takes its registered project's station)
  for (const std::string project : {"box-in-fixture", "snapfit-irb140"}) {
    const std::string id = Register(s, std::string(FC_SOURCE_DIR) + "/projects/" + project);
    const StationCapabilities caps = LoadStationCapabilities(
        std::string(FC_SOURCE_DIR) + "/projects/" + project + "/station.xml");
    Names runnable;
    for (const json& k : all["skills"]) {
      DeviceRequirements q;
      q.robot_kinds = k["requires"]["robots"].get<Names>();
      q.arms = k["requires"]["arms"];
      q.grippers = k["requires"]["grippers"].get<Names>();
      q.force_sensing = k["requires"]["force_sensing"].get<Names>();
      q.fixture = k["requires"]["fixture"];
      if (CanRun(caps, q)) runnable.push_back(k["name"]);
    }
    EXPECT_EQ(SkillNames(Call(s, "GET", "/library/skills?runnable_on=" + id)), runnable) << project;
  }
  // YuMi's cell runs the YuMi snapfit, not the IRB140's, and the IRB140's the other way round
  const Names yumi = SkillNames(Call(s, "GET", "/library/skills?runnable_on=box-in-fixture"));
  const Names irb140 = SkillNames(Call(s, "GET", "/library/skills?runnable_on=snapfit-irb140"));
  EXPECT_NE(std::find(yumi.begin(), yumi.end(), "box_in_fixture"), yumi.end());
  EXPECT_NE(std::find(yumi.begin(), yumi.end(), "snapfit"), yumi.end());
  EXPECT_EQ(std::find(yumi.begin(), yumi.end(), "snapfit_irb140"), yumi.end());
  EXPECT_NE(std::find(irb140.begin(), irb140.end(), "snapfit_irb140"), irb140.end());
  EXPECT_EQ(std::find(irb140.begin(), irb140.end(), "snapfit"), irb140.end());

  ExpectError(Call(s, "GET", "/library/skills?runnable_on=nope"), 400, "runnable_on", "no project \"nope\"");
  ExpectError(Call(s, "GET", "/library/skills?q=snap*&name=snapfit"), 400, "name", "got q and name");
  ExpectError(Call(s, "GET", "/library/skills?prefix=snap&runnable_on=box-in-fixture"), 400,
              "runnable_on", "got prefix and runnable_on");
  ExpectError(Call(s, "GET", "/library/skills?parameter="), 400, "parameter", "must not be empty");
}

TEST(ServerTest, OpenApiDocumentHasExactlyTheRegisteredRoutes) {
  TempDir dir;
  Server s(Options(dir));
  ASSERT_NE(s.Start(), 0);
  const HttpResponse r = Call(s, "GET", "/openapi.json");
  ASSERT_EQ(r.status, 200);
  EXPECT_EQ(r.body, OpenApiDocument());
  const json doc = Json(r);
  EXPECT_EQ(doc["openapi"].get<std::string>().substr(0, 2), "3.");
  std::set<std::pair<std::string, std::string>> documented;
  for (const auto& [path, item] : doc["paths"].items())
    for (const auto& [method, operation] : item.items()) {
      std::string m = method;
      for (char& c : m) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
      documented.emplace(m, path);
      EXPECT_TRUE(operation.contains("responses")) << m << " " << path;
    }
  const auto reg = s.registered_routes();
  const std::set<std::pair<std::string, std::string>> registered(reg.begin(), reg.end());
  EXPECT_EQ(registered.size(), reg.size());  // no route twice
  for (const auto& route : registered) EXPECT_TRUE(documented.count(route)) << "undocumented: " << route.first << " " << route.second;
  for (const auto& route : documented) EXPECT_TRUE(registered.count(route)) << "not served: " << route.first << " " << route.second;
  EXPECT_EQ(registered.size(), std::size(kRoutes));
  // Every documented route answers something other than 404/405 (it is really routed).
  for (const auto& [method, path] : documented) {
    std::string concrete = path;
    for (size_t b; (b = concrete.find('{')) != std::string::npos;)
      concrete.replace(b, concrete.find('}', b) - b + 1, "x");
    const int status = Call(s, method, concrete, method == "POST" ? "{}" : "").status;
    EXPECT_NE(status, 405) << method << " " << concrete;
    if (path.find('{') == std::string::npos) {
      EXPECT_NE(status, 404) << method << " " << concrete;
    }
  }
}

}  // namespace
}  // namespace fc
