#include "mortar/studio/server.hpp"

#include <httplib.h>

#include <atomic>
#include <chrono>
#include <random>
#include <thread>

#include "access.hpp"
#include "http_connections.hpp"
#include "mortar/studio/errors.hpp"

namespace mortar::studio {

bool is_loopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host == "[::1]" || host.rfind("127.", 0) == 0;
}

std::string new_token() {
  // 128 bits from the kernel's random source.
  std::random_device rd("/dev/urandom");
  static const char* kHex = "0123456789abcdef";
  std::string t;
  for (int i = 0; i < 8; ++i) {
    const unsigned v = rd();
    for (int k = 0; k < 4; ++k) t += kHex[(v >> (4 * k)) & 0xF];
  }
  return t;
}

struct Server::Impl {
  Studio* studio;
  ServerOptions options;
  internal::GuardedServer http{internal::ConnectionLimits{}};
  internal::AccessPolicy policy;
  int port = -1;
  // A stop may come before the listening loop is running, when httplib would ignore it: these
  // flags (sequentially consistent) make sure that either run() sees the stop or stop() sees run().
  std::atomic<bool> stop_requested{false}, run_started{false}, run_done{false};
};

namespace {

void answer(Studio& studio, const internal::AccessPolicy& policy, const httplib::Request& req,
            httplib::Response& res) {
  internal::RequestHead head{req.method,
                             req.path,
                             req.get_header_value("Host"),
                             req.get_header_value("Origin"),
                             req.get_header_value("Sec-Fetch-Site"),
                             req.get_header_value("Content-Type"),
                             req.get_header_value("X-Mortar-Token"),
                             req.get_header_value("Authorization")};
  if (const auto refused = internal::check_access(head, policy)) {
    res.status = http_error(refused->kind).status;
    res.set_content(error_body(refused->kind, refused->message), "application/json; charset=utf-8");
    return;
  }
  Request r{req.method, req.path, req.body, {}, {}};
  for (const auto& [k, v] : req.params) r.query.emplace(k, v);
  for (const char* h : {"Accept-Encoding", "If-None-Match"}) {
    if (req.has_header(h)) {
      std::string name = h;
      for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      r.headers.emplace(std::move(name), req.get_header_value(h));
    }
  }
  Response out = studio.handle(r);
  res.status = out.status;
  for (const auto& [k, v] : out.headers) res.set_header(k, v);
  res.set_content(std::move(out.body), out.content_type);
}

}  // namespace

Server::Server(Studio& studio, ServerOptions options) : impl_(std::make_unique<Impl>()) {
  impl_->studio = &studio;
  impl_->options = std::move(options);
  httplib::Server& h = impl_->http;
  // Every method and path goes to the studio, which routes, checks methods and answers errors;
  // first the access rules (access.hpp) decide whether it may.
  const auto handler = [s = &studio, p = &impl_->policy](const httplib::Request& req, httplib::Response& res) {
    answer(*s, *p, req, res);
  };
  h.Get(".*", handler);
  h.Post(".*", handler);
  h.Put(".*", handler);
  h.Patch(".*", handler);
  h.Delete(".*", handler);
  h.Options(".*", handler);
  // Bodies above the limit are refused while being read (413), not buffered whole.
  h.set_payload_max_length(studio.config().max_body_bytes);
  // The HTTP layer's own refusals, in the API's error shape.
  h.set_error_handler(httplib::Server::HandlerWithResponse([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
    if (res.status == 400 && internal::request_timed_out()) res.status = 408;
    const std::string type = req.get_header_value("Content-Type");
    if (res.status == 400 && type.rfind("multipart/", 0) == 0) res.status = 415;  // httplib refused the form
    const ApiErrorKind kind = api_error_kind_for_status(res.status);
    std::string message = "The request could not be read.";
    if (res.status == 413) message = "The request body is too large.";
    if (res.status == 414) message = "The address is too long (at most 8192 bytes are read).";
    if (res.status == 408) message = "The request did not arrive whole in time (10 s from its first byte).";
    if (res.status == 415) message = "The body is '" + type.substr(0, type.find(';')) +
                                     "': send it as JSON with 'Content-Type: application/json'.";
    if (res.status == 404) message = "There is no page at '" + req.path + "'.";
    if (res.status == 405) message = "This address does not take " + req.method + ".";
    if (res.status == 400) message = "The request is malformed: check the request line, headers and body.";
    res.set_content(error_body(kind, message), "application/json; charset=utf-8");
    return httplib::Server::HandlerResponse::Handled;
  }));
  h.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
    res.status = 500;
    res.set_content(error_body(ApiErrorKind::kInternal, "Something went wrong inside mortar (please report it)."),
                    "application/json; charset=utf-8");
  });
  // Connections: workers, deadlines and a per-address budget (http_connections.hpp).
}

Server::~Server() { stop(); }

std::string Server::serve_bytes(const std::string& request_bytes) {
  if (impl_->policy.hosts.empty() && impl_->policy.token.empty()) {
    impl_->policy = internal::access_policy(impl_->options.host, impl_->options.port, impl_->options.token);
  }
  return impl_->http.serve_bytes(request_bytes);
}

Expected<int> Server::bind() {
  const ServerOptions& o = impl_->options;
  const int port = o.port == 0 ? impl_->http.bind_to_any_port(o.host)
                               : (impl_->http.bind_to_port(o.host, o.port) ? o.port : -1);
  if (port < 0) {
    return Error(ErrorCode::kUnavailable,
                 "Cannot listen on " + o.host + ":" + std::to_string(o.port) +
                     ": the port is in use or the address is not on this machine. Try another --port (0 picks a free one).");
  }
  impl_->port = port;
  impl_->policy = internal::access_policy(o.host, port, o.token);
  return port;
}

mortar::Status Server::run() {
  if (impl_->port < 0) return Error(ErrorCode::kUsage, "The server was not bound to a port.");
  impl_->run_started = true;
  const bool listened = impl_->stop_requested || impl_->http.listen_after_bind();
  impl_->run_done = true;
  if (!listened) {
    return Error(ErrorCode::kUnavailable, "The server stopped listening on port " + std::to_string(impl_->port) + ".");
  }
  return Ok{};
}

void Server::stop() {
  if (!impl_) return;
  impl_->stop_requested = true;
  // run() may be between its check and the start of httplib's loop: wait (briefly) for the loop.
  while (impl_->run_started && !impl_->run_done) {
    if (impl_->http.is_running()) {
      impl_->http.stop();
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

}  // namespace mortar::studio
