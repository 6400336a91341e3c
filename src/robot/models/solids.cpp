// The solid shapes the robot descriptions are written with.
#include "models.hpp"

namespace mortar::robot::models {
namespace {

Solid capsule(std::string name, std::string part, int frame, const Vec3& centre, const Vec3& rpy, double length,
              double radius) {
  Solid s;
  s.name = std::move(name);
  s.part = std::move(part);
  s.shape = Solid::Shape::kCapsule;
  s.frame = frame;
  s.X_LS = make_pose(centre, rpy);
  s.size = Vec3(radius, radius, length);
  return s;
}

}  // namespace

Solid capsule_x(std::string name, std::string part, int frame, double x0, double x1, double y, double z,
                double radius) {
  return capsule(std::move(name), std::move(part), frame, Vec3((x0 + x1) / 2, y, z), Vec3(0, kPi / 2, 0),
                 x1 - x0, radius);  // local z → frame x
}

Solid capsule_z(std::string name, std::string part, int frame, double z0, double z1, double x, double y,
                double radius) {
  return capsule(std::move(name), std::move(part), frame, Vec3(x, y, (z0 + z1) / 2), Vec3::Zero(), z1 - z0, radius);
}

Solid capsule_y(std::string name, std::string part, int frame, double y0, double y1, double x, double z,
                double radius) {
  return capsule(std::move(name), std::move(part), frame, Vec3(x, (y0 + y1) / 2, z), Vec3(kPi / 2, 0, 0),
                 y1 - y0, radius);  // local z → frame −y (a capsule is symmetric)
}

Solid box(std::string name, std::string part, int frame, const Vec3& centre, const Vec3& size) {
  Solid s;
  s.name = std::move(name);
  s.part = std::move(part);
  s.shape = Solid::Shape::kBox;
  s.frame = frame;
  s.X_LS = make_pose(centre);
  s.size = size;
  return s;
}

}  // namespace mortar::robot::models
