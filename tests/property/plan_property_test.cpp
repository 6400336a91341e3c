// Property test of the promise: whatever primitive program arrives (random, absurd or
// malformed), on random scenes, a turn either plans with every motion reachable (forward
// kinematics of its joints equals its TCP within 0.1 mm) and within joint limits with no two
// objects overlapping, or fails with a plain message and leaves the plan exactly as it was.
// Seeded; MORTAR_PROPERTY_SAMPLES sets the number of random conversations.
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

#include "mortar/plan/motion.hpp"
#include "mortar/session/session.hpp"
#include "program_gen.hpp"

namespace mortar {
namespace {

using nlohmann::json;

int samples(int fallback) {
  const char* env = std::getenv("MORTAR_PROPERTY_SAMPLES");
  return env ? std::max(1, std::atoi(env)) : fallback;
}

using testing::random_program;
using testing::random_scene;
using testing::Rng;

// Independent of the planner's own checks: FK, limits, the cycle's shape, and no overlaps in
// the final arrangement.
void expect_plan_is_sound(const session::Session& s, const std::string& where) {
  const auto arm = plan::make_arm(s.scene());
  const auto& pl = s.plan();
  ASSERT_EQ(pl.motions.size(), 6 * pl.layout.placements.size()) << where;
  for (const auto& m : pl.motions) {
    ASSERT_TRUE(arm.model().within_limits(m.joints)) << where << " " << m.object;
    const Pose fk = arm.tcp_pose(m.joints);
    ASSERT_LT(position_error(fk, m.X_W_tcp), 1e-4) << where << " " << m.object << " " << plan::to_string(m.step);
    ASSERT_LT(rotation_error(fk, m.X_W_tcp), 1e-4) << where;
  }
  std::vector<Box> final_boxes;
  std::vector<std::string> names;
  for (const auto& o : s.scene().objects()) {
    Pose X = o.X_WO;
    for (const auto& p : pl.layout.placements) {
      if (p.object == o.name) X = p.X_W_to;
    }
    final_boxes.push_back(o.box_at(X));
    names.push_back(o.name);
  }
  for (std::size_t i = 0; i < final_boxes.size(); ++i) {
    for (std::size_t k = i + 1; k < final_boxes.size(); ++k) {
      ASSERT_FALSE(boxes_overlap(final_boxes[i], final_boxes[k], 0.001)) << where << ": " << names[i] << " / " << names[k];
    }
  }
}

TEST(PlanProperty, RandomProgramsOnRandomScenesPlanSoundlyOrFailCleanly) {
  Rng r{std::mt19937_64(20261213)};
  const int n = samples(150);
  int ok = 0, failed = 0;
  for (int c = 0; c < n; ++c) {
    session::Session s(random_scene(r));
    for (int t = 0; t < 4; ++t) {
      const json prog = random_program(r, s.scene(), t == 0);
      const auto before = s.plan();
      const std::string where = "conversation " + std::to_string(c) + " turn " + std::to_string(t) + ": " + prog.dump();
      const session::Turn& turn = s.apply(prog, "random", "test");
      ASSERT_FALSE(turn.message.empty()) << where;
      for (const char* bad : {"exception", "std::", "nan", "error code"}) {
        ASSERT_EQ(turn.message.find(bad), std::string::npos) << where << " → " << turn.message;
      }
      if (turn.status == session::Status::kOk) {
        ++ok;
        expect_plan_is_sound(s, where);
      } else {
        ++failed;
        if (std::getenv("MORTAR_PROPERTY_VERBOSE")) std::printf("refused (turn %d): %s\n   %s\n", t, turn.message.c_str(), prog.dump().c_str());
        ASSERT_EQ(s.plan().layout.placements.size(), before.layout.placements.size()) << where;
        ASSERT_EQ(s.plan().motions.size(), before.motions.size()) << where;
        for (std::size_t i = 0; i < before.motions.size(); ++i) {
          ASSERT_EQ(s.plan().motions[i].joints, before.motions[i].joints) << where;
        }
      }
    }
  }
  // Both outcomes must really occur, or the generator tests nothing.
  EXPECT_GT(ok, n / 5);
  EXPECT_GT(failed, n / 10);
  std::printf("%d turns planned, %d refused\n", ok, failed);
}

}  // namespace
}  // namespace mortar
