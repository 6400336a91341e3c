// The rambling stage on its own (issue 9): a spoken turn read as the request it states, on the
// desk and cell scenes of tests/data/scenes_gen9a. Each case says what the words become.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "rambling.hpp"
#include "mortar/scene/scene_io.hpp"
#include "../support/scenes.hpp"

namespace mortar::interpret::internal {
namespace {

struct Fixture {
  explicit Fixture(const std::string& name)
      : scene(mortar::testing::load_data("scenes_gen9a/" + name + ".json")), index(scene) {
    ctx.scene = &scene;
  }
  std::string plain(const std::string& text) const { return plain_request(text, index, ctx); }
  scene::Scene scene;
  SceneIndex index;
  Context ctx;
};

TEST(RamblingStage, PlainRequestsAreReadAsTyped) {
  const Fixture f("desk");
  for (const char* s : {"put the red cube on the blue cube", "stack all the cubes except the yellow one",
                        "move it 10 cm to the right", "how tall is it?"})
    EXPECT_EQ(f.plain(s), s);
}

TEST(RamblingStage, FillersHedgesAndPolitenessGo) {
  const Fixture f("desk");
  EXPECT_EQ(f.plain("right, so, what I'd like you to do, if you can, is put the red cube on the blue cube, ok?"),
            "put the red cube on the blue cube");
  EXPECT_EQ(f.plain("um, could you maybe, like, put the red cube on the blue one, please? cheers"),
            "could you put the red cube on the blue one");
  EXPECT_EQ(f.plain("Put it on the desk, please."), "put it on the desk");
  // a word that also means something keeps its meaning where it can mean it
  EXPECT_EQ(f.plain("move the red cube to the right, ok?"), "move the red cube to the right");
  EXPECT_EQ(f.plain("well, put the red cube like the blue one"), "put the red cube like the blue one");
}

TEST(RamblingStage, AsidesThatNameNothingGo) {
  const Fixture f("cell");
  EXPECT_EQ(f.plain("take the blue blocks (careful, they're heavy) and put them on table B"),
            "take the blue blocks , and put them on table b");
  EXPECT_EQ(f.plain("put the blue blocks \xE2\x80\x94 it's for the demo \xE2\x80\x94 on table B"),
            "put the blue blocks , on table b");
  // an aside that counts what was just named counts it
  EXPECT_EQ(f.plain("the orange blocks (all six of them) go on table C"), "put six of the orange blocks on table c");
}

TEST(RamblingStage, TheLastCorrectionWins) {
  const Fixture f("cell");
  EXPECT_EQ(f.plain("make a tower of 5, no wait, 4 orange blocks on table C"), "make a tower of 4 orange blocks on table c");
  EXPECT_EQ(f.plain("put the blue blocks on table C, er, no, on table B"), "put the blue blocks on table b");
  EXPECT_EQ(f.plain("stack four blue blocks on table B, no, three"), "stack three blue blocks on table b");
  const Fixture d("desk");
  EXPECT_EQ(d.plain("put the red cube on the green one, I mean the yellow one"), "put the red cube on the yellow one");
  EXPECT_EQ(d.plain("stack the white cube on the black cube, no sorry, the other way round"),
            "stack the black cube on the white cube");
  EXPECT_EQ(d.plain("move the black cube 20 cm to the right, no sorry, to the left"),
            "move the black cube 20 cm to the left");
  // "no" that excludes is no correction
  EXPECT_EQ(d.plain("stack the cubes, no red ones"), "stack the cubes, no red ones");
}

TEST(RamblingStage, SpokenStepOrder) {
  const Fixture f("cell");
  EXPECT_EQ(f.plain("after you've stacked three blue blocks on table C, put an orange block next to them"),
            "stack three blue blocks on table c , then put an orange block next to them");
  EXPECT_EQ(f.plain("so, two things. one, a tower of 3 blue blocks on table B. two, the orange blocks on table C."),
            "a tower of 3 blue blocks on table b . the orange blocks on table c .");
}

}  // namespace
}  // namespace mortar::interpret::internal
