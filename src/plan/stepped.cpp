// STEPPED: a pyramid (each course one object shorter, centred on the one below, so every object
// above the bottom rests on two), stairs (step i is i objects high, the columns side by side)
// and a wall whose end is racked back (each course set back one object at one end, the other
// end plumb, every object resting wholly on the one below). Courses are laid bottom first.
#include <algorithm>
#include <cmath>

#include "lay.hpp"
#include "supply.hpp"
#include "surface.hpp"
#include "tasks.hpp"

namespace mortar::plan::internal {

namespace {

using primitives::Along;
using primitives::StepShape;

// One course: how many objects and where the first starts, in pitches from the low end.
struct Course {
  int count;
  double start;  // [pitches]
};

std::vector<Course> courses_of(const primitives::Stepped& s, int base, int steps, int layers) {
  std::vector<Course> out;
  if (s.shape == StepShape::kStairs) {
    for (int k = 0; k < steps; ++k) out.push_back({steps - k, static_cast<double>(k)});
  } else if (s.shape == StepShape::kPyramid) {
    for (int k = 0; k < layers; ++k) out.push_back({base - k, k / 2.0});
  } else {
    // Whole-object steps in stack bond: without half bricks a running-bond course plumb at the
    // far end would hang half an object over the course below, which the physics check tips.
    for (int k = 0; k < layers; ++k) out.push_back({base - k, static_cast<double>(k)});
  }
  return out;
}

int total_of(const std::vector<Course>& cs) {
  int n = 0;
  for (const auto& c : cs) n += c.count;
  return n;
}

std::string shape_word(StepShape s) {
  return s == StepShape::kStairs ? "stairs" : s == StepShape::kPyramid ? "a pyramid" : "a wall with a racked-back end";
}

// Base, steps and courses from what was said (a count is matched exactly), or the refusal.
Expected<std::vector<Course>> plan_courses(const primitives::Stepped& s, const std::string& type) {
  const bool stairs = s.shape == StepShape::kStairs;
  auto build = [&](int size) {
    const int layers = stairs ? size : s.layers > 0 ? s.layers : size;
    return courses_of(s, stairs ? 0 : size, stairs ? size : 0, layers);
  };
  int size = stairs ? s.steps : s.base;
  if (size == 0 && s.count > 0) {
    int below = 0, above = 0;
    for (int k = 1; k <= 200 && size == 0; ++k) {
      const int least = s.layers;
      if (!stairs && s.layers > 0 && k < least) continue;
      const int t = total_of(build(k));
      if (t == s.count) size = k;
      else if (t < s.count) below = t;
      else if (above == 0) above = t;
    }
    if (size == 0) {
      std::string alt;
      if (below > 0) alt += count_of(below, type);
      if (above > 0) alt += (alt.empty() ? "" : " or ") + count_of(above, type);
      return Error(ErrorCode::kInfeasible, count_of(s.count, type) + " do not make " + shape_word(s.shape) +
                                               " with every course whole" + (alt.empty() ? "." : ": " + alt + " do.") +
                                               " Ask for one of those, or say its " + (stairs ? "steps." : "base."));
    }
  }
  if (size <= 0) return Error(ErrorCode::kInfeasible, std::string("Say how many ") + (stairs ? "steps the stairs have." : "objects the bottom course has."));
  if (s.shape == StepShape::kPyramid && s.layers > size) {
    return Error(ErrorCode::kInfeasible, "A pyramid with a base of " + count_of(size, type) + " has at most " +
                                             std::to_string(size) + " courses, not " + std::to_string(s.layers) + ".");
  }
  if (s.shape == StepShape::kRackedEnd && size < s.layers) {
    return Error(ErrorCode::kInfeasible, "A wall racked back over " + std::to_string(s.layers) + " courses needs at least " +
                                             count_of(s.layers, type) + " in its bottom course.");
  }
  auto cs = build(size);
  if (s.count > 0 && total_of(cs) != s.count) {
    return Error(ErrorCode::kInfeasible, shape_word(s.shape) + " of that size takes " + count_of(total_of(cs), type) +
                                             ", not " + std::to_string(s.count) + ". Say the count or the size.");
  }
  return cs;
}

Pattern stepped_pattern(const std::vector<Course>& cs, const Vec3& size, double joint, Along along, bool reverse) {
  const double L = size.x(), pitch = L + joint;
  double ext_u = 0.0;
  for (const auto& c : cs) ext_u = std::max(ext_u, (c.start + c.count) * pitch - joint);
  Pattern p;
  const Eigen::Vector2d ext = to_local(along, ext_u, size.y()).cwiseAbs();
  p.ext_x = ext.x();
  p.ext_y = ext.y();
  const double yaw = along == Along::kLeftRight ? 0.0 : kPi / 2;
  for (std::size_t k = 0; k < cs.size(); ++k) {
    for (int i = 0; i < cs[k].count; ++i) {
      double u = -ext_u / 2 + L / 2 + (cs[k].start + i) * pitch;
      if (reverse) u = -u;
      const Eigen::Vector2d q = to_local(along, u, 0.0);
      p.slots.push_back({q.x(), q.y(), yaw, static_cast<double>(k) * size.z()});
    }
  }
  return p;
}

}  // namespace

Expected<Applied> expand(const Layout& layout_in, const primitives::Stepped& st, const scene::Scene& scene) {
  auto target = target_of(scene, st.target);
  if (!target) return target.error();
  auto probe = choose_objects(layout_in, scene, first_only(st), 1, shape_word(st.shape));
  if (!probe) return probe.error();
  const std::string type = kind_of(probe->objects);
  auto cs = plan_courses(st, type);
  if (!cs) return Error(cs.error().code(), cs.error().message()).about(st.target);
  const int n = total_of(*cs);
  auto chosen = choose_objects(layout_in, scene, st, n, shape_word(st.shape) + " of " + std::to_string(n));
  if (!chosen) return chosen.error();
  const auto& objs = chosen->objects;
  const Layout layout = without_placements_of(layout_in, objs);
  const Vec3 size = max_size(objs);
  const Along other = st.along == Along::kLeftRight ? Along::kFrontBack : Along::kLeftRight;
  std::vector<Option> options = {{stepped_pattern(*cs, size, st.joint_gap, st.along, st.reverse), ""}};
  options.push_back({stepped_pattern(*cs, size, st.joint_gap, other, st.reverse),
                     std::string(", turned to run ") + (other == Along::kLeftRight ? "left to right" : "front to back") +
                         " so it fits on " + st.target});
  std::string summary;
  if (st.shape == StepShape::kStairs) {
    summary = "stairs of " + std::to_string(cs->size()) + " steps (" + count_of(n, type) + ")";
  } else if (st.shape == StepShape::kPyramid) {
    summary = "a pyramid of " + count_of(n, type) + ", " + std::to_string(cs->front().count) + " at the base, " +
              std::to_string(cs->size()) + " courses";
  } else {
    summary = "a " + std::to_string(cs->size()) + "-course wall of " + count_of(n, type) + " racked back at its " +
              (st.reverse ? (st.along == Along::kLeftRight ? "right" : "back") : (st.along == Along::kLeftRight ? "left" : "front")) +
              " end";
  }
  summary += " on " + st.target;
  const Surface s = top_surface(**target);
  const std::string too_big = "The " + std::string(st.shape == StepShape::kStairs ? "stairs do" : "structure does") +
                              " not fit on " + st.target + ": " + std::string(st.shape == StepShape::kStairs ? "they need " : "it needs ") +
                              metres(std::max(options[0].pattern.ext_x, options[0].pattern.ext_y)) + ", and " + st.target +
                              " is only " + metres(2 * s.half_x) + " by " + metres(2 * s.half_y) + ". Ask for a smaller one.";
  return lay(layout, scene, st, objs, options, {"STEPPED", chosen->source, st.target, summary}, too_big);
}

}  // namespace mortar::plan::internal
