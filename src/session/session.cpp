#include "mortar/session/session.hpp"

#include "mortar/core/utf8.hpp"
#include "mortar/plan/planner.hpp"
#include "mortar/primitives/primitives.hpp"
#include "utterance_check.hpp"

namespace mortar::session {

std::string to_string(Status s) {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kNeedsClarification: return "needs_clarification";
    case Status::kInfeasible: return "infeasible";
    case Status::kRejected: return "rejected";
  }
  return "rejected";
}

Session::Session(scene::Scene scene, std::shared_ptr<interpret::Interpreter> interpreter)
    : scene_(std::move(scene)), interpreter_(std::move(interpreter)), states_(1) {
  if (!interpreter_) interpreter_ = std::make_shared<interpret::BuiltinInterpreter>();
}

mortar::Status Session::approve() {
  if (plan().layout.placements.empty()) {
    return Error(ErrorCode::kUsage, "There is no plan to approve yet.");
  }
  approved_ = true;
  return Ok{};
}

mortar::Status Session::restore_turn(Turn turn) {
  if (turn.status == Status::kOk) {
    return Error(ErrorCode::kUsage, "An accepted turn changes the plan; replay its primitives instead of restoring it.");
  }
  finish(std::move(turn));
  return Ok{};
}

interpret::Context Session::context() const {
  interpret::Context ctx;
  ctx.scene = &scene_;
  for (const Turn& t : turns_) {
    ctx.history.push_back({t.said, to_string(t.status), t.message, t.primitives});
  }
  const plan::Layout& layout = plan().layout;
  for (std::size_t i = 0; i < layout.tasks.size(); ++i) {
    interpret::PlannedTask pt{layout.tasks[i].op, layout.tasks[i].source, layout.tasks[i].target, {}};
    for (const auto& p : layout.placements) {
      if (p.task == static_cast<int>(i)) pt.objects.push_back(p.object);
    }
    ctx.plan_tasks.push_back(std::move(pt));
  }
  return ctx;
}

const Turn& Session::finish(Turn turn) {
  turn.number = static_cast<int>(turns_.size()) + 1;
  turns_.push_back(std::move(turn));
  return turns_.back();
}

const Turn& Session::say(std::string_view text) {
  Turn turn;
  // Text from outside is checked once, here, before any interpreter reads it.
  if (auto problem = internal::utterance_problem(text)) {
    turn.said = repair_utf8(text);
    turn.status = Status::kRejected;
    turn.backend = "input";
    turn.message = std::move(*problem);
    return finish(std::move(turn));
  }
  turn.said = std::string(text);
  const interpret::Interpretation in = interpreter_->interpret(text, context());
  turn.backend = in.backend;
  switch (in.kind) {
    case interpret::Interpretation::Kind::kClarify:
      turn.status = Status::kNeedsClarification;
      turn.message = in.message;
      turn.choices = in.choices;
      return finish(std::move(turn));
    case interpret::Interpretation::Kind::kReject:
      turn.status = Status::kRejected;
      turn.message = in.message.empty() ? "That is not a task mortar can plan." : in.message;
      return finish(std::move(turn));
    case interpret::Interpretation::Kind::kProgram:
      break;
  }
  run(in.primitives, std::move(turn));
  // A note from the interpreter (e.g. which backend answered after a failure) comes first.
  if (!in.message.empty()) turns_.back().message = in.message + " " + turns_.back().message;
  return turns_.back();
}

const Turn& Session::apply(const nlohmann::json& primitives, std::string said, std::string backend) {
  Turn turn;
  turn.said = std::move(said);
  turn.backend = std::move(backend);
  return run(primitives, std::move(turn));
}

