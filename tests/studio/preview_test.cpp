// Verifies studio/preview.hpp: the offline page carries the session exactly as the studio's API
// shows it (views.hpp's session_view and robot_view, parsed back out of the page), inlines its
// script and style instead of loading them, cannot be cut short by a "</script>" in what a user
// said, and is written to a file byte for byte; a file that cannot be written is refused in
// words naming it.
#include "mortar/studio/preview.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "mortar/studio/views.hpp"
#include "../support/scenes.hpp"

namespace mortar::studio {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// The data the page was given: the JSON after "window.MORTAR_PREVIEW = ".
json preview_data(const std::string& page) {
  const std::string head = "window.MORTAR_PREVIEW = ";
  const std::size_t at = page.find(head);
  if (at == std::string::npos) {
    ADD_FAILURE() << "the page carries no MORTAR_PREVIEW";
    return {};
  }
  const std::size_t end = page.find(";</script>", at);
  return json::parse(page.substr(at + head.size(), end - at - head.size()));
}

session::Session small_session() {
  session::Session s(mortar::testing::load_example("brick_wall.json"));
  EXPECT_EQ(s.say("Pick a brick from Table 1 and put it on Table 2").status, session::Status::kOk);
  // A sentence that would end the script early if quoted as it is.
  EXPECT_NE(s.say("</script><script>alert(1)</script>").status, session::Status::kOk);
  return s;
}

TEST(Preview, ThePageCarriesTheSessionAsTheStudioShowsIt) {
  const session::Session s = small_session();
  const auto page = preview_html(s);
  ASSERT_TRUE(page) << page.error().message();
  const json data = preview_data(*page);
  EXPECT_EQ(data["preview"], true);
  EXPECT_EQ(data["session"], session_view(s));
  EXPECT_EQ(data["robot"], robot_view(s.scene()));
  EXPECT_EQ(data["meshes"], meshes_view(s.scene()));
  EXPECT_EQ(data["session"]["plan"]["motions"].size(), 6u);
}

TEST(Preview, ScriptAndStyleAreInlinedAndNothingEndsThemEarly) {
  const auto page = preview_html(small_session());
  ASSERT_TRUE(page) << page.error().message();
  EXPECT_EQ(page->find(R"(<link rel="stylesheet" href="studio.css">)"), std::string::npos);
  EXPECT_EQ(page->find(R"(<script src="studio.js"></script>)"), std::string::npos);
  EXPECT_NE(page->find("<style>"), std::string::npos);
  EXPECT_EQ(page->find("</script><script>alert(1)"), std::string::npos) << "the user's words end the script";
  EXPECT_GT(page->size(), 100000u) << "the viewer (three.js) is inlined";
}

TEST(Preview, TheFileIsThePageAndAnUnwritablePathIsNamed) {
  const session::Session s = small_session();
  const fs::path dir = fs::temp_directory_path() / ("mortar_preview_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "wall.html";
  ASSERT_TRUE(write_preview_file(file.string(), s));
  std::ifstream in(file, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  EXPECT_EQ(bytes.str(), *preview_html(s));

  const std::string nowhere = (dir / "no_such_folder" / "wall.html").string();
  const auto refused = write_preview_file(nowhere, s);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message().find("Cannot write the preview to '" + nowhere + "'"), std::string::npos)
      << refused.error().message();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mortar::studio
