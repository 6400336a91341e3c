// mortar plan: utterances given as arguments, one plan JSON object (or summary) per turn; with
// --batch, many conversations on one scene in one run, each from a fresh session.
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>

#include "cli_common.hpp"
#include "commands.hpp"
#include "llm_options.hpp"
#include "mortar/session/plan_json.hpp"
#include "mortar/sim/simulate.hpp"
#include "mortar/studio/preview.hpp"

namespace mortar::app {

namespace {

struct PlanOptions {
  std::string scene;
  std::string model;  // an IFC file in place of the scene's building_model
  std::vector<std::string> say;
  std::string batch;  // a file of conversations, one JSON array of utterances a line
  bool json = false;
  bool quiet = false;
  bool trajectory = false;  // add the sampled trajectory to the JSON
  bool simulate = false;    // run the physics check after every planned turn
  std::string preview;  // write a self-contained HTML preview of the plan here
  double speed = 30.0;  // [%] of the axis speeds and accelerations
  LlmOptions llm;
};

// One conversation from a fresh session on `scene`; `conversation` >= 0 tags each JSON line
// with it (--batch). The exit status of the conversation, or -1 after an internal failure.
int run_conversation(const PlanOptions& o, const scene::Scene& scene, const std::vector<std::string>& say,
                     int conversation) {
  std::string problem;
  auto interpreter = make_interpreter(o.llm, &problem);
  if (!interpreter) {
    std::cerr << "mortar plan: " << problem << "\n";
    return kExitUsage;
  }
  session::Session s(scene, interpreter);
  execute::Settings motion;
  motion.speed = o.speed / 100.0;
  s.set_motion(motion);
  int exit = kExitOk;
  for (const auto& text : say) {
    const session::Turn& t = s.say(text);
    // The physics check of the plan this turn made (mortar::sim).
    std::optional<sim::Result> physics;
    if (o.simulate && t.status == session::Status::kOk && !s.plan().layout.placements.empty()) {
      auto r = sim::simulate(s.scene(), s.plan().layout, s.plan().trajectory);
      if (!r) {
        std::cerr << "mortar plan: " << r.error().message() << "\n";
        return kExitInternal;
      }
      physics = std::move(*r);
      if (!physics->ok) exit = kExitTurnFailed;
    }
    if (o.json) {
      session::JsonOptions jo;
      jo.trajectory = o.trajectory;
      nlohmann::json j = session::turn_to_json(t, s.plan(), s.scene(), jo);
      if (physics) j["simulation"] = sim::result_to_json(*physics);
      if (conversation >= 0) j["conversation"] = conversation;
      std::cout << j.dump() << "\n";
    } else {
      std::cout << (conversation >= 0 ? "Conversation " + std::to_string(conversation + 1) + ", turn " : "Turn ")
                << t.number << ": \"" << t.said << "\"\n"
                << session::turn_summary(t, s.plan(), !o.quiet)
                << (physics ? "  physics: " + physics->message + "\n" : std::string()) << "\n";
    }
    if (t.status == session::Status::kInfeasible || t.status == session::Status::kRejected) {
      exit = kExitTurnFailed;
    }
  }
  std::cout.flush();
  if (!o.preview.empty()) {
    if (auto ok = studio::write_preview_file(o.preview, s); !ok) {
      std::cerr << o.preview << ": " << ok.error().message() << "\n";
      return kExitInternal;
    }
    std::cerr << "mortar plan: wrote the preview " << o.preview << " (open it in a browser; it works offline)\n";
  }
  return exit;
}

// The conversations of a --batch file: one JSON array of utterances (strings) a line; blank
// lines are skipped. Empty (and `problem` set) when the file cannot be read or a line is wrong.
std::vector<std::vector<std::string>> read_batch(const std::string& path, std::string& problem) {
  std::vector<std::vector<std::string>> out;
  std::ifstream in(path);
  if (!in) {
    problem = path + ": the batch file could not be opened";
    return {};
  }
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    std::vector<std::string> say;
    if (j.is_array()) {
      for (const auto& u : j) {
        if (!u.is_string()) break;
        say.push_back(u.get<std::string>());
      }
    }
    if (!j.is_array() || say.empty() || say.size() != j.size()) {
      problem = path + ":" + std::to_string(number) +
                ": a batch line must be a JSON array of one or more utterances (strings), like [\"stack 3 bricks\"]";
      return {};
    }
    out.push_back(std::move(say));
  }
  if (out.empty()) problem = path + ": the batch file holds no conversation";
  return out;
}

int run_plan(const PlanOptions& o) {
  if (o.say.empty() && o.batch.empty()) {
    std::cerr << "mortar plan: say what to do: --say \"…\" (one conversation) or --batch FILE (many)\n";
    return kExitUsage;
  }
  if (!o.say.empty() && !o.batch.empty()) {
    std::cerr << "mortar plan: --say and --batch cannot be used together: put the --say turns on a line of the batch file\n";
    return kExitUsage;
  }
  if (!o.batch.empty() && !o.preview.empty()) {
    std::cerr << "mortar plan: --preview shows one conversation; it cannot be used with --batch\n";
    return kExitUsage;
  }
  std::vector<std::vector<std::string>> conversations = {o.say};
  if (!o.batch.empty()) {
    std::string problem;
    conversations = read_batch(o.batch, problem);
    if (conversations.empty()) {
      std::cerr << "mortar plan: " << problem << "\n";
      return kExitBadInput;
    }
  }
  auto scene = load_scene_or_report(o.scene, false, o.model);
  if (!scene) return kExitBadInput;
  int exit = kExitOk;
  for (std::size_t k = 0; k < conversations.size(); ++k) {
    const int r = run_conversation(o, *scene, conversations[k], o.batch.empty() ? -1 : static_cast<int>(k));
    if (r == kExitInternal || r == kExitUsage) return r;
    if (r != kExitOk) exit = r;
  }
  return exit;
}

}  // namespace

