#include "mortar/studio/errors.hpp"

#include <nlohmann/json.hpp>

#include "mortar/core/utf8.hpp"

namespace mortar::studio {

HttpError http_error(ApiErrorKind kind) {
  switch (kind) {
    case ApiErrorKind::kMalformedJson: return {400, "malformed_json"};
    case ApiErrorKind::kInvalidRequest: return {400, "invalid_request"};
    case ApiErrorKind::kUnauthorized: return {401, "unauthorized"};
    case ApiErrorKind::kForbidden: return {403, "forbidden"};
    case ApiErrorKind::kNotFound: return {404, "not_found"};
    case ApiErrorKind::kMethodNotAllowed: return {405, "method_not_allowed"};
    case ApiErrorKind::kRequestTimeout: return {408, "request_timeout"};
    case ApiErrorKind::kPayloadTooLarge: return {413, "payload_too_large"};
    case ApiErrorKind::kUriTooLong: return {414, "uri_too_long"};
    case ApiErrorKind::kUnsupportedMediaType: return {415, "unsupported_media_type"};
    case ApiErrorKind::kConflict: return {409, "conflict"};
    case ApiErrorKind::kUnavailable: return {503, "unavailable"};
    case ApiErrorKind::kInternal: return {500, "internal"};
  }
  return {500, "internal"};
}

ApiErrorKind api_error_kind(ErrorCode code) {
  switch (code) {
    case ErrorCode::kUsage:
    case ErrorCode::kBadInput:
    case ErrorCode::kRejected:
    case ErrorCode::kAmbiguous:
    case ErrorCode::kInfeasible: return ApiErrorKind::kInvalidRequest;
    case ErrorCode::kNotFound: return ApiErrorKind::kNotFound;
    case ErrorCode::kUnavailable: return ApiErrorKind::kUnavailable;
    case ErrorCode::kInternal: return ApiErrorKind::kInternal;
  }
  return ApiErrorKind::kInternal;
}

ApiErrorKind api_error_kind_for_status(int http_status) {
  switch (http_status) {
    case 400: return ApiErrorKind::kInvalidRequest;
    case 401: return ApiErrorKind::kUnauthorized;
    case 403: return ApiErrorKind::kForbidden;
    case 404: return ApiErrorKind::kNotFound;
    case 405: return ApiErrorKind::kMethodNotAllowed;
    case 408: return ApiErrorKind::kRequestTimeout;
    case 409: return ApiErrorKind::kConflict;
    case 413: return ApiErrorKind::kPayloadTooLarge;
    case 414: return ApiErrorKind::kUriTooLong;
    case 415: return ApiErrorKind::kUnsupportedMediaType;
    case 503: return ApiErrorKind::kUnavailable;
    default: return ApiErrorKind::kInternal;
  }
}

std::string error_body(ApiErrorKind kind, const std::string& message) {
  const HttpError e = http_error(kind);
  // The message may quote what a client sent: repaired, so the answer is always valid JSON.
  return nlohmann::json{{"error", {{"type", e.type}, {"status", e.status}, {"message", repair_utf8(message)}}}}.dump();
}

}  // namespace mortar::studio
