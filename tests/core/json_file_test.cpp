// Verifies core/json_file.hpp: a JSON file read from disk is the document, and every way it can
// fail (no such file, a folder, broken JSON) is one diagnostic in plain words, never an exception;
// broken JSON says the line and column where parsing stopped (counted by hand).
#include "mortar/core/json_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace mortar {
namespace {

namespace fs = std::filesystem;

class JsonFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mortar_json_file_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  fs::path dir_;
};

TEST_F(JsonFile, ReadsTheDocument) {
  Diagnostics d;
  const auto j = read_json_file(write("ok.json", "{\"name\": \"wall\", \"layers\": [1, 2, 3]}\n"), d);
  ASSERT_TRUE(j) << d.joined();
  EXPECT_TRUE(d.empty());
  EXPECT_EQ((*j)["name"], "wall");
  EXPECT_EQ((*j)["layers"].size(), 3u);
}

TEST_F(JsonFile, AMissingFileIsOneProblemInWords) {
  Diagnostics d;
  EXPECT_FALSE(read_json_file((dir_ / "there_is_none.json").string(), d));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d.items().front().path, "");
  EXPECT_NE(d.joined().find("cannot open the file"), std::string::npos) << d.joined();
}

TEST_F(JsonFile, AFolderIsNotReadAsAFile) {
  Diagnostics d;
  EXPECT_FALSE(read_json_file(dir_.string(), d));
  ASSERT_EQ(d.size(), 1u) << d.joined();
  EXPECT_NE(d.joined().find("is a folder"), std::string::npos) << d.joined();
}

TEST_F(JsonFile, BrokenJsonSaysWhereParsingStopped) {
  Diagnostics d;
  // Line 3, column 14: the second comma of `  "b": [1, 2,, 3]`.
  EXPECT_FALSE(read_json_file(write("broken.json", "{\n  \"a\": 1,\n  \"b\": [1, 2,, 3]\n}\n"), d));
  ASSERT_EQ(d.size(), 1u) << d.joined();
  EXPECT_NE(d.joined().find("line 3, column 14"), std::string::npos) << d.joined();
}

}  // namespace
}  // namespace mortar
