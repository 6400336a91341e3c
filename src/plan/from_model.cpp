// BUILD_MODEL: the scene's target structure (its building model) built from the supply. Each
// element is an upright box in the model's frame; the model's x and y run along the target's
// x (left to right) and y (front to back), its lowest bottom on the target's top. Its
// footprint goes where the task says (centred by default), then the stated shifts move it.
// Every element gets an object of a matching type and size, bottom course first; elements the
// reader could not map are named in the message.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <optional>
#include <unordered_set>

#include "arrange.hpp"
#include "mortar/scene/frames.hpp"
#include "supply.hpp"
#include "surface.hpp"
#include "tasks.hpp"

namespace mortar::plan::internal {

namespace {

// Which scene type words stand for each kind of IFC element (a proxy may be anything; an
// element's own name, "brick", counts too).
struct KindWords {
  const char* ifc_type;
  std::vector<std::string> types;
};
const std::vector<KindWords>& kind_words() {
  static const std::vector<KindWords> kTable = {
      {"IfcBuildingElementPart", {"brick", "block", "stone", "paver", "tile", "part", "unit", "cube"}},
      {"IfcWall", {"block", "panel", "wall", "slab", "brick"}},
      {"IfcWallStandardCase", {"block", "panel", "wall", "slab", "brick"}},
      {"IfcBeam", {"beam", "stud", "joist", "timber", "lumber", "plank", "rafter", "board"}},
      {"IfcMember", {"member", "stud", "beam", "batten", "rail", "post", "joist", "timber", "plank", "board"}},
  };
  return kTable;
}

bool type_fits(const scene::TargetElement& e, const scene::Object& o) {
  if (e.ifc_type == "IfcBuildingElementProxy") return true;
  if (!e.name.empty() && same_type(e.name, o.type)) return true;
  for (const auto& k : kind_words()) {
    if (e.ifc_type != k.ifc_type) continue;
    for (const auto& t : k.types) {
      if (same_type(t, o.type)) return true;
    }
  }
  return false;
}

// The turn (0 or a quarter) that lays `o` as the element, or nullopt when the sizes differ.
std::optional<double> size_fit(const scene::TargetElement& e, const scene::Object& o, double tol) {
  const Vec3 d = (o.size - e.size).cwiseAbs();
  if (d.maxCoeff() <= tol) return 0.0;
  const Vec3 turned(o.size.y(), o.size.x(), o.size.z());
  if ((turned - e.size).cwiseAbs().maxCoeff() <= tol) return kPi / 2;
  return std::nullopt;
}

std::string millimetres(const Vec3& s) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%g × %g × %g mm", std::round(s.x() * 10000) / 10, std::round(s.y() * 10000) / 10,
                std::round(s.z() * 10000) / 10);
  return buf;
}

std::string element_text(const scene::TargetElement& e) {
  return e.id + " (" + e.ifc_type + (e.name.empty() ? "" : " \"" + e.name + "\"") + ", " + millimetres(e.size) + ")";
}

