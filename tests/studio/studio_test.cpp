// The studio's API without HTTP (Studio::handle): each kind of bad request gets its status,
// type string and a plain message; turns, undo and approval change the session and its file;
// a new Studio on the same directory resumes every session exactly. Reference: the session
// module's own plan, and errors.hpp's table.
#include "mortar/studio/studio.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "mortar/scene/scene_io.hpp"
#include "mortar/studio/errors.hpp"
#include "../support/scenes.hpp"

namespace mortar::studio {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* kPaper = "Pick bricks from Table 1 and stack them as a wall on Table 2 with 3 layers, 3 bricks per layer.";

scene::Scene brick_wall() { return mortar::testing::load_example("brick_wall.json"); }

class StudioApi : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mortar_studio_api_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    studio_ = make();
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::unique_ptr<Studio> make() {
    StudioConfig c;
    c.sessions_dir = dir_.string();
    auto s = std::make_unique<Studio>(brick_wall(), c);
    auto opened = s->open();
    EXPECT_TRUE(opened);
    return s;
  }
  Response call(const std::string& method, const std::string& path, const std::string& body = "") {
    return studio_->handle({method, path, body, {}, {}});
  }
  std::string create() {
    const Response r = call("POST", "/api/sessions", "{}");
    EXPECT_EQ(r.status, 201) << r.body;
    return json::parse(r.body)["id"];
  }
  static json error_of(const Response& r) { return json::parse(r.body)["error"]; }

  fs::path dir_;
  std::unique_ptr<Studio> studio_;
};

TEST(StudioErrors, EveryKindHasOneStatusAndType) {
  EXPECT_EQ(http_error(ApiErrorKind::kMalformedJson).status, 400);
  EXPECT_EQ(http_error(ApiErrorKind::kMalformedJson).type, "malformed_json");
  EXPECT_EQ(http_error(ApiErrorKind::kInvalidRequest).status, 400);
  EXPECT_EQ(http_error(ApiErrorKind::kNotFound).status, 404);
  EXPECT_EQ(http_error(ApiErrorKind::kMethodNotAllowed).status, 405);
  EXPECT_EQ(http_error(ApiErrorKind::kConflict).status, 409);
  EXPECT_EQ(http_error(ApiErrorKind::kPayloadTooLarge).status, 413);
  EXPECT_EQ(http_error(ApiErrorKind::kInternal).status, 500);
  EXPECT_EQ(http_error(ApiErrorKind::kUnavailable).status, 503);
  EXPECT_EQ(api_error_kind(ErrorCode::kNotFound), ApiErrorKind::kNotFound);
  EXPECT_EQ(api_error_kind_for_status(413), ApiErrorKind::kPayloadTooLarge);
}

TEST_F(StudioApi, MalformedJsonIs400WithWhere) {
  const std::string id = create();
  const Response r = call("POST", "/api/sessions/" + id + "/say", "{\"text\": ");
  EXPECT_EQ(r.status, 400);
  EXPECT_EQ(error_of(r)["type"], "malformed_json");
  EXPECT_NE(error_of(r)["message"].get<std::string>().find("not valid JSON"), std::string::npos);
}

TEST_F(StudioApi, WrongShapeIs400InvalidRequest) {
  const std::string id = create();
  for (const char* body : {"[1, 2]", "{\"txt\": \"hi\"}", "{\"text\": 3}", "{\"text\": \"   \"}"}) {
    const Response r = call("POST", "/api/sessions/" + id + "/say", body);
    EXPECT_EQ(r.status, 400) << body;
    EXPECT_EQ(error_of(r)["type"], "invalid_request") << body;
  }
  const Response r = call("POST", "/api/sessions/" + id + "/say", json{{"text", std::string(3000, 'a')}}.dump());
  EXPECT_EQ(r.status, 400);
  EXPECT_NE(error_of(r)["message"].get<std::string>().find("3000 characters"), std::string::npos);
}

TEST_F(StudioApi, UnknownSessionAndEndpointAre404) {
  for (const char* path : {"/api/sessions/s-nope", "/api/sessions/s-nope/plan", "/api/sessions/..%2F/plan",
                           "/api/nothing", "/no/page"}) {
    const Response r = call("GET", path);
    EXPECT_EQ(r.status, 404) << path;
    EXPECT_EQ(error_of(r)["type"], "not_found") << path;
  }
  const Response say = call("POST", "/api/sessions/s-nope/say", "{\"text\": \"hi\"}");
  EXPECT_EQ(say.status, 404);
  EXPECT_NE(error_of(say)["message"].get<std::string>().find("There is no session 's-nope'"), std::string::npos);
}

TEST_F(StudioApi, WrongMethodIs405) {
  const std::string id = create();
  EXPECT_EQ(call("GET", "/api/sessions/" + id + "/say").status, 405);
  EXPECT_EQ(call("DELETE", "/api/sessions/" + id).status, 405);
  EXPECT_EQ(call("POST", "/api/scene").status, 405);
  EXPECT_EQ(error_of(call("PUT", "/")).at("type"), "method_not_allowed");
}