Action add_plan_command(CLI::App& app) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand("plan", "Turn instructions into a checked pick-and-place plan");
  cmd->footer(
      "\nEach --say is one turn of the conversation, in order. With --json, one plan object per\n"
      "turn (CONTRACT §4) is printed per line. Exit status: 0 all turns planned, 2 usage error,\n"
      "3 bad scene file, 4 a turn was infeasible or rejected (or, with --simulate, its plan failed the\n"
      "physics check). --trajectory adds the timed joint trajectory (segments and samples every\n"
      "0.02 s) under \"trajectory\"; --simulate adds the MuJoCo check under \"simulation\".\n"
      "--batch FILE plans many conversations on the scene in one run, each from a fresh session: one\n"
      "JSON array of utterances a line; with --json each turn's object carries \"conversation\" (the\n"
      "line's number, from 0).\n\n"
      "Example:\n  mortar plan --scene examples/scenes/brick_wall.json \\\n"
      "    --say \"Pick bricks from Table 1 and stack them as a wall on Table 2 with 3 layers, 3 bricks per layer.\" \\\n"
      "    --say \"Move the wall 10cm backward.\"");
  cmd->add_option("--scene", o->scene, "Scene file (JSON, CONTRACT §3)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--say", o->say, "An instruction in plain English (repeat for more turns)");
  cmd->add_option("--batch", o->batch, "Many conversations in one run: a file of JSON arrays of instructions, one a line")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--json", o->json, "Print one plan JSON object per turn");
  cmd->add_flag("-q,--quiet", o->quiet, "Summary only, without the list of placements");
  cmd->add_flag("--trajectory", o->trajectory, "With --json, include the timed joint trajectory");
  add_speed_option(cmd, o->speed);
  add_model_option(cmd, o->model);
  cmd->add_flag("--simulate", o->simulate, "Check each planned turn in a physics simulation (MuJoCo)");
  cmd->add_option("--preview", o->preview, "Also write the plan as one self-contained HTML file (3D preview, opens offline)");
  add_llm_options(cmd, o->llm);
  return [o] { return run_plan(*o); };
}

}  // namespace mortar::app
