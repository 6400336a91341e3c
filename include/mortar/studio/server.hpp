#pragma once
// The studio over HTTP (cpp-httplib): every request goes to Studio::handle(), which answers it
// whole; the HTTP layer's own refusals (an oversized body, a bad request line) get the same
// JSON error shape. Loopback by default; the caller decides whether another address is allowed.
// Before the API: the access rules (src/studio/access.hpp: Host names, Origin, JSON bodies, the
// token beyond loopback); around it: deadlines and a connection budget per client address
// (src/studio/http_connections.hpp), so slow clients cannot starve the rest.
#include <memory>
#include <string>

#include "mortar/core/expected.hpp"
#include "mortar/studio/studio.hpp"

namespace mortar::studio {

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 8080;  // 0: an ephemeral port, chosen by the system
  // Required on every /api request when not empty (X-Mortar-Token or Authorization: Bearer);
  // give one (new_token()) whenever the host is not loopback.
  std::string token;
};

// True for 127.0.0.1, ::1, localhost and the rest of 127.0.0.0/8.
bool is_loopback(const std::string& host);
// A fresh random token (32 hex digits, 128 bits).
std::string new_token();

class Server {
 public:
  Server(Studio& studio, ServerOptions options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  // Binds the socket; the port it got, or why it could not ("port 8080 is in use …").
  Expected<int> bind();
  // Serves requests until stop() (blocking). bind() first.
  mortar::Status run();
  // Stops serving (from any thread); run() returns.
  void stop();

  // Serves one connection's bytes held in memory, as from 127.0.0.1 to options.host:port, and
  // returns what the server wrote back: the whole HTTP layer without a socket (tests, fuzzing).
  std::string serve_bytes(const std::string& request_bytes);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mortar::studio
