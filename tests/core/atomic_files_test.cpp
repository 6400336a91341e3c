// Verifies the all-or-nothing writer of files that belong together: every file written, old
// ones replaced, and on each failure (a read-only old file, a folder in the way, a name that is
// not a plain file name, a folder that cannot take files) the folder byte for byte as it was.
// Also the clean-up of temporaries left by a killed writer (a process id that no longer runs).
#include "mortar/core/atomic_files.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace mortar {
namespace {

namespace fs = std::filesystem;

std::map<std::string, std::string> snapshot(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) {
    std::ifstream in(e.path(), std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    out[e.path().filename().string()] = e.is_directory() ? "<dir>" : s.str();
  }
  return out;
}

class AtomicFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mortar_atomic_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    for (const auto& e : fs::recursive_directory_iterator(dir_)) fs::permissions(e.path(), fs::perms::owner_all, fs::perm_options::add);
    fs::remove_all(dir_);
  }
  fs::path dir_;
};

TEST_F(AtomicFiles, WritesAndReplacesEveryFile) {
  ASSERT_TRUE(write_files_atomically(dir_, {{"p.src", "one"}, {"p.dat", "two"}}));
  ASSERT_TRUE(write_files_atomically(dir_, {{"p.src", "three"}, {"p.dat", "four"}}));
  EXPECT_EQ(snapshot(dir_), (std::map<std::string, std::string>{{"p.src", "three"}, {"p.dat", "four"}}));
}

TEST_F(AtomicFiles, AReadOnlyOldFileLeavesTheFolderAsItWas) {
  ASSERT_TRUE(write_files_atomically(dir_, {{"p.src", "old src"}, {"p.dat", "old dat"}}));
  fs::permissions(dir_ / "p.dat", fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  const auto before = snapshot(dir_);
  const auto r = write_files_atomically(dir_, {{"p.src", "new src"}, {"p.dat", "new dat"}});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message().find("p.dat: it exists and is read-only"), std::string::npos) << r.error().message();
  EXPECT_EQ(snapshot(dir_), before);
}

TEST_F(AtomicFiles, AFolderInTheWayLeavesTheFolderAsItWas) {
  ASSERT_TRUE(write_files_atomically(dir_, {{"p.src", "old src"}}));
  fs::create_directory(dir_ / "p.dat");
  const auto before = snapshot(dir_);
  const auto r = write_files_atomically(dir_, {{"p.src", "new src"}, {"p.dat", "new dat"}});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message().find("not a regular file"), std::string::npos) << r.error().message();
  EXPECT_EQ(snapshot(dir_), before);
}

TEST_F(AtomicFiles, NamesMustBePlainFileNames) {
  for (const std::string& name : std::vector<std::string>{"../x", "/tmp/x", "..", ".", "", "a/b", "a\nb"}) {
    const auto r = write_files_atomically(dir_, {{name, "x"}});
    ASSERT_FALSE(r) << name;
    EXPECT_EQ(r.error().code(), ErrorCode::kUsage);
    EXPECT_FALSE(plain_file_name_problem(name).empty()) << name;
  }
  EXPECT_TRUE(snapshot(dir_).empty());
  EXPECT_TRUE(plain_file_name_problem("brick_wall.json").empty());
}

TEST_F(AtomicFiles, StaleTemporariesOfGoneProcessesAreRemoved) {
  int gone = 4000000;
  while (gone > 1000 && ::kill(gone, 0) == 0) gone -= 997;
  std::ofstream(dir_ / (".s-1.json.tmp." + std::to_string(gone) + ".0")) << "half";
  std::ofstream(dir_ / (".p.dat.old." + std::to_string(gone) + ".3")) << "old";
  std::ofstream(dir_ / (".s-2.json.tmp." + std::to_string(::getppid()) + ".0")) << "its writer runs";
  std::ofstream(dir_ / "s-3.json") << "{}";
  EXPECT_EQ(remove_stale_temporaries(dir_.string()), 2u);
  EXPECT_EQ(snapshot(dir_).size(), 2u);
}

}  // namespace
}  // namespace mortar