const Turn& Session::run(const nlohmann::json& program_json, Turn turn) {
  Diagnostics diag;
  auto program = primitives::parse_program(program_json, scene_, diag);
  if (!program) {
    turn.status = Status::kRejected;
    turn.message = "The instruction did not give a valid plan step: " + diag.joined() + ".";
    return finish(std::move(turn));
  }
  turn.primitives = program->normalized;
  // Work on a copy; the session changes only when everything succeeded.
  std::size_t base = states_.size() - 1;
  Plan work = states_[base];
  bool changed = false;
  std::vector<std::string> said;
  for (const auto& prim : program->items) {
    if (const auto* undo = std::get_if<primitives::Undo>(&prim)) {
      if (static_cast<std::size_t>(undo->steps) > base) {
        turn.status = Status::kInfeasible;
        turn.message = base == 0 ? "There is nothing to undo yet."
                                 : "Only " + std::to_string(base) + " change" + (base == 1 ? "" : "s") +
                                       " can be undone.";
        return finish(std::move(turn));
      }
      base -= static_cast<std::size_t>(undo->steps);
      work = states_[base];
      changed = false;
      said.push_back("Went back " + std::to_string(undo->steps) + " step" + (undo->steps == 1 ? "" : "s"));
      continue;
    }
    if (std::holds_alternative<primitives::Reset>(prim)) {
      work = Plan{};
      changed = true;
      said.push_back("Cleared the plan");
      continue;
    }
    auto applied = plan::apply_primitive(work.layout, prim, scene_);
    if (!applied) {
      turn.status = applied.error().code() == ErrorCode::kNotFound || applied.error().code() == ErrorCode::kAmbiguous
                        ? Status::kNeedsClarification
                        : Status::kInfeasible;
      turn.message = applied.error().message();
      turn.subject = applied.error().subject();
      if (turn.status == Status::kNeedsClarification && turn.message.find('?') == std::string::npos) {
        turn.message += " What should I do instead?";
      }
      return finish(std::move(turn));
    }
    work.layout = std::move(applied->layout);
    changed = true;
    said.push_back(applied->message);
  }
  if (auto ok = plan::check_layout(work.layout, scene_); !ok) {
    turn.status = Status::kInfeasible;
    turn.message = ok.error().message();
    turn.subject = ok.error().subject();
    return finish(std::move(turn));
  }
  auto motions = plan::plan_motions(work.layout, scene_, plan::make_arm(scene_));
  if (!motions) {
    turn.status = Status::kInfeasible;
    turn.message = motions.error().message();
    turn.subject = motions.error().subject();
    return finish(std::move(turn));
  }
  work.motions = std::move(*motions);
  // The execution layer: collision-free, timed motion, or the turn fails with its sentence.
  auto trajectory = execute::plan_trajectory(work.layout, scene_, plan::make_arm(scene_), work.motions);
  if (!trajectory) {
    turn.status = Status::kInfeasible;
    turn.message = trajectory.error().message();
    turn.subject = trajectory.error().subject();
    return finish(std::move(turn));
  }
  work.trajectory = std::move(*trajectory);
  states_.resize(base + 1);
  if (changed) states_.push_back(std::move(work));
  approved_ = false;  // the plan the user approved is not this one any more
  std::string msg;
  // "Went back 1 step; then moved …": a later clause continues the sentence in lower case
  // (unless it starts with a name or an acronym, "WALL", "Table_2").
  for (std::size_t i = 0; i < said.size(); ++i) {
    std::string part = said[i];
    const std::string first_word = part.substr(0, part.find(' '));
    if (i > 0 && part.size() > 1 && part[0] >= 'A' && part[0] <= 'Z' && part[1] >= 'a' && part[1] <= 'z' &&
        first_word.find_first_of("_0123456789") == std::string::npos) {
      part[0] = static_cast<char>(part[0] - 'A' + 'a');
    }
    msg += (i ? "; then " : "") + part;
  }
  const std::size_t n = plan().motions.size();
  msg += ": " + std::to_string(n) + " motion" + (n == 1 ? "" : "s") + ".";
  turn.status = Status::kOk;
  turn.message = msg;
  return finish(std::move(turn));
}

}  // namespace mortar::session