TEST_F(StudioApi, OversizedBodyIs413) {
  const std::string id = create();
  const Response r = call("POST", "/api/sessions/" + id + "/say", std::string(studio_->config().max_body_bytes + 1, ' '));
  EXPECT_EQ(r.status, 413);
  EXPECT_EQ(error_of(r)["type"], "payload_too_large");
}

TEST_F(StudioApi, ApproveWithoutAPlanIs409) {
  const std::string id = create();
  const Response r = call("POST", "/api/sessions/" + id + "/approve");
  EXPECT_EQ(r.status, 409);
  EXPECT_EQ(error_of(r)["type"], "conflict");
}

TEST_F(StudioApi, ThePageAndTheApiAreServed) {
  const Response page = call("GET", "/");
  EXPECT_EQ(page.status, 200);
  EXPECT_NE(page.content_type.find("text/html"), std::string::npos);
  EXPECT_EQ(call("GET", "/studio.js").status, 200);
  const json robot = json::parse(call("GET", "/api/robot").body);
  EXPECT_EQ(robot["model"], "kuka_kr60_3");
  EXPECT_EQ(robot["frames"].size(), 8u);
  EXPECT_EQ(json::parse(call("GET", "/api/scene").body)["objects"].size(), 11u);
  // A scene of boxes only has no meshes to draw; the endpoint is a GET like the others.
  const std::string id = create();
  const Response meshes = call("GET", "/api/sessions/" + id + "/meshes");
  EXPECT_EQ(meshes.status, 200) << meshes.body;
  EXPECT_EQ(json::parse(meshes.body), json::object());
  EXPECT_EQ(call("POST", "/api/sessions/" + id + "/meshes", "{}").status, 405);
}

TEST_F(StudioApi, TurnsUndoApproveAndResumeAfterRestart) {
  const std::string id = create();
  Response r = call("POST", "/api/sessions/" + id + "/say", json{{"text", kPaper}}.dump());
  ASSERT_EQ(r.status, 200) << r.body;
  json j = json::parse(r.body);
  EXPECT_EQ(j["turn"]["status"], "ok") << j["turn"]["message"];
  EXPECT_FALSE(j["turn"].contains("motions"));  // the plan comes once, in the session
  EXPECT_EQ(j["session"]["plan"]["motions"].size(), 54u);
  EXPECT_EQ(j["session"]["plan"]["placements"].size(), 9u);
  EXPECT_TRUE(j["saved"]);
  r = call("POST", "/api/sessions/" + id + "/say", json{{"text", "Move the wall 10cm backward"}}.dump());
  j = json::parse(r.body);
  EXPECT_EQ(j["turn"]["status"], "ok") << j["turn"]["message"];
  const json moved = j["session"]["plan"];
  r = call("POST", "/api/sessions/" + id + "/say", json{{"text", "move the wall 2 m to the left"}}.dump());
  EXPECT_NE(json::parse(r.body)["turn"]["status"], "ok");
  r = call("POST", "/api/sessions/" + id + "/approve");
  ASSERT_EQ(r.status, 200) << r.body;
  EXPECT_TRUE(json::parse(r.body)["session"]["approved"]);
  const json before = json::parse(call("GET", "/api/sessions/" + id).body);

  // A new studio on the same directory (the server restarted) has the session, exactly.
  studio_ = make();
  const json list = json::parse(call("GET", "/api/sessions").body)["sessions"];
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0]["id"], id);
  EXPECT_EQ(list[0]["turns"], 3);
  const json after = json::parse(call("GET", "/api/sessions/" + id).body);
  EXPECT_EQ(after, before);
  EXPECT_EQ(after["session"]["plan"], moved);
  // And it goes on: undo steps back to the first wall.
  r = call("POST", "/api/sessions/" + id + "/undo");
  j = json::parse(r.body);
  EXPECT_EQ(j["turn"]["status"], "ok");
  EXPECT_FALSE(j["session"]["approved"]);
  EXPECT_EQ(j["session"]["undo_depth"], 1);
}

TEST_F(StudioApi, AnUnreadableSessionFileIsReportedAndKept) {
  fs::create_directories(dir_);
  {
    std::ofstream(dir_ / "s-broken.json") << "{ not json";
  }
  StudioConfig c;
  c.sessions_dir = dir_.string();
  Studio s(brick_wall(), c);
  auto problems = s.open();
  ASSERT_TRUE(problems);
  ASSERT_EQ(problems->size(), 1u);
  EXPECT_NE((*problems)[0].find("s-broken.json: not resumed (the file is kept as it is)"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ / "s-broken.json"));
  EXPECT_EQ(s.session_count(), 0u);
}

}  // namespace
}  // namespace mortar::studio
