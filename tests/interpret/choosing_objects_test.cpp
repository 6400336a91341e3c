// Choosing objects by what was said (issue 9, points 11 and 12), stage by stage, on
// tests/data/scenes_gen9s10c/pallet_piles.json: a pile picked top first, a label every object
// of a kind shares read as that kind, trade and group colour words.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "analysis.hpp"
#include "colour_groups.hpp"
#include "label_kind.hpp"
#include "lexicon.hpp"
#include "pick_order.hpp"
#include "mortar/scene/scene_io.hpp"
#include "../support/scenes.hpp"

namespace mortar::interpret::internal {
namespace {

const scene::Scene& piles() {
  static const scene::Scene s = mortar::testing::load_data("scenes_gen9s10c/pallet_piles.json");
  return s;
}

TEST(PickOrder, WhatLiesOnTopComesBeforeWhatItLiesOn) {
  // brick_17 lies on brick_1, brick_18 on brick_2; brick_4 has nothing on it
  std::vector<std::string> names = {"brick_1", "brick_2", "brick_4", "brick_17", "brick_18"};
  order_for_picking(piles(), names);
  EXPECT_EQ(names, (std::vector<std::string>{"brick_4", "brick_17", "brick_18", "brick_1", "brick_2"}));
}

TEST(PickOrder, AGroupWithNothingOnItKeepsItsOrder) {
  std::vector<std::string> names = {"brick_6", "brick_4", "brick_5"};
  order_for_picking(piles(), names);
  EXPECT_EQ(names, (std::vector<std::string>{"brick_6", "brick_4", "brick_5"}));
}

TEST(LabelKind, ALabelAllOfAKindShareNamesTheKind) {
  const SceneIndex index(piles());
  EXPECT_TRUE(label_is_kind(index, {"quarter_1", "quarter_2", "quarter_3", "quarter_4"}));
  EXPECT_FALSE(label_is_kind(index, {"quarter_1", "quarter_2"}));  // not all of them: a group
  EXPECT_FALSE(label_is_kind(index, {"quarter_1"}));
  EXPECT_FALSE(label_is_kind(index, {"quarter_1", "brick_1"}));
}

TEST(LabelKind, ThreeQuarterBlocksIsACountOfTheKind) {
  const SceneIndex index(piles());
  Context ctx;
  ctx.scene = &piles();
  const Analysis a = make_analysis("tower of three quarter blocks on table 1", index, ctx);
  const Mention* kind = nullptr;
  for (const auto& m : a.mentions) {
    if (m.type == "quarter_block") kind = &m;
  }
  ASSERT_NE(kind, nullptr) << "no mention of the quarter_block kind";
  EXPECT_EQ(kind->kind, Mention::Kind::kType);
  EXPECT_EQ(kind->count, 3);
  EXPECT_EQ(kind->names.size(), 4u);
}

TEST(ColourWords, TradeAndGroupWordsChooseByLikeness) {
  EXPECT_EQ(alike_colours("buff").front(), "yellow");
  EXPECT_EQ(alike_colours("terracotta").front(), "red");
  EXPECT_TRUE(in_colour_group(colour_group("primary"), "Blue"));
  EXPECT_FALSE(in_colour_group(colour_group("primary"), "green"));
  EXPECT_TRUE(in_colour_group(colour_group("secondary"), "orange"));
}

}  // namespace
}  // namespace mortar::interpret::internal
