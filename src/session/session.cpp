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
  if (turn.status == Status::kOk && !turn.answer) {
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
    case interpret::Interpretation::Kind::kInfeasible:
      turn.status = Status::kInfeasible;
      turn.message = in.message;
      return finish(std::move(turn));
    case interpret::Interpretation::Kind::kProgram:
      break;
  }
  if (!in.readings.empty()) {
    decide(in.readings, std::move(turn));
  } else {
    accept(attempt(in.program, std::move(turn)));
  }
  // A note from the interpreter (e.g. which backend answered after a failure) comes first.
  if (!in.message.empty()) turns_.back().message = in.message + " " + turns_.back().message;
  return turns_.back();
}

const Turn& Session::apply(const nlohmann::json& primitives, std::string said, std::string backend) {
  Turn turn;
  turn.said = std::move(said);
  turn.backend = std::move(backend);
  // A program from outside (a file, the HTTP API) is JSON: it is validated here, at the edge.
  Diagnostics diag;
  auto program = primitives::parse_program(primitives, scene_, diag);
  if (!program) {
    turn.status = Status::kRejected;
    turn.message = "The instruction did not give a valid plan step: " + diag.joined() + ".";
    return finish(std::move(turn));
  }
  return accept(attempt(*program, std::move(turn)));
}

namespace {

// Fails the outcome with an error's words.
void fail(Session::Outcome& out, const Error& e, Status status) {
  out.ok = false;
  out.turn.status = status;
  out.turn.message = e.message();
  out.turn.subject = e.subject();
}

}  // namespace

Session::Outcome Session::attempt(const primitives::Program& program, Turn turn) const {
  Outcome out;
  out.turn = std::move(turn);
  if (program.items.empty()) {
    out.turn.status = Status::kRejected;
    out.turn.message = "The instruction did not give a plan step.";
    return out;
  }
  out.turn.primitives = program.normalized.is_array() ? program.normalized : primitives::to_json(program.items);
  // Work on a copy; the session changes only when everything succeeded.
  out.base = states_.size() - 1;
  out.work = states_[out.base];
  bool tasks = false;
  for (const auto& prim : program.items) {
    if (const auto* undo = std::get_if<primitives::Undo>(&prim)) {
      if (static_cast<std::size_t>(undo->steps) > out.base) {
        out.turn.status = Status::kInfeasible;
        out.turn.message = out.base == 0 ? "There is nothing to undo yet."
                                         : "Only " + std::to_string(out.base) + " change" + (out.base == 1 ? "" : "s") +
                                               " can be undone.";
        return out;
      }
      out.base -= static_cast<std::size_t>(undo->steps);
      out.work = states_[out.base];
      out.changed = false;
      tasks = true;
      out.said.push_back("Went back " + std::to_string(undo->steps) + " step" + (undo->steps == 1 ? "" : "s"));
      continue;
    }
    if (std::holds_alternative<primitives::Reset>(prim)) {
      out.work = Plan{};
      out.changed = tasks = true;
      out.said.push_back("Cleared the plan");
      continue;
    }
    if (const auto* q = std::get_if<primitives::Query>(&prim)) {
      // A question is answered against the plan as the steps before it leave it.
      auto a = plan::answer(out.work.layout, *q, scene_);
      if (!a) {
        fail(out, a.error(), Status::kNeedsClarification);
        return out;
      }
      out.answers.push_back(*a);
      continue;
    }
    auto applied = plan::apply_primitive(out.work.layout, prim, scene_);
    if (!applied) {
      const auto code = applied.error().code();
      fail(out, applied.error(), code == ErrorCode::kNotFound || code == ErrorCode::kAmbiguous
                                     ? Status::kNeedsClarification : Status::kInfeasible);
      if (out.turn.status == Status::kNeedsClarification && out.turn.message.find('?') == std::string::npos) {
        out.turn.message += " What should I do instead?";
      }
      return out;
    }
    out.work.layout = std::move(applied->layout);
    out.changed = tasks = true;
    out.said.push_back(applied->message);
  }
  if (!tasks) {
    // Only questions: answered in words, the plan as it is (CONTRACT §4).
    out.ok = true;
    return out;
  }
  if (auto ok = plan::check_layout(out.work.layout, scene_); !ok) {
    fail(out, ok.error(), Status::kInfeasible);
    return out;
  }
  auto motions = plan::plan_motions(out.work.layout, scene_, plan::make_arm(scene_));
  if (!motions) {
    fail(out, motions.error(), Status::kInfeasible);
    return out;
  }
  out.work.motions = std::move(*motions);
  // The execution layer: collision-free, timed motion, or the turn fails with its sentence.
  auto trajectory = execute::plan_trajectory(out.work.layout, scene_, plan::make_arm(scene_), out.work.motions, motion_);
  if (!trajectory) {
    fail(out, trajectory.error(), Status::kInfeasible);
    return out;
  }
  out.work.trajectory = std::move(*trajectory);
  out.ok = true;
  return out;
}

