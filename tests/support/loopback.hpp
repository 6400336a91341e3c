#pragma once
// HTTP over a plain loopback socket, byte for byte (so a test says precisely what is sent and
// sees precisely what came back): for the studio's in-process server and the real binary alike.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

namespace mortar::testing {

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

// True when `raw` holds a whole HTTP response: its head and as many body bytes as its
// Content-Length says. (After an answer to a request it could not parse, cpp-httplib keeps the
// connection for its 5 s read timeout before it closes: the answer is complete long before.)
inline bool complete_response(const std::string& raw) {
  const auto end = raw.find("\r\n\r\n");
  if (end == std::string::npos) return false;
  std::string head = raw.substr(0, end);
  for (char& c : head) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  const auto at = head.find("\r\ncontent-length:");
  if (at == std::string::npos) return false;  // no length: the close ends the body
  const long long length = std::atoll(head.c_str() + at + 17);
  return static_cast<long long>(raw.size() - end - 4) >= length;
}

// Reads until the peer closes, `timeout_s` passes or (with `whole_response`) a complete HTTP
// response has arrived; what arrived.
inline std::string read_all(int fd, int timeout_s, bool whole_response = false) {
  std::string out;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_s);
  while (std::chrono::steady_clock::now() < until) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) continue;
    char buf[8192];
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n <= 0) break;
    out.append(buf, static_cast<std::size_t>(n));
    if (whole_response && complete_response(out)) break;
  }
  return out;
}

// Sends `bytes` as they are on a new connection and returns the whole answer, read up to its
// Content-Length or the close ("" when the server did not answer within `timeout_s`).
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
  std::string out = read_all(fd, timeout_s, true);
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
