#include <algorithm>
#include <cctype>
#include <cmath>

#include "mortar/plan/planner.hpp"
#include "selection_part.hpp"
#include "supply.hpp"
#include "mortar/core/words.hpp"

namespace mortar::plan {

namespace {

std::string task_word(const std::string& op) {
  if (op == "WALL") return "wall";
  if (op == "GRID") return "grid";
  if (op == "LINEAR") return "row";
  if (op == "STACK") return "stack";
  return "placement";
}

// "the wall" also names a wall laid by a pattern of its own: along an arc, stepped, or from the
// building model.
bool names_task(const std::string& asked, const std::string& op) {
  if (asked == op) return true;
  return asked == "WALL" && (op == "ARC" || op == "STEPPED" || op == "BUILD_MODEL");
}

// "stack the boxes in the middle, then shift the stack": a tower built by putting one object on
// another (PLACE tasks) is "the stack" too: the column of planned objects under and over the
// last one placed, when it holds two or more.
std::vector<std::string> last_column(const Layout& layout) {
  std::vector<std::string> out;
  if (layout.placements.empty()) return out;
  const Vec3 top = layout.placements.back().X_W_to.translation();
  for (const auto& p : layout.placements) {
    const Vec3 q = p.X_W_to.translation();
    if (std::hypot(q.x() - top.x(), q.y() - top.y()) < 0.01) out.push_back(p.object);
  }
  if (out.size() < 2) out.clear();
  return out;
}

bool type_matches(const std::string& type, const std::string& want) {
  const std::string a = lower_case(type), b = lower_case(want);
  return a == b || a + "s" == b || a == b + "s";
}

// The objects of the last task of kind `op` ("" = the last task that built courses), grouped
// into courses by height, bottom first.
std::vector<std::vector<std::string>> courses_of_last(const Layout& layout, const std::string& op) {
  int last = -1;
  for (std::size_t t = 0; t < layout.tasks.size(); ++t) {
    const std::string& o = layout.tasks[t].op;
    if (op.empty() ? (o == "WALL" || o == "CONTINUE" || o == "GRID" || o == "STACK") : names_task(op, o)) last = static_cast<int>(t);
  }
  std::vector<std::pair<double, std::string>> zs;
  for (const auto& p : layout.placements) {
    if (p.task == last) zs.emplace_back(p.X_W_to.translation().z(), p.object);
  }
  std::stable_sort(zs.begin(), zs.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::vector<std::string>> out;
  double z = -1e9;
  for (const auto& [h, name] : zs) {
    if (out.empty() || h > z + 0.01) {
      out.emplace_back();
      z = h;
    }
    out.back().push_back(name);
  }
  return out;
}

Expected<std::vector<std::string>> select_raw(const Layout& layout, const primitives::Selection& sel,
                                              const scene::Scene& scene);

}  // namespace

Expected<std::vector<std::string>> select_objects(const Layout& layout,
                                                  const primitives::Selection& sel,
                                                  const scene::Scene& scene) {
  auto raw = select_raw(layout, sel, scene);
  if (!raw || sel.colour.empty() || sel.by == primitives::Selection::By::kColour) return raw;
  std::vector<std::string> out;
  for (const auto& n : *raw) {
    const scene::Object* o = scene.find(n);
    if (o && lower_case(o->color) == lower_case(sel.colour)) out.push_back(n);
  }
  if (out.empty()) {
    return Error(ErrorCode::kNotFound, "None of those objects is " + sel.colour + ".");
  }
  return out;
}

namespace {

Expected<std::vector<std::string>> select_raw(const Layout& layout,
                                                  const primitives::Selection& sel,
                                                  const scene::Scene& scene) {
  using By = primitives::Selection::By;
  std::vector<std::string> out;
  switch (sel.by) {
    case By::kAll:
      for (const auto& p : layout.placements) out.push_back(p.object);
      if (out.empty()) {
        return Error(ErrorCode::kInfeasible,
                     "There is nothing in the plan yet to change. First say what to build, for "
                     "example \"stack the bricks as a wall on Table_2 with 3 layers\".");
      }
      return out;
    case By::kTask: {
      int last = -1;
      for (std::size_t t = 0; t < layout.tasks.size(); ++t) {
        if (names_task(sel.task, layout.tasks[t].op)) last = static_cast<int>(t);
      }
      for (const auto& p : layout.placements) {
        if (p.task == last) out.push_back(p.object);
      }
      if (out.empty() && sel.task == "STACK") out = last_column(layout);
      if (out.empty()) {
        return Error(ErrorCode::kInfeasible, "There is no " + task_word(sel.task) +
                                                 " in the plan yet. Say first how to build one.");
      }
      return out;
    }
    case By::kObjects:
      return sel.objects;
    case By::kExcept: {
      for (const auto& p : layout.placements) {
        if (std::find(sel.objects.begin(), sel.objects.end(), p.object) == sel.objects.end()) out.push_back(p.object);
      }
      if (out.empty()) {
        return Error(ErrorCode::kInfeasible, "Apart from those, there is nothing in the plan to change.");
      }
      return out;
    }
    case By::kLayer: {
      const auto courses = courses_of_last(layout, sel.task);
      const int n = static_cast<int>(courses.size());
      const int k = sel.layer > 0 ? sel.layer - 1 : n + sel.layer;
      if (k < 0 || k >= n) {
        return Error(ErrorCode::kInfeasible,
                     n == 0 ? std::string("There is no wall in the plan yet, so there is no course to choose.")
                            : "The wall has only " + std::to_string(n) + " course" + (n == 1 ? "" : "s") +
                                  ", so there is no course " + std::to_string(sel.layer) + ".");
      }
      return courses[static_cast<std::size_t>(k)];
    }
    case By::kPart:
      return internal::select_part(layout, sel, scene);
    case By::kColour: {
      for (const auto& p : layout.placements) {
        const scene::Object* o = scene.find(p.object);
        if (o && lower_case(o->color) == lower_case(sel.colour)) out.push_back(p.object);
      }
      if (!out.empty()) return out;
      for (const auto& o : scene.objects()) {
        if (lower_case(o.color) == lower_case(sel.colour) && !scene.support_of(o.name).empty()) out.push_back(o.name);
      }
      if (out.empty()) return Error(ErrorCode::kNotFound, "There is nothing " + sel.colour + " in the scene or the plan.");
      return out;
    }
    case By::kType: {
      for (const auto& p : layout.placements) {
        const scene::Object* o = scene.find(p.object);
        if (o && type_matches(o->type, sel.type)) out.push_back(p.object);
      }
      if (!out.empty()) return out;
      // Nothing of that kind is planned yet: the objects where they stand in the scene.
      for (const auto& o : scene.objects()) {
        if (type_matches(o.type, sel.type) && !scene.support_of(o.name).empty()) out.push_back(o.name);
      }
      if (out.empty()) {
        return Error(ErrorCode::kNotFound, "There are no " + internal::plural(sel.type, 2) +
                                               " in the scene or the plan.");
      }
      return out;
    }
  }
  return out;
}

}  // namespace

}  // namespace mortar::plan
