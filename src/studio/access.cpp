#include "access.hpp"

#include <algorithm>
#include <cctype>

#include "mortar/core/utf8.hpp"
#include "mortar/core/words.hpp"

namespace mortar::studio::internal {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

bool changes_something(const std::string& method) {
  return method == "POST" || method == "PUT" || method == "PATCH" || method == "DELETE";
}

// Compares without leaking how much of the token matched through timing.
bool same_token(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i) diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

std::string quoted(const std::string& s) { return "'" + utf8_shorten(repair_utf8(s), 100) + "'"; }

}  // namespace

AccessPolicy access_policy(const std::string& host, int port, const std::string& token) {
  AccessPolicy p;
  p.token = token;
  if (!token.empty()) return p;  // beyond loopback: any name may reach it, the token decides
  const std::string bound = host.find(':') != std::string::npos && host.front() != '[' ? "[" + host + "]" : host;
  for (const std::string& name : {std::string("127.0.0.1"), std::string("localhost"), std::string("[::1]"), lower_case(bound)}) {
    p.hosts.push_back(name + ":" + std::to_string(port));
    if (port == 80) p.hosts.push_back(name);
  }
  std::sort(p.hosts.begin(), p.hosts.end());
  p.hosts.erase(std::unique(p.hosts.begin(), p.hosts.end()), p.hosts.end());
  return p;
}

std::optional<Refusal> check_access(const RequestHead& r, const AccessPolicy& policy) {
  const std::string host = lower_case(trim(r.host));
  if (!policy.hosts.empty() && std::find(policy.hosts.begin(), policy.hosts.end(), host) == policy.hosts.end()) {
    return Refusal{ApiErrorKind::kForbidden,
                   "The studio does not answer to the host name " + quoted(r.host) + ": open it as http://" +
                       policy.hosts.front() + "/ (another name may be a web page trying to reach it)."};
  }
  const bool api = r.path == "/api" || r.path.rfind("/api/", 0) == 0;
  if (api && !policy.token.empty()) {
    std::string given = trim(r.token);
    const std::string auth = trim(r.authorization);
    if (given.empty() && lower_case(auth.substr(0, 7)) == "bearer ") given = trim(auth.substr(7));
    if (!same_token(given, policy.token)) {
      return Refusal{ApiErrorKind::kUnauthorized,
                     given.empty() ? "This studio is open beyond this machine, so every request needs its token: open "
                                     "the address with ?token=… that `mortar studio` printed."
                                   : "The token is wrong: use the one `mortar studio` printed when it started."};
    }
  }
  if (!changes_something(r.method)) return std::nullopt;
  const std::string origin = trim(r.origin);
  if (!origin.empty() && lower_case(origin) != "http://" + host) {
    return Refusal{ApiErrorKind::kForbidden, "A page from " + quoted(origin) +
                                                 " may not change anything in the studio; use the studio's own page."};
  }
  const std::string site = lower_case(trim(r.sec_fetch_site));
  if (site == "cross-site" || site == "same-site") {
    return Refusal{ApiErrorKind::kForbidden,
                   "Another web site's page may not change anything in the studio; use the studio's own page."};
  }
  const std::string type = lower_case(trim(r.content_type.substr(0, r.content_type.find(';'))));
  const bool carries_body = r.method != "DELETE";  // the API takes no DELETE: that is a 405 below
  if (api && carries_body && type != "application/json") {
    return Refusal{ApiErrorKind::kUnsupportedMediaType,
                   (type.empty() ? std::string("The request does not say what its body is")
                                 : "The body is " + quoted(type)) +
                       ": send it as JSON with 'Content-Type: application/json' (an empty object {} when there is "
                       "nothing to say)."};
  }
  return std::nullopt;
}

}  // namespace mortar::studio::internal
