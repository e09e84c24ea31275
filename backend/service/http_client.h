#pragma once
// A minimal blocking HTTP/1.1 client over a TCP socket: one request per connection, bodies
// by Content-Length. Enough for `forcecell run --service` and the service tests; no TLS.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace fc {

struct HttpUrl {
  std::string host = "127.0.0.1";
  uint16_t port = 80;
  std::string base;  // path prefix without a trailing slash ("" or "/api")
};
// "http://HOST[:PORT][/PREFIX]"; InputError naming `field` otherwise.
HttpUrl ParseHttpUrl(const std::string& url, const std::string& field);

using HttpHeaders = std::vector<std::pair<std::string, std::string>>;

struct HttpResponse {
  int status = 0;
  HttpHeaders headers;  // names as sent
  std::string body;
  std::string Header(const std::string& name) const;  // case-insensitive; "" when absent
};

// Sends one request (body with Content-Type application/json when not empty) and reads the
// whole response. std::runtime_error when the server cannot be reached or answers garbage.
HttpResponse HttpRequest(const HttpUrl& url, const std::string& method, const std::string& path,
                         const std::string& body = "", const HttpHeaders& headers = {},
                         int timeout_s = 60);

}  // namespace fc
