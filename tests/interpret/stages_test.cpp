// The interpreter's stages one by one, on the development set's scenes (copied into
// tests/data/scenes): sizes, spacing, edge offsets, bare colour mentions, standing structures,
// ordered towers and continuing what stands.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "analysis.hpp"
#include "fill_continue.hpp"
#include "position.hpp"
#include "sizes.hpp"
#include "spacing.hpp"
#include "structures.hpp"
#include "mortar/scene/scene_io.hpp"
#include "../support/scenes.hpp"

namespace mortar::interpret::internal {
namespace {

const scene::Scene& devset_scene(const std::string& name) {
  static std::map<std::string, scene::Scene> cache;
  if (auto it = cache.find(name); it != cache.end()) return it->second;
  return cache.emplace(name, mortar::testing::load_data("scenes/" + name + ".json")).first->second;
}

struct Fixture {
  explicit Fixture(const std::string& scene) : index(devset_scene(scene)) { ctx.scene = &devset_scene(scene); }
  Analysis read(const std::string& text) { return make_analysis(text, index, ctx); }
  SceneIndex index;
  Context ctx;
};

Sizes sizes_of(Fixture& f, const std::string& text, const std::string& op) {
  const Analysis a = f.read(text);
  return read_sizes(a, op, find_lengths(a.w()));
}

TEST(SizesStage, CountsNextToSizeWordsAreCounts) {
  Fixture f("s4_pallet_high_table");
  const Sizes a = sizes_of(f, "a two-course wall, three bricks to a course", "WALL");
  EXPECT_EQ(a.layers, 2);
  EXPECT_EQ(a.per_layer, 3);
  const Sizes b = sizes_of(f, "a wall 4 courses high, 2 bricks long", "WALL");
  EXPECT_EQ(b.layers, 4);
  EXPECT_EQ(b.per_layer, 2);
  const Sizes c = sizes_of(f, "grid them up, 2 rows by 4", "GRID");
  EXPECT_EQ(c.rows, 2);
  EXPECT_EQ(c.columns, 4);
  const Sizes d = sizes_of(f, "lay a single course of five bricks", "WALL");
  EXPECT_EQ(d.layers, 1);
  EXPECT_EQ(d.per_layer, 5);
  const Sizes e = sizes_of(f, "a 3x4 grid", "GRID");
  EXPECT_EQ(e.cross_a, 3);
  EXPECT_EQ(e.cross_b, 4);
}

// Counts said with "of", "x" and the words of a length or a height.
TEST(SizesStage, CountsOfCoursesLengthsAndTimes) {
  Fixture f("s7_bricks_pavers");
  const Sizes a = sizes_of(f, "build a two-course wall of four on the work table", "WALL");
  EXPECT_EQ(a.layers, 2);
  EXPECT_EQ(a.per_layer, 4);
  const Sizes b = sizes_of(f, "a wall with a length of four bricks and a height of two", "WALL");
  EXPECT_EQ(b.per_layer, 4);
  EXPECT_EQ(b.high, 2);
  const Sizes c = sizes_of(f, "lay pavers x4 in a row", "LINEAR");
  EXPECT_EQ(c.total, 4);
  const Sizes d = sizes_of(f, "a 45 by 35 cm patch of pavers", "GRID");
  EXPECT_EQ(d.cross_a, 0);  // an area, not 45 rows
}

TEST(SizesStage, OneTowerIsOneStructureNotOneObject) {
  Fixture f("s1_bench_cubes");
  const Sizes s = sizes_of(f, "stack all the cubes into one tower", "STACK");
  EXPECT_EQ(s.structures, 1);
  EXPECT_EQ(s.total, 0);
  const Sizes t = sizes_of(f, "stack them as three towers of three", "STACK");
  EXPECT_EQ(t.structures, 3);
  EXPECT_EQ(t.per_layer, 3);
}

TEST(SpacingStage, GapsCentresAndBareMillimetres) {
  Fixture f("s3_narrow_studs");
  auto spacing = [&](const std::string& text) {
    const Analysis a = f.read(text);
    return read_spacing(a, find_lengths(a.w()));
  };
  auto gap = spacing("three studs, 12 cm apart");
  ASSERT_TRUE(gap);
  EXPECT_EQ(gap->kind, SpacingHit::Kind::kGap);
  EXPECT_NEAR(gap->metres, 0.12, 1e-9);
  auto pitch = spacing("two studs 16 inches on centre");
  ASSERT_TRUE(pitch);
  EXPECT_EQ(pitch->kind, SpacingHit::Kind::kPitch);
  EXPECT_NEAR(pitch->metres, 0.4064, 1e-9);
  auto bare = spacing("two studs, 400 on centre");
  ASSERT_TRUE(bare);
  EXPECT_EQ(bare->kind, SpacingHit::Kind::kPitch);
  EXPECT_NEAR(bare->metres, 0.4, 1e-9);
  auto between = spacing("four studs with 100 between them");
  ASSERT_TRUE(between);
  EXPECT_EQ(between->kind, SpacingHit::Kind::kGap);
  EXPECT_NEAR(between->metres, 0.1, 1e-9);
  auto touch = spacing("four studs touching");
  ASSERT_TRUE(touch);
  EXPECT_EQ(touch->kind, SpacingHit::Kind::kTouching);
  EXPECT_FALSE(spacing("four studs on the narrow table"));
}

TEST(PositionStage, OffsetsFromEdges) {
  Fixture f("s4_pallet_high_table");
  auto position = [&](const std::string& text) {
    const Analysis a = f.read(text);
    auto p = read_position(a, find_lengths(a.w()));
    return p ? p->position : nlohmann::json();
  };
  EXPECT_EQ(position("150 mm in from the left edge of table A"), (nlohmann::json{{"x", {{"edge", "left"}, {"offset_m", 0.15}}}}));
  EXPECT_EQ(position("a course parallel to Table A's back edge, set 5 cm in from it"),
            (nlohmann::json{{"y", {{"edge", "back"}, {"offset_m", 0.05}}}}));
  EXPECT_EQ(position("hard up against the front edge of table B"), (nlohmann::json{{"y", {{"edge", "front"}}}}));
  EXPECT_EQ(position("evenly spaced and centred left to right"), (nlohmann::json{{"x", {{"edge", "center"}}}}));
  EXPECT_TRUE(position("on table B").is_null());
  EXPECT_EQ(position("very close to the back side of table B"), (nlohmann::json{{"y", {{"edge", "back"}}}}));
  EXPECT_TRUE(position("on the back side of table B").is_null());  // a half of the table, no edge
}

TEST(MentionStage, SceneNamesComeFirstAndBareColoursNameObjects) {
  Fixture f("s1_bench_cubes");
  const Analysis a = f.read("put yellow on green");
  ASSERT_EQ(a.mentions.size(), 2u);
  EXPECT_EQ(a.mentions[0].names, std::vector<std::string>{"yellow_cube"});
  EXPECT_EQ(a.mentions[1].names, std::vector<std::string>{"green_cube"});
  const Analysis b = f.read("the crimson cube on the navy one");  // colours by likeness
  ASSERT_GE(b.mentions.size(), 2u);
  EXPECT_EQ(b.mentions[0].names, std::vector<std::string>{"red_cube"});
  EXPECT_EQ(b.mentions[1].names, std::vector<std::string>{"blue_cube"});
  Fixture g("s2_partial_wall_tower");
  const Analysis c = g.read("stack them on the wall table");  // a name, not a wall
  bool table = false;
  for (const auto& m : c.mentions) table = table || (m.names.size() == 1 && m.names[0] == "Wall_Table");
  EXPECT_TRUE(table);
}

// A colour word between two the scene has asks; a colour said as a noun names all of them;
// objects are picked by their row.
TEST(MentionStage, ColoursByLikenessAsNounsAndRows) {
  Fixture f("s6_tower_shelf");
  const Analysis a = f.read("put the magenta block on the tower");
  ASSERT_FALSE(a.mentions.empty());
  EXPECT_EQ(a.mentions[0].kind, Mention::Kind::kMissing);
  EXPECT_EQ(a.mentions[0].choices, (std::vector<std::string>{"pink_block", "purple_block"}));
  const Analysis b = f.read("put the tangerine block on the tower");
  ASSERT_FALSE(b.mentions.empty());
  EXPECT_EQ(b.mentions[0].names, std::vector<std::string>{"orange_block"});
  Fixture g("s7_bricks_pavers");
  const Analysis c = g.read("build a wall from the reds");
  bool reds = false;
  for (const auto& m : c.mentions) reds = reds || (m.plural && m.names.size() == 8);
  EXPECT_TRUE(reds);
  Fixture h("s1_bench_cubes");
  const Analysis d = h.read("stack the back-row cubes");
  ASSERT_FALSE(d.mentions.empty());
  EXPECT_EQ(d.mentions[0].names, (std::vector<std::string>{"red_cube", "orange_cube", "yellow_cube", "green_cube"}));
  const Analysis e = h.read("the four cubes of the front row");
  ASSERT_FALSE(e.mentions.empty());
  EXPECT_EQ(e.mentions[0].names.size(), 4u);
  EXPECT_EQ(e.mentions[0].names[0], "blue_cube");
}

TEST(StructureStage, TheWallAndTheTowerThatStand) {
  const auto s = standing_structures(SceneIndex(devset_scene("s2_partial_wall_tower")));
  ASSERT_EQ(s.size(), 2u);
  for (const auto& st : s) {
    if (st.kind == StandingStructure::Kind::kWall) {
      EXPECT_EQ(st.support, "Wall_Table");
      EXPECT_EQ(st.layers, 2);
      EXPECT_EQ(st.per_layer, 4);
    } else {
      EXPECT_EQ(st.kind, StandingStructure::Kind::kTower);
      EXPECT_EQ(st.objects, (std::vector<std::string>{"block_1", "block_2"}));
    }
  }
  // cubes loose on a bench, bricks on a pallet: no structure to continue
  EXPECT_TRUE(standing_structures(SceneIndex(devset_scene("s1_bench_cubes"))).empty());
  EXPECT_TRUE(standing_structures(SceneIndex(devset_scene("s4_pallet_high_table"))).empty());
}

TEST(ContinueStage, ReadsWhatToAdd) {
  Fixture f("s2_partial_wall_tower");
  auto prog = [&](const std::string& text) {
    auto r = read_continue(f.read(text));
    return r && r->kind == Interpretation::Kind::kProgram ? r->primitives : nlohmann::json();
  };
  EXPECT_EQ(prog("one more course on the wall")[0].value("add_layers", 0), 1);
  EXPECT_EQ(prog("finish the wall off at four courses")[0].value("to_layers", 0), 4);
  EXPECT_EQ(prog("build the tower up to five blocks")[0].value("to_count", 0), 5);
  EXPECT_EQ(prog("two more blocks on the tower")[0].value("add_count", 0), 2);
  EXPECT_EQ(prog("put every spare block on the tower")[0].value("add_count", 0), 4);
  EXPECT_EQ(prog("add a course to the wall and one block to the tower").size(), 2u);
  auto ask = read_continue(f.read("take the wall up to the usual height"));
  ASSERT_TRUE(ask);
  EXPECT_EQ(ask->kind, Interpretation::Kind::kClarify);
  EXPECT_FALSE(read_continue(f.read("stack three blocks on the wall table, clear of the wall")));
  // a height in blocks of 12 cm, a clause per structure, a course that means the standing wall
  EXPECT_EQ(prog("raise the tower by 24 cm")[0].value("add_count", 0), 2);
  const auto both = prog("first one more course on the wall, then two more blocks on the tower");
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0].value("add_layers", 0), 1);
  EXPECT_EQ(both[1].value("add_count", 0), 2);
  EXPECT_EQ(prog("one more course, and once that's done, a block on the tower").size(), 2u);
  // named objects go on the standing tower one on another, the one said "on top" last
  Fixture g("s6_tower_shelf");
  auto named = read_continue(g.read("the green and the orange blocks on the tower, orange on top"));
  ASSERT_TRUE(named && named->kind == Interpretation::Kind::kProgram);
  ASSERT_EQ(named->primitives.size(), 2u);
  EXPECT_EQ(named->primitives[0]["on_top_of"], "white_block");
  EXPECT_EQ(named->primitives[1]["objects"][0], "orange_block");
}

}  // namespace
}  // namespace mortar::interpret::internal
