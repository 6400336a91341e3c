#pragma once
// Every robot model mortar knows, by the name a scene's `robot.model` gives it.
#include <string>
#include <string_view>
#include <vector>

#include "mortar/robot/kinematics.hpp"

namespace mortar::robot {

// The model named `model` (exactly, as in a scene file), or nullptr.
const RobotModel* find_robot(std::string_view model) noexcept;
// The model named `model`; throws std::invalid_argument for a name find_robot() does not know
// (callers hold a name a scene loader has checked).
const RobotModel& robot_model(std::string_view model);
// The known names, sorted: "abb_irb4600_60_205", "kuka_kr60_3", "ur10e".
std::vector<std::string> known_robots();
// The same as one phrase: "\"abb_irb4600_60_205\", \"kuka_kr60_3\" or \"ur10e\"".
std::string known_robots_text();

}  // namespace mortar::robot
