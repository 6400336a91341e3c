#include "query_scene.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "mortar/core/words.hpp"
#include "mortar/plan/planner.hpp"
#include "supply.hpp"

namespace mortar::plan::internal {

namespace {

using primitives::Selection;

// A length as people write it: "0.90 m", "0.215 m", "0.045 m" (three decimals at most).
std::string length_text(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", m);
  std::string s = buf;
  while (s.back() == '0' && s.size() - s.find('.') > 3) s.pop_back();  // keep two decimals
  return s + " m";
}

bool movable(const scene::Scene& scene, const scene::Object& o) { return !scene.support_of(o.name).empty(); }

// The kind the objects share, for the words of an answer ("cube"), or "object".
std::string common_type(const std::vector<std::string>& names, const scene::Scene& scene) {
  std::string t;
  for (const auto& n : names) {
    const scene::Object* o = scene.find(n);
    if (!o) continue;
    if (t.empty()) t = o->type;
    else if (!same_type(t, o->type)) return "object";
  }
  return t.empty() ? std::string("object") : t;
}

// "the cubes on Bench", "blue_cube", "the blocks".
std::string they(const std::vector<std::string>& names, const primitives::Query& q, const scene::Scene& scene) {
  if (names.size() == 1) return names.front();
  std::string s = "The " + plural(common_type(names, scene), 2);
  if (!q.on.empty()) s += " on " + q.on;
  return s;
}

}  // namespace

std::string names_text(const std::vector<std::string>& names) {
  constexpr std::size_t kMax = 12;
  return and_list(names, kMax);
}

std::string where_now(const Layout& layout, const scene::Scene& scene, const std::string& name) {
  const int i = layout.index_of(name);
  if (i >= 0) return layout.tasks[static_cast<std::size_t>(layout.placements[static_cast<std::size_t>(i)].task)].target;
  const auto chain = scene.support_chain(name);
  return chain.empty() ? std::string() : chain.back();
}

std::vector<std::string> scene_subject(const Layout& layout, const primitives::Query& q, const scene::Scene& scene) {
  std::vector<std::string> names;
  if (q.about) {
    auto sel = select_objects(layout, *q.about, scene);
    if (sel) names = *sel;
  } else {
    for (const auto& o : scene.objects()) {
      if (movable(scene, o)) names.push_back(o.name);
    }
  }
  if (q.on.empty()) return names;
  std::vector<std::string> out;
  for (const auto& n : names) {
    const std::string base = where_now(layout, scene, n);
    const int i = layout.index_of(n);
    // Standing on it directly, on a pile on it, or planned to go there.
    if (base == q.on || (i < 0 && scene.rests_on(n, q.on))) out.push_back(n);
  }
  return out;
}

std::string structure_seed(const Layout& layout, const primitives::Query& q, const scene::Scene& scene) {
  if (q.about && !q.about->objects.empty() && q.about->by == Selection::By::kObjects) return q.about->objects.front();
  std::string task = q.about && q.about->by == Selection::By::kTask ? q.about->task : "";
  for (auto it = layout.placements.rbegin(); it != layout.placements.rend(); ++it) {
    const auto& t = layout.tasks[static_cast<std::size_t>(it->task)];
    if ((task.empty() || t.op == task || (task == "WALL" && t.op == "CONTINUE")) && (q.on.empty() || t.target == q.on)) {
      return it->object;
    }
  }
  // Nothing planned of that kind: what stands in the scene.
  using Kind = Structure::Kind;
  std::string best;
  int best_count = 1;
  for (const auto& o : scene.objects()) {
    if (!movable(scene, o) || layout.index_of(o.name) >= 0) continue;
    if (!q.on.empty() && !scene.rests_on(o.name, q.on)) continue;
    auto st = recognise(layout, scene, o.name);
    if (!st || st->count() <= best_count) continue;
    const bool fits = task.empty() || (task == "WALL" && st->kind == Kind::kWall) ||
                      (task == "STACK" && st->kind == Kind::kTower) || (task == "LINEAR" && st->kind == Kind::kRow);
    if (!fits) continue;
    best = o.name;
    best_count = st->count();
  }
  return best;
}

std::string colour_answer(const Layout& layout, const primitives::Query& q, const scene::Scene& scene) {
  const auto names = scene_subject(layout, q, scene);
  if (names.empty()) return "There is nothing like that" + (q.on.empty() ? std::string() : " on " + q.on) + ".";
  std::map<std::string, std::vector<std::string>> by;
  std::vector<std::string> order;
  for (const auto& n : names) {
    const scene::Object* o = scene.find(n);
    const std::string c = o && !o->color.empty() ? lower_case(o->color) : "of no recorded colour";
    if (!by.count(c)) order.push_back(c);
    by[c].push_back(n);
  }
  if (names.size() == 1) return names.front() + " is " + order.front() + ".";
  if (order.size() == 1) {
    return they(names, q, scene) + " are all " + order.front() + " (" + names_text(names) + ").";
  }
  std::vector<std::string> parts;
  for (const auto& c : order) parts.push_back(c + " (" + names_text(by[c]) + ")");
  return they(names, q, scene) + " are " + and_list(parts) + ".";
}

std::string size_answer(const Layout& layout, const primitives::Query& q, const scene::Scene& scene) {
  const auto names = scene_subject(layout, q, scene);
  if (names.empty()) return "There is nothing like that" + (q.on.empty() ? std::string() : " on " + q.on) + ".";
  // Grouped by kind and size: long side, short side, height.
  std::map<std::string, std::vector<std::string>> by;
  std::vector<std::string> order;
  std::map<std::string, std::string> words;
  for (const auto& n : names) {
    const scene::Object* o = scene.find(n);
    if (!o) continue;
    const double l = std::max(o->size.x(), o->size.y()), w = std::min(o->size.x(), o->size.y());
    const std::string key = o->type + "|" + length_text(l) + length_text(w) + length_text(o->size.z());
    if (!by.count(key)) {
      order.push_back(key);
      words[key] = length_text(l) + " long, " + length_text(w) + " wide and " + length_text(o->size.z()) + " high";
    }
    by[key].push_back(n);
  }
  std::string s;
  for (const auto& k : order) {
    const auto& group = by[k];
    const std::string type = k.substr(0, k.find('|'));
    s += (s.empty() ? "" : " ") + (group.size() == 1 ? group.front() + " is " : "The " + plural(type, 2) + " are ") +
         words[k] + (group.size() == 1 ? "." : " (" + std::to_string(group.size()) + ": " + names_text(group) + ").");
  }
  return s;
}

namespace {

// Where an object ends as the plan leaves it: its placement, or where it stands.
Pose final_pose(const Layout& layout, const scene::Scene& scene, const std::string& name) {
  const int i = layout.index_of(name);
  if (i >= 0) return layout.placements[static_cast<std::size_t>(i)].X_W_to;
  const scene::Object* o = scene.find(name);
  return o ? o->X_WO : Pose::Identity();
}

// True when `name` ends resting right on `base` (directly), as the plan leaves them.
bool ends_on(const Layout& layout, const scene::Scene& scene, const std::string& name, const std::string& base) {
  const scene::Object* o = scene.find(name);
  const scene::Object* b = scene.find(base);
  if (!o || !b) return false;
  if (layout.index_of(name) < 0 && layout.index_of(base) < 0) return scene.support_of(name) == base;
  const Pose po = final_pose(layout, scene, name), pb = final_pose(layout, scene, base);
  const double bottom = po.translation().z() - o->size.z() / 2, top = pb.translation().z() + b->size.z() / 2;
  const Vec3 d = pb.inverse() * po.translation();  // the object's centre in the base's frame
  return std::abs(bottom - top) < 0.005 && std::abs(d.x()) <= b->size.x() / 2 && std::abs(d.y()) <= b->size.y() / 2;
}

// "Is A on B?": yes or no for each object asked about, and where it stands when not.
std::string on_answer(const Layout& layout, const primitives::Query& q, const scene::Scene& scene) {
  primitives::Query any = q;
  any.on.clear();
  const auto names = scene_subject(layout, any, scene);
  if (names.empty()) return "I cannot tell which object you mean.";
  std::string s;
  for (const auto& n : names) {
    if (ends_on(layout, scene, n, q.on)) {
      s += (s.empty() ? "" : " ") + std::string("Yes, ") + n + " is on " + q.on + ".";
      continue;
    }
    const std::string under = layout.index_of(n) >= 0 ? where_now(layout, scene, n) : scene.support_of(n);
    s += (s.empty() ? "" : " ") + std::string("No, ") + n + " is not on " + q.on + "; it " +
         (layout.index_of(n) >= 0 ? "goes on " : "stands on ") + (under.empty() ? std::string("nothing") : under) + ".";
  }
  return s;
}

}  // namespace

std::string where_answer(const Layout& layout, const primitives::Query& q, const scene::Scene& scene) {
  if (!q.on.empty() && q.about) return on_answer(layout, q, scene);
  std::vector<std::string> names;
  if (q.about) {
    names = scene_subject(layout, q, scene);
  } else if (!layout.tasks.empty()) {
    // "which table did you put them on?": the last task's objects.
    const int last = static_cast<int>(layout.tasks.size()) - 1;
    for (const auto& p : layout.placements) {
      if (p.task == last) names.push_back(p.object);
    }
  }
  if (names.empty()) return "There is nothing planned yet, so nothing has been put anywhere.";
  std::map<std::string, std::vector<std::string>> by;
  std::vector<std::string> order;
  bool planned = true;
  for (const auto& n : names) {
    const std::string w = where_now(layout, scene, n);
    planned = planned && layout.index_of(n) >= 0;
    if (!by.count(w)) order.push_back(w);
    by[w].push_back(n);
  }
  std::string s;
  for (const auto& w : order) {
    const auto& g = by[w];
    const bool one = g.size() == 1;
    const bool goes = layout.index_of(g.front()) >= 0;
    s += (s.empty() ? "" : " ") + names_text(g) + (goes ? (one ? " goes on " : " go on ") : (one ? " stands on " : " stand on ")) +
         (w.empty() ? std::string("nothing") : w) + ".";
  }
  if (planned && order.size() == 1) {
    const int i = layout.index_of(names.front());
    s.pop_back();  // the summary goes before the full stop
    s += " (" + layout.tasks[static_cast<std::size_t>(layout.placements[static_cast<std::size_t>(i)].task)].summary + ").";
  }
  return s;
}

std::string exists_answer(const Layout& layout, const primitives::Query& q, const scene::Scene& scene) {
  const auto names = scene_subject(layout, q, scene);
  std::string what = q.about && !q.about->colour.empty() ? q.about->colour + " " : "";
  what += q.about && q.about->by == Selection::By::kType ? q.about->type : names.empty() ? "object" : common_type(names, scene);
  const std::string where = q.on.empty() ? std::string(" here") : " on " + q.on;
  if (names.empty()) return "No, there is no " + what + where + ".";
  std::string s = "Yes: " + names_text(names);
  if (names.size() == 1) {
    const scene::Object* o = scene.find(names.front());
    if (o && !o->color.empty()) s += " (" + lower_case(o->color) + ")";
  }
  const std::string w = where_now(layout, scene, names.front());
  return s + (names.size() == 1 ? " is" : " are") + (layout.index_of(names.front()) >= 0 ? " planned on " : " on ") + w + ".";
}

std::string contents_answer(const Layout& layout, const primitives::Query& q, const scene::Scene& scene) {
  if (q.on.empty()) return "Which surface do you mean?";
  primitives::Query all = q;
  all.about.reset();
  const auto names = scene_subject(layout, all, scene);
  if (names.empty()) return "Nothing stands on " + q.on + (layout.placements.empty() ? "." : " as planned.");
  std::map<std::string, int> kinds;
  for (const auto& n : names) {
    if (const scene::Object* o = scene.find(n)) ++kinds[o->type];
  }
  std::vector<std::string> counts;
  for (const auto& [t, n] : kinds) counts.push_back(std::to_string(n) + " " + plural(t, n));
  return "On " + q.on + (layout.placements.empty() ? "" : " as planned") + ": " + and_list(counts) + " (" +
         names_text(names) + ").";
}

}  // namespace mortar::plan::internal
