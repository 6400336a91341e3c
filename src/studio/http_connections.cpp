#include "http_connections.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>

#include "mortar/studio/errors.hpp"

namespace mortar::studio::internal {

namespace {

using Clock = std::chrono::steady_clock;

// Set while the request being served on this thread ran out of time (see request_timed_out()).
thread_local bool t_timed_out = false;

// Milliseconds until `t`, at least 0, at most `cap`.
int ms_until(Clock::time_point t, std::chrono::milliseconds cap) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(t - Clock::now());
  return static_cast<int>(std::clamp(left, std::chrono::milliseconds(0), cap).count());
}

bool wait_for(socket_t sock, short events, int timeout_ms) {
  pollfd p{sock, events, 0};
  int n;
  do {
    n = ::poll(&p, 1, timeout_ms);
  } while (n < 0 && errno == EINTR);
  return n > 0 && (p.revents & (events | POLLHUP | POLLERR)) != 0;
}

void address_of(socket_t sock, bool peer, std::string& ip, int& port) {
  sockaddr_storage a{};
  socklen_t len = sizeof a;
  const int r = peer ? ::getpeername(sock, reinterpret_cast<sockaddr*>(&a), &len)
                     : ::getsockname(sock, reinterpret_cast<sockaddr*>(&a), &len);
  ip.clear();
  port = -1;
  if (r != 0) return;
  char buf[INET6_ADDRSTRLEN] = {};
  if (a.ss_family == AF_INET) {
    const auto* v4 = reinterpret_cast<const sockaddr_in*>(&a);
    ::inet_ntop(AF_INET, &v4->sin_addr, buf, sizeof buf);
    port = ntohs(v4->sin_port);
  } else if (a.ss_family == AF_INET6) {
    const auto* v6 = reinterpret_cast<const sockaddr_in6*>(&a);
    ::inet_ntop(AF_INET6, &v6->sin6_addr, buf, sizeof buf);
    port = ntohs(v6->sin6_port);
  }
  ip = buf;
}

// A socket whose reads must all be done by one deadline (the request's) and whose writes by
// another (the response's, counted from the first write).
class DeadlineStream final : public httplib::Stream {
 public:
  DeadlineStream(socket_t sock, const ConnectionLimits& limits)
      : sock_(sock), limits_(limits), read_by_(Clock::now() + limits.request_deadline) {}

  bool is_readable() const override { return wait_for(sock_, POLLIN, ms_until(read_by_, kSlice)); }
  bool is_writable() const override {
    return wait_for(sock_, POLLOUT, ms_until(write_by(), std::chrono::milliseconds(limits_.response_deadline)));
  }
  ssize_t read(char* ptr, size_t size) override {
    if (!is_readable()) {
      // Nothing came in time (the deadline, whatever the poll's rounding): the request is over.
      timed_out_ = true;
      t_timed_out = true;
      return -1;
    }
    ssize_t n;
    do {
      n = ::recv(sock_, ptr, size, 0);
    } while (n < 0 && errno == EINTR);
    return n;
  }
  ssize_t write(const char* ptr, size_t size) override {
    if (!write_started_) {
      write_started_ = true;
      write_by_ = Clock::now() + limits_.response_deadline;
    }
    if (!is_writable()) return -1;
    ssize_t n;
    do {
      n = ::send(sock_, ptr, size, MSG_NOSIGNAL);
    } while (n < 0 && errno == EINTR);
    return n;
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override { address_of(sock_, true, ip, port); }
  void get_local_ip_and_port(std::string& ip, int& port) const override { address_of(sock_, false, ip, port); }
  socket_t socket() const override { return sock_; }

  bool timed_out() const { return timed_out_; }

 private:
  static constexpr std::chrono::milliseconds kSlice{60000};
  Clock::time_point write_by() const { return write_started_ ? write_by_ : Clock::now() + limits_.response_deadline; }

  socket_t sock_;
  const ConnectionLimits& limits_;
  Clock::time_point read_by_;
  mutable bool timed_out_ = false;
  bool write_started_ = false;
  Clock::time_point write_by_{};
};

// One connection's bytes in memory (serve_bytes).
class MemoryStream final : public httplib::Stream {
 public:
  explicit MemoryStream(const std::string& in) : in_(in) {}
  bool is_readable() const override { return at_ < in_.size(); }
  bool is_writable() const override { return true; }
  ssize_t read(char* ptr, size_t size) override {
    if (at_ >= in_.size()) return 0;
    const std::size_t n = std::min(size, in_.size() - at_);
    std::copy_n(in_.data() + at_, n, ptr);
    at_ += n;
    return static_cast<ssize_t>(n);
  }
  ssize_t write(const char* ptr, size_t size) override {
    out_.append(ptr, size);
    return static_cast<ssize_t>(size);
  }
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    ip = "127.0.0.1";
    port = 40000;
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    ip = "127.0.0.1";
    port = 8080;
  }
  socket_t socket() const override { return INVALID_SOCKET; }
  bool exhausted() const { return at_ >= in_.size(); }
  const std::string& out() const { return out_; }

