// Property test of the promise: whatever primitive program arrives (random, absurd or
// malformed), on random scenes, a turn either plans with every motion reachable (forward
// kinematics of its joints equals its TCP within 0.1 mm) and within joint limits with no two
// objects overlapping, or fails with a plain message and leaves the plan exactly as it was.
// Seeded; MORTAR_SEED and MORTAR_PROPERTY_SAMPLES (tests/support/property.hpp) set the seed and
// the number of random conversations.
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

#include "mortar/plan/motion.hpp"
#include "mortar/session/session.hpp"
#include "../support/property.hpp"
#include "plan_checks.hpp"
#include "program_gen.hpp"

namespace mortar {
namespace {

using nlohmann::json;


using testing::random_program;
using testing::random_scene;
using testing::Rng;
using testing::expect_plan_is_sound;

TEST(PlanProperty, RandomProgramsOnRandomScenesPlanSoundlyOrFailCleanly) {
  const std::uint64_t seed = mortar::testing::property_seed(20261213);
  Rng r{std::mt19937_64(seed)};
  const int n = mortar::testing::property_samples(150);
  int ok = 0, failed = 0;
  for (int c = 0; c < n; ++c) {
    session::Session s(random_scene(r));
    for (int t = 0; t < 4; ++t) {
      const json prog = random_program(r, s.scene(), t == 0);
      const auto before = s.plan();
      const std::string where = mortar::testing::trace(seed, c, n) + ", turn " + std::to_string(t) + ": " + prog.dump();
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