bool attributes_fit(const scene::Object& o, const primitives::Filter& f) {
  auto low = [](std::string s) {
    for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  return (f.colour.empty() || low(o.color) == low(f.colour)) && (f.material.empty() || low(o.material) == low(f.material));
}

// The objects the task may take: movable, not planned yet, not excluded, from its source (or any
// supply but the target).
std::vector<const scene::Object*> supply_pool(const Layout& layout, const scene::Scene& scene,
                                              const primitives::BuildModel& b) {
  std::unordered_set<std::string> used(b.exclude.begin(), b.exclude.end());
  for (const auto& p : layout.placements) used.insert(p.object);
  std::vector<const scene::Object*> pool;
  for (const auto& o : scene.objects()) {
    if (used.count(o.name) || o.name == b.target || scene.support_of(o.name).empty()) continue;
    if (!b.source.empty() ? !scene.rests_on(o.name, b.source) : scene.rests_on(o.name, b.target)) continue;
    if (!attributes_fit(o, b.filter)) continue;
    pool.push_back(&o);
  }
  // Pick order: the highest top first, so nothing is pulled from under another object.
  std::stable_sort(pool.begin(), pool.end(), [](const scene::Object* x, const scene::Object* y) {
    return x->box().top_z() > y->box().top_z() + 1e-6;
  });
  return pool;
}

struct Match {
  const scene::TargetElement* element;
  const scene::Object* object;
  double turn;  // [rad] added to the element's heading
};

// An object for every element, in build order; an object is taken only when nothing not yet
// taken stands on it.
Expected<std::vector<Match>> match_objects(const std::vector<const scene::TargetElement*>& build,
                                           std::vector<const scene::Object*> pool, const scene::Scene& scene,
                                           double tol) {
  std::unordered_set<std::string> left;
  for (const auto* o : pool) left.insert(o->name);
  auto free_to_pick = [&](const scene::Object& o) {
    for (const auto& above : scene.supported_by(o.name)) {
      if (left.count(above)) return false;
    }
    return true;
  };
  std::vector<Match> out;
  for (const auto* e : build) {
    const scene::Object* chosen = nullptr;
    double turn = 0.0;
    int same_kind = 0;
    for (const auto* o : pool) {
      if (!type_fits(*e, *o)) continue;
      const auto t = size_fit(*e, *o, tol);
      if (!t) continue;
      ++same_kind;
      if (!chosen && left.count(o->name) && free_to_pick(*o)) {
        chosen = o;
        turn = *t;
      }
    }
    if (!chosen) {
      const std::string why = same_kind > 0 ? "the matching ones are all used by the elements before it"
                                            : "none is of a matching type within " + metres(tol) + " of its size";
      return Error(ErrorCode::kInfeasible, "No object in the supply can be the model's element " + element_text(*e) +
                                               ": " + why + ". Add such objects to the scene, or build fewer courses.");
    }
    left.erase(chosen->name);
    out.push_back({e, chosen, turn});
  }
  return out;
}

// The elements to build, bottom course first, and how many courses that is.
Expected<std::vector<const scene::TargetElement*>> elements_to_build(const scene::TargetStructure& t, int courses_asked,
                                                                    int& courses) {
  const auto courses_all = scene::courses_of(t);
  if (courses_all.empty()) {
    std::string why = t.unmapped.empty() ? "it has no walls, parts, members, beams or proxies"
                                         : std::to_string(t.unmapped.size()) + " elements could not be mapped";
    return Error(ErrorCode::kInfeasible, "The building model has nothing mortar can build: " + why + ".");
  }
  if (courses_asked > static_cast<int>(courses_all.size())) {
    return Error(ErrorCode::kInfeasible, "The building model has only " + std::to_string(courses_all.size()) +
                                             " course" + (courses_all.size() == 1 ? "" : "s") + ", not " +
                                             std::to_string(courses_asked) + ". Ask for at most " +
                                             std::to_string(courses_all.size()) + ".");
  }
  courses = courses_asked > 0 ? courses_asked : static_cast<int>(courses_all.size());
  std::vector<const scene::TargetElement*> out;
  for (int k = 0; k < courses; ++k) {
    for (std::size_t i : courses_all[static_cast<std::size_t>(k)]) out.push_back(&t.elements[i]);
  }
  return out;
}

// The model as a pattern on the target: slots relative to its footprint centre.
Pattern model_pattern(const std::vector<Match>& matches) {
  double x0 = 1e18, y0 = 1e18, x1 = -1e18, y1 = -1e18, z0 = 1e18;
  for (const auto& m : matches) {
    const auto& e = *m.element;
    const Vec3 c = e.X_MO.translation();
    const double yaw = yaw_of(e.X_MO.linear());
    const double hx = (std::abs(std::cos(yaw)) * e.size.x() + std::abs(std::sin(yaw)) * e.size.y()) / 2;
    const double hy = (std::abs(std::sin(yaw)) * e.size.x() + std::abs(std::cos(yaw)) * e.size.y()) / 2;
    x0 = std::min(x0, c.x() - hx); x1 = std::max(x1, c.x() + hx);
    y0 = std::min(y0, c.y() - hy); y1 = std::max(y1, c.y() + hy);
    z0 = std::min(z0, c.z() - e.size.z() / 2);
  }
  Pattern p;
  p.ext_x = x1 - x0;
  p.ext_y = y1 - y0;
  for (const auto& m : matches) {
    const auto& e = *m.element;
    const Vec3 c = e.X_MO.translation();
    p.slots.push_back({c.x() - (x0 + x1) / 2, c.y() - (y0 + y1) / 2, yaw_of(e.X_MO.linear()) + m.turn,
                       c.z() - e.size.z() / 2 - z0});
  }
  return p;
}

// The stated shifts as one move on the surface [m]; up and down are refused.
Expected<Eigen::Vector2d> shift_on(const Surface& s, const primitives::BuildModel& b, const scene::Scene& scene) {
  Eigen::Vector2d d(0, 0);
  for (const auto& sh : b.shifts) {
    if (sh.direction == "up" || sh.direction == "down") {
      return Error(ErrorCode::kInfeasible, "The model stands on " + b.target + "; it cannot be moved " + sh.direction +
                                               ". Say left, right, forward or back.");
    }
    const bool compass = scene::word_vector("world", sh.direction) && !scene::word_vector("object", sh.direction);
    auto v_W = scene::direction_in_world(scene, compass ? std::string(scene::kWorldFrame) : b.target, sh.direction);
    if (!v_W) return v_W.error();
    const Vec3 v_S = s.X_WS.linear().transpose() * *v_W;
    d += Eigen::Vector2d(v_S.x(), v_S.y()) * sh.magnitude;
  }
  return d;
}

// "; #128 IfcDoor not built: the model reader could not map it" (or "" when all were mapped).
std::string not_built(const scene::TargetStructure& t) {
  if (t.unmapped.empty()) return "";
  std::string s = "; ";
  for (std::size_t i = 0; i < t.unmapped.size(); ++i) {
    if (i == 5) {
      s += " and " + std::to_string(t.unmapped.size() - 5) + " more";
      break;
    }
    s += (i ? ", " : "") + t.unmapped[i].id + " " + t.unmapped[i].ifc_type;
  }
  return s + " not built: the model reader could not map " + (t.unmapped.size() == 1 ? "it" : "them");
}

}  // namespace

