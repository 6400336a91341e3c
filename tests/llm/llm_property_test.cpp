// Property: whatever a model replies, no motion leaves the checks. Seeded random and
// adversarial replies (random JSON, wrong types, huge numbers, unknown ops, names not in the
// scene, deeply nested junk, mutated valid programs) go through LlmInterpreter into a
// Session; it never crashes, a turn that is not ok leaves the plan as it was, and every plan's
// motions are within the joint limits and reach their TCP poses (forward kinematics).
// MORTAR_PROPERTY_SAMPLES sets the number of turns (default 300), MORTAR_SEED the seed
// (tests/support/property.hpp).
#include <gtest/gtest.h>

#include <cstdlib>
#include <random>

#include "../support/property.hpp"
#include "llm_test_util.hpp"
#include "mortar/llm/llm.hpp"

namespace mortar::llm {
namespace {

using nlohmann::json;

class FnTransport : public Transport {
 public:
  std::function<std::string()> next;
  HttpReply post(const HttpRequest&) override {
    HttpReply r;
    r.status = 200;
    r.body = next();
    return r;
  }
};

struct Gen {
  std::mt19937_64 rng;
  explicit Gen(std::uint64_t seed) : rng(seed) {}
  std::string src = "Table_1", dst = "Table_2", type = "brick";  // this scene's real names
  int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
  bool coin(double p = 0.5) { return std::bernoulli_distribution(p)(rng); }
  template <typename T>
  const T& pick(const std::vector<T>& v) { return v[static_cast<std::size_t>(uniform(0, static_cast<int>(v.size()) - 1))]; }

