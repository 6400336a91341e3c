#pragma once
// The real `mortar studio` binary as a child process on 127.0.0.1 with an ephemeral port; the
// requests to it, as exact bytes over a plain socket, are tests/support/loopback.hpp's.
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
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

#include "../support/loopback.hpp"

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

}  // namespace mortar::testing
