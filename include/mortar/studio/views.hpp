#pragma once
// What the studio page reads: a session, its plan and the robot, as JSON. The preview file and
// the API use the same functions, so the page draws a shared plan exactly as the studio does.
#include <nlohmann/json.hpp>
#include <string>

#include "mortar/scene/scene.hpp"
#include "mortar/session/session.hpp"

namespace mortar::studio {

// One turn as the conversation panel shows it: turn, said, status, message, backend,
// primitives, and choices (a clarification) and subject (the object at fault) when present.
nlohmann::json turn_view(const session::Turn& turn, const scene::Scene& scene);

// The current plan: robot, placements and motions (CONTRACT §4), and a time-parameterised
// trajectory under "trajectory" when one is available (the page interpolates between the
// motions otherwise).
nlohmann::json plan_view(const session::Session& session);

// The robot's geometry for drawing, from the same description the collision model uses
// (robot::RobotGeometry::to_json()), with the scene's base pose under "base".
nlohmann::json robot_view(const scene::Scene& scene);

// The triangles of every scene object that names a mesh, by object name, in the object's frame:
// {"NAME": {"vertices": [x, y, z, …] (metres), "triangles": [i, j, k, …] (vertex indices)}}.
nlohmann::json meshes_view(const scene::Scene& scene);

// Everything the page needs to show a session: scene, turns, plan, approval, undo depth.
nlohmann::json session_view(const session::Session& session);

}  // namespace mortar::studio
