#include "supply.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_set>
#include "mortar/core/words.hpp"

namespace mortar::plan::internal {

bool same_type(const std::string& a, const std::string& b) {
  auto low = [](std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    if (s.size() > 1 && s.back() == 's') s.pop_back();
    return s;
  };
  return low(a) == low(b);
}

namespace {

bool matches_filter(const scene::Object& o, const primitives::Filter& f) {
  return (f.colour.empty() || lower_case(o.color) == lower_case(f.colour)) &&
         (f.material.empty() || lower_case(o.material) == lower_case(f.material));
}

// The supply an object is taken from: what the bottom of its pile stands on.
std::string supply_of(const scene::Scene& scene, const std::string& name) {
  const auto chain = scene.support_chain(name);
  return chain.empty() ? std::string() : chain.back();
}

// "red bricks", "bricks" — for messages.
std::string described(const primitives::Filter& f, const std::string& kind, int n) {
  std::string s = plural(kind.empty() ? std::string("object") : kind, n);
  if (!f.material.empty()) s = f.material + " " + s;
  if (!f.colour.empty()) s = f.colour + " " + s;
  return s;
}

std::vector<const scene::Object*> candidates(const Layout& layout, const scene::Scene& scene,
                                             const std::string& source) {
  std::unordered_set<std::string> placed;
  for (const auto& p : layout.placements) placed.insert(p.object);
  std::vector<const scene::Object*> out;
  for (const auto& o : scene.objects()) {
    if (!placed.count(o.name) && scene.rests_on(o.name, source)) out.push_back(&o);
  }
  return out;
}

// Where the plan puts its objects down, as boxes (name, box).
std::vector<std::pair<std::string, Box>> planned_boxes(const Layout& layout, const scene::Scene& scene) {
  std::vector<std::pair<std::string, Box>> out;
  for (const auto& p : layout.placements) {
    if (const scene::Object* q = scene.find(p.object)) out.emplace_back(q->name, q->box_at(p.X_W_to));
  }
  return out;
}

// True when the plan puts something down on `o` where it stands: it cannot be taken then.
bool planned_on(const std::vector<std::pair<std::string, Box>>& planned, const scene::Object& o) {
  const Box top = o.box();
  for (const auto& [name, b] : planned) {
    if (name != o.name && std::abs(b.bottom_z() - top.top_z()) <= 0.002 && footprints_overlap(b, top)) return true;
  }
  return false;
}

// An object built into a structure standing on a work table (a wall's course, a tower):
// it rests on another object of its kind or one rests on it, and the bottom of it stands on a
// table or bench, not on a pallet, rack or shelf that holds stock.
bool in_standing_structure(const scene::Scene& scene, const scene::Object& o) {
  static constexpr std::string_view kWorkSurfaces[] = {"table", "bench", "workbench", "desk", "worktable",
                                                       "worktop", "counter", "stand", "platform", "deck"};
  const auto* base = scene.find(supply_of(scene, o.name));
  if (!base || std::find(std::begin(kWorkSurfaces), std::end(kWorkSurfaces), lower_case(base->type)) == std::end(kWorkSurfaces))
    return false;
  const std::string under = scene.support_of(o.name);
  if (const auto* u = scene.find(under); u && u->type == o.type) return true;
  for (const auto& other : scene.objects()) {
    if (other.type == o.type && scene.support_of(other.name) == o.name) return true;
  }
  return false;
}

}  // namespace

std::string plural(const std::string& word, int n) {
  if (n == 1 || word.empty()) return word;
  const char last = word.back();
  if (last == 's' || last == 'x' || last == 'h') return word + "es";
  return word + "s";
}

std::string default_type(const Layout& layout, const scene::Scene& scene, const std::string& source) {
  std::map<std::string, int> count;
  std::string best;
  for (const auto* o : candidates(layout, scene, source)) {
    if (++count[o->type] > count[best] || best.empty()) best = o->type;
  }
  return best;
}

Expected<std::vector<const scene::Object*>> take_supply(const Layout& layout,
                                                        const scene::Scene& scene,
                                                        const std::string& source,
                                                        const std::string& type, int count,
                                                        const std::string& what) {
  const std::string kind = type.empty() ? default_type(layout, scene, source) : type;
  std::vector<const scene::Object*> pool;
  for (const auto* o : candidates(layout, scene, source)) {
    if (same_type(o->type, kind)) pool.push_back(o);
  }
  if (static_cast<int>(pool.size()) < count) {
    const std::string k = kind.empty() ? "object" : kind;
    int in_plan = 0;
    for (const auto& p : layout.placements) {
      const scene::Object* o = scene.find(p.object);
      if (o && same_type(o->type, kind) && scene.rests_on(o->name, source)) ++in_plan;
    }
    std::string msg = pool.empty() && in_plan > 0
        ? "All " + std::to_string(in_plan) + " " + plural(k, in_plan) + " from " + source +
              " are already used by the plan"
        : pool.empty()
        ? "There are no " + plural(k, 2) + " left on " + source + " to take"
        : "There " + std::string(pool.size() == 1 ? "is" : "are") + " only " +
              std::to_string(pool.size()) + " " + plural(k, static_cast<int>(pool.size())) +
              " left on " + source;
    msg += ", and " + what + " needs " + std::to_string(count) + ". Ask for fewer, or name another source.";
    return Error(ErrorCode::kInfeasible, msg).about(source);
  }
  // Pick order: the highest top first, so nothing is pulled from under another object.
  std::stable_sort(pool.begin(), pool.end(), [](const scene::Object* a, const scene::Object* b) {
    return a->box().top_z() > b->box().top_z() + 1e-6;
  });
  pool.resize(static_cast<std::size_t>(count));
  return pool;
}

std::vector<const scene::Object*> supply_pool(const Layout& layout, const scene::Scene& scene,
                                             const primitives::Task& t, std::unordered_set<std::string> used) {
  used.insert(t.exclude.begin(), t.exclude.end());
  for (const auto& p : layout.placements) used.insert(p.object);
  // Movable objects (they stand on something) of the source, or of any supply but the target
  // when no source is named (what stands on the target is not a supply then).
  std::vector<const scene::Object*> pool;
  const auto planned = planned_boxes(layout, scene);
  for (const auto& o : scene.objects()) {
    if (used.count(o.name) || o.name == t.target || scene.support_of(o.name).empty()) continue;
    if (!t.source.empty() ? !scene.rests_on(o.name, t.source)
                          : (!t.target.empty() && scene.rests_on(o.name, t.target))) continue;
    if (!matches_filter(o, t.filter) || planned_on(planned, o)) continue;
    pool.push_back(&o);
  }
  return pool;
}

std::string supply_of_object(const scene::Scene& scene, const std::string& name) { return supply_of(scene, name); }

Expected<Chosen> choose_objects(const Layout& layout, const scene::Scene& scene,
                                const primitives::Task& t, int count, const std::string& what) {
  Chosen out;
  if (static_cast<int>(t.objects.size()) > count) {
    // Nothing said is dropped: more names than places is a contradiction to point out.
    return Error(ErrorCode::kInfeasible, std::to_string(t.objects.size()) + " objects are named, but " + what +
                                             " has room for " + std::to_string(count) + ". Name fewer, or ask for " +
                                             std::to_string(t.objects.size()) + ".");
  }
  std::unordered_set<std::string> used(t.exclude.begin(), t.exclude.end());
  for (const auto& n : t.objects) {
    const scene::Object* o = scene.find(n);
    if (!o) return Error(ErrorCode::kNotFound, "There is no object called " + n + " in the scene.");
    if (used.count(n)) {
      return Error(ErrorCode::kInfeasible, n + " is both named to use and to leave out. Say which.").about(n);
    }
    used.insert(n);
    out.objects.push_back(o);
  }
  if (static_cast<int>(out.objects.size()) >= count) {
    out.objects.resize(static_cast<std::size_t>(count));
    out.source = out.objects.empty() ? std::string() : supply_of(scene, out.objects.front()->name);
    for (const auto* o : out.objects) {
      if (supply_of(scene, o->name) != out.source) out.source.clear();
    }
    if (!t.source.empty()) out.source = t.source;
    return out;
  }
  std::vector<const scene::Object*> pool = supply_pool(layout, scene, t, used);
  std::string kind = t.object_type;
  if (kind.empty() && !out.objects.empty()) kind = out.objects.front()->type;
  if (kind.empty() && t.filter.empty()) {
    std::map<std::string, int> n;
    for (const auto* o : pool) {
      if (++n[o->type] > n[kind] || kind.empty()) kind = o->type;
    }
  }
  std::vector<const scene::Object*> kept;
  for (const auto* o : pool) {
    if (kind.empty() || same_type(o->type, kind)) kept.push_back(o);
  }
  pool = std::move(kept);
  const int need = count - static_cast<int>(out.objects.size());
  if (t.source.empty() && !pool.empty()) {
    // From one supply when one holds enough: the one with the most of them.
    std::map<std::string, int> per;
    for (const auto* o : pool) ++per[supply_of(scene, o->name)];
    std::string best;
    for (const auto& [name, n] : per) {
      if (n >= need && (best.empty() || n > per[best])) best = name;
    }
    if (!best.empty()) {
      std::erase_if(pool, [&](const scene::Object* o) { return supply_of(scene, o->name) != best; });
      out.source = best;
    }
  } else {
    out.source = t.source;
  }
  // Rearranging again on the same surface: objects the plan already lays there may be taken
  // again (the expander drops their earlier placements), the last laid first (a pile's top).
  // (Only when told to rearrange there: source and target the same surface.)
  const std::string here = t.source;
  std::vector<const scene::Object*> again;
  if (static_cast<int>(pool.size()) < need && !here.empty() && here == t.target) {
    std::unordered_set<std::string> named(t.objects.begin(), t.objects.end());
    named.insert(t.exclude.begin(), t.exclude.end());
    for (auto it = layout.placements.rbegin(); it != layout.placements.rend(); ++it) {
      const scene::Object* o = scene.find(it->object);
      if (!o || named.count(o->name) || layout.tasks[static_cast<std::size_t>(it->task)].target != here) continue;
      if (!matches_filter(*o, t.filter) || (!kind.empty() && !same_type(o->type, kind))) continue;
      if (std::find(again.begin(), again.end(), o) == again.end()) again.push_back(o);
    }
    if (out.source.empty() && !again.empty()) out.source = here;
  }
  if (static_cast<int>(pool.size() + again.size()) < need) {
    const int have = static_cast<int>(pool.size() + again.size() + out.objects.size());
    const std::string where = t.source.empty() ? std::string(" to take") : " left on " + t.source;
    std::string msg = have == 0 ? "There are no " + described(t.filter, kind, 2) + where
                                : "There " + std::string(have == 1 ? "is" : "are") + " only " +
                                      std::to_string(have) + " " + described(t.filter, kind, have) + where;
    msg += ", and " + what + " needs " + std::to_string(count) + ". Ask for at most " +
           std::to_string(have) + ", or name another source.";
    return Error(ErrorCode::kInfeasible, msg).about(t.source);
  }
  // Pick order: the highest top first, so nothing is pulled from under another object; of the
  // rest, those with nothing on them before those under something neither the task nor the
  // plan takes
  std::stable_sort(pool.begin(), pool.end(), [](const scene::Object* a, const scene::Object* b) {
    return a->box().top_z() > b->box().top_z() + 1e-6;
  });
  std::unordered_set<std::string> in_pool;  // taken before it: this task's pool, what the plan moved
  for (const auto* o : pool) in_pool.insert(o->name);
  for (const auto& p : layout.placements) in_pool.insert(p.object);
  std::stable_partition(pool.begin(), pool.end(), [&](const scene::Object* o) {
    const auto on = scene.supported_by(o->name);
    return std::all_of(on.begin(), on.end(), [&](const std::string& n) { return in_pool.count(n) > 0; });
  });
  if (t.source.empty()) {
    // with no source said, a wall or tower standing on another table is taken apart last
    std::stable_partition(pool.begin(), pool.end(),
                          [&](const scene::Object* o) { return !in_standing_structure(scene, *o); });
  }
  pool.insert(pool.end(), again.begin(), again.end());
  pool.resize(static_cast<std::size_t>(need));
  out.objects.insert(out.objects.end(), pool.begin(), pool.end());
  return out;
}

}  // namespace mortar::plan::internal
