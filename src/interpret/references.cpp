#include "references.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

#include "numbers.hpp"
#include "mortar/core/words.hpp"

namespace mortar::interpret::internal {

namespace {

bool contains(const std::vector<std::string>& v, std::string_view s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// Type synonyms, used when the surface word is not itself a scene type.
constexpr std::pair<const char*, const char*> kTypeSynonyms[] = {
    {"beam", "beam timber lumber stud stick plank board joist rafter batten lath wood log post "
             "piece 2x4"},
    {"stud", "stud timber lumber plank board joist batten stick 2x4 2x6 4x4 two-by-four"},
    {"brick", "brick block paver"},
    {"block", "block brick cinderblock cube"},
    {"cube", "cube block box dice"},
    {"paver", "paver slab flag flagstone paving tile sett"},
    {"table", "table bench workbench desk worktable workstation surface"},
    {"pallet", "pallet skid"},
    {"stack", "stack rack"},
};

}  // namespace

SceneIndex::SceneIndex(const scene::Scene& scene) : scene_(&scene) {
  std::set<std::string> movable;
  for (const auto& o : scene.objects()) {
    if (!scene.support_of(o.name).empty()) movable.insert(lower_case(o.type));
  }
  for (const auto& o : scene.objects()) {
    const std::string t = lower_case(o.type);
    if (movable.count(t) && !contains(movable_, t)) movable_.push_back(t);
  }
  for (const auto& o : scene.objects()) {
    if (!movable.count(lower_case(o.type))) supports_.push_back(o.name);
  }
}

bool SceneIndex::is_type(std::string_view t) const {
  for (const auto& o : scene_->objects()) {
    if (lower_case(o.type) == t) return true;
  }
  return false;
}

bool SceneIndex::is_movable_type(std::string_view t) const { return contains(movable_, t); }

std::string SceneIndex::type_of(std::string_view name) const {
  if (const auto* o = scene_->find(name)) return lower_case(o->type);
  return "";
}

std::string SceneIndex::type_of_word(std::string_view w) const {
  if (w.empty()) return "";
  if (is_type(w)) return std::string(w);
  for (const auto& [type, syns] : kTypeSynonyms) {
    if (!is_type(type)) continue;
    std::string list = std::string(" ") + syns + " ";
    if (list.find(" " + std::string(w) + " ") != std::string::npos) return type;
  }
  // Plurals of the synonyms: "studs", "planks", "boards".
  if (w.size() > 3 && w.back() == 's') {
    const std::string sing(w.substr(0, w.size() - 1));
    if (is_type(sing)) return sing;
    for (const auto& [type, syns] : kTypeSynonyms) {
      if (!is_type(type)) continue;
      std::string list = std::string(" ") + syns + " ";
      if (list.find(" " + sing + " ") != std::string::npos) return type;
    }
  }
  // A material word names the type of the objects made of it ("the timber").
  for (const auto& o : scene_->objects()) {
    if (!o.material.empty() && lower_case(o.material) == w) return lower_case(o.type);
  }
  return "";
}

std::vector<std::string> SceneIndex::of_type(std::string_view t) const {
  std::vector<std::string> out;
  for (const auto& o : scene_->objects()) {
    if (lower_case(o.type) == t) out.push_back(o.name);
  }
  return out;
}

std::vector<std::string> SceneIndex::sources_of(std::string_view t) const {
  std::vector<std::string> out;
  for (const auto& name : of_type(t)) {
    for (const auto& s : scene_->support_chain(name)) {
      if (type_of(s) != t) {
        if (!contains(out, s)) out.push_back(s);
        break;
      }
    }
  }
  return out;
}

std::vector<std::string> SceneIndex::on_support(std::string_view type, std::string_view support) const {
  std::vector<std::string> out;
  for (const auto& name : of_type(type)) {
    if (scene_->rests_on(name, support)) out.push_back(name);
  }
  return out;
}

std::string SceneIndex::display(std::string_view type, long n) {
  std::string t(type);
  if (!t.empty()) t[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(t[0])));
  return t + " " + std::to_string(n);
}

bool covered_by_mention(const std::vector<Mention>& ms, std::size_t i) {
  for (const auto& m : ms) {
    if (i >= m.begin && i < m.end) return true;
  }
  return false;
}

}  // namespace mortar::interpret::internal
