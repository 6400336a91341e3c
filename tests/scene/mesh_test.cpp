// Verifies scene/mesh.hpp on mesh files the test writes (ASCII STL, OBJ, PLY of boxes whose
// triangles and extents are known): each format gives the same triangles, moved so that their
// bounding box is centred on the origin; a missing file, a folder, a file that is no mesh, one
// without triangles and one with a vertex that is not a number are refused with the file named.
#include "mortar/scene/mesh.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include "../support/meshes.hpp"

namespace mortar::scene {
namespace {

namespace fs = std::filesystem;
using mortar::testing::MeshBox;

class MeshFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mortar_mesh_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// An L of two boxes, 0.4 × 0.3 × 0.1 m overall, its corner away from the origin.
const std::vector<MeshBox> kL = {{{1.0, 2.0, 0.0}, {1.4, 2.1, 0.1}}, {{1.0, 2.1, 0.0}, {1.1, 2.3, 0.1}}};

TEST_F(MeshFiles, EachFormatGivesTheTrianglesCentredOnTheirBox) {
  const auto t = mortar::testing::triangles_of(kL);
  mortar::testing::write_obj(dir_ / "l.obj", t);
  mortar::testing::write_stl(dir_ / "l.stl", t);
  mortar::testing::write_ply(dir_ / "l.ply", t);
  for (const char* name : {"l.obj", "l.stl", "l.ply"}) {
    const auto m = read_mesh((dir_ / name).string());
    ASSERT_TRUE(m) << name << ": " << m.error().message();
    EXPECT_EQ(m->triangles.size(), 24u) << name;
    EXPECT_LT((m->lo() - Vec3(-0.2, -0.15, -0.05)).norm(), 1e-6) << name;
    EXPECT_LT((m->hi() - Vec3(0.2, 0.15, 0.05)).norm(), 1e-6) << name;
    EXPECT_TRUE(fs::path(m->file).is_absolute()) << m->file;
    // The L's inner corner, centred: (1.1, 2.1) − (1.2, 2.15) is a vertex.
    bool corner = false;
    for (const Vec3& v : m->vertices) corner = corner || (v - Vec3(-0.1, -0.05, 0.05)).norm() < 1e-6;
    EXPECT_TRUE(corner) << name;
  }
}

TEST_F(MeshFiles, BadFilesAreRefusedNamingTheFile) {
  const auto refused = [](const fs::path& p) {
    const auto m = read_mesh(p.string());
    EXPECT_FALSE(m) << p;
    if (m) return std::string();
    EXPECT_NE(m.error().message().find(p.string()), std::string::npos) << m.error().message();
    EXPECT_EQ(m.error().code(), ErrorCode::kBadInput);
    return m.error().message();
  };
  EXPECT_NE(refused(dir_ / "nothing.stl").find("does not exist"), std::string::npos);
  EXPECT_NE(refused(dir_).find("is a folder"), std::string::npos);
  mortar::testing::write_text(dir_ / "words.stl", "these are words, not triangles\n");
  EXPECT_NE(refused(dir_ / "words.stl").find("cannot be read"), std::string::npos);
  mortar::testing::write_text(dir_ / "points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
  const std::string none = refused(dir_ / "points.obj");
  EXPECT_TRUE(none.find("no triangles") != std::string::npos || none.find("cannot be read") != std::string::npos) << none;
  mortar::testing::write_text(dir_ / "nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_NE(refused(dir_ / "nan.obj").find("not a finite number"), std::string::npos);
}

}  // namespace
}  // namespace mortar::scene
