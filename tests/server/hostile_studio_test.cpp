// The real `mortar studio` binary on 127.0.0.1 under hostile requests (issue 10, points 1, 4, 6,
// 7, 8): paths that are not UTF-8, a title cut inside a character, a number too large in a body
// and in a session file, foreign Host and Origin headers, bodies that are not JSON, a studio bound
// beyond loopback (a token), eight slow clients, an over-long URL, a temporary file left by a
// killed write. Every request is sent as exact bytes over a socket. Reference: the API's error
// table (docs/STUDIO.md) and RFC 9110 (Host, Origin, 414, 415).
#include <gtest/gtest.h>
#include <signal.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "studio_process.hpp"

namespace mortar::testing {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kScene = std::string(MORTAR_SOURCE_DIR) + "/examples/scenes/brick_wall.json";
const std::vector<std::string> kJson = {"Content-Type: application/json"};

class HostileStudio : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("mortar_hostile_studio_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name()))
               .string();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    fs::remove_all(dir_);
    fs::remove(dir_ + ".stderr");
  }
  std::string dir_;
};

json body_of(const RawResponse& r) { return json::parse(r.body, nullptr, false); }

std::string create_session(int port) {
  const auto r = request(port, "POST", "/api/sessions", "{}", kJson);
  EXPECT_EQ(r.status, 201) << r.head << r.body;
  const json j = body_of(r);
  return j.is_object() && j.contains("id") ? j["id"].get<std::string>() : "";
}

TEST_F(HostileStudio, PathsThatAreNotUtf8Get404AndTheStudioGoesOn) {
  StudioProcess studio(kScene, dir_);
  ASSERT_GT(studio.port(), 0) << studio.stderr_text();
  for (const std::string path : {"/%FF", "/api/%FF", "/api/sessions/%FF", "/%C0%AF", "/api/sessions/%ED%A0%80/plan"}) {
    const auto r = request(studio.port(), "GET", path);
    EXPECT_EQ(r.status, 404) << path << ": " << r.head;
    const json j = body_of(r);
    ASSERT_TRUE(j.is_object()) << path << ": " << r.body;
    EXPECT_EQ(j["error"]["type"], "not_found") << path;
    ASSERT_TRUE(studio.alive()) << "the studio stopped on " << path << ": " << studio.stderr_text();
  }
  EXPECT_EQ(request(studio.port(), "GET", "/api/health").status, 200);
}

TEST_F(HostileStudio, ATitleCutInsideACharacterListsAlsoAfterARestart) {
  // 76 ASCII bytes, then two-byte characters: a cut at 77 bytes falls inside one.
  const std::string text = std::string(76, 'x') + "\xC3\xA9\xC3\xA9\xC3\xA9 move the wall";
  {
    StudioProcess studio(kScene, dir_);
    ASSERT_GT(studio.port(), 0) << studio.stderr_text();
    const std::string id = create_session(studio.port());
    const auto said = request(studio.port(), "POST", "/api/sessions/" + id + "/say", json{{"text", text}}.dump(), kJson);
    EXPECT_EQ(said.status, 200) << said.body;
    const auto list = request(studio.port(), "GET", "/api/sessions");
    EXPECT_EQ(list.status, 200) << list.body;
  }
  StudioProcess again(kScene, dir_);
  ASSERT_GT(again.port(), 0) << again.stderr_text();
  const auto list = request(again.port(), "GET", "/api/sessions");
  ASSERT_EQ(list.status, 200) << list.body;
  const json j = body_of(list);
  ASSERT_EQ(j["sessions"].size(), 1u);
  const std::string title = j["sessions"][0]["title"];
  EXPECT_EQ(title.rfind(std::string(76, 'x'), 0), 0u) << title;
  EXPECT_LE(title.size(), 80u);
}

TEST_F(HostileStudio, ANumberTooLargeInABodyIs400) {
  StudioProcess studio(kScene, dir_);
  ASSERT_GT(studio.port(), 0) << studio.stderr_text();
  const std::string id = create_session(studio.port());
  for (const std::string body : {"{\"text\": 1e309}", "{\"text\": \"rotate\", \"x\": -1e400}"}) {
    const auto r = request(studio.port(), "POST", "/api/sessions/" + id + "/say", body, kJson);
    EXPECT_EQ(r.status, 400) << body << ": " << r.body;
    EXPECT_EQ(body_of(r)["error"]["type"], "malformed_json") << r.body;
  }
  // Duplicate keys, a BOM and a NUL byte are refused too, each with its reason.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{\"text\": \"undo\", \"text\": \"reset\"}", "twice"},
      {"\xEF\xBB\xBF{\"text\": \"undo\"}", "byte order mark"},
      {std::string("{\"text\": \"undo\"}\0{\"text\": \"reset\"}", 34), "NUL byte"}};
  for (const auto& [body, words] : cases) {
    const auto r = request(studio.port(), "POST", "/api/sessions/" + id + "/say", body, kJson);
    EXPECT_EQ(r.status, 400) << r.body;
    EXPECT_NE(r.body.find(words), std::string::npos) << r.body;
  }
  const auto s = body_of(request(studio.port(), "GET", "/api/sessions/" + id));
  EXPECT_TRUE(s["session"]["turns"].empty()) << s.dump();
}

