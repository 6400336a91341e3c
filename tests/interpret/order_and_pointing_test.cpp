// Issue 9 session 10 (fixer A), stage by stage: the steps of a turn in an order the robot can
// follow, a topic said first, and "them all" read as every object of the scene's one kind.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "step_order.hpp"
#include "topic_first.hpp"

namespace mortar::interpret::internal {
namespace {

using nlohmann::json;

json place_on(const std::string& what, const std::string& on) {
  return {{"op", "PLACE"}, {"objects", json::array({what})}, {"on_top_of", on}};
}

TEST(StepOrder, AStepThatMovesWhatAnEarlierOneStacksOnGoesFirst) {
  json prog = json::array({place_on("E", "A"), place_on("A", "F")});  // "E on A and A on F"
  in_workable_order(prog);
  ASSERT_EQ(prog.size(), 2u);
  EXPECT_EQ(prog[0]["objects"][0], "A") << prog.dump();
  EXPECT_EQ(prog[1]["objects"][0], "E") << prog.dump();
}

TEST(StepOrder, ThreeLevelsSaidTopFirstEndBottomFirst) {
  json prog = json::array({place_on("D", "C"), place_on("C", "B"), place_on("B", "A")});
  in_workable_order(prog);
  EXPECT_EQ(prog[0]["objects"][0], "B") << prog.dump();
  EXPECT_EQ(prog[1]["objects"][0], "C") << prog.dump();
  EXPECT_EQ(prog[2]["objects"][0], "D") << prog.dump();
}

TEST(StepOrder, AnOrderThatWorksAndACycleAreLeftAsSaid) {
  json fine = json::array({place_on("A", "F"), place_on("E", "A")});
  const json before = fine;
  in_workable_order(fine);
  EXPECT_EQ(fine, before);
  json cycle = json::array({place_on("A", "B"), place_on("B", "A")});  // cannot both hold
  const json said = cycle;
  in_workable_order(cycle);
  EXPECT_EQ(cycle, said);
}

TEST(TopicFirst, TheTopicTakesThePronounsPlace) {
  EXPECT_EQ(with_topic_in_place("the red block, stick it on the green one will ya").value_or(""),
            "stick the red block on the green one will ya");
  EXPECT_EQ(with_topic_in_place("those two bricks - move them to the cart").value_or(""),
            "move those two bricks to the cart");
}

TEST(TopicFirst, NoTopicWithoutAPronounOrWithAVerbBeforeTheComma) {
  EXPECT_FALSE(with_topic_in_place("the red block, the blue one and the green one on the table"));
  EXPECT_FALSE(with_topic_in_place("the bricks go on the cart, then put it on the table"));
  EXPECT_FALSE(with_topic_in_place("put the red block, then stack it"));
}

}  // namespace
}  // namespace mortar::interpret::internal
