#include "fill_model.hpp"

#include <cmath>

#include "task_frame.hpp"

namespace mortar::interpret::internal {

namespace {

using nlohmann::json;

// The words that name the building model: "the model", "the building model", "the IFC", "the
// BIM". ("The drawing shows a grid" describes a task, not the model.)
bool names_model(const Analysis& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& r = a.raw(i);
    if (r == "ifc" || r == "bim") return true;
    if (r == "model" && i > 0 &&
        (a.raw(i - 1) == "the" || a.raw(i - 1) == "building" || a.raw(i - 1) == "this" || a.raw(i - 1) == "our"))
      return true;
  }
  return false;
}

// "only the first two courses", "just the bottom course", "the first 2 layers": how many of the
// lowest courses; 0 when not said.
int courses_said(const Analysis& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.at(i) != "layer") continue;
    std::size_t k = i;
    if (k > 0 && a.w()[k - 1].is_num) {
      const Word& n = a.w()[k - 1];
      if (n.num >= 1 && std::floor(n.num) == n.num) return static_cast<int>(n.num);
    }
    if (k > 0 && (a.raw(k - 1) == "bottom" || a.raw(k - 1) == "first" || a.raw(k - 1) == "lowest")) return 1;
  }
  return 0;
}

// A direction word near a length: "10 cm further back", "5 cm to the left", "2 inches forward".
std::string shift_direction(const Analysis& a, const Length& l) {
  for (std::size_t k = l.end; k < a.size() && k < l.end + 4; ++k) {
    const std::string& w = a.at(k);
    if (w == "left" || w == "right" || w == "forward" || w == "backward" || w == "up" || w == "down") return w;
    // As the refinements read them: "10 cm back" toward the viewer, "toward the back" away.
    if (w == "back") return a.at(k - 1) == "the" ? "forward" : "backward";
    if (w == "front" && a.at(k - 1) == "the") return "backward";
    if (w == "north" || w == "south" || w == "east" || w == "west") return w;
  }
  return "";
}

json shifts_said(const Analysis& a) {
  json shifts = json::array();
  for (const auto& l : find_lengths(a.w())) {
    const std::string d = shift_direction(a, l);
    if (d.empty() || !(l.metres > 0)) continue;
    shifts.push_back({{"direction", d}, {"magnitude_m", l.metres}});
    if (shifts.size() == 3) break;
  }
  return shifts;
}

// The BUILD_MODEL of the last turn that planned, and that turn, if that is the last thing done.
const json* last_model(const Analysis& a) {
  const PastTurn* t = last_program_turn(*a.ctx);
  if (!t || !t->primitives.is_array()) return nullptr;
  for (auto p = t->primitives.rbegin(); p != t->primitives.rend(); ++p) {
    if (p->is_object() && p->value("op", "") == "BUILD_MODEL") return &*p;
  }
  return nullptr;
}

// A compass word moves in the world; the others in the target's frame, which is the default.
json with_overrides(json p, int courses, const json& shifts) {
  if (courses > 0) p["courses"] = courses;
  if (!shifts.empty()) {
    json all = p.contains("shifts") ? p["shifts"] : json::array();
    for (const auto& s : shifts) {
      if (all.size() < 3) all.push_back(s);
    }
    p["shifts"] = all;
  }
  return p;
}

}  // namespace

std::optional<Interpretation> build_from_model(const Analysis& a) {
  const scene::Scene* scene = a.ctx ? a.ctx->scene : nullptr;
  if (!scene) return std::nullopt;
  const bool asked = names_model(a);
  if (!scene->target_structure()) {
    if (!asked) return std::nullopt;
    return refuse("This scene has no building model to build from. Name its IFC file in the scene's "
                  "\"building_model\" field (or read it with 'mortar scene from-ifc').");
  }
  const int courses = courses_said(a);
  const json shifts = shifts_said(a);
  if (!asked) {
    // "only the first two courses", "but 10 cm further back": the model just planned, changed
    const json* prev = last_model(a);
    const bool only = a.has_raw("only") || a.has_raw("just") || a.has_raw("but");
    if (!prev || !only || (courses == 0 && shifts.empty())) return std::nullopt;
    return program(json::array({{{"op", "UNDO"}}, with_overrides(*prev, courses, shifts)}), 0.85);
  }
  json p = {{"op", "BUILD_MODEL"}};
  std::vector<std::string> places;
  for (const auto& m : a.mentions) {
    if (m.kind != Mention::Kind::kObject || m.names.size() != 1 || is_movable(a, m)) continue;
    if (prep_before(a, m) == "from") p["source"] = m.names[0];
    else places.push_back(m.names[0]);
  }
  if (places.size() > 1) {
    return clarify("Which of " + or_list(places) + " should I build the model on?", places);
  }
  if (places.empty()) {
    std::vector<std::string> tables;
    for (const auto& o : scene->objects()) {
      if (!a.index->is_movable_type(o.type) && scene->support_of(o.name).empty() && o.name != p.value("source", ""))
        tables.push_back(o.name);
    }
    if (tables.size() != 1) return clarify("Which table should I build the model on?", tables);
    places = tables;
  }
  p["target"] = places[0];
  return program(json::array({with_overrides(p, courses, shifts)}), 0.9);
}

}  // namespace mortar::interpret::internal