Expected<Applied> expand(const Layout& layout, const primitives::BuildModel& b, const scene::Scene& scene) {
  const scene::Object* target = scene.find(b.target);
  if (!target) return Error(ErrorCode::kNotFound, "There is no object called " + b.target + " in the scene.");
  const auto& model = scene.target_structure();
  if (!model) {
    return Error(ErrorCode::kInfeasible, "The scene has no building model: name its IFC file in the scene's "
                                         "\"building_model\" field.");
  }
  int courses = 0;
  auto build = elements_to_build(*model, b.courses, courses);
  if (!build) return build.error();
  auto matches = match_objects(*build, supply_pool(layout, scene, b), scene, b.size_tolerance);
  if (!matches) return matches.error();
  const Pattern pattern = model_pattern(*matches);
  const Surface s = top_surface(*target);
  SpatialIndex state = state_after(layout, scene);
  auto site = site_for(b, s, pattern, layout, state, scene);
  if (!site) return site.error();
  auto shift = shift_on(s, b, scene);
  if (!shift) return shift.error();
  Eigen::Vector2d c = site->centre + *shift;
  const std::string size = metres(pattern.ext_x) + " by " + metres(pattern.ext_y);
  if (!fits_on(s, c, pattern.ext_x, pattern.ext_y)) {
    return Error(ErrorCode::kInfeasible, "The model's footprint, " + size + ", does not fit on " + b.target +
                                             (b.shifts.empty() ? "" : " where the shift puts it") + " (" +
                                             metres(2 * s.half_x) + " by " + metres(2 * s.half_y) +
                                             "). Build it on a larger table" +
                                             (b.shifts.empty() ? "." : ", or move it less."))
        .about(b.target);
  }
  std::vector<const scene::Object*> moving;
  for (const auto& m : *matches) moving.push_back(m.object);
  std::string note;
  const auto obstacles = obstacles_on(s, *target, state, moving, scene);
  if (!clear_of(c, pattern.ext_x, pattern.ext_y, obstacles)) {
    const bool stated = site->stated || !b.shifts.empty();
    auto spot = stated || !b.fit ? std::nullopt : free_spot(s, c, pattern.ext_x, pattern.ext_y, obstacles);
    if (!spot) {
      return Error(ErrorCode::kInfeasible, "The model's footprint, " + size + ", is not clear on " + b.target +
                                               ": something stands there. Move it elsewhere, or clear the table.")
          .about(b.target);
    }
    c = *spot;
    note = ", moved clear of what stands on " + b.target;
  }
  const std::string source = b.source;
  const std::string summary = "the building model's " + std::to_string(matches->size()) + " elements in " +
                              std::to_string(courses) + " course" + (courses == 1 ? "" : "s") + " on " + b.target;
  Applied out{layout, "Planned " + summary + " (" + std::to_string(matches->size()) + " of " +
                          std::to_string(model->elements.size()) + " elements" +
                          (model->source.empty() ? "" : " of " + model->source) + not_built(*model) + ")" + note};
  const int task = static_cast<int>(out.layout.tasks.size());
  out.layout.tasks.push_back({"BUILD_MODEL", source, b.target, summary});
  for (std::size_t i = 0; i < matches->size(); ++i) {
    const scene::Object& o = *(*matches)[i].object;
    const Slot& sl = pattern.slots[i];
    Placement pl;
    pl.object = o.name;
    pl.X_W_from = o.X_WO;
    pl.X_W_to = pose_on(s, o, c.x() + sl.x, c.y() + sl.y, sl.yaw, sl.lift);
    pl.X_W_to.linear() = nearest_equivalent(pl.X_W_to.linear(), o.X_WO.linear());
    pl.task = task;
    out.layout.placements.push_back(std::move(pl));
  }
  return out;
}

}  // namespace mortar::plan::internal
