// The target structure as JSON, and its courses.
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "field_readers.hpp"
#include "mortar/scene/target.hpp"

namespace mortar::scene {

namespace {

using nlohmann::json;

// Model elements from 1 mm to 50 m, as scene objects.
constexpr internal::SizeRule kElementSize = {0.001, true, "a size must be at least 1 mm", 50.0,
                                             "more than 50 m: sizes are in metres, not millimetres"};

void read_element(const json& e, const std::string& path, Diagnostics& diag, TargetStructure& out) {
  if (!e.is_object()) {
    diag.add(path, "must be an object with id, ifc_type, size and pose");
    return;
  }
  const std::size_t before = diag.size();
  TargetElement el;
  internal::read_text(e, "id", path, diag, el.id, true);
  internal::read_text(e, "ifc_type", path, diag, el.ifc_type, true);
  internal::read_text(e, "name", path, diag, el.name, false);
  internal::read_text(e, "part_of", path, diag, el.part_of, false);
  internal::read_size(e, path, kElementSize, diag, el.size);
  internal::read_centre_pose(e, path, "the element's", diag, el.X_MO);
  for (const auto& [key, value] : e.items()) {
    if (key != "id" && key != "ifc_type" && key != "name" && key != "part_of" && key != "size" && key != "pose") {
      diag.add(path + "." + key, "is not an element field (id, ifc_type, name, part_of, size, pose)");
    }
  }
  if (diag.size() == before && std::abs(el.X_MO.linear()(2, 2) - 1.0) > 1e-6) {
    diag.add(path + ".pose", "must be turned about the vertical only (roll and pitch 0)");
  }
  if (diag.size() == before) out.elements.push_back(std::move(el));
}

void read_unmapped(const json& e, const std::string& path, Diagnostics& diag, TargetStructure& out) {
  if (!e.is_object()) {
    diag.add(path, "must be an object with id, ifc_type and reason");
    return;
  }
  UnmappedElement u;
  internal::read_text(e, "id", path, diag, u.id, true);
  internal::read_text(e, "ifc_type", path, diag, u.ifc_type, true);
  internal::read_text(e, "reason", path, diag, u.reason, false);
  out.unmapped.push_back(std::move(u));
}

}  // namespace

std::vector<std::vector<std::size_t>> courses_of(const TargetStructure& t, double tolerance) {
  std::vector<std::pair<double, std::size_t>> bottoms;
  for (std::size_t i = 0; i < t.elements.size(); ++i) {
    const auto& e = t.elements[i];
    bottoms.emplace_back(e.X_MO.translation().z() - e.size.z() / 2, i);
  }
  std::stable_sort(bottoms.begin(), bottoms.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::vector<std::size_t>> courses;
  double level = 0.0;
  for (const auto& [z, i] : bottoms) {
    if (courses.empty() || z > level + tolerance) {
      courses.emplace_back();
      level = z;
    }
    courses.back().push_back(i);
  }
  for (auto& c : courses) std::sort(c.begin(), c.end());
  return courses;
}

json target_structure_to_json(const TargetStructure& t) {
  json elements = json::array();
  for (const auto& e : t.elements) {
    json je = {{"id", e.id}, {"ifc_type", e.ifc_type}, {"size", {e.size.x(), e.size.y(), e.size.z()}},
               {"pose", pose_to_json(e.X_MO)}};
    if (!e.name.empty()) je["name"] = e.name;
    if (!e.part_of.empty()) je["part_of"] = e.part_of;
    elements.push_back(std::move(je));
  }
  json unmapped = json::array();
  for (const auto& u : t.unmapped) unmapped.push_back({{"id", u.id}, {"ifc_type", u.ifc_type}, {"reason", u.reason}});
  return {{"source", t.source},
          {"length_unit", t.length_unit},
          {"metres_per_unit", t.metres_per_unit},
          {"elements", std::move(elements)},
          {"unmapped", std::move(unmapped)}};
}

std::optional<TargetStructure> parse_target_structure(const json& j, const std::string& path, Diagnostics& diag) {
  if (!j.is_object()) {
    diag.add(path, "must be an object with elements (what `mortar scene from-ifc` writes)");
    return std::nullopt;
  }
  const std::size_t before = diag.size();
  TargetStructure t;
  internal::read_text(j, "source", path, diag, t.source, false);
  internal::read_text(j, "length_unit", path, diag, t.length_unit, false);
  if (j.contains("metres_per_unit")) {
    const json& m = j["metres_per_unit"];
    if (!m.is_number() || !(m.get<double>() > 0.0) || !std::isfinite(m.get<double>())) {
      diag.add(path + ".metres_per_unit", "must be a positive number");
    } else {
      t.metres_per_unit = m.get<double>();
    }
  }
  if (!j.contains("elements") || !j["elements"].is_array()) {
    diag.add(path + ".elements", "must be a list of elements (each with id, ifc_type, size and pose)");
  } else {
    for (std::size_t i = 0; i < j["elements"].size(); ++i) {
      read_element(j["elements"][i], path + ".elements[" + std::to_string(i) + "]", diag, t);
    }
  }
  if (j.contains("unmapped")) {
    if (!j["unmapped"].is_array()) {
      diag.add(path + ".unmapped", "must be a list");
    } else {
      for (std::size_t i = 0; i < j["unmapped"].size(); ++i) {
        read_unmapped(j["unmapped"][i], path + ".unmapped[" + std::to_string(i) + "]", diag, t);
      }
    }
  }
  for (const auto& [key, value] : j.items()) {
    if (key != "source" && key != "length_unit" && key != "metres_per_unit" && key != "elements" && key != "unmapped") {
      diag.add(path + "." + key, "is not a target structure field (source, length_unit, metres_per_unit, elements, unmapped)");
    }
  }
  if (diag.size() != before) return std::nullopt;
  return t;
}

}  // namespace mortar::scene
