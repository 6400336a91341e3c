#pragma once
// Private: one function per robot model, each in its own file in this folder, and the helpers
// their solids are written with. The registry (registry.cpp) lists them.
#include <string>

#include "mortar/robot/description.hpp"

namespace mortar::robot::models {

RobotDescription kuka_kr60_3();
RobotDescription abb_irb4600_60_205();
RobotDescription ur10e();

// A capsule along its frame's x axis from x0 to x1, through (y, z).
Solid capsule_x(std::string name, std::string part, int frame, double x0, double x1, double y, double z,
                double radius);
// A capsule along its frame's z axis from z0 to z1, through (x, y).
Solid capsule_z(std::string name, std::string part, int frame, double z0, double z1, double x, double y,
                double radius);
// A capsule along its frame's y axis from y0 to y1, through (x, z).
Solid capsule_y(std::string name, std::string part, int frame, double y0, double y1, double x, double z,
                double radius);
Solid box(std::string name, std::string part, int frame, const Vec3& centre, const Vec3& size);

}  // namespace mortar::robot::models
