// The property campaign (issue 10): a bounded, benchmark-like run of random and adversarial
// primitive programs and language-model replies into sessions on random scenes. Every turn is
// checked independently of the planner: an accepted plan's motions reach their TCP poses
// (forward kinematics within 0.1 mm and 0.1 mrad), lie within the joint limits and follow the
// six-step cycle; a turn that is not accepted leaves the plan exactly as it was; nothing throws.
//   stress_campaign [--samples N] [--seconds S] [--seed K]
// Prints the counts and exits 1 if any invalid motion, crash or changed plan was seen.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <string>

#include "../property/program_gen.hpp"
#include "mortar/core/utf8.hpp"
#include "mortar/llm/llm.hpp"
#include "mortar/plan/motion.hpp"
#include "mortar/session/session.hpp"

namespace mortar::testing {
namespace {

class FnTransport : public llm::Transport {
 public:
  std::function<std::string()> next;
  llm::HttpReply post(const llm::HttpRequest&) override {
    llm::HttpReply r;
    r.status = 200;
    r.body = next();
    return r;
  }
};

// What a confused or hostile source might make of a program: numbers far out of range or not
// finite, wrong types, missing or unknown keys, deep nesting, names that do not exist.
json mutate(Rng& r, json j, int depth = 0) {
  if (j.is_object()) {
    if (!j.empty() && r.coin(0.15)) j.erase(j.begin());
    if (r.coin(0.1)) j[r.of(std::vector<std::string>{"x", "xyz", "joint_a1", "op", "selection"})] = r.uni(-1e6, 1e6);
    for (auto& [k, v] : j.items()) {
      if (r.coin(0.3)) v = mutate(r, v, depth + 1);
    }
    return j;
  }
  if (j.is_array()) {
    for (auto& v : j) {
      if (r.coin(0.3)) v = mutate(r, v, depth + 1);
    }
    if (r.coin(0.1)) j.push_back(j.empty() ? json(1) : j.front());
    return j;
  }
  switch (r.pick(0, 9)) {
    case 0: return 1e308;
    case 1: return -1e300;
    case 2: return r.coin() ? json(std::numeric_limits<double>::quiet_NaN()) : json(HUGE_VAL);
    case 3: return "Table_404";
    case 4: return json::array();
    case 5: return depth < 40 ? json{{"nest", mutate(r, json::object(), depth + 8)}} : json(nullptr);
    case 6: return r.pick(-1000000, 1000000);
    case 7: return j.is_number() ? json(j.get<double>() * -1.0) : json(true);
    case 8: return std::string("\xEF\xBF\xBD brick_1");
    default: return j;
  }
}

// A model server's answer: an OpenAI-style envelope round the program, or something broken.
std::string reply_body(Rng& r, const json& program) {
  const json reply = {{"primitives", program}};
  switch (r.pick(0, 9)) {
    case 0: return "{\"choices\": [{\"message\": {\"content\": \"" + std::string("not json at all") + "\"}}]}";
    case 1: return R"({"choices": [{"message": {"content": "{\"primitives\": [{\"op\": \"ROTATE\", \"angle_deg\": 1e309}]}"}}]})";
    case 2: {  // a reply cut off half-way (at a character boundary: the envelope itself stays valid)
      const std::string text = reply.dump();
      return "{\"choices\": [{\"message\": {\"content\": " + json(std::string(utf8_prefix(text, text.size() / 2))).dump() + "}}]}";
    }
    case 3: return "{\"choices\": [], \"x\": 1e400}";
    case 4: return std::string("\xFF\xFE{\"choices\"") ;
    default: return json{{"choices", {{{"message", {{"content", reply.dump()}}}}}}}.dump();
  }
}

// Why the current plan is not sound ("" when it is): FK, limits and the six-step cycle.
std::string unsound(const session::Session& s) {
  const auto arm = plan::make_arm(s.scene());
  const auto& pl = s.plan();
  if (pl.motions.size() != 6 * pl.layout.placements.size()) return "not six motions per placement";
  for (const auto& m : pl.motions) {
    if (!arm.model().within_limits(m.joints)) return m.object + ": a joint beyond its limit";
    const Pose fk = arm.tcp_pose(m.joints);
    if (!(position_error(fk, m.X_W_tcp) < 1e-4) || !(rotation_error(fk, m.X_W_tcp) < 1e-4)) {
      return m.object + " " + plan::to_string(m.step) + ": its joints do not reach its TCP pose";
    }
  }
  return "";
}

