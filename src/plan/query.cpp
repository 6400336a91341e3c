// QUERY: questions about the plan or the scene, answered from the same geometry the planner
// uses (a trial CONTINUE for "is there room for another course?"), never changing the plan.
#include <algorithm>
#include <cmath>
#include <optional>

#include "mortar/plan/motion.hpp"
#include "mortar/plan/planner.hpp"
#include "query_scene.hpp"
#include "structure.hpp"
#include "supply.hpp"
#include "tasks.hpp"

namespace mortar::plan {

namespace {

using internal::metres;
using internal::plural;

// The objects the question is about: its selection, else everything planned.
Expected<std::vector<std::string>> subject(const Layout& layout, const primitives::Query& q, const scene::Scene& scene) {
  if (q.about) return select_objects(layout, *q.about, scene);
  primitives::Selection all;
  return select_objects(layout, all, scene);
}

std::string height_answer(const Layout& layout, const primitives::Query& q, const scene::Scene& scene) {
  const std::string seed = internal::structure_seed(layout, q, scene);
  if (seed.empty()) return "There is nothing planned or standing here to measure.";
  auto st = internal::recognise(layout, scene, seed);
  if (!st) return st.error().message();
  const scene::Object* table = scene.find(st->support);
  const double h = st->bottom + st->layers() * st->course_height;
  const double floor_top = table ? table->box().top_z() + h : h;
  const std::string levels = st->kind == internal::Structure::Kind::kWall
                                 ? std::to_string(st->layers()) + (st->layers() == 1 ? " course" : " courses")
                                 : std::to_string(st->count()) + " " + plural(st->type, st->count());
  return "The " + st->noun() + " on " + st->support + " stands " + metres(h) + " high (" + levels + "); its top is " +
         metres(floor_top) + " above the floor.";
}

// "How long is that wall?": the structure's length along its run, its depth and its height.
std::optional<std::string> structure_size_answer(const Layout& layout, const primitives::Query& q,
                                                 const scene::Scene& scene) {
  if (!q.about || q.about->by != primitives::Selection::By::kTask) return std::nullopt;
  const std::string seed = internal::structure_seed(layout, q, scene);
  if (seed.empty()) return std::nullopt;
  auto st = internal::recognise(layout, scene, seed);
  if (!st) return std::nullopt;
  const double c = std::abs(std::cos(st->yaw)), s = std::abs(std::sin(st->yaw));
  const bool lr = st->along == primitives::Along::kLeftRight;
  const double along = lr ? c * st->size.x() + s * st->size.y() : s * st->size.x() + c * st->size.y();
  const double across = lr ? s * st->size.x() + c * st->size.y() : c * st->size.x() + s * st->size.y();
  const double length = (st->per_layer() - 1) * st->pitch + std::abs(st->bond_shift) + along;
  const double high = st->layers() * st->course_height;
  const std::string levels = st->kind == internal::Structure::Kind::kWall
                                 ? std::to_string(st->layers()) + (st->layers() == 1 ? " course" : " courses") + " of " +
                                       std::to_string(st->per_layer()) + " " + plural(st->type, st->per_layer())
                                 : std::to_string(st->count()) + " " + plural(st->type, st->count());
  if (st->kind == internal::Structure::Kind::kTower) {
    return "The tower on " + st->support + " is " + metres(high) + " high and " + metres(along) + " by " +
           metres(across) + " across (" + levels + ").";
  }
  return "The " + st->noun() + " on " + st->support + " is " + metres(length) + " long, " + metres(across) +
         " deep and " + metres(high) + " high (" + levels + ").";
}

std::string remaining_answer(const Layout& layout, const primitives::Query& q, const scene::Scene& scene) {
  // "Which bricks are still on the pallet?": what stands there and the plan does not move.
  std::string supply;
  std::string type;
  if (q.about && q.about->by == primitives::Selection::By::kObjects && q.about->objects.size() == 1 &&
      !scene.supported_by(q.about->objects.front()).empty()) {
    supply = q.about->objects.front();
  }
  if (q.about && q.about->by == primitives::Selection::By::kType) type = q.about->type;
  if (!q.on.empty()) supply = q.on;
  std::vector<std::string> left;
  for (const auto& o : scene.objects()) {
    if (scene.support_of(o.name).empty() || layout.index_of(o.name) >= 0) continue;
    if (!supply.empty() && !scene.rests_on(o.name, supply)) continue;
    if (!type.empty() && !internal::same_type(o.type, type)) continue;
    if (q.about && !q.about->colour.empty() && o.color != q.about->colour) continue;
    const bool listed = q.about && q.about->by == primitives::Selection::By::kObjects && supply.empty();
    if (listed && std::find(q.about->objects.begin(), q.about->objects.end(), o.name) == q.about->objects.end()) continue;
    left.push_back(o.name);
  }
  const std::string where = supply.empty() ? std::string(" where they stand") : " on " + supply;
  // "how many are left?" "none": said as the word and the number, so no reader misses it
  if (left.empty()) {
    return "None: 0 " + (type.empty() ? std::string("objects") : plural(type, 2)) + " are left" + where +
           "; the plan uses them all.";
  }
  return std::to_string(left.size()) + (left.size() == 1 ? " object is" : " objects are") + " still" + where +
         ": " + internal::names_text(left) + ".";
}

// "How many courses has the wall got?": its courses and how many each.
std::string layers_answer(const Layout& layout, const primitives::Query& q, const scene::Scene& scene) {
  const std::string seed = internal::structure_seed(layout, q, scene);
  if (seed.empty()) return "There is no wall or tower planned or standing here.";
  auto st = internal::recognise(layout, scene, seed);
  if (!st) return st.error().message();
  const std::string on = " on " + st->support + (st->task >= 0 ? " (as planned)" : "");
  if (st->kind == internal::Structure::Kind::kTower) {
    return "The tower" + on + " has " + std::to_string(st->count()) + " " + plural(st->type, st->count()) + ".";
  }
  const int n = st->layers();
  return "The " + st->noun() + on + " has " + std::to_string(n) + (n == 1 ? " course" : " courses") + " of " +
         std::to_string(st->per_layer()) + " " + plural(st->type, st->per_layer()) + ".";
}

std::string room_answer(const Layout& layout, const primitives::Query& q, const scene::Scene& scene) {
  const std::string seed = internal::structure_seed(layout, q, scene);
  if (seed.empty()) return "There is nothing planned or standing here to add to.";
  auto st = internal::recognise(layout, scene, seed);
  if (!st) return st.error().message();
  primitives::Continue c;
  c.structure = seed;
  const bool wall = st->kind == internal::Structure::Kind::kWall;
  if (wall) c.add_layers = std::max(1, q.layers);
  else c.add_count = std::max(1, q.count > 0 ? q.count : q.layers);
  const std::string more = wall ? (c.add_layers == 1 ? "another course" : std::to_string(c.add_layers) + " more courses")
                                : (c.add_count == 1 ? "another " + st->type : std::to_string(c.add_count) + " more " + plural(st->type, 2));
  auto trial = internal::expand(layout, c, scene);
  if (!trial) return "No, there is no room for " + more + " on the " + st->noun() + ": " + trial.error().message();
  if (auto ok = check_layout(trial->layout, scene); !ok) {
    return "No, there is no room for " + more + " on the " + st->noun() + ": " + ok.error().message();
  }
  if (auto m = plan_motions(trial->layout, scene, make_arm(scene)); !m) {
    return "No, the robot could not add " + more + " to the " + st->noun() + ": " + m.error().message();
  }
  return "Yes, there is room for " + more + " on the " + st->noun() + " on " + st->support +
         " (nothing was changed; say \"add " + more + "\" to plan it).";
}

std::string reach_answer(const Layout& layout, const primitives::Query& q, const scene::Scene& scene) {
  auto names = subject(layout, q, scene);
  if (!names) return names.error().message();
  std::vector<std::string> out_of_reach;
  const robot::Arm arm = make_arm(scene);
  for (const auto& n : *names) {
    const scene::Object* o = scene.find(n);
    if (!o) continue;
    Layout probe;
    probe.tasks.push_back({"PLACE", "", scene.support_of(n), n});
    const int i = layout.index_of(n);
    const Pose X = i < 0 ? o->X_WO : layout.placements[static_cast<std::size_t>(i)].X_W_to;
    probe.placements.push_back({n, X, X, 0});
    if (!plan_motions(probe, scene, arm)) out_of_reach.push_back(n);
  }
  if (out_of_reach.empty()) return "Yes, the robot can reach " + internal::names_text(*names) + ".";
  return "No, the robot cannot reach " + internal::names_text(out_of_reach) + " with the gripper pointing down.";
}

// "How many blue blocks are there?", "how many bricks are on the cart?": the number of the
// objects asked about (their kind and colour said back), on the surface asked about.
Expected<std::string> count_answer(const Layout& layout, const primitives::Query& q, const scene::Scene& scene) {
  std::vector<std::string> names;
  if (!q.on.empty()) {
    names = internal::scene_subject(layout, q, scene);
  } else {
    auto sel = subject(layout, q, scene);
    if (!sel) {
      if (!q.about || q.about->colour.empty()) return sel.error();
      sel = std::vector<std::string>{};  // "how many blue bricks?" with none: 0, not an error
    }
    names = *sel;
  }
  const std::size_t n = names.size();
  const bool planned = !names.empty() && layout.index_of(names.front()) >= 0;
  std::string kind = q.about && q.about->by == primitives::Selection::By::kType ? q.about->type : "object";
  if (q.about && q.about->by != primitives::Selection::By::kType && !names.empty()) {
    kind = scene.find(names.front()) ? scene.find(names.front())->type : "object";
    for (const auto& nm : names) {
      const scene::Object* o = scene.find(nm);
      if (!o || !internal::same_type(o->type, kind)) kind = "object";
    }
  }
  std::string s = std::to_string(n) + " ";
  if (q.about && !q.about->colour.empty()) s += q.about->colour + " ";
  s += plural(kind, static_cast<int>(n)) + (q.on.empty() ? "" : " on " + q.on) + (planned ? " in the plan" : "");
  if (n > 0 && (q.ask == primitives::Ask::kWhich || n <= 12)) s += ": " + internal::names_text(names);
  // "which block is closest to the left edge?": the one, and its colour (what tells it apart)
  if (n == 1 && q.ask == primitives::Ask::kWhich && scene.find(names.front()) && !scene.find(names.front())->color.empty())
    s += " (" + scene.find(names.front())->color + ")";
  return s + ".";
}

}  // namespace

Expected<std::string> answer(const Layout& layout, const primitives::Query& q, const scene::Scene& scene) {
  using primitives::Ask;
  switch (q.ask) {
    case Ask::kHeight: return height_answer(layout, q, scene);
    case Ask::kRemaining: return remaining_answer(layout, q, scene);
    case Ask::kRoomForMore: return room_answer(layout, q, scene);
    case Ask::kLayers: return layers_answer(layout, q, scene);
    case Ask::kColour: return internal::colour_answer(layout, q, scene);
    case Ask::kSize: {
      if (auto whole = structure_size_answer(layout, q, scene)) return *whole;
      return internal::size_answer(layout, q, scene);
    }
    case Ask::kWhere: return internal::where_answer(layout, q, scene);
    case Ask::kExists: return internal::exists_answer(layout, q, scene);
    case Ask::kContents: return internal::contents_answer(layout, q, scene);
    case Ask::kReach: return reach_answer(layout, q, scene);
    case Ask::kFits: {
      if (layout.placements.empty()) return std::string("There is nothing planned yet.");
      if (auto ok = check_layout(layout, scene); !ok) return "No: " + ok.error().message();
      return std::string("Yes, everything planned fits where it goes, on its support and clear of the rest.");
    }
    case Ask::kCount:
    case Ask::kWhich: return count_answer(layout, q, scene);
  }
  return std::string("I cannot answer that.");
}

}  // namespace mortar::plan
