// Verifies the built-in interpreter sentence by sentence against the table in
// tests/data/interpret_cases.json (expected primitive fields written by hand from the paper's
// sentences, CONTRACT §2 and the primitive schema); every program must also pass
// primitives::parse_program against its scene. One test per case, named by the case's "id"
// (Table/InterpretCases.Case/<id>), so a failure names the sentence; every case that is not ok
// names the words its message must contain. Run one: ctest --test-dir build -R 'Case/<id> '.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "../support/scenes.hpp"
#include "draft.hpp"
#include "mortar/interpret/interpreter.hpp"
#include "mortar/primitives/primitives.hpp"
#include "mortar/scene/scene_io.hpp"

namespace {

using nlohmann::json;
using mortar::interpret::BuiltinInterpreter;
using mortar::interpret::Context;
using mortar::interpret::Interpretation;

const mortar::scene::Scene& scene_named(const std::string& name) { return mortar::testing::case_scene(name); }

// A refusal before planning (kInfeasible) and words that are no task (kReject) are both "reject"
// in the table: the session tells them apart by status (tests/data/gen9s9c_cases.json).
std::string kind_name(Interpretation::Kind k) {
  return k == Interpretation::Kind::kProgram ? "ok" : k == Interpretation::Kind::kClarify ? "clarify" : "reject";
}

// Feeds one utterance and records the turn the way a session would.
Interpretation say(BuiltinInterpreter& in, Context& ctx, const std::string& text) {
  Interpretation r = in.interpret(text, ctx);
  mortar::interpret::PastTurn t;
  t.said = text;
  t.status = r.kind == Interpretation::Kind::kProgram ? "ok"
             : r.kind == Interpretation::Kind::kClarify ? "needs_clarification"
             : r.kind == Interpretation::Kind::kInfeasible ? "infeasible" : "rejected";
  t.message = r.message;
  if (r.kind == Interpretation::Kind::kProgram) {
    t.primitives = r.program.normalized;
    for (const auto& p : r.program.normalized) {
      const std::string op = p["op"];
      if (op == "RESET") ctx.plan_tasks.clear();
      if (op == "WALL" || op == "GRID" || op == "LINEAR" || op == "STACK" || op == "PLACE" || op == "ARC" || op == "STEPPED") {
        ctx.plan_tasks.push_back({op, p.value("source", ""), p.value("target", p.value("on_top_of", "")), {}});
      }
    }
  }
  ctx.history.push_back(t);
  return r;
}

// Every key of `want` must match `got`; "<absent>" means the key must not be there.
void expect_subset(const json& want, const json& got, const std::string& where) {
  for (auto it = want.begin(); it != want.end(); ++it) {
    if (it.value() == "<absent>") {
      EXPECT_FALSE(got.contains(it.key())) << where << ": " << it.key() << " should be absent in " << got.dump();
      continue;
    }
    ASSERT_TRUE(got.contains(it.key())) << where << ": missing " << it.key() << " in " << got.dump();
    const json& g = got[it.key()];
    if (it.value().is_number() && g.is_number()) {
      EXPECT_NEAR(it.value().get<double>(), g.get<double>(), 1e-9) << where << ": " << it.key();
    } else if (it.value().is_object()) {
      expect_subset(it.value(), g, where + "." + it.key());
    } else {
      EXPECT_EQ(it.value(), g) << where << ": " << it.key() << " in " << got.dump();
    }
  }
}

// A case's test name: its "id", or (for a case added without one) the first words of its
// sentence; only letters, digits and '_', as GoogleTest requires.
std::string name_of(const json& c) {
  std::string raw = c.contains("id") ? c["id"].get<std::string>() : c.value("say", "");
  std::string out;
  for (char ch : raw) {
    const auto u = static_cast<unsigned char>(ch);
    if (std::isalnum(u) != 0) {
      out += static_cast<char>(std::tolower(u));
    } else if (!out.empty() && out.back() != '_') {
      out += '_';
    }
    if (out.size() >= 60) break;
  }
  while (!out.empty() && out.back() == '_') out.pop_back();
  return out.empty() ? "blank" : out;
}

struct Case {
  std::string name;
  json data;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

// The table, read when the tests are registered. A missing or broken file is one failing case.
std::vector<Case> load_cases() {
  std::ifstream f(std::string(MORTAR_SOURCE_DIR) + "/tests/data/interpret_cases.json");
  json table = json::parse(f, nullptr, /*allow_exceptions=*/false, /*ignore_comments=*/true);
  if (!table.is_array()) return {{"table_unreadable", json::object()}};
  std::vector<Case> cases;
  std::map<std::string, int> seen;
  for (const json& c : table) {
    std::string name = name_of(c);
    // Unique names: a repeated sentence without an id gets _2, _3, …
    if (const int n = ++seen[name]; n > 1) name += "_" + std::to_string(n);
    cases.push_back({name, c});
  }
  return cases;
}

// The words a message must contain: "message_has" is one string or a list of them.
std::vector<std::string> message_words(const json& c) {
  std::vector<std::string> words;
  if (!c.contains("message_has")) return words;
  if (c["message_has"].is_string()) return {c["message_has"].get<std::string>()};
  for (const json& w : c["message_has"]) words.push_back(w.get<std::string>());
  return words;
}

std::string lower(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

class InterpretCases : public ::testing::TestWithParam<Case> {};

TEST_P(InterpretCases, Case) {
  const json& c = GetParam().data;
  ASSERT_TRUE(c.contains("say")) << "tests/data/interpret_cases.json is missing, unreadable or has a case without \"say\"";
  const std::string said = c["say"];
  SCOPED_TRACE("\"" + said + "\"");
  const auto& scene = scene_named(c.value("scene", "brick_wall"));
  BuiltinInterpreter in;
  Context ctx;
  ctx.scene = &scene;
  for (const auto& b : c.value("before", json::array())) say(in, ctx, b.get<std::string>());
  // What the interpreter said, before it is typed (defaults not filled in), for the subset check.
  const json drafted = mortar::interpret::internal::interpret_draft(said, ctx).primitives;
  const Interpretation r = say(in, ctx, said);
  const std::string want = c.value("kind", "ok");
  ASSERT_EQ(want, kind_name(r.kind)) << "message: " << r.message << " program: " << r.program.normalized.dump();
  if (r.kind == Interpretation::Kind::kProgram) {
    mortar::Diagnostics diag;
    EXPECT_TRUE(mortar::primitives::parse_program(r.program.normalized, scene, diag).has_value()) << diag.joined();
    EXPECT_GT(r.confidence, 0.0);
    EXPECT_LE(r.confidence, 1.0);
    if (c.contains("program")) {
      ASSERT_EQ(c["program"].size(), drafted.size()) << drafted.dump();
      for (std::size_t i = 0; i < c["program"].size(); ++i) {
        expect_subset(c["program"][i], drafted[i], "primitives[" + std::to_string(i) + "]");
      }
    }
  } else {
    EXPECT_FALSE(r.message.empty());
    for (const char* bad : {"exception", "error code", "std::"}) {
      EXPECT_EQ(r.message.find(bad), std::string::npos) << r.message;
    }
    if (r.kind == Interpretation::Kind::kClarify) {
      EXPECT_NE(r.message.find('?'), std::string::npos) << r.message;
      EXPECT_FALSE(r.choices.empty()) << r.message;
    }
    EXPECT_FALSE(message_words(c).empty()) << "a case that is not ok must name the words its message contains "
                                              "(\"message_has\"); the message is: " << r.message;
  }
  // Words are matched regardless of case: a sentence may start with one.
  for (const std::string& w : message_words(c)) {
    EXPECT_NE(lower(r.message).find(lower(w)), std::string::npos) << "the message lacks \"" << w << "\": " << r.message;
  }
  if (c.contains("choices_has")) {
    const std::string ch = c["choices_has"];
    EXPECT_NE(std::find(r.choices.begin(), r.choices.end(), ch), r.choices.end()) << ch;
  }
}

INSTANTIATE_TEST_SUITE_P(Table, InterpretCases, ::testing::ValuesIn(load_cases()),
                         [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

// Names are stable and unique: a case's id is not taken twice.
TEST(InterpretCaseTable, IdsAreUnique) {
  std::ifstream f(std::string(MORTAR_SOURCE_DIR) + "/tests/data/interpret_cases.json");
  const json table = json::parse(f, nullptr, false, true);
  ASSERT_TRUE(table.is_array());
  std::set<std::string> ids;
  for (const json& c : table) {
    if (!c.contains("id")) continue;
    EXPECT_TRUE(ids.insert(c["id"].get<std::string>()).second) << "the id \"" << c["id"] << "\" is used twice";
  }
}

}  // namespace
