// `mortar export` when the folder fights back (issue 10, point 2): an older read-only .dat
// beside the .src, a folder where the .dat goes, a name that points outside --out. Reference: the folder's bytes before the
// run — a failed export leaves every file as it was and adds none; a KRL pair always carries one
// checksum.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "run_command.hpp"

namespace mortar::testing {
namespace {

namespace fs = std::filesystem;

const std::string kScene = std::string(MORTAR_SOURCE_DIR) + "/examples/scenes/brick_wall.json";
const std::string kWall =
    "Pick bricks from Table 1 and stack them as a wall on Table 2 with 3 layers, 3 bricks per layer.";

fs::path fresh_dir(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("mortar_hostile_export_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir;
}

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every file in the folder (temporaries included) and its bytes.
std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out[e.path().filename().string()] = read(e.path());
  return out;
}

std::vector<std::string> snapshot_names(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string checksum_in(const std::string& text) {
  const auto at = text.find("fnv1a64:");
  return at == std::string::npos ? "" : text.substr(at, 24);
}

CommandResult export_krl(const fs::path& dir, const std::string& second_turn) {
  std::vector<std::string> args = {"export", "--scene", kScene, "--say", kWall};
  if (!second_turn.empty()) args.insert(args.end(), {"--say", second_turn});
  args.insert(args.end(), {"--approve", "--format", "krl", "--out", dir.string()});
  return run(args);
}

TEST(HostileExport, AReadOnlyOldDatLeavesTheOldPairWhole) {
  const auto dir = fresh_dir("readonly");
  ASSERT_EQ(export_krl(dir, "").exit_code, 0);
  const auto old_checksum = checksum_in(read(dir / "brick_wall.src"));
  ASSERT_FALSE(old_checksum.empty());
  ASSERT_EQ(checksum_in(read(dir / "brick_wall.dat")), old_checksum);
  ::chmod((dir / "brick_wall.dat").c_str(), 0444);
  const auto before = snapshot(dir);
  const auto r = export_krl(dir, "move the wall 10 cm backward");
  // Refused even for root, whom the mode does not stop: a read-only file says "keep me".
  EXPECT_NE(r.exit_code, 0) << r.out;
  EXPECT_NE(r.err.find("brick_wall.dat"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("read-only"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(dir), before) << "a failed export changed the folder";
  // Whatever happened, the pair in the folder carries one checksum.
  EXPECT_EQ(checksum_in(read(dir / "brick_wall.src")), checksum_in(read(dir / "brick_wall.dat")));
  fs::remove_all(dir);
}

TEST(HostileExport, AFileThatCannotBeWrittenLeavesTheFolderAsItWas) {
  const auto dir = fresh_dir("blocked");
  ASSERT_EQ(export_krl(dir, "").exit_code, 0);
  fs::remove(dir / "brick_wall.dat");
  fs::create_directory(dir / "brick_wall.dat");  // in the way of the second file, for anyone
  const auto before = snapshot_names(dir);
  const auto old_src = read(dir / "brick_wall.src");
  const auto r = export_krl(dir, "move the wall 10 cm backward");
  EXPECT_NE(r.exit_code, 0) << r.out;
  EXPECT_NE(r.err.find("brick_wall.dat"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot_names(dir), before);
  EXPECT_EQ(read(dir / "brick_wall.src"), old_src) << "the .src was replaced although its .dat was not";
  fs::remove_all(dir);
}

TEST(HostileExport, AWritablePairIsReplacedWholeWithNoTemporariesLeft) {
  const auto dir = fresh_dir("replace");
  ASSERT_EQ(export_krl(dir, "").exit_code, 0);
  const auto old_checksum = checksum_in(read(dir / "brick_wall.src"));
  const auto r = export_krl(dir, "move the wall 10 cm backward");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto files = snapshot(dir);
  EXPECT_EQ(files.size(), 2u);  // the pair, nothing else
  const auto new_checksum = checksum_in(files.at("brick_wall.src"));
  EXPECT_NE(new_checksum, old_checksum);
  EXPECT_EQ(checksum_in(files.at("brick_wall.dat")), new_checksum);
  fs::remove_all(dir);
}

TEST(HostileExport, NamesArePlainFileNames) {
  const auto root = fresh_dir("names");
  const auto out = root / "a" / "b";
  for (const std::string format : {"json", "csv"}) {
    for (const std::string& name : std::vector<std::string>{"../../x", (root / "abs").string(), "..", "sub/x", ""}) {
      const auto r = run({"export", "--scene", kScene, "--say", kWall, "--approve", "--format", format, "--out",
                          out.string(), "--name", name});
      if (name.empty()) continue;  // an empty --name means the default
      EXPECT_NE(r.exit_code, 0) << format << " --name '" << name << "'\n" << r.out;
      EXPECT_NE(r.err.find("file name"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(fs::exists(root / "x.json") || fs::exists(root / "x.csv") || fs::exists(root / "abs.json") ||
                 fs::exists(root / "abs.csv") || fs::exists(root / "a" / "x.json"));
  }
  fs::remove_all(root);
}

}  // namespace
}  // namespace mortar::testing
