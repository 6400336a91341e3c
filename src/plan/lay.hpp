#pragma once
// What every task expander shares (defined in tasks.cpp): the target, the objects' size, the
// words for counts, and lay(): the first way of laying a pattern that fits, where the user said
// or where it is clear of what stands there.
#include <string>
#include <vector>

#include "arrange.hpp"
#include "tasks.hpp"

namespace mortar::plan::internal {

Expected<const scene::Object*> target_of(const scene::Scene& scene, const std::string& name);
// Largest extents of the objects: they may differ slightly; lay out for the largest.
Vec3 max_size(const std::vector<const scene::Object*>& objs);
std::string count_of(int n, const std::string& type);  // "3 bricks"
std::string kind_of(const std::vector<const scene::Object*>& objs);
// Local (x, y) on the target of a point (u along the arrangement, v across it).
Eigen::Vector2d to_local(primitives::Along along, double u, double v);
// The plan without the earlier placements of objects this task lays again.
Layout without_placements_of(const Layout& layout, const std::vector<const scene::Object*>& objs);

// Option and lay() (the first way of laying a pattern that fits) are tasks.hpp's.

// The task as far as its first object: to learn the objects' size before counting them.
primitives::Task first_only(const primitives::Task& t);

}  // namespace mortar::plan::internal
