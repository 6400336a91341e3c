// The studio over real HTTP on loopback (cpp-httplib server and client): concurrent clients on
// one session and on many, malformed requests (bad JSON, a garbage request line, an oversized
// body) answered with the API's JSON errors while the server keeps serving, and a restart of the
// server in the middle of a session that loses nothing. Reference: the session files on disk.
#include "mortar/studio/server.hpp"

#include <gtest/gtest.h>
#include <httplib.h>

#include <atomic>
#include <filesystem>
#include <thread>

#include "mortar/scene/scene_io.hpp"
#include "mortar/session/session_io.hpp"
#include "../support/loopback.hpp"
#include "../support/scenes.hpp"

namespace mortar::studio {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

scene::Scene brick_wall() { return mortar::testing::load_example("brick_wall.json"); }

// A studio and its server on 127.0.0.1 with an ephemeral port, serving on a thread.
struct Running {
  explicit Running(const std::string& dir) {
    StudioConfig c;
    c.sessions_dir = dir;
    studio = std::make_unique<Studio>(brick_wall(), c);
    EXPECT_TRUE(studio->open());
    server = std::make_unique<Server>(*studio, ServerOptions{"127.0.0.1", 0, ""});
    auto p = server->bind();
    EXPECT_TRUE(p);
    port = *p;
    thread = std::thread([this] { (void)server->run(); });
    httplib::Client probe("127.0.0.1", port);
    for (int i = 0; i < 100 && !probe.Get("/api/health"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ~Running() {
    server->stop();
    thread.join();
  }
  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port);
    c.set_read_timeout(60, 0);
    return c;
  }
  std::unique_ptr<Studio> studio;
  std::unique_ptr<Server> server;
  std::thread thread;
  int port = 0;
};

class StudioServer : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = (fs::temp_directory_path() / ("mortar_studio_server_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name()))
               .string();
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string dir_;
};

std::string create(httplib::Client& c) {
  auto r = c.Post("/api/sessions", "{}", "application/json");
  EXPECT_TRUE(r);
  EXPECT_EQ(r->status, 201);
  return json::parse(r->body)["id"];
}

TEST(StudioHost, LoopbackIsRecognised) {
  EXPECT_TRUE(is_loopback("127.0.0.1"));
  EXPECT_TRUE(is_loopback("localhost"));
  EXPECT_TRUE(is_loopback("::1"));
  EXPECT_FALSE(is_loopback("0.0.0.0"));
  EXPECT_FALSE(is_loopback("192.168.1.4"));
}

TEST_F(StudioServer, ConcurrentClientsOnOneSessionAndOnMany) {
  Running s(dir_);
  auto c0 = s.client();
  const std::string shared = create(c0);
  constexpr int kClients = 8, kEach = 4;
  std::atomic<int> failures{0};
  std::vector<std::thread> clients;
  std::vector<std::string> own(kClients);
  for (int k = 0; k < kClients; ++k) {
    clients.emplace_back([&, k] {
      auto c = s.client();
      own[static_cast<std::size_t>(k)] = create(c);
      for (int i = 0; i < kEach; ++i) {
        // Turns that do not change the plan are cheap: what matters is that none is lost.
        for (const std::string& id : {shared, own[static_cast<std::size_t>(k)]}) {
          auto r = c.Post(("/api/sessions/" + id + "/say").c_str(),
                          json{{"text", "move the wall 2 m to the left " + std::to_string(k) + "." + std::to_string(i)}}.dump(),
                          "application/json");
          if (!r || r->status != 200) ++failures;
        }
        auto g = c.Get("/api/sessions");
        if (!g || g->status != 200) ++failures;
      }
    });
  }
  for (auto& t : clients) t.join();
  EXPECT_EQ(failures, 0);
  auto r = c0.Get(("/api/sessions/" + shared).c_str());
  ASSERT_TRUE(r);
  EXPECT_EQ(json::parse(r->body)["session"]["turns"].size(), static_cast<std::size_t>(kClients * kEach));
  EXPECT_EQ(s.studio->session_count(), static_cast<std::size_t>(kClients + 1));
  // The files on disk hold every turn too.
  Diagnostics d;
  auto file = session::load_session_file(dir_ + "/" + shared + ".json", d);
  ASSERT_TRUE(file) << d.joined();
  EXPECT_EQ(file->turns().size(), static_cast<std::size_t>(kClients * kEach));
  for (const auto& id : own) {
    Diagnostics d2;
    auto f = session::load_session_file(dir_ + "/" + id + ".json", d2);
    ASSERT_TRUE(f);
    EXPECT_EQ(f->turns().size(), static_cast<std::size_t>(kEach));
  }
}

TEST_F(StudioServer, MalformedAndOversizedRequestsGetJsonErrorsAndTheServerGoesOn) {
  Running s(dir_);
  auto c = s.client();
  const std::string id = create(c);
  auto bad = c.Post(("/api/sessions/" + id + "/say").c_str(), "{\"text\": \"unterminated", "application/json");
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_EQ(json::parse(bad->body)["error"]["type"], "malformed_json");

  auto big = c.Post(("/api/sessions/" + id + "/say").c_str(), std::string(1 << 20, 'x'), "application/json");
  ASSERT_TRUE(big);
  EXPECT_EQ(big->status, 413);
  EXPECT_EQ(json::parse(big->body)["error"]["type"], "payload_too_large");

  auto missing = c.Get("/api/sessions/s-unknown");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  EXPECT_EQ(json::parse(missing->body)["error"]["type"], "not_found");

  auto wrong = c.Delete(("/api/sessions/" + id).c_str());
  ASSERT_TRUE(wrong);
  EXPECT_EQ(wrong->status, 405);

  // Not HTTP at all, then a header line far too long: refused, and nothing breaks.
  const std::string garbage = mortar::testing::raw_exchange(s.port, "GARBAGE\r\n\r\n");
  // cpp-httplib answers a request line it cannot parse with 400.
  EXPECT_EQ(garbage.rfind("HTTP/1.1 400 ", 0), 0u) << garbage;
  const std::string long_header = mortar::testing::raw_exchange(
      s.port, "GET /api/health HTTP/1.1\r\nHost: x\r\nConnection: close\r\nX-Long: " + std::string(20000, 'a') + "\r\n\r\n");
  EXPECT_EQ(long_header.find("200 OK"), std::string::npos);

  auto health = c.Get("/api/health");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  EXPECT_TRUE(json::parse(health->body)["ok"]);
}

TEST_F(StudioServer, ARestartInTheMiddleOfASessionLosesNothing) {
  const char* paper = "Pick bricks from Table 1 and stack them as a wall on Table 2 with 3 layers, 3 bricks per layer.";
  std::string id;
  json before;
  {
    Running s(dir_);
    auto c = s.client();
    id = create(c);
    for (const char* text : {paper, "Move the wall 10cm backward", "put the bricks on the moon"}) {
      auto r = c.Post(("/api/sessions/" + id + "/say").c_str(), json{{"text", text}}.dump(), "application/json");
      ASSERT_TRUE(r);
      ASSERT_EQ(r->status, 200);
    }
    auto a = c.Post(("/api/sessions/" + id + "/approve").c_str(), "", "application/json");
    ASSERT_TRUE(a);
    EXPECT_EQ(a->status, 200);
    before = json::parse(c.Get(("/api/sessions/" + id).c_str())->body);
  }  // the server stops here
  Running again(dir_);
  auto c = again.client();
  auto r = c.Get(("/api/sessions/" + id).c_str());
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200);
  EXPECT_EQ(json::parse(r->body), before);
  EXPECT_EQ(before["session"]["turns"].size(), 3u);
  EXPECT_TRUE(before["session"]["approved"]);
  // The conversation goes on where it stopped.
  auto u = c.Post(("/api/sessions/" + id + "/undo").c_str(), "", "application/json");
  ASSERT_TRUE(u);
  const json undone = json::parse(u->body);
  EXPECT_EQ(undone["turn"]["status"], "ok");
  EXPECT_EQ(undone["session"]["plan"]["placements"].size(), 9u);
  EXPECT_EQ(undone["session"]["undo_depth"], 1);
}

}  // namespace
}  // namespace mortar::studio
