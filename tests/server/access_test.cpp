// Verifies the studio's access rules (src/studio/access.hpp) case by case against what browsers
// send (RFC 9110 Host, RFC 6454 Origin, Fetch Metadata's Sec-Fetch-Site) and what a DNS-rebinding
// page or a cross-site form sends instead; and the HTTP layer without a socket
// (Server::serve_bytes) answering exact bytes.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "access.hpp"
#include "mortar/scene/scene_io.hpp"
#include "mortar/studio/server.hpp"
#include "../support/scenes.hpp"

namespace mortar::studio {
namespace {

using internal::access_policy;
using internal::check_access;
using internal::RequestHead;

RequestHead post(const std::string& host, const std::string& origin = "", const std::string& type = "application/json") {
  return {"POST", "/api/sessions", host, origin, "", type, "", ""};
}

TEST(StudioAccess, LoopbackNamesAreServedAndOthersAreNot) {
  const auto p = access_policy("127.0.0.1", 8080, "");
  for (const char* host : {"127.0.0.1:8080", "localhost:8080", "LOCALHOST:8080", "[::1]:8080"}) {
    EXPECT_FALSE(check_access({"GET", "/api/sessions", host, "", "", "", "", ""}, p)) << host;
  }
  for (const char* host : {"evil.example:8080", "127.0.0.1:8081", "", "localhost"}) {
    const auto r = check_access({"GET", "/", host, "", "", "", "", ""}, p);
    ASSERT_TRUE(r) << host;
    EXPECT_EQ(r->kind, ApiErrorKind::kForbidden);
  }
  EXPECT_FALSE(check_access({"GET", "/", "127.0.0.2:9000", "", "", "", "", ""}, access_policy("127.0.0.2", 9000, "")));
}

TEST(StudioAccess, ChangesComeOnlyFromTheStudiosOwnPageAndAsJson) {
  const auto p = access_policy("127.0.0.1", 8080, "");
  EXPECT_FALSE(check_access(post("127.0.0.1:8080", "http://127.0.0.1:8080"), p));
  EXPECT_FALSE(check_access(post("localhost:8080", "http://localhost:8080", "application/json; charset=utf-8"), p));
  EXPECT_FALSE(check_access(post("127.0.0.1:8080"), p));  // curl, scripts: no Origin
  EXPECT_EQ(check_access(post("127.0.0.1:8080", "http://evil.example"), p)->kind, ApiErrorKind::kForbidden);
  EXPECT_EQ(check_access(post("127.0.0.1:8080", "http://localhost:8080"), p)->kind, ApiErrorKind::kForbidden);
  EXPECT_EQ(check_access(post("127.0.0.1:8080", "null"), p)->kind, ApiErrorKind::kForbidden);
  EXPECT_EQ(check_access(post("127.0.0.1:8080", "", "text/plain"), p)->kind, ApiErrorKind::kUnsupportedMediaType);
  EXPECT_EQ(check_access(post("127.0.0.1:8080", "", ""), p)->kind, ApiErrorKind::kUnsupportedMediaType);
  RequestHead cross = post("127.0.0.1:8080");
  cross.sec_fetch_site = "cross-site";
  EXPECT_EQ(check_access(cross, p)->kind, ApiErrorKind::kForbidden);
  // A GET needs neither: a foreign page cannot read the answer (no CORS headers).
  EXPECT_FALSE(check_access({"GET", "/api/sessions", "127.0.0.1:8080", "http://evil.example", "", "", "", ""}, p));
}

TEST(StudioAccess, BeyondLoopbackTheTokenDecides) {
  const auto p = access_policy("0.0.0.0", 8080, "0123456789abcdef0123456789abcdef");
  RequestHead r{"GET", "/api/sessions", "studio.local:8080", "", "", "", "", ""};
  EXPECT_EQ(check_access(r, p)->kind, ApiErrorKind::kUnauthorized);
  r.token = "0123456789abcdef0123456789abcdeX";
  EXPECT_EQ(check_access(r, p)->kind, ApiErrorKind::kUnauthorized);
  r.token = "0123456789abcdef0123456789abcdef";
  EXPECT_FALSE(check_access(r, p));
  r.token = "";
  r.authorization = "Bearer 0123456789abcdef0123456789abcdef";
  EXPECT_FALSE(check_access(r, p));
  EXPECT_FALSE(check_access({"GET", "/studio.js", "studio.local:8080", "", "", "", "", ""}, p));  // the page holds no data
  EXPECT_EQ(new_token().size(), 32u);
  EXPECT_NE(new_token(), new_token());
}

TEST(StudioHttp, ServeBytesAnswersExactBytes) {
  const auto dir = std::filesystem::temp_directory_path() / ("mortar_access_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  StudioConfig c;
  c.sessions_dir = dir.string();
  Studio st(mortar::testing::load_example("brick_wall.json"), c);
  ASSERT_TRUE(st.open());
  Server server(st, {"127.0.0.1", 8080, ""});
  const std::string out = server.serve_bytes("GET /%FF HTTP/1.1\r\nHost: 127.0.0.1:8080\r\n\r\n"
                                             "POST /api/sessions HTTP/1.1\r\nHost: evil.example\r\nContent-Length: 2\r\n\r\n{}");
  EXPECT_EQ(out.rfind("HTTP/1.1 404 ", 0), 0u) << out;
  EXPECT_NE(out.find("HTTP/1.1 403 "), std::string::npos) << out;
  EXPECT_NE(out.find("\"not_found\""), std::string::npos);
  EXPECT_EQ(st.session_count(), 0u);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mortar::studio
