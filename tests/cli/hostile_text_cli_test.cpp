// Hostile utterances through the real binary (issue 10, points 1, 3 and 8): bytes that are not
// UTF-8, numbers in scientific notation, empty chat lines. Reference: CONTRACT §4 (one JSON
// object per input line; a refused turn leaves the plan exactly as it was) and the arithmetic
// of the numbers typed (9e1 = 90, 5e-1 cm = 0.005 m, 2e-1 m = 0.2 m).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_command.hpp"

namespace mortar {
namespace {

using nlohmann::json;
using testing::lines;
using testing::run;

const std::string kWall = std::string(MORTAR_SOURCE_DIR) + "/examples/scenes/brick_wall.json";
const std::string kPaperWall =
    "Pick bricks from Table 1 and stack them as a wall on Table 2 with 3 layers, 3 bricks per layer.";

std::vector<json> turns(const std::string& out) {
  std::vector<json> t;
  for (const auto& l : lines(out)) t.push_back(json::parse(l));  // throws (fails) on a bad line
  return t;
}

TEST(HostileText, PlanRefusesAnUtteranceThatIsNotUtf8AndKeepsThePlan) {
  for (const std::string bad : {"move the wall \xFF left", "move the wall \xC0\xAF 10 cm left", "\xED\xA0\x80"}) {
    const auto r = run({"plan", "--scene", kWall, "--say", kPaperWall, "--say", bad, "--say",
                        "move the wall 10 cm backward", "--json"});
    EXPECT_EQ(r.exit_code, 4) << r.err;  // a refused turn, not an internal problem (1)
    EXPECT_EQ(r.err.find("internal"), std::string::npos) << r.err;
    const auto t = turns(r.out);
    ASSERT_EQ(t.size(), 3u) << r.err;
    EXPECT_EQ(t[1]["status"], "rejected");
    EXPECT_NE(t[1]["message"].get<std::string>().find("UTF-8"), std::string::npos) << t[1]["message"];
    EXPECT_EQ(t[1]["placements"], t[0]["placements"]);
    EXPECT_EQ(t[1]["motions"], t[0]["motions"]);
    EXPECT_EQ(t[2]["status"], "ok") << t[2]["message"];
  }
}

TEST(HostileText, ChatGoesOnAfterABadLineAndAnswersEveryLineOnce) {
  const std::string input = kPaperWall + "\n" + "rotate the wall \xFF\xFE 90 degrees\n" + "\n" + "   \n" + "undo\n";
  const auto r = run({"chat", "--scene", kWall, "--json"}, input);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto t = turns(r.out);
  ASSERT_EQ(t.size(), 5u) << r.err;  // one line per input line, the empty ones too
  EXPECT_EQ(t[0]["status"], "ok");
  EXPECT_EQ(t[1]["status"], "rejected");
  EXPECT_EQ(t[1]["placements"], t[0]["placements"]);
  EXPECT_EQ(t[2]["status"], "rejected");
  EXPECT_NE(t[2]["message"].get<std::string>().find("empty"), std::string::npos) << t[2]["message"];
  EXPECT_EQ(t[3]["status"], "rejected");
  EXPECT_EQ(t[4]["status"], "ok") << t[4]["message"];  // undo goes back past the refusals to no plan
  EXPECT_TRUE(t[4]["placements"].empty());
}

// The ROTATE / MOVE primitive of the second turn.
json second_primitive(const std::string& say) {
  const auto r = run({"plan", "--scene", kWall, "--say", kPaperWall, "--say", say, "--json"});
  const auto t = turns(r.out);
  if (t.size() != 2 || t[1]["status"] != "ok" || t[1]["primitives"].empty()) return json{{"turn", t}};
  return t[1]["primitives"][0];
}

TEST(HostileText, ScientificNotationIsReadWhole) {
  EXPECT_DOUBLE_EQ(second_primitive("rotate the wall 9e1 degrees").value("angle_deg", 0.0), 90.0);
  EXPECT_DOUBLE_EQ(second_primitive("rotate the wall 4.5E1 degrees").value("angle_deg", 0.0), 45.0);
  EXPECT_DOUBLE_EQ(second_primitive("move the wall 5e-1 cm to the left").value("magnitude_m", 0.0), 0.005);
  EXPECT_DOUBLE_EQ(second_primitive("move the wall 2e-2 m to the left").value("magnitude_m", 0.0), 0.02);
  EXPECT_DOUBLE_EQ(second_primitive("move the wall 1e+1 cm to the left").value("magnitude_m", 0.0), 0.1);
}

TEST(HostileText, NumbersTooLargeAreRefusedInWordsAndThePlanStays) {
  for (const std::string& say : std::vector<std::string>{"rotate the wall 1e9 degrees", "rotate the wall 1e309 degrees",
                                "move the wall 1e400 cm to the left", "move the wall " + std::string(400, '9') + " m left"}) {
    const auto r = run({"plan", "--scene", kWall, "--say", kPaperWall, "--say", say, "--json"});
    EXPECT_EQ(r.exit_code, 4) << say << "\n" << r.err;
    const auto t = turns(r.out);
    ASSERT_EQ(t.size(), 2u) << r.err;
    EXPECT_NE(t[1]["status"], "ok") << say << ": " << t[1]["message"];
    EXPECT_FALSE(t[1]["message"].get<std::string>().empty());
    EXPECT_EQ(t[1]["placements"], t[0]["placements"]) << say;
  }
}

}  // namespace
}  // namespace mortar
