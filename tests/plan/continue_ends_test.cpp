// Verifies CONTINUE's `end` on a standing row laid with gaps and a standing wall
// (tests/data/scenes_gen9s10b/yard_rows.json): the end named grows, both ends for "both", the
// far end by default or the other one when only that one has room; a refusal says the edge it
// would hang over and how many fit; an end for a tower is refused; the standing objects stay.
// And QUERY size of a whole structure: its length, depth and height.
#include <gtest/gtest.h>

#include "v2_fixture.hpp"
#include "../support/scenes.hpp"

namespace mortar::plan {
namespace {

using testing::apply;

scene::Scene yard() { return mortar::testing::load_data("scenes_gen9s10b/yard_rows.json"); }

// The along-row coordinate (the table's x, world -y here) of each placed object.
std::vector<double> placed_x(const Layout& l) {
  std::vector<double> out;
  for (const auto& p : l.placements) out.push_back(0.2 - p.X_W_to.translation().y());
  return out;
}

TEST(ContinueEnds, TheNamedEndOfARowWithGapsGrowsAtItsPitch) {
  const auto s = yard();
  auto left = apply({}, R"([{"op": "CONTINUE", "structure": "paver_2", "add_count": 1, "end": "left"}])", s);
  ASSERT_TRUE(left) << left.error().message();
  ASSERT_EQ(left->placements.size(), 1u);
  EXPECT_NEAR(placed_x(*left)[0], -0.45, 0.005);  // 250 mm before the first paver
  auto right = apply({}, R"([{"op": "CONTINUE", "structure": "paver_1", "add_count": 1, "end": "right"}])", s);
  ASSERT_TRUE(right) << right.error().message();
  EXPECT_NEAR(placed_x(*right)[0], 0.55, 0.005);
  auto both = apply({}, R"([{"op": "CONTINUE", "structure": "paver_3", "add_count": 1, "end": "both"}])", s);
  ASSERT_TRUE(both) << both.error().message();
  ASSERT_EQ(both->placements.size(), 2u);
  for (const auto& p : both->placements) EXPECT_TRUE(s.rests_on(p.object, "Paver_Crate")) << p.object;
}

TEST(ContinueEnds, AnEndWithNoRoomIsRefusedSayingTheEdgeAndWhatFits) {
  const auto s = yard();
  auto two = apply({}, R"([{"op": "CONTINUE", "structure": "paver_1", "add_count": 2, "end": "right"}])", s);
  ASSERT_FALSE(two);
  const std::string m = two.error().message();
  EXPECT_NE(m.find("over the right edge of Wall_Table"), std::string::npos) << m;
  EXPECT_NE(m.find("2 more pavers would make the row on Wall_Table 1.20 m long"), std::string::npos) << m;
  EXPECT_NE(m.find("1 paver at the right end"), std::string::npos) << m;
  auto front = apply({}, R"([{"op": "CONTINUE", "structure": "paver_1", "add_count": 1, "end": "front"}])", s);
  ASSERT_FALSE(front);
  EXPECT_NE(front.error().message().find("runs left to right"), std::string::npos) << front.error().message();
  auto tower = apply({}, R"([{"op": "CONTINUE", "structure": "block_1", "add_count": 1, "end": "left"}])", s);
  ASSERT_FALSE(tower);
  EXPECT_NE(tower.error().message().find("grows on top"), std::string::npos) << tower.error().message();
}

TEST(ContinueEnds, AWallMadeLongerUsesTheEndWithRoomOrSaysNeitherHasIt) {
  const auto s = yard();
  // the wall's left end is 55 mm from the table's edge: one brick longer goes on at the right
  auto one = apply({}, R"([{"op": "CONTINUE", "structure": "brick_21", "add_count": 1}])", s);
  ASSERT_TRUE(one) << one.error().message();
  ASSERT_EQ(one->placements.size(), 2u);  // one a course
  for (double x : placed_x(*one)) EXPECT_GT(x, 0.3);
  auto left = apply({}, R"([{"op": "CONTINUE", "structure": "brick_21", "add_count": 1, "end": "left"}])", s);
  ASSERT_FALSE(left);
  EXPECT_NE(left.error().message().find("over the left edge"), std::string::npos) << left.error().message();
  auto three = apply({}, R"([{"op": "CONTINUE", "structure": "brick_21", "add_count": 3}])", s);
  ASSERT_FALSE(three);
  const std::string m = three.error().message();
  EXPECT_NE(m.find("at the right end it would hang"), std::string::npos) << m;
  EXPECT_NE(m.find("There is room for 2 bricks at the right end"), std::string::npos) << m;
  EXPECT_EQ(m.find("at each end"), std::string::npos) << m;  // either end was tried, not both
}

TEST(ContinueEnds, AnEndWithoutACountIsAnError) {
  const auto s = yard();
  Diagnostics d;
  auto prog = primitives::parse_program(nlohmann::json::parse(R"([{"op": "CONTINUE", "structure": "paver_1", "end": "left"}])"), s, d);
  EXPECT_FALSE(prog);
  EXPECT_NE(d.joined().find("goes with add_count"), std::string::npos) << d.joined();
}

TEST(ContinueEnds, TheSizeOfAWholeStructureIsItsLengthDepthAndHeight) {
  const auto s = yard();
  Diagnostics d;
  auto prog = primitives::parse_program(
      nlohmann::json::parse(R"([{"op": "QUERY", "ask": "size", "about": {"by": "task", "task": "WALL"}}])"), s, d);
  ASSERT_TRUE(prog) << d.joined();
  auto a = answer({}, std::get<primitives::Query>(prog->items.front()), s);
  ASSERT_TRUE(a) << a.error().message();
  // four bricks on 225 mm centres, two courses
  EXPECT_NE(a->find("is 0.89 m long, 0.10 m deep and 0.13 m high (2 courses of 4 bricks)"), std::string::npos) << *a;
}

}  // namespace
}  // namespace mortar::plan