bool same_plan(const session::Plan& a, const session::Plan& b) {
  if (a.layout.placements.size() != b.layout.placements.size() || a.motions.size() != b.motions.size()) return false;
  for (std::size_t i = 0; i < a.motions.size(); ++i) {
    if (a.motions[i].joints != b.motions[i].joints || a.motions[i].object != b.motions[i].object) return false;
  }
  return true;
}

long arg(int argc, char** argv, const char* name, long fallback) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], name) == 0) return std::atol(argv[i + 1]);
  }
  return fallback;
}

int run(int argc, char** argv) {
  const long samples = arg(argc, argv, "--samples", 100000);
  const long seconds = arg(argc, argv, "--seconds", 1500);
  const auto seed = static_cast<std::uint64_t>(arg(argc, argv, "--seed", 20261215));
  Rng r{std::mt19937_64(seed)};
  auto transport = std::make_shared<FnTransport>();
  json next_program;
  transport->next = [&] { return reply_body(r, next_program); };
  llm::ModelConfig config;
  config.url = "http://127.0.0.1:9/v1";
  config.model = "stress";
  config.fallback = llm::Fallback::kAsk;  // only the replies can change the plan
  auto model = std::make_shared<llm::LlmInterpreter>(config, std::make_shared<interpret::BuiltinInterpreter>(), transport);

  long turns = 0, programs = 0, replies = 0, accepted = 0, refused = 0;
  long invalid_motions = 0, crashes = 0, changed_by_refusal = 0;
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
  bool timed_out = false;
  while (turns < samples) {
    if (elapsed() > static_cast<double>(seconds)) {
      timed_out = true;
      break;
    }
    session::Session s(random_scene(r), model);
    for (int t = 0; t < 8 && turns < samples; ++t, ++turns) {
      const session::Plan before = s.plan();
      try {
        json prog = random_program(r, s.scene(), t == 0);
        if (r.coin(0.35)) prog = mutate(r, prog);
        const session::Turn* turn = nullptr;
        if (r.coin(0.3)) {
          ++replies;
          next_program = prog;
          turn = &s.say("build something with what is on the tables, then adjust it");
        } else {
          ++programs;
          turn = &s.apply(prog, "stress", "stress");
        }
        if (turn->status == session::Status::kOk) {
          ++accepted;
          if (const std::string why = unsound(s); !why.empty()) {
            ++invalid_motions;
            std::fprintf(stderr, "invalid motion (seed %llu, turn %ld): %s\n", static_cast<unsigned long long>(seed), turns, why.c_str());
          }
        } else {
          ++refused;
          if (!same_plan(before, s.plan())) {
            ++changed_by_refusal;
            std::fprintf(stderr, "a refused turn changed the plan (turn %ld): %s\n", turns, turn->message.c_str());
          }
        }
      } catch (const std::exception& e) {
        ++crashes;
        std::fprintf(stderr, "exception (turn %ld): %s\n", turns, e.what());
      } catch (...) {
        ++crashes;
        std::fprintf(stderr, "unknown exception (turn %ld)\n", turns);
      }
      if (turns > 0 && turns % (samples / 10 > 0 ? samples / 10 : 1) == 0) {
        std::fprintf(stderr, "stress: %ld turns, %.0f s\n", turns, elapsed());
      }
    }
  }
  const double secs = elapsed();
  std::printf("stress campaign (seed %llu): %ld turns in %.0f s (%.0f turns/s)%s\n",
              static_cast<unsigned long long>(seed), turns, secs, turns / std::max(secs, 1e-9),
              timed_out ? ", stopped by the time bound" : "");
  std::printf("  primitive programs %ld, language-model replies %ld; accepted %ld, refused %ld\n", programs, replies,
              accepted, refused);
  std::printf("  invalid motions emitted %ld, crashes %ld, plans changed by a refused turn %ld\n", invalid_motions,
              crashes, changed_by_refusal);
  const bool ok = invalid_motions == 0 && crashes == 0 && changed_by_refusal == 0 && accepted > 0 && refused > 0;
  return ok ? 0 : 1;
}

}  // namespace
}  // namespace mortar::testing

int main(int argc, char** argv) { return mortar::testing::run(argc, argv); }
