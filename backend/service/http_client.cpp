#include "backend/service/http_client.h"

#include <netdb.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "station/errors.h"

namespace fc {
namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// Closes the socket on every path out.
class Socket {
 public:
  explicit Socket(int fd) : fd_(fd) {}
  ~Socket() {
    if (fd_ >= 0) ::close(fd_);
  }
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;
  int fd() const { return fd_; }

 private:
  int fd_;
};

int Connect(const HttpUrl& url, int timeout_s) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const std::string port = std::to_string(url.port);
  const int rc = ::getaddrinfo(url.host.c_str(), port.c_str(), &hints, &found);
  if (rc != 0)
    throw std::runtime_error("cannot resolve " + url.host + ": " + ::gai_strerror(rc));
  int fd = -1;
  int err = 0;
  for (addrinfo* a = found; a != nullptr && fd < 0; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype, a->ai_protocol);
    if (fd < 0) continue;
    timeval tv{timeout_s, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
    if (::connect(fd, a->ai_addr, a->ai_addrlen) != 0) {
      err = errno;
      ::close(fd);
      fd = -1;
    }
  }
  ::freeaddrinfo(found);
  if (fd < 0)
    throw std::runtime_error("cannot connect to http://" + url.host + ":" + port + ": " +
                             std::strerror(err));
  return fd;
}

}  // namespace

HttpUrl ParseHttpUrl(const std::string& text, const std::string& field) {
  const std::string scheme = "http://";
  if (text.rfind(scheme, 0) != 0)
    throw InputError("command line", 0, field, "\"" + text + "\": expected http://HOST[:PORT]");
  std::string rest = text.substr(scheme.size());
  HttpUrl url;
  const size_t slash = rest.find('/');
  if (slash != std::string::npos) {
    url.base = rest.substr(slash);
    rest.resize(slash);
    while (!url.base.empty() && url.base.back() == '/') url.base.pop_back();
  }
  std::string host = rest;
  const size_t colon = rest.rfind(':');
  if (colon != std::string::npos && rest.find(']', colon) == std::string::npos) {
    host = rest.substr(0, colon);
    const std::string port = rest.substr(colon + 1);
    const bool digits = !port.empty() && port.size() <= 5 &&
                        std::all_of(port.begin(), port.end(), [](char c) { return c >= '0' && c <= '9'; });
    if (!digits || std::stoi(port) == 0 || std::stoi(port) > 65535)
      throw InputError("command line", 0, field, "\"" + text + "\": bad port");
    url.port = static_cast<uint16_t>(std::stoi(port));
  }
  if (host.size() > 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
  if (host.empty()) throw InputError("command line", 0, field, "\"" + text + "\": no host");
  url.host = host;
  return url;
}

std::string HttpResponse::Header(const std::string& name) const {
  const std::string want = Lower(name);
  for (const auto& [k, v] : headers)
    if (Lower(k) == want) return v;
  return "";
}

HttpResponse HttpRequest(const HttpUrl& url, const std::string& method, const std::string& path,
                         const std::string& body, const HttpHeaders& headers, int timeout_s) {
  Socket sock(Connect(url, timeout_s));
  std::string req = method + " " + url.base + path + " HTTP/1.1\r\nHost: " + url.host + ":" +
                    std::to_string(url.port) + "\r\nConnection: close\r\nAccept: */*\r\n";
  if (!body.empty() || method == "POST")
    req += "Content-Type: application/json\r\nContent-Length: " + std::to_string(body.size()) + "\r\n";
  for (const auto& [k, v] : headers) req += k + ": " + v + "\r\n";
  req += "\r\n" + body;
  for (size_t sent = 0; sent < req.size();) {
    const ssize_t n = ::send(sock.fd(), req.data() + sent, req.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) throw std::runtime_error(std::string("cannot send the request: ") + std::strerror(errno));
    sent += static_cast<size_t>(n);
  }
  std::string in;
  size_t header_end = std::string::npos;
  long content_length = -1;
  HttpResponse r;
  char buf[16384];
  for (;;) {
    if (header_end != std::string::npos && content_length >= 0 &&
        in.size() >= header_end + 4 + static_cast<size_t>(content_length))
      break;
    const ssize_t n = ::recv(sock.fd(), buf, sizeof buf, 0);
    if (n < 0) throw std::runtime_error(std::string("no answer from the service: ") + std::strerror(errno));
    if (n == 0) break;
    in.append(buf, static_cast<size_t>(n));
    if (header_end == std::string::npos && (header_end = in.find("\r\n\r\n")) != std::string::npos) {
      // Status line and headers.
      const std::string head = in.substr(0, header_end);
      size_t line_end = head.find("\r\n");
      const std::string status_line = head.substr(0, line_end);
      if (status_line.rfind("HTTP/1.", 0) != 0 || status_line.size() < 12)
        throw std::runtime_error("not an HTTP answer: " + status_line);
      r.status = std::stoi(status_line.substr(9, 3));
      while (line_end != std::string::npos) {
        const size_t next = head.find("\r\n", line_end + 2);
        const std::string line = head.substr(line_end + 2, next == std::string::npos ? std::string::npos : next - line_end - 2);
        const size_t colon = line.find(':');
        if (colon != std::string::npos) {
          std::string v = line.substr(colon + 1);
          v.erase(0, v.find_first_not_of(' '));
          r.headers.emplace_back(line.substr(0, colon), v);
        }
        line_end = next;
      }
      if (Lower(r.Header("Transfer-Encoding")) == "chunked")
        throw std::runtime_error("chunked answers are not supported");
      const std::string cl = r.Header("Content-Length");
      if (!cl.empty()) content_length = std::stol(cl);
    }
  }
  if (header_end == std::string::npos) throw std::runtime_error("the service closed the connection without an answer");
  r.body = in.substr(header_end + 4);
  if (content_length >= 0 && r.body.size() > static_cast<size_t>(content_length)) r.body.resize(content_length);
  if (content_length >= 0 && r.body.size() < static_cast<size_t>(content_length))
    throw std::runtime_error("the answer ended early");
  return r;
}

}  // namespace fc
