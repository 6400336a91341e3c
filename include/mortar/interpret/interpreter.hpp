#pragma once
// The neural component's interface: an utterance, the scene and the conversation so far in;
// a typed primitive program, one clarification question, or a rejection out. The built-in
// interpreter is offline and deterministic; language-model backends implement the same. Every
// backend validates its program against the schema and the scene before it hands it over, so
// what crosses this boundary is typed and checked; JSON stays at the edges (files, CLI, HTTP,
// the model's reply).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mortar/primitives/primitives.hpp"
#include "mortar/scene/scene.hpp"

namespace mortar::interpret {

// One task of the current plan, as the interpreter may refer to it ("the wall").
struct PlannedTask {
  std::string op;                    // WALL, GRID, LINEAR, STACK, PLACE
  std::string source;
  std::string target;
  std::vector<std::string> objects;  // the objects it places
  bool this_turn = false;            // made by an earlier clause of the turn being read: no objects chosen yet
};

// One earlier turn of the conversation.
struct PastTurn {
  std::string said;
  std::string status;           // ok, needs_clarification, infeasible, rejected
  std::string message;          // what mortar answered (for a clarification: the question)
  nlohmann::json primitives;    // the program that turn produced (null if none)
};

struct Context {
  const scene::Scene* scene = nullptr;
  std::vector<PastTurn> history;        // oldest first
  std::vector<PlannedTask> plan_tasks;  // the tasks of the current plan, in order
};

// One reading of an ambiguous sentence: its program and a short phrase saying what it means
// ("left as the table sees it"). The session plans each and asks only when feasible readings
// differ.
struct Reading {
  primitives::Program program;
  std::string says;
};

struct Interpretation {
  // kInfeasible: a real task that cannot be carried out here (it does not fit, there are too few
  // objects, it is out of reach), refused before planning; kReject: words that are not a task.
  enum class Kind { kProgram, kClarify, kReject, kInfeasible };
  Kind kind = Kind::kReject;
  primitives::Program program;         // for kProgram: validated, typed (normalized JSON inside)
  std::string message;                 // the question (kClarify) or the reason (kReject, kInfeasible)
  std::vector<std::string> choices;    // short answers a user may click (kClarify)
  std::vector<Reading> readings;       // kProgram: when not empty, these instead of `program`
  double confidence = 0.0;             // 0…1: how sure the interpreter is (hybrid mode)
  std::string backend = "builtin";
};

class Interpreter {
 public:
  virtual ~Interpreter() = default;
  virtual Interpretation interpret(std::string_view utterance, const Context& context) = 0;
};

// Why the built-in interpreter refuses this text before trying to understand it (empty or
// overlong input, control characters, attempts to override the rules, raw coordinates, poses
// or joint angles), or nullopt. Every backend screens the user's words with it, so a model
// never sees what the built-in interpreter would refuse.
std::optional<std::string> screen_user_text(std::string_view utterance, const scene::Scene& scene);

// The built-in, offline interpreter: a lexicon and a grammar for the construction domain.
class BuiltinInterpreter : public Interpreter {
 public:
  Interpretation interpret(std::string_view utterance, const Context& context) override;
};

}  // namespace mortar::interpret
