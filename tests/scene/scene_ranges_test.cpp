// Verifies the range of every scene number (scene_ranges.hpp) on hand-made scenes: each value
// out of range is named by its field with the rule broken; values at the limits pass; the
// quaternion check accepts four-decimal unit quaternions and refuses [1e300]×4 (which a silent
// normalisation would turn into a rotation).
#include "scene_ranges.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace mortar::scene::internal {
namespace {

using nlohmann::json;

json scene_with(const json& base, const json& tool, const json& object_pose, double mass = 1.0) {
  return {{"robot", {{"model", "kuka_kr60_3"}, {"base", base}, {"tool", tool}}},
          {"objects", {{{"name", "b"}, {"pose", object_pose}, {"mass", mass}}}}};
}

const json kPose = {{"xyz", {0, 0, 0}}, {"rpy_deg", {0, 0, 0}}};

std::string problems(const json& scene) {
  Diagnostics d;
  EXPECT_FALSE(check_ranges(scene, d));
  return d.joined();
}

TEST(SceneRanges, LimitsPass) {
  Diagnostics d;
  EXPECT_TRUE(check_ranges(scene_with({{"xyz", {1000, -1000, 0}}, {"rpy_deg", {360, -360, 0}}},
                                      {{"xyz", {0, 0, 2.0}}, {"quat_wxyz", {0.7071, 0, 0, 0.7071}}}, kPose, 10000),
                           d))
      << d.joined();
}

TEST(SceneRanges, EachNumberOutOfRangeIsNamed) {
  EXPECT_NE(problems(scene_with({{"xyz", {1e300, 0, 0}}}, kPose, kPose)).find("robot.base.xyz[0]: is 1e+300 m"),
            std::string::npos);
  EXPECT_NE(problems(scene_with({{"xyz", {0, 0, 0}}, {"rpy_deg", {0, 0, 1e308}}}, kPose, kPose))
                .find("robot.base.rpy_deg[2]: is 1e+308 degrees, outside ±360 degrees"),
            std::string::npos);
  EXPECT_NE(problems(scene_with(kPose, {{"xyz", {0, 0, 1e6}}}, kPose)).find("robot.tool.xyz[2]"), std::string::npos);
  EXPECT_NE(problems(scene_with(kPose, kPose, {{"xyz", {0, 0, 0}}, {"rpy_deg", {0, 0, 400}}}))
                .find("objects[0].pose.rpy_deg[2]"),
            std::string::npos);
  EXPECT_NE(problems(scene_with(kPose, kPose, kPose, 2e4)).find("objects[0].mass: is 20000 kg"), std::string::npos);
}

TEST(SceneRanges, QuaternionsMustBeUnit) {
  const std::string huge = problems(scene_with({{"xyz", {0, 0, 0}}, {"quat_wxyz", {1e300, 1e300, 1e300, 1e300}}}, kPose, kPose));
  EXPECT_NE(huge.find("robot.base.quat_wxyz: has length far above 1"), std::string::npos) << huge;
  const std::string half = problems(scene_with(kPose, kPose, {{"xyz", {0, 0, 0}}, {"quat_wxyz", {0.5, 0, 0, 0}}}));
  EXPECT_NE(half.find("objects[0].pose.quat_wxyz: has length 0.5"), std::string::npos) << half;
}

}  // namespace
}  // namespace mortar::scene::internal
