#include "structure.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_set>

#include "arrange.hpp"
#include "supply.hpp"

namespace mortar::plan::internal {

namespace {

constexpr double kNear = 0.03;  // [m] objects this close side by side belong together

struct Member {
  std::string name;
  Vec3 p_S;  // centre in the support's frame
  double yaw;
};

// What `name` stands on at the bottom of its pile, as the plan leaves it.
std::string base_support(const Layout& layout, const scene::Scene& scene, const std::string& name) {
  const int i = layout.index_of(name);
  if (i >= 0) return layout.tasks[static_cast<std::size_t>(layout.placements[static_cast<std::size_t>(i)].task)].target;
  const auto chain = scene.support_chain(name);
  return chain.empty() ? std::string() : chain.back();
}

bool neighbours(const Box& a, const Box& b) {
  const Vec3 d = (a.centre() - b.centre()).cwiseAbs();
  const double rx = a.half_extent_along(Vec3::UnitX()) + b.half_extent_along(Vec3::UnitX()) + kNear;
  const double ry = a.half_extent_along(Vec3::UnitY()) + b.half_extent_along(Vec3::UnitY()) + kNear;
  const double rz = a.half_extent_along(Vec3::UnitZ()) + b.half_extent_along(Vec3::UnitZ()) + 0.003;
  return d.x() <= rx && d.y() <= ry && d.z() <= rz;
}

// A row laid with gaps (pavers on 250 mm centres) is one structure too: objects of its kind on
// its level and on its line, up to half an object's length apart, join it. Only a single
// course is read this way, so loose objects beside a wall never join the wall.
void join_row_with_gaps(const Layout& layout, const scene::Scene& scene, const SpatialIndex& state, const Structure& st,
                        std::vector<std::string>& group, std::unordered_set<std::string>& seen) {
  const double z = state.find(group.front())->centre().z();
  for (const auto& n : group) {
    if (std::abs(state.find(n)->centre().z() - z) > 0.003) return;
  }
  const double longest = std::max(st.size.x(), st.size.y());
  auto on_level = [&](const scene::Object& o) {
    return !seen.count(o.name) && same_type(o.type, st.type) && state.find(o.name) &&
           base_support(layout, scene, o.name) == st.support && std::abs(state.find(o.name)->centre().z() - z) <= 0.003;
  };
  if (group.size() == 1) {
    // a lone seed: its nearest neighbour of the kind, within a gap, gives the row's line
    const scene::Object* nearest = nullptr;
    double best = 1.5 * longest + 0.013;
    for (const auto& o : scene.objects()) {
      if (!on_level(o)) continue;
      Vec3 e = state.find(o.name)->centre() - state.find(group.front())->centre();
      e.z() = 0;
      if (e.norm() <= best) best = e.norm(), nearest = &o;
    }
    if (!nearest) return;
    seen.insert(nearest->name);
    group.push_back(nearest->name);
  }
  for (bool grew = true; grew;) {
    grew = false;
    const Vec3 a = state.find(group.front())->centre(), b = state.find(group[1])->centre();
    Vec3 u = b - a;
    u.z() = 0;
    if (u.norm() < 1e-9) return;
    u.normalize();
    for (const auto& o : scene.objects()) {
      if (!on_level(o)) continue;
      const Vec3 c = state.find(o.name)->centre();
      Vec3 d = c - a;
      d.z() = 0;
      if ((d - d.dot(u) * u).norm() > 0.02) continue;  // off the line
      double nearest = 1e9;
      for (const auto& g : group) {
        Vec3 e = c - state.find(g)->centre();
        e.z() = 0;
        nearest = std::min(nearest, e.norm());
      }
      if (nearest > 1.5 * longest + 0.013) continue;
      seen.insert(o.name);
      group.push_back(o.name);
      grew = true;
    }
  }
}

}  // namespace

int Structure::count() const {
  int n = 0;
  for (const auto& c : courses) n += static_cast<int>(c.size());
  return n;
}

std::vector<std::string> Structure::members() const {
  std::vector<std::string> out;
  for (const auto& c : courses) out.insert(out.end(), c.begin(), c.end());
  return out;
}

std::vector<double> Structure::top_gaps() const {
  std::vector<double> out;
  if (kind != Kind::kWall || layers() < 2 || pitch <= 0 || top_u.empty()) return out;
  const int per = per_layer();
  // the top course's phase against the first: 0 (stack bond) or half a pitch (running bond,
  // one fewer whole object between the first course's ends)
  double phase = std::fmod(top_u.front() - u0, pitch);
  if (phase > pitch / 2) phase -= pitch;
  if (phase < -pitch / 2) phase += pitch;
  const bool half = std::abs(std::abs(phase) - pitch / 2) < pitch / 8;
  const int slots = half ? per - 1 : per;
  const double start = u0 + (half ? pitch / 2 : phase);
  if (static_cast<int>(top_u.size()) >= slots) return out;
  for (int i = 0; i < slots; ++i) {
    const double u = start + i * pitch;
    const bool taken = std::any_of(top_u.begin(), top_u.end(), [&](double t) { return std::abs(t - u) < pitch / 4; });
    if (!taken) out.push_back(u);
  }
  return out;
}

Expected<Structure> recognise(const Layout& layout, const scene::Scene& scene, const std::string& name) {
  const scene::Object* seed = scene.find(name);
  if (!seed) return Error(ErrorCode::kNotFound, "There is no object called " + name + " in the scene.");
  Structure st;
  st.support = base_support(layout, scene, name);
  const scene::Object* table = scene.find(st.support);
  if (!table) return Error(ErrorCode::kInfeasible, name + " does not stand on anything to build on.");
  st.type = seed->type;
  st.size = seed->size;
  const SpatialIndex state = state_after(layout, scene);
  // The objects of that kind joined to it, side by side or one on another.
  std::vector<std::string> group{name};
  std::unordered_set<std::string> seen{name};
  for (std::size_t i = 0; i < group.size(); ++i) {
    const Box& b = *state.find(group[i]);
    for (const std::string* n : state.near(b)) {
      const scene::Object* o = scene.find(*n);
      if (seen.count(*n) || !o || !same_type(o->type, st.type)) continue;
      if (!neighbours(b, *state.find(*n)) || base_support(layout, scene, *n) != st.support) continue;
      seen.insert(*n);
      group.push_back(*n);
    }
  }
  join_row_with_gaps(layout, scene, state, st, group, seen);
  const Surface s = top_surface(*table);
  const Pose X_SW = s.X_WS.inverse();
  std::vector<Member> ms;
  for (const auto& n : group) {
    const Box& b = *state.find(n);
    const Pose X_SB = X_SW * b.X_WB;
    ms.push_back({n, X_SB.translation(), yaw_of(X_SB.linear())});
  }
  // Courses by height.
  std::sort(ms.begin(), ms.end(), [](const Member& a, const Member& b) { return a.p_S.z() < b.p_S.z(); });
  std::vector<std::vector<Member>> levels;
  for (const auto& m : ms) {
    if (levels.empty() || m.p_S.z() > levels.back().front().p_S.z() + st.size.z() / 3) levels.emplace_back();
    levels.back().push_back(m);
  }
  const auto& first = levels.front();
  double sx = 0, sy = 0;
  for (const auto& m : first) {
    sx = std::max(sx, std::abs(m.p_S.x() - first.front().p_S.x()));
    sy = std::max(sy, std::abs(m.p_S.y() - first.front().p_S.y()));
  }
  st.along = sy > sx ? primitives::Along::kFrontBack : primitives::Along::kLeftRight;
  auto u_of = [&](const Member& m) { return st.along == primitives::Along::kLeftRight ? m.p_S.x() : m.p_S.y(); };
  auto v_of = [&](const Member& m) { return st.along == primitives::Along::kLeftRight ? m.p_S.y() : m.p_S.x(); };
  for (auto& lv : levels) {
    std::sort(lv.begin(), lv.end(), [&](const Member& a, const Member& b) { return u_of(a) < u_of(b); });
    st.courses.emplace_back();
    for (const auto& m : lv) st.courses.back().push_back(m.name);
  }
  for (const auto& m : levels.back()) st.top_u.push_back(u_of(m));
  st.yaw = first.front().yaw;
  st.u0 = u_of(first.front());
  st.v0 = v_of(first.front());
  st.bottom = first.front().p_S.z() - st.size.z() / 2;
  st.course_height = levels.size() > 1 ? levels[1].front().p_S.z() - levels[0].front().p_S.z() : st.size.z();
  if (first.size() > 1) st.pitch = (u_of(first.back()) - u_of(first.front())) / static_cast<double>(first.size() - 1);
  if (levels.size() > 1) st.bond_shift = u_of(levels[1].front()) - st.u0;
  // Its extent along the run, to tell a wall's joints from a row's gaps.
  const Vec3 along_S = st.along == primitives::Along::kLeftRight ? Vec3::UnitX() : Vec3::UnitY();
  const Box& b0 = *state.find(first.front().name);
  const double w_along = 2 * b0.half_extent_along(s.X_WS.linear() * along_S);
  if (first.size() == 1) {
    st.kind = Structure::Kind::kTower;
    st.pitch = w_along;
  } else if (levels.size() == 1 && st.pitch - w_along > 0.0125) {
    st.kind = Structure::Kind::kRow;
  }
  const int i = layout.index_of(name);
  if (i >= 0) st.task = layout.placements[static_cast<std::size_t>(i)].task;
  return st;
}

}  // namespace mortar::plan::internal
