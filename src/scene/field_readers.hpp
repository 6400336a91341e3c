#pragma once
// Readers of the fields that objects and zones share (a name, a size, a centre pose), so both
// report a bad value in the same words. A private part of the scene module.
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "mortar/core/diagnostics.hpp"
#include "mortar/core/pose.hpp"

namespace mortar::scene::internal {

inline constexpr double kMaxCoordinate = 1000.0;  // [m] a position farther out is a unit mistake

std::string quote(const std::string& s);
std::string shown(double v);  // a number as a person would write it (6 significant digits)

// What a size must be: each extent above `min` (or at least `min` when `min_allowed`) and at
// most `max`; the words finish "is -2 m; …" and "is 5000 m, …".
struct SizeRule {
  double min;
  bool min_allowed;
  const char* too_small;  // "a size must be at least 1 mm"
  double max;
  const char* too_large;  // "more than 50 m: sizes are in metres, not millimetres"
};

// Reads `o.key` as a text string into `out`; a missing field is a problem only when `required`.
bool read_text(const nlohmann::json& o, const char* key, const std::string& path, Diagnostics& diag,
               std::string& out, bool required);

// Reads `o.size` ([x, y, z] in metres) into `out`, one problem per bad extent.
void read_size(const nlohmann::json& o, const std::string& path, const SizeRule& rule, Diagnostics& diag,
               Vec3& out);

// Reads `o.pose` (the centre) into `out`: a finite pose within 1 km of the origin. `what` names
// whose centre it is in the message for a missing pose ("the object's").
void read_centre_pose(const nlohmann::json& o, const std::string& path, const char* what, Diagnostics& diag,
                      Pose& out);

}  // namespace mortar::scene::internal
