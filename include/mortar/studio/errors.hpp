#pragma once
// How the studio's API reports a failure: an HTTP status, a stable type string a program can
// switch on, and a plain message a person reads. The mapping lives in one place (errors.cpp).
//
//   {"error": {"type": "not_found", "message": "There is no session 's-…'. …"}}
#include <string>
#include <string_view>

#include "mortar/core/error.hpp"

namespace mortar::studio {

enum class ApiErrorKind {
  kMalformedJson,     // 400 malformed_json: the body is not JSON
  kInvalidRequest,    // 400 invalid_request: JSON, but not what the endpoint takes
  kUnauthorized,      // 401 unauthorized: beyond loopback, the token is missing or wrong
  kForbidden,         // 403 forbidden: a foreign Host, or a change asked by a foreign page (Origin)
  kNotFound,          // 404 not_found: no such session, page or endpoint
  kMethodNotAllowed,  // 405 method_not_allowed
  kRequestTimeout,    // 408 request_timeout: the request did not arrive in time
  kPayloadTooLarge,   // 413 payload_too_large
  kUriTooLong,        // 414 uri_too_long
  kUnsupportedMediaType,  // 415 unsupported_media_type: a body that is not declared application/json
  kConflict,          // 409 conflict: the session is not in a state for this (approve without a plan)
  kUnavailable,       // 503 unavailable: an outside service (the model, the disk) failed
  kInternal,          // 500 internal: a bug; the message says so
};

struct HttpError {
  int status;
  std::string_view type;
};

// THE mapping from a kind of failure to its HTTP status and type string.
HttpError http_error(ApiErrorKind kind);
// A library error's kind (ErrorCode → ApiErrorKind).
ApiErrorKind api_error_kind(ErrorCode code);
// The kind of a refusal made by the HTTP layer itself before the API saw the request
// (an oversized body, a malformed request line); kInternal for a status it does not know.
ApiErrorKind api_error_kind_for_status(int http_status);

// The JSON body of an error response.
std::string error_body(ApiErrorKind kind, const std::string& message);

}  // namespace mortar::studio
