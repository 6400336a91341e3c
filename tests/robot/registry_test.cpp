// Verifies robot/registry.hpp: the models mortar knows by the exact names scene files use (the
// three of docs/ROBOTS.md), a name it does not know found as nothing, or refused with a sentence
// that lists the names it does know.
#include "mortar/robot/registry.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace mortar::robot {
namespace {

TEST(Registry, KnowsTheThreeModelsSorted) {
  EXPECT_EQ(known_robots(), (std::vector<std::string>{"abb_irb4600_60_205", "kuka_kr60_3", "ur10e"}));
  EXPECT_EQ(known_robots_text(), "\"abb_irb4600_60_205\", \"kuka_kr60_3\" or \"ur10e\"");
}

TEST(Registry, FindsEachByItsExactName) {
  for (const std::string& name : known_robots()) {
    const RobotModel* m = find_robot(name);
    ASSERT_NE(m, nullptr) << name;
    EXPECT_EQ(m->name(), name);
    EXPECT_EQ(&robot_model(name), m) << "one model per name, not a copy";
  }
  // Exactly: no case folding, no prefix, no trailing space.
  for (const char* other : {"KUKA_KR60_3", "kuka_kr60", "kuka_kr60_3 ", "", "abb_irb120"}) {
    EXPECT_EQ(find_robot(other), nullptr) << "'" << other << "'";
  }
}

TEST(Registry, AnUnknownNameIsRefusedWithTheKnownOnes) {
  try {
    (void)robot_model("abb_irb120");
    FAIL() << "robot_model accepted a name it does not know";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "\"abb_irb120\" is not a robot mortar knows; use \"abb_irb4600_60_205\", \"kuka_kr60_3\" or \"ur10e\"");
  }
}

}  // namespace
}  // namespace mortar::robot
