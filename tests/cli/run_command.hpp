#pragma once
// Runs the real mortar binary as a user would, capturing what it prints and its exit status.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace mortar::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Single-quotes an argument for /bin/sh.
inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The binary under test: MORTAR_TEST_BIN when set (to run these tests against another build,
// e.g. main's, and see them fail there), else the one built beside the tests.
inline std::string mortar_bin() {
  const char* e = std::getenv("MORTAR_TEST_BIN");
  return e && *e ? std::string(e) : std::string(MORTAR_BIN);
}

inline CommandResult run(const std::vector<std::string>& args, const std::string& stdin_text = "") {
  char in_path[] = "/tmp/mortar_cli_in_XXXXXX";
  char err_path[] = "/tmp/mortar_cli_err_XXXXXX";
  const int in_fd = mkstemp(in_path);
  const int err_fd = mkstemp(err_path);
  if (in_fd >= 0) {
    [[maybe_unused]] const auto w = write(in_fd, stdin_text.data(), stdin_text.size());
    close(in_fd);
  }
  if (err_fd >= 0) close(err_fd);
  std::string cmd = shell_quote(mortar_bin());
  for (const auto& a : args) cmd += " " + shell_quote(a);
  cmd += std::string(" <") + in_path + " 2>" + err_path;
  CommandResult r;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream e(err_path);
  std::stringstream ss;
  ss << e.rdbuf();
  r.err = ss.str();
  unlink(in_path);
  unlink(err_path);
  return r;
}

inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string l;
  while (std::getline(ss, l)) {
    if (!l.empty()) out.push_back(l);
  }
  return out;
}

}  // namespace mortar::testing