TEST_F(HostileStudio, ForeignHostsOriginsAndBodiesThatAreNotJsonAreRefused) {
  StudioProcess studio(kScene, dir_);
  const int port = studio.port();
  ASSERT_GT(port, 0) << studio.stderr_text();
  const std::string self = "http://127.0.0.1:" + std::to_string(port);
  // The campaign's attack: a text/plain POST from a foreign page with a foreign Host.
  auto r = request(port, "POST", "/api/sessions", "{}", {"Content-Type: text/plain", "Origin: http://evil.example"},
                   "evil.example");
  EXPECT_EQ(r.status, 403) << r.head << r.body;
  // DNS rebinding: our address under a foreign name, even for a read.
  r = request(port, "GET", "/api/sessions", "", {}, "evil.example:" + std::to_string(port));
  EXPECT_EQ(r.status, 403) << r.body;
  EXPECT_NE(r.body.find("evil.example"), std::string::npos) << r.body;
  // Our Host, a foreign page: no change.
  r = request(port, "POST", "/api/sessions", "{}", {"Content-Type: application/json", "Origin: http://evil.example"});
  EXPECT_EQ(r.status, 403) << r.body;
  r = request(port, "POST", "/api/sessions", "{}", {"Content-Type: application/json", "Origin: null"});
  EXPECT_EQ(r.status, 403) << r.body;
  r = request(port, "POST", "/api/sessions", "{}", {"Content-Type: application/json", "Sec-Fetch-Site: cross-site"});
  EXPECT_EQ(r.status, 403) << r.body;
  // A body that is not declared JSON.
  for (const std::string type : {"text/plain", "application/x-www-form-urlencoded", "multipart/form-data; boundary=x"}) {
    r = request(port, "POST", "/api/sessions", "{}", {"Content-Type: " + type});
    EXPECT_EQ(r.status, 415) << type << ": " << r.body;
    EXPECT_EQ(body_of(r)["error"]["type"], "unsupported_media_type") << r.body;
  }
  r = request(port, "POST", "/api/sessions", "{}");
  EXPECT_EQ(r.status, 415) << r.body;
  EXPECT_EQ(body_of(request(port, "GET", "/api/health"))["sessions"], 0) << "a refused request created a session";
  // What the page itself sends is served, under each loopback name.
  r = request(port, "POST", "/api/sessions", "{}", {"Content-Type: application/json; charset=utf-8", "Origin: " + self});
  EXPECT_EQ(r.status, 201) << r.body;
  r = request(port, "GET", "/api/sessions", "", {}, "localhost:" + std::to_string(port));
  EXPECT_EQ(r.status, 200) << r.body;
  r = request(port, "GET", "/", "", {}, "127.0.0.1:" + std::to_string(port));
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(body_of(request(port, "GET", "/api/health"))["sessions"], 1);
}

TEST_F(HostileStudio, BeyondLoopbackEveryApiRequestNeedsTheTokenItPrinted) {
  StudioProcess studio(kScene, dir_, {"--host", "0.0.0.0"});
  const int port = studio.port();
  ASSERT_GT(port, 0) << studio.stderr_text();
  EXPECT_NE(studio.stderr_text().find("warning"), std::string::npos) << studio.stderr_text();
  const std::string tail = studio.url_tail();
  ASSERT_EQ(tail.rfind("?token=", 0), 0u) << studio.stdout_text();
  const std::string token = tail.substr(7);
  EXPECT_GE(token.size(), 32u);
  EXPECT_EQ(request(port, "GET", "/api/sessions").status, 401);
  EXPECT_EQ(request(port, "POST", "/api/sessions", "{}", kJson).status, 401);
  EXPECT_EQ(request(port, "GET", "/api/sessions", "", {"X-Mortar-Token: " + token.substr(1) + "x"}).status, 401);
  EXPECT_EQ(request(port, "GET", "/api/sessions", "", {"X-Mortar-Token: " + token}).status, 200);
  EXPECT_EQ(request(port, "POST", "/api/sessions", "{}", {"Content-Type: application/json", "Authorization: Bearer " + token}).status, 201);
  EXPECT_EQ(request(port, "GET", "/").status, 200);  // the page itself holds no data
}

TEST_F(HostileStudio, OtherLoopbackAddressesNeedNoTokenAndGetNoWarning) {
  StudioProcess studio(kScene, dir_, {"--host", "127.0.0.2"});
  ASSERT_GT(studio.port(), 0) << studio.stderr_text();
  EXPECT_EQ(studio.stderr_text().find("warning"), std::string::npos) << studio.stderr_text();
  EXPECT_TRUE(studio.url_tail().empty()) << studio.stdout_text();
}