 private:
  const std::string& in_;
  std::size_t at_ = 0;
  std::string out_;
};

void send_all(socket_t sock, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    if (!wait_for(sock, POLLOUT, 2000)) return;
    const ssize_t n = ::send(sock, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

std::string busy_response() {
  const std::string body = error_body(ApiErrorKind::kUnavailable,
                                      "Too many connections from your address are open at once; close some and try again.");
  return "HTTP/1.1 503 Service Unavailable\r\nContent-Type: application/json; charset=utf-8\r\nContent-Length: " +
         std::to_string(body.size()) + "\r\nRetry-After: 1\r\nConnection: close\r\n\r\n" + body;
}

}  // namespace

bool request_timed_out() { return t_timed_out; }

GuardedServer::GuardedServer(ConnectionLimits limits) : limits_(limits) {
  const std::size_t workers = limits_.workers;
  new_task_queue = [workers] { return new httplib::ThreadPool(workers); };
  set_keep_alive_max_count(limits_.keep_alive_requests);
  set_keep_alive_timeout(limits_.keep_alive.count());
}

bool GuardedServer::admit(const std::string& address) {
  std::lock_guard lock(mutex_);
  std::size_t& n = per_address_[address];
  if (n >= limits_.per_client) return false;
  ++n;
  return true;
}

void GuardedServer::leave(const std::string& address) {
  std::lock_guard lock(mutex_);
  const auto it = per_address_.find(address);
  if (it != per_address_.end() && --it->second == 0) per_address_.erase(it);
}

bool GuardedServer::process_and_close_socket(socket_t sock) {
  std::string address;
  int port = 0;
  address_of(sock, true, address, port);
  bool ok = false;
  if (!admit(address)) {
    send_all(sock, busy_response());
  } else {
    const auto idle_by = [&] { return Clock::now() + limits_.keep_alive; };
    for (std::size_t served = 0; served < limits_.keep_alive_requests; ++served) {
      // Wait for the next request's first byte (in slices, so stop() is not held up).
      const auto until = idle_by();
      bool readable = false;
      while (svr_sock_ != INVALID_SOCKET && Clock::now() < until && !readable) {
        readable = wait_for(sock, POLLIN, std::min(200, ms_until(until, std::chrono::milliseconds(200))));
      }
      if (!readable || svr_sock_ == INVALID_SOCKET) break;
      DeadlineStream stream(sock, limits_);
      t_timed_out = false;
      bool closed = false;
      ok = process_request(stream, served + 1 == limits_.keep_alive_requests, closed, nullptr);
      if (!ok || closed || stream.timed_out()) break;
    }
    leave(address);
  }
  ::shutdown(sock, SHUT_RDWR);
  ::close(sock);
  return ok;
}

std::string GuardedServer::serve_bytes(const std::string& request_bytes) {
  MemoryStream stream(request_bytes);
  for (std::size_t served = 0; served < limits_.keep_alive_requests && !stream.exhausted(); ++served) {
    bool closed = false;
    if (!process_request(stream, false, closed, nullptr) || closed) break;
  }
  return stream.out();
}

}  // namespace mortar::studio::internal
