// Verifies studio/errors.hpp, the one mapping from a failure to its HTTP answer, against the
// table in its header and RFC 9110's status codes: each kind its status and stable type string,
// each library error code its kind, a refusal of the HTTP layer its kind back (a round trip for
// every kind but malformed_json, which shares 400), and a body that is valid JSON whatever bytes
// the message quotes.
#include "mortar/studio/errors.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>

namespace mortar::studio {
namespace {

struct Row {
  ApiErrorKind kind;
  int status;
  const char* type;
};
const Row kTable[] = {
    {ApiErrorKind::kMalformedJson, 400, "malformed_json"},
    {ApiErrorKind::kInvalidRequest, 400, "invalid_request"},
    {ApiErrorKind::kUnauthorized, 401, "unauthorized"},
    {ApiErrorKind::kForbidden, 403, "forbidden"},
    {ApiErrorKind::kNotFound, 404, "not_found"},
    {ApiErrorKind::kMethodNotAllowed, 405, "method_not_allowed"},
    {ApiErrorKind::kRequestTimeout, 408, "request_timeout"},
    {ApiErrorKind::kConflict, 409, "conflict"},
    {ApiErrorKind::kPayloadTooLarge, 413, "payload_too_large"},
    {ApiErrorKind::kUriTooLong, 414, "uri_too_long"},
    {ApiErrorKind::kUnsupportedMediaType, 415, "unsupported_media_type"},
    {ApiErrorKind::kInternal, 500, "internal"},
    {ApiErrorKind::kUnavailable, 503, "unavailable"},
};

TEST(HttpErrors, EveryKindHasItsStatusAndType) {
  std::set<std::string_view> types;
  for (const Row& r : kTable) {
    const HttpError e = http_error(r.kind);
    EXPECT_EQ(e.status, r.status) << r.type;
    EXPECT_EQ(e.type, r.type);
    EXPECT_TRUE(types.insert(e.type).second) << r.type << " is used twice";
    if (r.kind != ApiErrorKind::kMalformedJson) {
      EXPECT_EQ(api_error_kind_for_status(r.status), r.kind) << r.status;
    }
  }
  EXPECT_EQ(api_error_kind_for_status(400), ApiErrorKind::kInvalidRequest);
  EXPECT_EQ(api_error_kind_for_status(418), ApiErrorKind::kInternal);  // a status it does not know
}

TEST(HttpErrors, LibraryErrorsMapToKinds) {
  for (ErrorCode c : {ErrorCode::kUsage, ErrorCode::kBadInput, ErrorCode::kRejected, ErrorCode::kAmbiguous,
                      ErrorCode::kInfeasible}) {
    EXPECT_EQ(api_error_kind(c), ApiErrorKind::kInvalidRequest) << to_string(c);
  }
  EXPECT_EQ(api_error_kind(ErrorCode::kNotFound), ApiErrorKind::kNotFound);
  EXPECT_EQ(api_error_kind(ErrorCode::kUnavailable), ApiErrorKind::kUnavailable);
  EXPECT_EQ(api_error_kind(ErrorCode::kInternal), ApiErrorKind::kInternal);
}

TEST(HttpErrors, TheBodyIsValidJsonWithTheMessage) {
  const auto j = nlohmann::json::parse(error_body(ApiErrorKind::kNotFound, "There is no session 's-1'."));
  EXPECT_EQ(j["error"]["type"], "not_found");
  EXPECT_EQ(j["error"]["status"], 404);
  EXPECT_EQ(j["error"]["message"], "There is no session 's-1'.");
  // A message quoting broken UTF-8 from a client still gives a body that parses.
  const std::string body = error_body(ApiErrorKind::kInvalidRequest, std::string("bad byte \xC3( here"));
  EXPECT_TRUE(nlohmann::json::accept(body)) << body;
  EXPECT_NE(body.find("bad byte"), std::string::npos) << body;
}

}  // namespace
}  // namespace mortar::studio
