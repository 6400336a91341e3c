// mortar plan: utterances given as arguments, one plan JSON object (or summary) per turn.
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
  bool json = false;
  bool quiet = false;
  bool trajectory = false;  // add the sampled trajectory to the JSON
  bool simulate = false;    // run the physics check after every planned turn
  std::string preview;  // write a self-contained HTML preview of the plan here
  double speed = 30.0;  // [%] of the axis speeds and accelerations
  LlmOptions llm;
};

int run_plan(const PlanOptions& o) {
  auto scene = load_scene_or_report(o.scene, false, o.model);
  if (!scene) return kExitBadInput;
  std::string problem;
  auto interpreter = make_interpreter(o.llm, &problem);
  if (!interpreter) {
    std::cerr << "mortar plan: " << problem << "\n";
    return kExitUsage;
  }
  session::Session s(std::move(*scene), interpreter);
  execute::Settings motion;
  motion.speed = o.speed / 100.0;
  s.set_motion(motion);
  int exit = kExitOk;
  for (const auto& text : o.say) {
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
      std::cout << j.dump() << "\n";
    } else {
      std::cout << "Turn " << t.number << ": \"" << t.said << "\"\n"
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

}  // namespace

Action add_plan_command(CLI::App& app) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* cmd = app.add_subcommand("plan", "Turn instructions into a checked pick-and-place plan");
  cmd->footer(
      "\nEach --say is one turn of the conversation, in order. With --json, one plan object per\n"
      "turn (CONTRACT §4) is printed per line. Exit status: 0 all turns planned, 2 usage error,\n"
      "3 bad scene file, 4 a turn was infeasible or rejected (or, with --simulate, its plan failed the\n"
      "physics check). --trajectory adds the timed joint trajectory (segments and samples every\n"
      "0.02 s) under \"trajectory\"; --simulate adds the MuJoCo check under \"simulation\".\n\n"
      "Example:\n  mortar plan --scene examples/scenes/brick_wall.json \\\n"
      "    --say \"Pick bricks from Table 1 and stack them as a wall on Table 2 with 3 layers, 3 bricks per layer.\" \\\n"
      "    --say \"Move the wall 10cm backward.\"");
  cmd->add_option("--scene", o->scene, "Scene file (JSON, CONTRACT §3)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--say", o->say, "An instruction in plain English (repeat for more turns)")->required();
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
