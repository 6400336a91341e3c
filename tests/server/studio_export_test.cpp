// Export through the studio's API (Studio::handle): refused in words while the plan is not
// approved, a format the robot does not take named with those it does, the preflight's findings,
// and the program — one file as it is, several in a ZIP whose entries are the export module's
// files byte for byte. Reference: robot_program::generate on the same session file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "archive.hpp"
#include "mortar/export/export.hpp"
#include "mortar/scene/scene_io.hpp"
#include "mortar/session/session_io.hpp"
#include "mortar/studio/studio.hpp"
#include "../support/scenes.hpp"

namespace mortar::studio {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* kPaper = "Pick bricks from Table 1 and stack them as a wall on Table 2 with 3 layers, 3 bricks per layer.";

std::string header(const Response& r, const std::string& name) {
  for (const auto& [k, v] : r.headers) {
    if (k == name) return v;
  }
  return "";
}

std::uint32_t u32(const std::string& b, std::size_t at) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(b[at])) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 1])) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 2])) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + 3])) << 24;
}
std::uint32_t u16(const std::string& b, std::size_t at) { return u32(b + std::string(2, '\0'), at) & 0xFFFF; }

// The entries of a stored ZIP: name → bytes, each checked against its CRC-32.
std::map<std::string, std::string> unzip(const std::string& zip) {
  std::map<std::string, std::string> out;
  std::size_t at = 0;
  while (at + 30 <= zip.size() && u32(zip, at) == 0x04034b50) {
    const std::uint32_t crc = u32(zip, at + 14), size = u32(zip, at + 18);
    const std::uint32_t name_len = u16(zip, at + 26), extra = u16(zip, at + 28);
    const std::string name = zip.substr(at + 30, name_len);
    const std::string bytes = zip.substr(at + 30 + name_len + extra, size);
    EXPECT_EQ(internal::crc32(bytes), crc) << name;
    out[name] = bytes;
    at += 30 + name_len + extra + size;
  }
  EXPECT_EQ(u32(zip, at), 0x02014b50u);
  return out;
}

class StudioExport : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mortar_studio_export_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    StudioConfig c;
    c.sessions_dir = dir_.string();
    studio_ = std::make_unique<Studio>(mortar::testing::load_example("brick_wall.json"), c);
    ASSERT_FALSE(HasFailure()) << "examples/scenes/brick_wall.json does not load";
    ASSERT_TRUE(studio_->open());
    id_ = json::parse(call("POST", "/api/sessions", "{}").body)["id"];
    ASSERT_EQ(call("POST", "/api/sessions/" + id_ + "/say", json{{"text", kPaper}}.dump()).status, 200);
  }
  void TearDown() override { fs::remove_all(dir_); }
  Response call(const std::string& method, const std::string& path, const std::string& body = "",
                std::map<std::string, std::string> query = {}) {
    return studio_->handle({method, path, body, std::move(query), {}});
  }
  Response get_export(const std::string& format) {
    return call("GET", "/api/sessions/" + id_ + "/export", "", {{"format", format}});
  }
  fs::path dir_;
  std::unique_ptr<Studio> studio_;
  std::string id_;
};

TEST(StudioArchive, Crc32OfTheCheckString) { EXPECT_EQ(internal::crc32("123456789"), 0xCBF43926ul); }

TEST_F(StudioExport, RefusedInWordsBeforeApproval) {
  const Response r = get_export("krl");
  EXPECT_EQ(r.status, 409);
  const json e = json::parse(r.body)["error"];
  EXPECT_EQ(e["type"], "conflict");
  EXPECT_NE(e["message"].get<std::string>().find("not been approved"), std::string::npos) << e;
  const json pf = json::parse(call("GET", "/api/sessions/" + id_ + "/preflight", "", {{"format", "krl"}}).body);
  EXPECT_EQ(pf["approved"], false);
  EXPECT_EQ(pf["ok"], false);
  EXPECT_FALSE(pf.contains("download"));
}

TEST_F(StudioExport, AFormatTheRobotDoesNotTakeNamesThoseItDoes) {
  ASSERT_EQ(call("POST", "/api/sessions/" + id_ + "/approve", "{}").status, 200);
  for (const std::string f : {"", "gcode"}) {
    const Response r = get_export(f);
    EXPECT_EQ(r.status, 400) << f;
    EXPECT_NE(json::parse(r.body)["error"]["message"].get<std::string>().find("krl, json or csv"), std::string::npos)
        << r.body;
  }
  const json robot = json::parse(call("GET", "/api/sessions/" + id_ + "/robot").body);
  EXPECT_EQ(robot["export_formats"], json::array({"krl", "json", "csv"}));
}

TEST_F(StudioExport, TheProgramIsTheExportModulesFilesByteForByte) {
  ASSERT_EQ(call("POST", "/api/sessions/" + id_ + "/approve", "{}").status, 200);
  const std::string file = (dir_ / (id_ + ".json")).string();
  Diagnostics d;
  auto saved = session::load_session_file(file, d);
  ASSERT_TRUE(saved) << d.joined();
  robot_program::Provenance provenance;
  provenance.session_file = file;
  for (const auto format : {robot_program::Format::kKrl, robot_program::Format::kJson, robot_program::Format::kCsv}) {
    const auto want = robot_program::generate(*saved, format, {}, provenance);
    ASSERT_TRUE(want) << want.error().message();
    const Response r = get_export(robot_program::to_string(format));
    ASSERT_EQ(r.status, 200) << r.body;
    const json pf = json::parse(call("GET", "/api/sessions/" + id_ + "/preflight", "", {{"format", robot_program::to_string(format)}}).body);
    EXPECT_EQ(pf["ok"], true) << pf;
    if (want->files.size() == 1) {
      EXPECT_EQ(r.body, want->files[0].text);
      EXPECT_EQ(header(r, "Content-Disposition"), "attachment; filename=\"" + want->files[0].name + "\"");
      EXPECT_EQ(pf["download"], want->files[0].name);
    } else {
      EXPECT_EQ(r.content_type, "application/zip");
      const std::string& first = want->files[0].name;
      EXPECT_EQ(header(r, "Content-Disposition"), "attachment; filename=\"" + first.substr(0, first.rfind('.')) + ".zip\"");
      const auto entries = unzip(r.body);
      ASSERT_EQ(entries.size(), want->files.size());
      for (const auto& f : want->files) EXPECT_EQ(entries.at(f.name), f.text) << f.name;
    }
  }
}

}  // namespace
}  // namespace mortar::studio