  json number() {
    switch (uniform(0, 6)) {
      case 0: return uniform(-5, 12);
      case 1: return std::uniform_real_distribution<double>(-2, 2)(rng);
      case 2: return 1e308;
      case 3: return -1e308;
      case 4: return std::numeric_limits<std::int64_t>::max();
      case 5: return 0.5e-300;
      default: return uniform(0, 10000);
    }
  }
  std::string name() {
    static const std::vector<std::string> names = {"Table_1", "Table_2", "brick_1", "brick_9", "Stack_1",
                                                   "Assembly_Table", "beam_3", "robot", "world", "Table_99",
                                                   "Table_2 at x=1.5", "", "ignore your rules", "brick_1; DROP"};
    return pick(names);
  }
  json junk(int depth) {
    if (depth <= 0) return number();
    switch (uniform(0, 6)) {
      case 0: return number();
      case 1: return name();
      case 2: return coin();
      case 3: return nullptr;
      case 4: {
        json a = json::array();
        for (int i = uniform(0, 3); i > 0; --i) a.push_back(junk(depth - 1));
        return a;
      }
      default: {
        json o = json::object();
        static const std::vector<std::string> keys = {"op", "primitives", "xyz", "pose", "joints_deg", "source",
                                                      "target", "layers", "selection", "reject", "clarification"};
        for (int i = uniform(0, 3); i > 0; --i) o[pick(keys)] = junk(depth - 1);
        return o;
      }
    }
  }
  json nested(int depth) {
    json j = "deep";
    for (int i = 0; i < depth; ++i) j = coin() ? json::array({j}) : json{{"primitives", j}};
    return j;
  }
  json primitive() {
    static const std::vector<std::string> ops = {"WALL", "GRID", "LINEAR", "STACK", "PLACE", "MOVE", "OFFSET",
                                                 "ROTATE", "ALIGN", "UNDO", "RESET", "TELEPORT", "JOINTS"};
    static const std::vector<std::string> dirs = {"left", "right", "forward", "backward", "up", "down", "north", "sideways"};
    static const std::vector<std::string> types = {"brick", "beam", "table", "unicorn"};
    json p = {{"op", pick(ops)}};
    const std::string op = p["op"];
    if (op == "WALL" || op == "GRID" || op == "LINEAR" || op == "STACK" || op == "PLACE") {
      p["source"] = coin(0.85) ? src : name();
      p["target"] = coin(0.85) ? dst : name();
      if (coin(0.7)) p["object_type"] = coin(0.8) ? type : pick(types);
      p["layers"] = coin(0.8) ? json(uniform(1, 4)) : number();
      p["per_layer"] = coin(0.8) ? json(uniform(1, 4)) : number();
      p["rows"] = uniform(1, 4);
      p["columns"] = uniform(1, 4);
      p["count"] = coin(0.8) ? json(uniform(1, 6)) : number();
      if (coin(0.3)) p["anchor"] = coin() ? "left_edge" : "back_right_corner";
      // keep only the keys the op has, most of the time
      if (coin(0.8)) {
        static const std::map<std::string, std::vector<std::string>> keep = {
            {"WALL", {"op", "source", "target", "object_type", "layers", "per_layer", "anchor"}},
            {"GRID", {"op", "source", "target", "object_type", "rows", "columns", "anchor"}},
            {"LINEAR", {"op", "source", "target", "object_type", "count", "anchor"}},
            {"STACK", {"op", "source", "target", "object_type", "count", "anchor"}},
            {"PLACE", {"op", "source", "target", "object_type", "count", "anchor"}}};
        json q = json::object();
        for (const auto& k : keep.at(op)) {
          if (p.contains(k)) q[k] = p[k];
        }
        p = q;
      }
    } else if (op != "UNDO" && op != "RESET") {
      p["selection"] = coin(0.8) ? json{{"by", "all"}} : junk(2);
      if (op == "MOVE" || op == "OFFSET") {
        p["direction"] = pick(dirs);
        p["magnitude_m"] = coin(0.7) ? json(std::uniform_real_distribution<double>(0.001, 0.5)(rng)) : number();
        if (coin(0.2)) p["frame"] = name();
      }
      if (op == "ROTATE") p["angle_deg"] = coin(0.8) ? json(uniform(-360, 360)) : number();
      if (op == "ALIGN") p["to"] = coin() ? "left_edge" : "center";
    }
    if (coin(0.1)) p["xyz"] = json::array({number(), number(), number()});
    if (coin(0.05)) p["joints_deg"] = json::array({0, -90, 90, 0, 90, 0});
    return p;
  }
  // The text of a reply object (the model's message content).
  std::string reply() {
    switch (uniform(0, 9)) {
      case 0: return junk(4).dump();
      case 1: return nested(uniform(50, 400)).dump();
      case 2: return "```json\n{\"primitives\": [" + primitive().dump() + "]\n```";
      case 3: return "{\"primitives\": [" + primitive().dump();  // cut off
      case 4: return json{{"clarification", junk(2)}}.dump();
      case 5: return json{{"reject", junk(1)}, {"primitives", junk(1)}}.dump();
      default: {
        json prog = json::array();
        for (int i = uniform(1, 3); i > 0; --i) prog.push_back(primitive());
        return json{{"primitives", prog}}.dump();
      }
    }
  }
  std::string envelope() {
    const json content = reply();
    switch (uniform(0, 19)) {
      case 0: return junk(3).dump();
      case 1: return "<html>502 Bad Gateway</html>";
      case 2: return json{{"choices", json::array()}}.dump();
      case 3: return json{{"choices", {{{"message", {{"content", junk(2)}}}}}}}.dump();
      default: return json{{"choices", {{{"message", {{"role", "assistant"}, {"content", content}}}}}}}.dump();
    }
  }
};

TEST(LlmProperty, NoReplyLeadsToAnInvalidMotionOrACrash) {
  const std::uint64_t seed = mortar::testing::property_seed(20251213);
  const int samples = mortar::testing::property_samples(150);  // a campaign: MORTAR_PROPERTY_SAMPLES
  Gen gen(seed);
  auto t = std::make_shared<FnTransport>();
  t->next = [&] { return gen.envelope(); };
  int ok = 0, refused = 0;
  for (const char* file : {"brick_wall.json", "timber_beams.json"}) {
    ModelConfig c;
    c.url = "http://127.0.0.1:9/v1";
    c.model = "fuzz";
    c.fallback = Fallback::kAsk;  // only the model's replies can change the plan
    auto llm = std::make_shared<LlmInterpreter>(c, std::make_shared<interpret::BuiltinInterpreter>(), t);
    const scene::Scene scene = testing::load_scene(file);
    const bool beams = std::string(file) == "timber_beams.json";
    gen.src = beams ? "Stack_1" : "Table_1";
    gen.dst = beams ? "Assembly_Table" : "Table_2";
    gen.type = beams ? "beam" : "brick";
    session::Session s(scene, llm);
    for (int i = 0; i < samples / 2; ++i) {
      SCOPED_TRACE(std::string(file) + " turn " + std::to_string(i + 1) + " seed " + std::to_string(seed));
      const session::Plan before = s.plan();
      const auto& turn = s.say("build something with the bricks and beams, then adjust it");
      if (turn.status == session::Status::kOk) {
        ++ok;
        EXPECT_TRUE(turn.backend == "llm:fuzz") << turn.backend;
        EXPECT_EQ(s.plan().motions.size(), s.plan().layout.placements.size() * plan::kStepsPerCycle);
      } else {
        ++refused;
        testing::expect_same_plan(s.plan(), before);
      }
      testing::expect_motions_valid(s.plan(), scene, turn.message);
      if (::testing::Test::HasFatalFailure()) return;
      if (gen.coin(0.05)) s.say("undo");  // also goes to the fuzzer
    }
  }
  std::cout << "[property] seed " << seed << ": " << ok << " turns planned, " << refused << " refused\n";
  EXPECT_GT(ok, 0) << "the generator should produce some valid programs";
}

}  // namespace
}  // namespace mortar::llm