// SIGTERM right after the address line can reach the server before its listening loop runs,
// when httplib ignores a stop: the studio must still end, cleanly, every time.
TEST_F(HostileStudio, StopsCleanlyWhenToldTheMomentItStarts) {
  for (int round = 0; round < 15; ++round) {
    StudioProcess studio(kScene, dir_);
    ASSERT_GT(studio.port(), 0) << studio.stderr_text();
    ASSERT_TRUE(studio.stop(10)) << "round " << round << ": the studio did not stop within 10 s of SIGTERM";
    EXPECT_TRUE(WIFEXITED(studio.exit_status()) && WEXITSTATUS(studio.exit_status()) == 0)
        << "round " << round << ": exit status " << studio.exit_status() << "; " << studio.stderr_text();
  }
}

TEST_F(HostileStudio, EightSlowClientsDoNotStarveANormalRequest) {
  StudioProcess studio(kScene, dir_);
  const int port = studio.port();
  ASSERT_GT(port, 0) << studio.stderr_text();
  constexpr int kSlow = 8;
  std::atomic<bool> stop{false};
  std::atomic<int> holding{0}, cut_off{0};
  std::vector<std::thread> slow;
  for (int k = 0; k < kSlow; ++k) {
    slow.emplace_back([&] {
      const int fd = connect_loopback(port);
      if (fd < 0) return;
      const std::string head = "GET /api/health HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) + "\r\nX-Pad: ";
      bool counted = false;
      // A byte at a time, for up to 60 s, until told to stop or cut off by the server.
      for (std::size_t i = 0; i < 240 && !stop; ++i) {
        const char c = i < head.size() ? head[i] : 'a';
        if (::send(fd, &c, 1, MSG_NOSIGNAL) != 1) {
          ++cut_off;
          break;
        }
        if (!counted && i > 4) {
          ++holding;
          counted = true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(250));
      }
      ::close(fd);
    });
  }
  while (holding < kSlow) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  // All eight hold a connection; a normal request is answered all the same (bound: 20 s, while
  // the slow clients would go on for 60 s).
  const std::string answer = raw_exchange(port, http_request("GET", "/api/health", port), 20);
  const bool still_sending = cut_off < kSlow;
  EXPECT_EQ(parse_response(answer).status, 200) << "no answer while " << kSlow << " slow clients held connections";
  EXPECT_TRUE(still_sending);
  // And the server ends each slow request itself instead of waiting for it for ever.
  for (auto& t : slow) t.join();
  EXPECT_EQ(cut_off, kSlow) << "the server waited for a request sent a byte every 250 ms for a minute";
  EXPECT_TRUE(studio.alive());
}

TEST_F(HostileStudio, AnOverLongUrlIs414InTheApiShape) {
  StudioProcess studio(kScene, dir_);
  ASSERT_GT(studio.port(), 0) << studio.stderr_text();
  const auto r = request(studio.port(), "GET", "/api/health?x=" + std::string(20000, 'a'));
  EXPECT_EQ(r.status, 414) << r.head;
  const json j = body_of(r);
  ASSERT_TRUE(j.is_object()) << r.body;
  EXPECT_EQ(j["error"]["status"], 414);
  EXPECT_EQ(j["error"]["type"], "uri_too_long");
}

// A pid that no process has now.
int unused_pid() {
  for (int pid = 4000000; pid > 1000; pid -= 997) {
    if (::kill(pid, 0) != 0 && errno == ESRCH) return pid;
  }
  return 999999;
}

TEST_F(HostileStudio, ABadSessionFileIsSkippedWithAWarningAndKilledWritesAreCleanedUp) {
  std::string good;
  {
    StudioProcess studio(kScene, dir_);
    ASSERT_GT(studio.port(), 0) << studio.stderr_text();
    good = create_session(studio.port());
  }
  std::ifstream in(dir_ + "/" + good + ".json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find("\"approved\": false");
  ASSERT_NE(at, std::string::npos) << text;
  std::ofstream(dir_ + "/s-overflow.json") << text.substr(0, at) + "\"approved\": 1e309" + text.substr(at + 17);
  const std::string temp = dir_ + "/." + good + ".json.tmp." + std::to_string(unused_pid()) + ".0";
  std::ofstream(temp) << text.substr(0, 100);  // a write killed half way
  StudioProcess studio(kScene, dir_);
  ASSERT_GT(studio.port(), 0) << "the studio did not start: " << studio.stderr_text();
  EXPECT_NE(studio.stderr_text().find("s-overflow.json"), std::string::npos) << studio.stderr_text();
  EXPECT_NE(studio.stderr_text().find("too large"), std::string::npos) << studio.stderr_text();
  const json list = body_of(request(studio.port(), "GET", "/api/sessions"));
  ASSERT_EQ(list["sessions"].size(), 1u) << list.dump();
  EXPECT_EQ(list["sessions"][0]["id"], good);
  EXPECT_TRUE(fs::exists(dir_ + "/s-overflow.json")) << "a file that was not read must stay as it is";
  EXPECT_FALSE(fs::exists(temp)) << "the temporary of a killed write is still there";
}

}  // namespace
}  // namespace mortar::testing
