#include "zone_io.hpp"

#include "field_readers.hpp"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

namespace mortar::scene::internal {

namespace {

using nlohmann::json;

constexpr double kMaxTcpSpeed = 10.0;      // [m/s] faster than any arm: a unit mistake (mm/s?)

// Zones up to 200 m: a larger one is surely a unit mistake.
constexpr SizeRule kZoneSize = {0.0, false, "a zone's size must be more than 0", 200.0,
                                "more than 200 m: sizes are in metres, not millimetres"};

const std::set<std::string> kZoneKeys = {"name", "kind", "size", "pose", "max_tcp_speed", "description"};

void read_name(const json& z, const std::string& path, Diagnostics& diag, Zone& out) {
  if (!z.contains("name")) {
    diag.add(path + ".name", "is missing (a zone needs a name, e.g. \"walkway\")");
  } else if (!z["name"].is_string()) {
    diag.add(path + ".name", "must be a text string");
  } else if (z["name"].get<std::string>().empty()) {
    diag.add(path + ".name", "is empty");
  } else {
    out.name = z["name"].get<std::string>();
  }
}

// True when the kind was read.
bool read_kind(const json& z, const std::string& path, Diagnostics& diag, Zone& out) {
  if (!z.contains("kind")) {
    diag.add(path + ".kind", "is missing (\"keep_out\" or \"reduced_speed\")");
    return false;
  }
  if (!z["kind"].is_string()) {
    diag.add(path + ".kind", "must be \"keep_out\" or \"reduced_speed\"");
    return false;
  }
  const std::string kind = z["kind"].get<std::string>();
  if (kind == "keep_out") {
    out.kind = ZoneKind::kKeepOut;
  } else if (kind == "reduced_speed") {
    out.kind = ZoneKind::kReducedSpeed;
  } else {
    diag.add(path + ".kind", quote(kind) + " is not a kind of zone; use \"keep_out\" or \"reduced_speed\"");
    return false;
  }
  return true;
}

void read_speed(const json& z, const std::string& path, Diagnostics& diag, Zone& out, bool kind_known) {
  const std::string p = path + ".max_tcp_speed";
  if (!z.contains("max_tcp_speed")) {
    if (kind_known && out.kind == ZoneKind::kReducedSpeed) {
      diag.add(p, "is missing (the highest speed of the tool centre point inside, in m/s, e.g. 0.25)");
    }
    return;
  }
  if (kind_known && out.kind == ZoneKind::kKeepOut) {
    diag.add(p, "is only for a reduced_speed zone; the robot never enters a keep_out zone");
    return;
  }
  const json& v = z["max_tcp_speed"];
  if (!v.is_number()) {
    diag.add(p, "must be a number of metres per second");
    return;
  }
  const double s = v.get<double>();
  if (!std::isfinite(s) || s <= 0.0) {
    diag.add(p, "is " + shown(s) + " m/s; the speed must be more than 0 (a zone the robot must not enter is keep_out)");
  } else if (s > kMaxTcpSpeed) {
    diag.add(p, "is " + shown(s) + " m/s, more than 10 m/s: speeds are in metres per second, not mm/s");
  } else {
    out.max_tcp_speed = s;
  }
}

}  // namespace

std::vector<Zone> read_zones(const json& scene, Diagnostics& diag) {
  std::vector<Zone> zones;
  if (!scene.is_object() || !scene.contains("zones")) return zones;
  const json& list = scene["zones"];
  if (!list.is_array()) {
    diag.add("zones", "must be a list of zones (each with name, kind, size and pose)");
    return zones;
  }
  std::map<std::string, std::size_t> seen;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json& z = list[i];
    const std::string path = "zones[" + std::to_string(i) + "]";
    if (!z.is_object()) {
      diag.add(path, "must be an object with name, kind, size and pose");
      continue;
    }
    const std::size_t before = diag.size();
    Zone zone;
    read_name(z, path, diag, zone);
    const bool kind_known = read_kind(z, path, diag, zone);
    read_size(z, path, kZoneSize, diag, zone.size);
    read_centre_pose(z, path, "the zone's", diag, zone.X_WZ);
    read_speed(z, path, diag, zone, kind_known);
    for (const auto& [key, value] : z.items()) {
      if (!kZoneKeys.count(key)) diag.add(path + "." + key, "is not a zone field (name, kind, size, pose, max_tcp_speed)");
    }
    if (!zone.name.empty()) {
      const auto [it, fresh] = seen.emplace(zone.name, i);
      if (!fresh) {
        diag.add(path + ".name", quote(zone.name) + " is already the name of zones[" + std::to_string(it->second) +
                                     "]; zone names must be unique");
      }
    }
    if (diag.size() == before) zones.push_back(std::move(zone));
  }
  return zones;
}

json zones_to_json(const std::vector<Zone>& zones) {
  json out = json::array();
  for (const Zone& z : zones) {
    json jz = {{"name", z.name},
               {"kind", std::string(zone_kind_word(z.kind))},
               {"size", {z.size.x(), z.size.y(), z.size.z()}},
               {"pose", pose_to_json(z.X_WZ)}};
    if (z.kind == ZoneKind::kReducedSpeed) jz["max_tcp_speed"] = z.max_tcp_speed;
    out.push_back(std::move(jz));
  }
  return out;
}

}  // namespace mortar::scene::internal
