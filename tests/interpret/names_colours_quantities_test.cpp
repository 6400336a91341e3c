// Names, colours and quantities stage by stage (issue 9, gen9b), on the scenes of
// tests/data/scenes_gen9b: scene names before directions, ranges and letters of names, colours
// by shade, fractions written with digits, vague counts.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "analysis.hpp"
#include "colour_groups.hpp"
#include "exception_words.hpp"
#include "mortar/scene/scene_io.hpp"
#include "../support/scenes.hpp"

namespace mortar::interpret::internal {
namespace {

const scene::Scene& gen9b_scene(const std::string& name) {
  static std::map<std::string, scene::Scene> cache;
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  return cache.emplace(name, mortar::testing::load_data("scenes_gen9b/" + name + ".json")).first->second;
}

struct Fixture {
  explicit Fixture(const std::string& scene) : index(gen9b_scene(scene)) { ctx.scene = &gen9b_scene(scene); }
  Analysis read(const std::string& text) { return make_analysis(text, index, ctx); }
  const Mention* naming(const Analysis& a, const std::string& name) const {
    for (const auto& m : a.mentions) {
      if (m.names.size() == 1 && m.names[0] == name) return &m;
    }
    return nullptr;
  }
  SceneIndex index;
  Context ctx;
};

TEST(NamesStage, ASupportsNameIsNoDirection) {
  Fixture f("named_yard");
  const Analysis a = f.read("put the bricks on the left pallet in a row on row a");
  ASSERT_FALSE(a.mentions.empty());
  EXPECT_EQ(a.mentions[0].names.size(), 8u) << "'on the left' took some of the bricks";
  EXPECT_NE(f.naming(a, "Left_Pallet"), nullptr);
  EXPECT_NE(f.naming(a, "Row_A"), nullptr);
  Fixture g("two_trays");
  const Analysis b = g.read("put the blue blocks from the right tray on the work table");
  EXPECT_FALSE(find_anchor(b).has_value()) << "'the right tray' read as an edge";
}

TEST(NamesStage, RangesLettersAndTheKindAfterAName) {
  Fixture f("named_yard");
  const Analysis a = f.read("put bricks 1 to 4 on row A");
  ASSERT_FALSE(a.mentions.empty());
  EXPECT_EQ(a.mentions[0].names, (std::vector<std::string>{"brick_1", "brick_2", "brick_3", "brick_4"}));
  const Analysis b = f.read("stack blocks A through C on the base");
  ASSERT_FALSE(b.mentions.empty());
  EXPECT_EQ(b.mentions[0].names, (std::vector<std::string>{"block_A", "block_B", "block_C"}));
  const Analysis c = f.read("put the B block on tower 2");
  EXPECT_NE(f.naming(c, "block_B"), nullptr);
  const Analysis d = f.read("put block E on the base");
  ASSERT_FALSE(d.mentions.empty());
  EXPECT_EQ(d.mentions[0].kind, Mention::Kind::kMissing);
  EXPECT_EQ(d.mentions[0].missing, "block E");
  const Analysis e = f.read("put brick 3 on the row A table");
  const Mention* row = f.naming(e, "Row_A");
  ASSERT_NE(row, nullptr);
  EXPECT_EQ(row->end, e.size()) << "the kind after the name is the name's";
}

TEST(ColoursStage, ShadesAndLeanings) {
  Fixture f("two_trays");
  const Analysis a = f.read("put the darkest block on the work table");
  EXPECT_NE(f.naming(a, "block_10"), nullptr) << "black is the darkest";
  const Analysis b = f.read("put the reddish-brown block on the work table");
  EXPECT_NE(f.naming(b, "block_12"), nullptr) << "reddish-brown is brown";
  const Analysis c = f.read("put the tan block on the work table");
  EXPECT_NE(f.naming(c, "block_12"), nullptr) << "tan leans to brown";
  EXPECT_GT(lightness("white"), lightness("grey"));
  EXPECT_GT(lightness("grey"), lightness("black"));
  EXPECT_EQ(lightness("chartreuse"), -1);
}

TEST(QuantitiesStage, FractionsInDigitsAndVagueCounts) {
  EXPECT_EQ(exception_words::fractions_in_words("put 2/3 of the bricks"), "put 2 thirds of the bricks");
  EXPECT_EQ(exception_words::fractions_in_words("use 50% of them"), "use 50 percent of them");
  EXPECT_EQ(exception_words::fractions_in_words("brick 12/7 and 1/9"), "brick 12/7 and 1/9");
  Fixture f("depot");
  for (const char* said : {"put a few blocks on the build table", "put several bricks on the build table",
                           "put a handful of blocks on the build table"}) {
    const Analysis a = f.read(said);
    bool three = false;
    for (const auto& w : a.w()) three = three || (w.is_num && w.num == 3);
    EXPECT_TRUE(three) << said;
  }
  const Analysis cm = f.read("move it a few cm to the left");
  for (const auto& w : cm.w()) EXPECT_FALSE(w.is_num && w.num == 3) << "a few cm is no amount to guess";
  const Analysis dozens = f.read("put two dozen bricks on the build table");
  bool twenty_four = false;
  for (const auto& w : dozens.w()) twenty_four = twenty_four || (w.is_num && w.num == 24);
  EXPECT_TRUE(twenty_four);
}

}  // namespace
}  // namespace mortar::interpret::internal