const Turn& Session::accept(Outcome out) {
  Turn turn = std::move(out.turn);
  if (!out.ok) return finish(std::move(turn));
  std::string answers;
  for (const auto& a : out.answers) answers += (answers.empty() ? "" : " ") + a;
  if (out.said.empty()) {
    turn.status = Status::kOk;
    turn.answer = true;
    turn.primitives = nlohmann::json::array();
    turn.message = answers;
    return finish(std::move(turn));
  }
  states_.resize(out.base + 1);
  if (out.changed) states_.push_back(std::move(out.work));
  approved_ = false;  // the plan the user approved is not this one any more
  std::string msg;
  // "Went back 1 step; then moved …": a later clause continues the sentence in lower case
  // (unless it starts with a name or an acronym, "WALL", "Table_2").
  for (std::size_t i = 0; i < out.said.size(); ++i) {
    std::string part = out.said[i];
    const std::string first_word = part.substr(0, part.find(' '));
    if (i > 0 && part.size() > 1 && part[0] >= 'A' && part[0] <= 'Z' && part[1] >= 'a' && part[1] <= 'z' &&
        first_word.find_first_of("_0123456789") == std::string::npos) {
      part[0] = static_cast<char>(part[0] - 'A' + 'a');
    }
    msg += (i ? "; then " : "") + part;
  }
  const std::size_t n = plan().motions.size();
  msg += ": " + std::to_string(n) + " motion" + (n == 1 ? "" : "s") + ".";
  if (!answers.empty()) msg += " " + answers;
  turn.status = Status::kOk;
  turn.message = msg;
  return finish(std::move(turn));
}

namespace {

// True when two plans put the same objects in the same places (1 mm, 1°).
bool same_placements(const plan::Layout& a, const plan::Layout& b) {
  if (a.placements.size() != b.placements.size()) return false;
  for (const auto& p : a.placements) {
    const int i = b.index_of(p.object);
    if (i < 0) return false;
    const auto& q = b.placements[static_cast<std::size_t>(i)];
    if ((p.X_W_to.translation() - q.X_W_to.translation()).norm() > 1e-3) return false;
    if (std::abs(wrap_angle(yaw_of(p.X_W_to.linear()) - yaw_of(q.X_W_to.linear()))) > deg_to_rad(1.0)) {
      // A box turned half a turn is the same box.
      if (std::abs(std::abs(wrap_angle(yaw_of(p.X_W_to.linear()) - yaw_of(q.X_W_to.linear()))) - kPi) > deg_to_rad(1.0)) {
        return false;
      }
    }
  }
  return true;
}

}  // namespace

const Turn& Session::decide(const std::vector<interpret::Reading>& readings, Turn turn) {
  std::vector<Outcome> feasible;
  std::vector<std::string> says;
  std::optional<Outcome> first;
  for (const auto& r : readings) {
    Outcome o = attempt(r.program, turn);
    if (!o.ok) {
      if (!first) first = std::move(o);
      continue;
    }
    says.push_back(r.says);
    feasible.push_back(std::move(o));
  }
  if (feasible.empty()) return accept(std::move(*first));
  bool all_same = true;
  for (std::size_t i = 1; i < feasible.size(); ++i) {
    all_same = all_same && same_placements(feasible[i].work.layout, feasible[0].work.layout) &&
               feasible[i].answers == feasible[0].answers;
  }
  if (feasible.size() == 1 || all_same) return accept(std::move(feasible.front()));
  // Feasible readings that differ: one question whose choices say what each means.
  turn.status = Status::kNeedsClarification;
  turn.message = "Do you mean ";
  for (std::size_t i = 0; i < says.size(); ++i) {
    turn.message += (i == 0 ? "" : i + 1 == says.size() ? " or " : ", ") + says[i];
  }
  turn.message += "?";
  turn.choices = says;
  return finish(std::move(turn));
}

}  // namespace mortar::session
