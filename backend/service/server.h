#pragma once
// `forcecell serve`: the HTTP JSON API of the backend (DESIGN.md "Service"), on QtHttpServer
// in a thread of its own. Routes are in routes.h and documented in openapi.json. Runs are
// jobs on a worker pool (jobs.h) kept under the data folder, so a restarted service lists
// them and serves their reports. Loopback by default; a non-loopback address needs a token,
// which is then checked on every request (Authorization: Bearer <token>).
//
// Every error is {"error": message, "field": field}: 400 bad body (the field named), 401,
// 404 unknown resource, 405 wrong method, 429 queue full, 501 not yet implemented.
//
// No Qt type appears here: the CLI and the tests include it without Qt.

#include <cstdint>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace fc {

struct ServerOptions {
  std::string listen = "127.0.0.1:8765";  // HOST:PORT; port 0: any free port
  std::string library_path;               // "" : DefaultLibraryPath()
  int workers = 1;                        // run jobs at once
  size_t queue_limit = 16;                // queued jobs at most; more: 429
  std::string data_dir;                   // "" : DefaultServiceDataDir()
  std::string token;                      // required for a non-loopback address
  // Tests: called on a worker after a job is marked running, before it runs.
  std::function<void(const std::string& job_id)> before_run;
};

// $XDG_DATA_HOME/forcecell/service, else ~/.local/share/forcecell/service.
std::string DefaultServiceDataDir();
// The token in a file (surrounding white space dropped); InputError when empty or unreadable.
std::string ReadTokenFile(const std::string& path);

class Server {
 public:
  explicit Server(ServerOptions options);
  ~Server();  // Stop()
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  // Opens the data folder and the library, starts the workers and listens. Returns the
  // port. InputError (field "--listen", "--token", "--data", "--library") when it cannot.
  uint16_t Start();
  // Stops listening, then the workers (running jobs end failed "interrupted").
  void Stop();
  uint16_t port() const;
  std::string url() const;  // "http://127.0.0.1:PORT"
  // (method, OpenAPI path) of every route registered with the HTTP server.
  std::vector<std::pair<std::string, std::string>> registered_routes() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

// The `serve` command: starts a Server and runs until SIGINT or SIGTERM. Prints where it
// listens on `log`. Returns the exit code.
int ServeUntilSignal(const ServerOptions& options, std::ostream& log);

}  // namespace fc
