#pragma once
// The real `mortar studio` binary as a child process on 127.0.0.1 with an ephemeral port, and
// requests to it as exact bytes over a plain socket (so a test says precisely what is sent).
#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace mortar::testing {

// MORTAR_TEST_BIN when set (to run these tests against another build), else the one built here.
inline std::string studio_bin() {
  const char* e = std::getenv("MORTAR_TEST_BIN");
  return e && *e ? std::string(e) : std::string(MORTAR_BIN);
}

class StudioProcess {
 public:
  // Starts `mortar studio --scene scene --port 0 --sessions dir [extra…]` and waits (up to 60 s)
  // for the line with its address. port() is 0 when it did not start; stderr_text() says why.
  StudioProcess(const std::string& scene, const std::string& dir, std::vector<std::string> extra = {}) {
    err_path_ = dir + ".stderr";
    int out[2];
    if (::pipe(out) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(out[1], 1);
      const int err = ::open(err_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(err, 2);
      ::close(out[0]);
      std::vector<std::string> args = {studio_bin(), "studio", "--scene", scene, "--port", "0", "--sessions", dir};
      args.insert(args.end(), extra.begin(), extra.end());
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(out[1]);
    out_fd_ = out[0];
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    static const std::regex kAddress(R"(open http://([^ ]+):(\d+)/(\S*) in a browser)");
    while (std::chrono::steady_clock::now() < until) {
      pollfd p{out_fd_, POLLIN, 0};
      if (::poll(&p, 1, 200) <= 0) continue;
      char buf[4096];
      const ssize_t n = ::read(out_fd_, buf, sizeof buf);
      if (n <= 0) break;
      stdout_.append(buf, static_cast<std::size_t>(n));
      std::smatch m;
      if (std::regex_search(stdout_, m, kAddress)) {
        port_ = std::stoi(m[2]);
        url_tail_ = m[3];
        break;
      }
    }
  }
  ~StudioProcess() {
    if (!stop()) ADD_FAILURE() << "the studio did not stop within 20 s of SIGTERM";
  }
  StudioProcess(const StudioProcess&) = delete;
  StudioProcess& operator=(const StudioProcess&) = delete;

  int port() const { return port_; }
  const std::string& url_tail() const { return url_tail_; }  // "?token=…" when one is printed
  const std::string& stdout_text() const { return stdout_; }
  std::string stderr_text() const {
    std::ifstream in(err_path_);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  // True while the process runs.
  bool alive() {
    if (pid_ <= 0) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      exit_status_ = status;
      pid_ = -1;
      return false;
    }
    return true;
  }
  int exit_status() const { return exit_status_; }
  // SIGTERM, then up to `seconds` for the process to end; false (and SIGKILL) when it did not,
  // so a studio that ignores the stop fails a test instead of hanging it.
  bool stop(int seconds = 20) {
    bool ended = true;
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
      while (::waitpid(pid_, &exit_status_, WNOHANG) != pid_) {
        if (std::chrono::steady_clock::now() > until) {
          ended = false;
          ::kill(pid_, SIGKILL);
          ::waitpid(pid_, &exit_status_, 0);
          break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      pid_ = -1;
    }
    if (out_fd_ >= 0) ::close(out_fd_);
    out_fd_ = -1;
    return ended;
  }

 private:
  pid_t pid_ = -1;
  int out_fd_ = -1;
  int port_ = 0;
  int exit_status_ = -1;
  std::string stdout_, url_tail_, err_path_;
};

// A TCP connection to 127.0.0.1:port, or -1.
inline int connect_loopback(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<uint16_t>(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
    ::close(fd);
    return -1;
  }
  return fd;
}

// Reads until the peer closes or `timeout_s` passes; what arrived.
inline std::string read_all(int fd, int timeout_s) {
  std::string out;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
  while (std::chrono::steady_clock::now() < until) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    char buf[8192];
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n <= 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  return out;
}

// Sends `bytes` as they are on a new connection and returns the whole answer ("" when the
// server did not answer within `timeout_s`).
inline std::string raw_exchange(int port, const std::string& bytes, int timeout_s = 30) {
  const int fd = connect_loopback(port);
  if (fd < 0) return "";
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::send(fd, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL);
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  // No half-close: cpp-httplib takes a peer that shut its sending side for gone, and does not
  // answer. Every request says Connection: close, so the server ends the exchange.
  std::string out = read_all(fd, timeout_s);
  ::close(fd);
  return out;
}

struct RawResponse {
  int status = 0;
  std::string head, body;
};

inline RawResponse parse_response(const std::string& raw) {
  RawResponse r;
  const auto end = raw.find("\r\n\r\n");
  if (raw.rfind("HTTP/1.1 ", 0) != 0 || end == std::string::npos) return r;
  r.status = std::atoi(raw.c_str() + 9);
  r.head = raw.substr(0, end);
  r.body = raw.substr(end + 4);
  return r;
}

// A complete HTTP/1.1 request with Connection: close; `headers` are extra lines ("Origin: …").
inline std::string http_request(const std::string& method, const std::string& target, int port,
                                const std::string& body = "", const std::vector<std::string>& headers = {},
                                const std::string& host = "") {
  std::string r = method + " " + target + " HTTP/1.1\r\nHost: " + (host.empty() ? "127.0.0.1:" + std::to_string(port) : host) +
                  "\r\nConnection: close\r\n";
  for (const auto& h : headers) r += h + "\r\n";
  if (!body.empty() || method == "POST") r += "Content-Length: " + std::to_string(body.size()) + "\r\n";
  return r + "\r\n" + body;
}

inline RawResponse request(int port, const std::string& method, const std::string& target,
                           const std::string& body = "", const std::vector<std::string>& headers = {},
                           const std::string& host = "") {
  return parse_response(raw_exchange(port, http_request(method, target, port, body, headers, host)));
}

}  // namespace mortar::testing
