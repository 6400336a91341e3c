// Verifies the check every utterance passes where it enters a session (utterance_check.hpp):
// UTF-8 per Unicode Table 3-7 with the place of the first bad byte, empty text, numbers above
// 10^9 or beyond a double refused whole; digits inside names are not numbers. And that a refused
// utterance leaves the session's plan and undo history as they were.
#include "utterance_check.hpp"

#include <gtest/gtest.h>

#include "mortar/scene/scene_io.hpp"
#include "mortar/session/session.hpp"
#include "../support/scenes.hpp"

namespace mortar::session {
namespace {

using internal::utterance_problem;

TEST(UtteranceCheck, PlainInstructionsPass) {
  for (const char* ok : {"move the wall 10cm left", "rotate it 9e1 degrees", "stack brick_100000000000 on Table_2",
                         "a wall 1000000000 mm long", "45\xC2\xB0 turn"}) {
    EXPECT_FALSE(utterance_problem(ok)) << ok;
  }
}

TEST(UtteranceCheck, BadTextIsRefusedInWords) {
  EXPECT_NE(utterance_problem("move \xFF left")->find("byte 0xFF at position 6 is not UTF-8"), std::string::npos);
  EXPECT_NE(utterance_problem("  \t ")->find("empty"), std::string::npos);
  EXPECT_NE(utterance_problem("rotate 1e309 degrees")->find("'1e309' is too large"), std::string::npos);
  EXPECT_NE(utterance_problem("move it 1e10 mm")->find("'1e10'"), std::string::npos);
  EXPECT_NE(utterance_problem("move it " + std::string(400, '9') + " m")->find("too large"), std::string::npos);
}

TEST(UtteranceCheck, ARefusedUtteranceChangesNothing) {
  Session s(mortar::testing::load_example("brick_wall.json"));
  ASSERT_EQ(s.say("Pick bricks from Table 1 and stack them as a wall on Table 2 with 3 layers, 3 bricks per layer.").status,
            Status::kOk);
  const auto motions = s.plan().motions.size();
  for (const char* bad : {"\xC0\xAF", "", "rotate the wall 1e400 degrees"}) {
    const Turn& t = s.say(bad);
    EXPECT_EQ(t.status, Status::kRejected);
    EXPECT_EQ(t.backend, "input");
    EXPECT_EQ(s.plan().motions.size(), motions);
    EXPECT_EQ(s.undo_depth(), 1u);
  }
  EXPECT_EQ(s.turns()[1].said, "\xEF\xBF\xBD\xEF\xBF\xBD");  // recorded as text, the bad bytes replaced
}

}  // namespace
}  // namespace mortar::session
