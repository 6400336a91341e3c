#include "field_readers.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

namespace mortar::scene::internal {

using nlohmann::json;

std::string quote(const std::string& s) { return "\"" + s + "\""; }

std::string shown(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

bool read_text(const json& o, const char* key, const std::string& path, Diagnostics& diag, std::string& out,
               bool required) {
  if (!o.contains(key)) {
    if (required) diag.add(path + "." + key, "is missing");
    return false;
  }
  if (!o[key].is_string()) {
    diag.add(path + "." + key, "must be a text string");
    return false;
  }
  out = o[key].get<std::string>();
  return true;
}

void read_size(const json& o, const std::string& path, const SizeRule& rule, Diagnostics& diag, Vec3& out) {
  if (!o.contains("size")) {
    diag.add(path + ".size", "is missing (full extents [x, y, z] in metres)");
    return;
  }
  if (!o["size"].is_array() || o["size"].size() != 3) {
    diag.add(path + ".size", "must be a list of 3 numbers [x, y, z] in metres");
    return;
  }
  for (int k = 0; k < 3; ++k) {
    const json& v = o["size"][static_cast<std::size_t>(k)];
    const std::string p = path + ".size[" + std::to_string(k) + "]";
    if (!v.is_number()) {
      diag.add(p, "must be a number of metres");
      continue;
    }
    const double x = v.get<double>();
    const bool big_enough = rule.min_allowed ? x >= rule.min : x > rule.min;
    if (!std::isfinite(x) || !big_enough) {
      diag.add(p, "is " + shown(x) + " m; " + rule.too_small);
    } else if (x > rule.max) {
      diag.add(p, "is " + shown(x) + " m, " + rule.too_large);
    } else {
      out[k] = x;
    }
  }
}

void read_centre_pose(const json& o, const std::string& path, const char* what, Diagnostics& diag, Pose& out) {
  if (!o.contains("pose")) {
    diag.add(path + ".pose", std::string("is missing (the pose of ") + what + " centre)");
    return;
  }
  if (!pose_from_json(o["pose"], path + ".pose", diag, out)) return;
  const Vec3 t = out.translation();
  if (!t.allFinite() || t.cwiseAbs().maxCoeff() > kMaxCoordinate) {
    diag.add(path + ".pose.xyz", "is more than 1 km from the origin: positions are in metres");
  }
  if (!out.linear().allFinite()) diag.add(path + ".pose", "is not a finite rotation");
}

}  // namespace mortar::scene::internal
