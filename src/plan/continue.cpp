// CONTINUE: more courses on a wall, more objects on a tower or a row, in the pattern that
// stands; the objects already there stay where they are.
#include <cmath>

#include "arrange.hpp"
#include "continue_ends.hpp"
#include "structure.hpp"
#include "supply.hpp"
#include "tasks.hpp"

namespace mortar::plan::internal {

namespace {

std::string n_of(int n, const std::string& word) { return std::to_string(n) + " " + plural(word, n); }

// How many courses (wall) or objects (tower, row) to add, from what was said.
Expected<int> amount_to_add(const primitives::Continue& c, const Structure& st) {
  const bool wall = st.kind == Structure::Kind::kWall;
  const int have = wall ? st.layers() : st.kind == Structure::Kind::kTower ? st.layers() : st.per_layer();
  const std::string unit = wall ? "course" : st.type;
  int target = 0;
  if (c.to_layers > 0) target = c.to_layers;
  if (c.to_count > 0) target = wall ? c.to_count / std::max(1, st.per_layer()) : c.to_count;
  if (c.to_height_m) target = static_cast<int>(std::lround((*c.to_height_m - st.bottom) / st.course_height));
  if (target > 0) {
    // "finish it at two courses" with the second only part laid: that course is completed
    if (target == have && !st.top_gaps().empty()) return 0;
    if (target <= have) {
      return Error(ErrorCode::kInfeasible, "The " + st.noun() + " on " + st.support + " already has " +
                                               n_of(have, unit) + ", so there is nothing to add to reach " +
                                               std::to_string(target) + ".");
    }
    return target - have;
  }
  if (c.add_height_m) {
    // "20 cm taller": whole courses (objects, for a tower) of the height that stands.
    const int k = static_cast<int>(std::lround(*c.add_height_m / st.course_height));
    if (k < 1) {
      return Error(ErrorCode::kInfeasible, metres(*c.add_height_m) + " is less than one " + unit + " of the " +
                                               st.noun() + " on " + st.support + " (" + metres(st.course_height) +
                                               " high). Ask for at least one.");
    }
    return k;
  }
  if (c.add_layers > 0) return c.add_layers;
  if (c.add_count > 0) return c.add_count;
  return 1;  // "another", "carry on": one more
}

// "one brick longer": every course grows at its far end (not a height, not courses).
bool grows_longer(const primitives::Continue& c) {
  return c.add_count > 0 && c.add_layers == 0 && c.to_layers == 0 && !c.to_height_m && !c.add_height_m;
}

// True when the objects go on at an end of each course (a row, a wall "one brick longer").
bool lengthens(const primitives::Continue& c, const Structure& st) {
  return st.kind == Structure::Kind::kRow || (st.kind == Structure::Kind::kWall && grows_longer(c));
}

// Slots in the support's frame for the objects to add.
Pattern continuation(const Structure& st, int add, const Ends& ends) {
  Pattern p;
  auto slot = [&](double u, double v, double lift) {
    const Eigen::Vector2d q = st.along == primitives::Along::kLeftRight ? Eigen::Vector2d(u, v) : Eigen::Vector2d(v, u);
    p.slots.push_back({q.x(), q.y(), st.yaw, lift});
  };
  const double shift = st.bond_shift;
  if (ends.start || ends.far) {
    // a row, or a wall made longer: every course grows at the ends asked for, in its own bond
    for (int k = 0; k < st.layers(); ++k) {
      const double start = st.u0 + (k % 2 == 1 ? shift : 0.0);
      const double lift = st.bottom + k * st.course_height;
      for (int m = 0; m < add && ends.far; ++m) slot(start + (st.per_layer() + m) * st.pitch, st.v0, lift);
      for (int m = 0; m < add && ends.start; ++m) slot(start - (m + 1) * st.pitch, st.v0, lift);
    }
    return p;
  }
  const int per = st.kind == Structure::Kind::kTower ? 1 : st.per_layer();
  // a top course left short is completed first, in its own bond, before any course goes on it
  for (double u : st.top_gaps()) slot(u, st.v0, st.bottom + (st.layers() - 1) * st.course_height);
  for (int k = st.layers(); k < st.layers() + add; ++k) {
    const double start = st.u0 + (k % 2 == 1 ? shift : 0.0);
    for (int i = 0; i < per; ++i) slot(start + i * st.pitch, st.v0, st.bottom + k * st.course_height);
  }
  return p;
}

// "a course of three red bricks, then a course of yellow ones on top of it" in one turn: the
// words cannot name a brick the plan has not chosen yet, so `structure` names the table, and the
// structure meant is the one the plan built on it last.
std::string seed_of(const Layout& layout, const std::string& name) {
  if (layout.index_of(name) >= 0) return name;
  for (auto p = layout.placements.rbegin(); p != layout.placements.rend(); ++p) {
    const bool on_it = p->task >= 0 && static_cast<std::size_t>(p->task) < layout.tasks.size() &&
                       layout.tasks[static_cast<std::size_t>(p->task)].target == name;
    if (on_it) return p->object;
  }
  return name;
}

}  // namespace

Expected<Applied> expand(const Layout& layout, const primitives::Continue& c, const scene::Scene& scene) {
  auto st = recognise(layout, scene, seed_of(layout, c.structure));
  if (!st) return st.error();
  auto add = amount_to_add(c, *st);
  if (!add) return add.error();
  if (!c.end.empty() && !lengthens(c, *st)) {
    return Error(ErrorCode::kInfeasible, "The " + st->noun() + " on " + st->support + " grows " +
                                             (st->kind == Structure::Kind::kTower ? "on top" : "by courses") +
                                             ", not at its " + c.end + (c.end == "both" ? " ends." : " end."))
        .about(st->support);
  }
  Ends ends;
  if (lengthens(c, *st)) {
    auto grow = ends_to_grow(c, *st, *add, top_surface(*scene.find(st->support)));
    if (!grow) return grow.error();
    ends = *grow;
  }
  Pattern p = continuation(*st, *add, ends);
  const int n = static_cast<int>(p.slots.size());
  primitives::Task pick;
  pick.source = c.source;
  pick.target = st->support;
  pick.object_type = c.object_type.empty() ? st->type : c.object_type;
  pick.filter = c.filter;
  pick.exclude = st->members();
  const bool wall = st->kind == Structure::Kind::kWall;
  const bool completes = wall && *add == 0;  // only the short top course is laid
  const std::string what = "adding " + (completes ? std::to_string(n) + " to finish the top course"
                                        : wall && c.add_count == 0 ? n_of(*add, "course") + " (" + std::to_string(n) + ")"
                                                                   : std::to_string(n)) +
                           " to the " + st->noun() + " on " + st->support;
  // From any other holder of that kind, never the table the structure stands on; only when
  // no other holds any, the loose ones beside it on that table.
  auto chosen = choose_objects(layout, scene, pick, n, what);
  if (!chosen && c.source.empty()) {
    primitives::Task here = pick;
    here.source = st->support;
    auto loose = choose_objects(layout, scene, here, n, what);
    if (loose) chosen = std::move(loose);
  }
  if (!chosen) return chosen.error();
  const scene::Object* table = scene.find(st->support);
  const Surface s = top_surface(*table);
  std::string summary;
  if (wall) {
    const int layers = st->layers() + (grows_longer(c) ? 0 : *add);
    const int per = st->per_layer() + (layers == st->layers() ? *add * (ends.start + ends.far) : 0);
    summary = "the wall on " + st->support + ", now " + n_of(layers, "course") + " of " + n_of(per, st->type);
  } else {
    summary = "the " + st->noun() + " on " + st->support + ", now " + n_of(st->count() + n, st->type);
  }
  const std::string op = wall ? "WALL" : st->kind == Structure::Kind::kTower ? "STACK" : "LINEAR";
  Applied out = commit_pattern(layout, scene, {op, chosen->source, st->support, summary}, chosen->objects, p,
                               Eigen::Vector2d::Zero(), s,
                               "Added " + n_of(n, chosen->objects.front()->type) + " to " + summary);
  if (st->task >= 0) {
    // A structure the plan builds grows as one: "the wall" still means all of it.
    const int added = static_cast<int>(out.layout.tasks.size()) - 1;
    for (auto& pl : out.layout.placements) {
      if (pl.task == added) pl.task = st->task;
    }
    out.layout.tasks[static_cast<std::size_t>(st->task)].summary = summary;
    out.layout.tasks.pop_back();
  }
  return out;
}

}  // namespace mortar::plan::internal
