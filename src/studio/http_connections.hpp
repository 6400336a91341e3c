#pragma once
// How the studio serves its connections, on top of cpp-httplib 0.11 (whose own loop waits for
// every byte with a timeout that each byte restarts, so eight clients sending a byte a second
// hold its eight threads for ever): a request must arrive whole within a deadline counted from
// its first byte, a response must be taken within another, one client address may hold only a
// share of the worker threads, and the workers are more than the browsers of a team need.
// httplib parses and routes as before: only the socket loop and the stream are ours.
#include <httplib.h>

#include <chrono>
#include <map>
#include <mutex>
#include <string>

namespace mortar::studio::internal {

struct ConnectionLimits {
  std::size_t workers = 32;            // threads serving connections
  std::size_t per_client = 16;         // connections one address may hold at once
  std::chrono::seconds request_deadline{10};  // from a request's first byte to its last
  std::chrono::seconds response_deadline{30}; // for the client to take the whole answer
  std::chrono::seconds keep_alive{5};         // an idle connection is closed after this
  std::size_t keep_alive_requests = 100;
};

// True while the request being answered on this thread ran out of time before it was whole (its
// error answer is then 408, not httplib's 400).
bool request_timed_out();

class GuardedServer : public httplib::Server {
 public:
  explicit GuardedServer(ConnectionLimits limits);

  // Serves one connection held in memory (the bytes a client sent) and returns what the server
  // wrote back, as from 127.0.0.1; for tests and fuzzing.
  std::string serve_bytes(const std::string& request_bytes);

 private:
  bool process_and_close_socket(socket_t sock) override;
  bool admit(const std::string& address);
  void leave(const std::string& address);

  ConnectionLimits limits_;
  std::mutex mutex_;
  std::map<std::string, std::size_t> per_address_;
};

}  // namespace mortar::studio::internal
