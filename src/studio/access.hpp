#pragma once
// Who may use the studio, decided before a request reaches the API (the defences a local web
// server needs against the pages a person has open in the same browser):
//  - DNS rebinding: only the Host names the studio is served under are answered (loopback:
//    127.0.0.1, localhost, [::1] and the address it is bound to, with its port);
//  - cross-site requests: a request that changes something (POST, PUT, PATCH, DELETE) must not
//    come from another page (Origin, Sec-Fetch-Site) and must send its body as application/json,
//    which a plain HTML form or a "simple" cross-site fetch cannot;
//  - beyond loopback: every /api request carries the token the start message printed
//    (X-Mortar-Token: T, or Authorization: Bearer T).
#include <optional>
#include <string>
#include <vector>

#include "mortar/studio/errors.hpp"

namespace mortar::studio::internal {

struct AccessPolicy {
  std::vector<std::string> hosts;  // accepted Host header values ("127.0.0.1:8080"); empty: any
  std::string token;               // required on /api requests when not empty
};

// The policy for a studio bound to `host`:`port`; `token` empty on loopback.
AccessPolicy access_policy(const std::string& host, int port, const std::string& token);

struct Refusal {
  ApiErrorKind kind;
  std::string message;
};

struct RequestHead {
  std::string method, path;
  std::string host, origin, sec_fetch_site, content_type, token, authorization;
};

// Why the request is refused, or nullopt when it may go on to the API.
std::optional<Refusal> check_access(const RequestHead& r, const AccessPolicy& policy);

}  // namespace mortar::studio::internal
