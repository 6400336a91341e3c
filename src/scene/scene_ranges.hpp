#pragma once
// The sane range of every number in a scene file, checked before anything is built from it: a
// robot base within 1 km of the origin, a tool within 2 m of the flange, angles within ±360°,
// quaternions of length 1, masses up to 10 t. Sizes and object positions are checked where they
// are read (scene_io.cpp). Type problems are reported by the readers, not here.
#include <nlohmann/json_fwd.hpp>

#include "mortar/core/diagnostics.hpp"

namespace mortar::scene::internal {

inline constexpr double kMaxBaseDistance = 1000.0;  // [m] |robot.base.xyz[k]|
inline constexpr double kMaxToolOffset = 2.0;       // [m] |robot.tool.xyz[k]|
inline constexpr double kMaxAngleDeg = 360.0;       // [deg] |rpy_deg[k]|
inline constexpr double kUnitQuatTolerance = 1e-3;  // | |q| - 1 |
inline constexpr double kMaxMass = 10000.0;         // [kg]

// Adds one diagnostic per number out of its range, naming the field ("robot.base.rpy_deg[2]").
// True when every number is in range.
bool check_ranges(const nlohmann::json& scene, Diagnostics& diag);

}  // namespace mortar::scene::internal
