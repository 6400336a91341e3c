// The registry: one line per robot model (its description is in models/<model>.cpp).
#include "mortar/robot/registry.hpp"

#include <algorithm>
#include <stdexcept>

#include "models/models.hpp"

namespace mortar::robot {
namespace {

const std::vector<RobotModel>& registry() {
  static const std::vector<RobotModel> all = [] {
    std::vector<RobotModel> out;
    out.emplace_back(models::kuka_kr60_3());
    out.emplace_back(models::abb_irb4600_60_205());
    out.emplace_back(models::ur10e());
    return out;
  }();
  return all;
}

}  // namespace

const RobotModel* find_robot(std::string_view model) noexcept {
  for (const RobotModel& m : registry())
    if (m.name() == model) return &m;
  return nullptr;
}

const RobotModel& robot_model(std::string_view model) {
  if (const RobotModel* m = find_robot(model)) return *m;
  throw std::invalid_argument("\"" + std::string(model) + "\" is not a robot mortar knows; use " +
                              known_robots_text());
}

std::vector<std::string> known_robots() {
  std::vector<std::string> names;
  for (const RobotModel& m : registry()) names.push_back(m.name());
  std::sort(names.begin(), names.end());
  return names;
}

std::string known_robots_text() {
  const std::vector<std::string> names = known_robots();
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += "\"" + names[i] + "\"";
  }
  return out;
}

}  // namespace mortar::robot
