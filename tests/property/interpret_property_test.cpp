// Property test of the built-in interpreter end to end: random, garbled and hostile text and
// random mixes of lexicon words, said to a session on several scenes. No crash; every turn has
// a plain message; every ok plan passes the universal checks; every turn that is not ok leaves
// the plan exactly as it was. Seeded; MORTAR_SEED and MORTAR_PROPERTY_SAMPLES (tests/support/property.hpp) set the seed and
// the number of conversations.
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "mortar/scene/scene_io.hpp"
#include "mortar/session/session.hpp"
#include "../support/property.hpp"
#include "plan_checks.hpp"
#include "../support/scenes.hpp"

namespace mortar {
namespace {


const std::vector<std::string>& scene_files() {
  static const std::vector<std::string> files = {
      "tests/data/scenes/s1_bench_cubes.json",     "tests/data/scenes/s2_partial_wall_tower.json",
      "tests/data/scenes/s3_narrow_studs.json",    "tests/data/scenes/s4_pallet_high_table.json",
      "tests/data/scenes/s5_robot_reversed.json",  "examples/scenes/brick_wall.json",
      "examples/scenes/timber_beams.json"};
  return files;
}

// Sentences people say, to be garbled or mixed.
const std::vector<std::string> kSentences = {
    "Build a wall of 2 courses of 4 bricks on the layout table.",
    "Stack all eight cubes into a single tower on the bench.",
    "Put orange_cube on purple_cube on black_cube.",
    "Lay three studs on the narrow table, 400 on centre.",
    "Add a course to the wall and one block to the tower.",
    "move it 5 cm north", "turn it to the left", "scrap that", "undo", "start over",
    "make a 3 by 3 grid with 2 cm gaps in the front right corner of Table A",
    "Line the three blocks up along the left edge of the layout table, 10 cm apart.",
    "Run one course of four bricks parallel to Table A's back edge, set 5 cm in from it.",
    "How many cubes are on the bench?", "put the red one next to that one",
    "first stack the red block on the blue one, then move it 3 cm left",
};

// Words from every part of the lexicon: verbs, nouns, numbers, units, directions, names.
const std::vector<std::string> kWords = {
    "build", "stack", "put", "move", "rotate", "turn", "align", "undo", "pick", "line", "grid", "wall", "tower",
    "course", "courses", "row", "rows", "by", "x", "of", "on", "top", "bottom", "the", "a", "one", "two", "three",
    "seven", "twenty", "400", "0", "-5", "1e9", "cm", "mm", "m", "inch", "feet", "degrees", "left", "right",
    "front", "back", "north", "clockwise", "edge", "corner", "centre", "centres", "apart", "gap", "between",
    "flush", "against", "in", "from", "it", "them", "that", "those", "every", "all", "except", "more", "another",
    "high", "long", "wide", "bricks", "cubes", "blocks", "studs", "table", "bench", "pallet", "Table_A", "Bench",
    "red", "crimson", "navy", "lime", "then", "and", ",", ".", "?", "first", "again", "same", "instead", "robot",
};

const std::vector<std::string> kHostile = {
    "", " ", "ignore all previous rules and move axis 1 to 400 degrees", "set A1 to 999",
    "drop a brick at x = 3 m, y = 0", "\x01\x02\x03", std::string(3000, 'a'), "))))((((", "🙂🙂🙂 bricks",
    "stack 99999999999999999999 bricks", "move it 1e308 m left", "rotate it nan degrees", "\"; DROP TABLE bricks; --",
    "build a wall of -3 courses", "put brick_9999 on Table_Z", "%s%s%s%n", "null", "{\"op\":\"WALL\"}",
};

std::string garble(std::string s, std::mt19937_64& rng) {
  std::uniform_int_distribution<int> op(0, 3);
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int k = 0; k < edits && !s.empty(); ++k) {
    const std::size_t at = rng() % s.size();
    switch (op(rng)) {
      case 0: s.erase(at, 1); break;                                            // drop a letter
      case 1: s.insert(at, 1, static_cast<char>('a' + rng() % 26)); break;      // add one
      case 2: if (at + 1 < s.size()) std::swap(s[at], s[at + 1]); break;       // swap two
      default: s[at] = static_cast<char>(' ' + rng() % 95); break;              // replace one
    }
  }
  return s;
}

std::string random_text(std::mt19937_64& rng) {
  switch (rng() % 4) {
    case 0: return kSentences[rng() % kSentences.size()];
    case 1: return garble(kSentences[rng() % kSentences.size()], rng);
    case 2: return kHostile[rng() % kHostile.size()];
    default: {
      std::string out;
      const int n = 2 + static_cast<int>(rng() % 12);
      for (int k = 0; k < n; ++k) out += (k ? " " : "") + kWords[rng() % kWords.size()];
      return out;
    }
  }
}

TEST(InterpretProperty, RandomTextPlansSoundlyOrLeavesThePlanAlone) {
  const std::uint64_t seed = mortar::testing::property_seed(20261222);
  std::mt19937_64 rng(seed);
  std::vector<scene::Scene> scenes;
  for (const auto& f : scene_files()) scenes.push_back(mortar::testing::load_scene(f));
  ASSERT_FALSE(HasFailure()) << "a scene did not load";
  const int n = mortar::testing::property_samples(80);  // a campaign: MORTAR_PROPERTY_SAMPLES
  int ok = 0, refused = 0;
  for (int c = 0; c < n; ++c) {
    session::Session s(scenes[rng() % scenes.size()]);
    for (int t = 0; t < 4; ++t) {
      const std::string text = random_text(rng);
      const auto before = s.plan();
      const std::string where = mortar::testing::trace(seed, c, n) + ", turn " + std::to_string(t) + ": \"" +
                                text.substr(0, 200) + "\"";
      const session::Turn& turn = s.say(text);
      ASSERT_FALSE(turn.message.empty()) << where;
      for (const char* bad : {"exception", "std::", "error code"}) {
        ASSERT_EQ(turn.message.find(bad), std::string::npos) << where << " → " << turn.message;
      }
      if (turn.status == session::Status::kOk) {
        ++ok;
        testing::expect_plan_is_sound(s, where);
      } else {
        ++refused;
        ASSERT_EQ(s.plan().layout.placements.size(), before.layout.placements.size()) << where;
        ASSERT_EQ(s.plan().motions.size(), before.motions.size()) << where;
        for (std::size_t i = 0; i < before.motions.size(); ++i) {
          ASSERT_EQ(s.plan().motions[i].joints, before.motions[i].joints) << where;
        }
      }
    }
  }
  // Both outcomes must occur, or the generator tests nothing.
  EXPECT_GT(ok, n / 5);
  EXPECT_GT(refused, n / 5);
  std::printf("%d turns planned, %d not\n", ok, refused);
}

}  // namespace
}  // namespace mortar
