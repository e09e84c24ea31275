// End-to-end: `forcecell serve` as its own process, driven over plain HTTP on loopback: the
// stock box-in-fixture project registered, two runs at once on two workers, their reports
// and plots, the library export, errors, and a clean exit on SIGTERM; and `forcecell run
// --service` as a client process of it. The port is the one the server prints (it listens on
// port 0: any free port).

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <thread>

#include "backend/service/http_client.h"
#include "tests/support/http_json.h"

namespace fc {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

const std::string kBoxInFixture = std::string(FC_SOURCE_DIR) + "/projects/box-in-fixture";

// Bounds that only keep a broken service from hanging the suite; nothing is asserted about
// how long anything takes.
constexpr auto kStartTimeout = std::chrono::seconds(60);
constexpr auto kRunTimeout = std::chrono::seconds(120);
constexpr auto kExitTimeout = std::chrono::seconds(60);

bool Done(const std::string& status) {
  return status == "succeeded" || status == "failed" || status == "cancelled";
}

using fc::test::Json;

// True when a TCP connection to 127.0.0.1:port is accepted.
bool Accepts(uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return false;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const bool ok = ::connect(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0;
  ::close(fd);
  return ok;
}

class ServeProcessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("fc-serve-process-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }

  void TearDown() override {
    if (pid_ > 0) {  // a failed test left the server running
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (out_fd_ >= 0) ::close(out_fd_);
    fs::remove_all(dir_);
  }

  // Starts `forcecell serve` on port 0 with its stdout on a pipe; returns the port it
  // prints, 0 when it printed none in time.
  uint16_t StartServer() {
    int out[2];
    if (::pipe(out) != 0) return 0;
    const std::string data = (dir_ / "data").string();
    const std::string library = (dir_ / "lib.db").string();
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(out[1], STDOUT_FILENO);
      ::close(out[0]);
      ::close(out[1]);
      ::execl(FC_CLI_PATH, FC_CLI_PATH, "serve", "--listen", "127.0.0.1:0", "--workers", "2",
              "--data", data.c_str(), "--library", library.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(out[1]);
    if (pid_ < 0) {
      ::close(out[0]);
      return 0;
    }
    out_fd_ = out[0];
    // "forcecell serve: listening on http://127.0.0.1:PORT (...)"
    const std::regex listening(R"(listening on http://127\.0\.0\.1:(\d+))");
    const auto deadline = Clock::now() + kStartTimeout;
    while (Clock::now() < deadline) {
      std::smatch m;
      if (std::regex_search(output_, m, listening)) return static_cast<uint16_t>(std::stoi(m[1]));
      if (!ReadOutput(500)) break;  // the server closed its stdout: it has died
    }
    return 0;
  }

  // Reads what the server printed for up to timeout_ms; false at end of file.
  bool ReadOutput(int timeout_ms) {
    pollfd p{out_fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return true;
    char buf[4096];
    const ssize_t n = ::read(out_fd_, buf, sizeof buf);
    if (n <= 0) return false;
    output_.append(buf, static_cast<size_t>(n));
    return true;
  }

  // Sends SIGTERM and waits for the exit; the wait status, -1 when it did not exit in time.
  int Terminate() {
    ::kill(pid_, SIGTERM);
    const auto deadline = Clock::now() + kExitTimeout;
    while (Clock::now() < deadline) {
      int status = 0;
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        pid_ = -1;
        while (ReadOutput(100)) {
        }
        return status;
      }
      if (r < 0) return -1;
      ReadOutput(100);  // keeps the pipe drained so the server's last line cannot block it
    }
    return -1;
  }

  HttpResponse Call(const std::string& method, const std::string& path, const std::string& body = "") {
    return HttpRequest(url_, method, path, body);
  }

  // Runs `forcecell ARGS...` as its own process, stdout and stderr into *output; its wait
  // status, -1 when it did not exit within kRunTimeout (it is killed then).
  int RunClient(const std::vector<std::string>& args, std::string* output) {
    const std::string log = (dir_ / "client.txt").string();
    std::vector<char*> argv = {const_cast<char*>(FC_CLI_PATH)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const pid_t pid = ::fork();
    if (pid == 0) {
      FILE* f = std::fopen(log.c_str(), "w");
      if (f == nullptr) ::_exit(126);
      ::dup2(::fileno(f), STDOUT_FILENO);
      ::dup2(::fileno(f), STDERR_FILENO);
      ::execv(FC_CLI_PATH, argv.data());
      ::_exit(127);
    }
    if (pid < 0) return -1;
    int status = -1;
    const auto deadline = Clock::now() + kRunTimeout;
    while (::waitpid(pid, &status, WNOHANG) == 0) {
      if (Clock::now() > deadline) {
        ::kill(pid, SIGKILL);
        ::waitpid(pid, nullptr, 0);
        status = -1;
        break;
      }
      // keeps the server's stdout pipe drained meanwhile (and waits)
      if (!ReadOutput(100)) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    std::ifstream in(log);
    output->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    return status;
  }

  // Polls GET /runs/{id} until the run has finished; the last answer.
  json WaitDone(const std::string& id) {
    const auto deadline = Clock::now() + kRunTimeout;
    json j;
    while (Clock::now() < deadline) {
      j = Json(Call("GET", "/runs/" + id));
      if (Done(j.value("status", ""))) return j;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    ADD_FAILURE() << "run " << id << " did not finish: " << j.dump();
    return j;
  }

  fs::path dir_;
  pid_t pid_ = -1;
  int out_fd_ = -1;
  std::string output_;  // the server's stdout so far
  HttpUrl url_;
};

TEST_F(ServeProcessTest, TwoConcurrentRunsReportsLibraryErrorsAndSigterm) {
  const uint16_t port = StartServer();
  ASSERT_NE(port, 0) << "no port printed; stdout: " << output_;
  url_.port = port;
  bool accepted = false;
  for (int i = 0; i < 100 && !accepted; ++i) {
    accepted = Accepts(port);
    if (!accepted) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(accepted) << "port " << port << " accepts no connection";

  const HttpResponse reg = Call("POST", "/projects", json{{"path", kBoxInFixture}}.dump());
  ASSERT_TRUE(reg.status == 201 || reg.status == 200) << reg.status << " " << reg.body;
  const std::string project = Json(reg).value("id", "");
  ASSERT_FALSE(project.empty()) << reg.body;

  // Both started before either is polled: with --workers 2 they run at the same time.
  std::string ids[2];
  for (int k = 0; k < 2; ++k) {
    const HttpResponse r = Call("POST", "/runs", json{{"project", project}, {"seed", k + 1}}.dump());
    ASSERT_EQ(r.status, 202) << r.body;
    ids[k] = Json(r).value("id", "");
    ASSERT_FALSE(ids[k].empty()) << r.body;
  }
  ASSERT_NE(ids[0], ids[1]);

  json reports[2];
  for (int k = 0; k < 2; ++k) {
    const json run = WaitDone(ids[k]);
    EXPECT_EQ(run.value("status", ""), "succeeded") << run.dump();
    const HttpResponse report = Call("GET", "/runs/" + ids[k] + "/report");
    ASSERT_EQ(report.status, 200) << report.body;
    reports[k] = Json(report);
    EXPECT_EQ(reports[k].value("outcome", ""), "succeeded") << report.body;
    EXPECT_EQ(reports[k].value("seed", 0), k + 1) << report.body;

    const HttpResponse png = Call("GET", "/runs/" + ids[k] + "/files/states.png");
    ASSERT_EQ(png.status, 200) << png.body.substr(0, 200);
    EXPECT_EQ(png.Header("Content-Type"), "image/png");
    EXPECT_EQ(png.body.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  }
  EXPECT_NE(reports[0].value("seed", 0), reports[1].value("seed", 0));

  // The library of --library, created on first use and seeded with the stock skills.
  const HttpResponse xml = Call("GET", "/library/export");
  ASSERT_EQ(xml.status, 200) << xml.body;
  EXPECT_EQ(xml.Header("Content-Type"), "application/xml; charset=utf-8");
  EXPECT_NE(xml.body.find("<skill_library version=\"1\">"), std::string::npos) << xml.body.substr(0, 300);
  EXPECT_NE(xml.body.find("name=\"snapfit\""), std::string::npos);

  const HttpResponse bad = Call("POST", "/runs", "{not json");
  EXPECT_EQ(bad.status, 400) << bad.body;
  EXPECT_EQ(Json(bad).value("field", ""), "body") << bad.body;
  const HttpResponse unknown = Call("GET", "/nothing/here");
  EXPECT_EQ(unknown.status, 404) << unknown.body;
  EXPECT_EQ(Json(unknown).value("field", ""), "path") << unknown.body;

  const int status = Terminate();
  ASSERT_NE(status, -1) << "no exit within the bound after SIGTERM";
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal " << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_NE(output_.find("stopping (SIGTERM)"), std::string::npos) << output_;
}

TEST_F(ServeProcessTest, RunWithServiceIsAClientThatFetchesTheReport) {
  const uint16_t port = StartServer();
  ASSERT_NE(port, 0) << "no port printed; stdout: " << output_;
  url_.port = port;
  const std::string service = "http://127.0.0.1:" + std::to_string(port);
  const fs::path out = dir_ / "client-out";

  std::string log;
  const int status = RunClient({"run", kBoxInFixture, "--out", out.string(), "--service", service}, &log);
  ASSERT_NE(status, -1) << "the client did not exit within the bound; output:\n" << log;
  ASSERT_TRUE(WIFEXITED(status)) << log;
  EXPECT_EQ(WEXITSTATUS(status), 0) << log;
  for (const char* name : {"report.json", "report.html", "signals.csv"})
    EXPECT_TRUE(fs::exists(out / name) && fs::file_size(out / name) > 0) << name << " not fetched; output:\n" << log;

  // the run the client started, as the service reports it: the same outcome and cycle time
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(service: run (\S+) of box-in-fixture on )"))) << log;
  EXPECT_NE(log.find(" on " + service), std::string::npos) << log;
  const json run = Json(Call("GET", "/runs/" + m[1].str()));
  EXPECT_EQ(run.value("status", ""), "succeeded") << run.dump();
  std::ifstream in(out / "report.json");
  const json report = json::parse(in, nullptr, false);
  ASSERT_FALSE(report.is_discarded()) << "report.json is not JSON";
  EXPECT_EQ(report.value("outcome", ""), "succeeded") << report.dump().substr(0, 400);
  EXPECT_EQ(report.value("seed", 0), 1);  // forcecell run's default seed
  ASSERT_TRUE(report.contains("cycle_time_s") && run.contains("cycle_time_s"));
  EXPECT_GT(report["cycle_time_s"].get<double>(), 0.0);
  EXPECT_EQ(report["cycle_time_s"].get<double>(), run["cycle_time_s"].get<double>());

  // nothing listens on port 1: a non-zero exit naming the URL
  log.clear();
  const int refused = RunClient({"run", kBoxInFixture, "--out", (dir_ / "refused").string(), "--service",
                                 "http://127.0.0.1:1"},
                                &log);
  ASSERT_NE(refused, -1) << log;
  ASSERT_TRUE(WIFEXITED(refused)) << log;
  EXPECT_NE(WEXITSTATUS(refused), 0) << log;
  EXPECT_NE(log.find("http://127.0.0.1:1"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir_ / "refused" / "report.json"));

  const int term = Terminate();
  ASSERT_NE(term, -1) << "no exit within the bound after SIGTERM";
  EXPECT_TRUE(WIFEXITED(term) && WEXITSTATUS(term) == 0);
}

}  // namespace
}  // namespace fc
