// The physics check on MuJoCo 2.2.2: the model is MJCF text built here and loaded from a
// virtual file (2.2.2 predates mjSpec), then stepped along the planned trajectory.
#include "mortar/sim/simulate.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>

#include "box_contacts.hpp"
#include "mortar/robot/geometry.hpp"

namespace mortar::sim {

std::string to_string(ObjectResult::Verdict v) {
  switch (v) {
    case ObjectResult::Verdict::kStands: return "stands";
    case ObjectResult::Verdict::kSlid: return "slid";
    case ObjectResult::Verdict::kTipped: return "tipped";
    case ObjectResult::Verdict::kFell: return "fell";
    case ObjectResult::Verdict::kMoving: return "moving";
  }
  return "stands";
}

namespace {

// Contact groups: robot geoms touch objects only; objects and supports touch each other.
constexpr const char* kRobotContact = R"( contype="2" conaffinity="0")";
constexpr const char* kObjectContact = R"( contype="1" conaffinity="3")";
constexpr const char* kSupportContact = R"( contype="1" conaffinity="1")";

std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", std::abs(x) < 1e-15 ? 0.0 : x);
  return buf;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string pose_attrs(const Pose& X) {
  const Eigen::Quaterniond q(X.linear());
  const Vec3 p = X.translation();
  return " pos=\"" + num(p.x()) + " " + num(p.y()) + " " + num(p.z()) + "\" quat=\"" + num(q.w()) + " " +
         num(q.x()) + " " + num(q.y()) + " " + num(q.z()) + "\"";
}

std::string box_size(const Vec3& full) {
  return " size=\"" + num(full.x() / 2) + " " + num(full.y() / 2) + " " + num(full.z() / 2) + "\"";
}

std::string solid_geom(const robot::Solid& s, const Pose& X) {
  std::string g = "<geom name=\"robot_" + s.name + "\"";
  if (s.shape == robot::Solid::Shape::kBox) {
    g += " type=\"box\"" + box_size(s.size);
  } else {
    g += " type=\"capsule\" size=\"" + num(s.radius()) + " " + num(s.length() / 2) + "\"";
  }
  return g + pose_attrs(X) + kRobotContact + " rgba=\"1 0.45 0 1\"/>\n";
}

// Densities by material or type word [kg/m³].
const std::map<std::string, double>& densities() {
  static const std::map<std::string, double> d = {
      {"clay", 1900},     {"brick", 1900},    {"concrete", 2400}, {"stone", 2600},  {"timber", 500},
      {"wood", 600},      {"beam", 500},      {"plank", 500},     {"steel", 7850},  {"aluminium", 2700},
      {"aluminum", 2700}, {"plastic", 1000},  {"foam", 30},       {"cardboard", 700}, {"block", 1900},
  };
  return d;
}

std::set<std::string> moved_objects(const plan::Layout& layout) {
  std::set<std::string> out;
  for (const auto& p : layout.placements) out.insert(p.object);
  return out;
}

// True when two placed objects end closer than 1 mm side by side (their heights overlapping).
bool touching_side_by_side(const scene::Scene& scene, const plan::Layout& layout) {
  struct Aabb {
    Vec3 lo, hi;
  };
  std::vector<Aabb> boxes;
  for (const auto& p : layout.placements) {
    const scene::Object* o = scene.find(p.object);
    if (!o) continue;
    Aabb a{Vec3::Constant(1e9), Vec3::Constant(-1e9)};
    for (int k = 0; k < 8; ++k) {
      const Vec3 c((k & 1 ? 0.5 : -0.5) * o->size.x(), (k & 2 ? 0.5 : -0.5) * o->size.y(), (k & 4 ? 0.5 : -0.5) * o->size.z());
      const Vec3 w = p.X_W_to * c;
      a.lo = a.lo.cwiseMin(w);
      a.hi = a.hi.cwiseMax(w);
    }
    boxes.push_back(a);
  }
  constexpr double kClose = 0.001;  // [m]
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    for (std::size_t j = i + 1; j < boxes.size(); ++j) {
      const Aabb &a = boxes[i], &b = boxes[j];
      const bool level = std::min(a.hi.z(), b.hi.z()) - std::max(a.lo.z(), b.lo.z()) > kClose;
      const bool near = a.lo.x() < b.hi.x() + kClose && b.lo.x() < a.hi.x() + kClose &&
                        a.lo.y() < b.hi.y() + kClose && b.lo.y() < a.hi.y() + kClose;
      if (level && near) return true;
    }
  }
  return false;
}

std::string build_xml(const scene::Scene& scene, const plan::Layout& layout, const robot::RobotGeometry& g,
                      const Settings& st) {
  const std::set<std::string> moved = moved_objects(layout);
  std::string x;
  x += "<mujoco model=\"mortar\">\n";
  x += "<compiler angle=\"radian\"/>\n";
  x += "<option timestep=\"" + num(st.timestep) + "\" gravity=\"0 0 -9.81\" cone=\"" +
       (st.elliptic_cones ? "elliptic" : "pyramidal") + "\" impratio=\"" + num(st.impratio) +
       "\" noslip_iterations=\"" + std::to_string(st.noslip_iterations) +
       "\" iterations=\"30\" tolerance=\"1e-6\" jacobian=\"sparse\"/>\n";
  // Room for every contact: a brick on two others touches at up to 8 points, and a full buffer
  // drops contacts (bricks then fall through each other), so it grows with the objects moved.
  const int ncon = std::max(100, 48 * static_cast<int>(moved.size()));
  // A contact takes 3 constraint rows (elliptic cones, condim 3), 4 with pyramidal ones; MuJoCo
  // 2.2.2 allocates njmax² of them (efc_AR), so 8 per contact failed from 42 objects on
  // ("could not create mjData": 3 GB).
  x += "<size nconmax=\"" + std::to_string(ncon) + "\" njmax=\"" + std::to_string(4 * ncon) + "\"/>\n";

  // Beds stiffer in impedance than MuJoCo's default (0.9 0.95) when the placed objects stand
  // apart side by side (walls with head joints): under five courses and a lintel the soft
  // default lets each bed sink, which adds up up the wall. Objects laid touching side by side
  // keep the default: stiff contacts between touching faces push them apart.
  const std::string imp = touching_side_by_side(scene, layout) ? "" : " solimp=\"0.99 0.99 0.001\"";
  x += "<default><geom friction=\"" + num(st.friction) + " 0.005 0.0001\"" + imp + "/></default>\n";
  x += "<worldbody>\n";
  x += std::string("<geom name=\"floor\" type=\"plane\" size=\"50 50 0.1\"") + kSupportContact + "/>\n";
  for (const auto& o : scene.objects()) {
    if (moved.count(o.name)) continue;
    x += "<geom name=\"" + escape(o.name) + "\" type=\"box\"" + box_size(o.size) + pose_attrs(o.X_WO) +
         kSupportContact + " rgba=\"0.6 0.6 0.6 1\"/>\n";
  }
  // The robot: frame 0 fixed in the world, frames 1…7 as mocap bodies that follow the trajectory.
  const Pose X_WB = scene.robot().X_WB;
  const auto X_BL = g.frames(scene.robot_model().home());
  for (const robot::Solid& s : g.solids()) {
    if (s.frame == robot::kBaseFrame) x += solid_geom(s, X_WB * s.X_LS);
  }
  for (int f = 1; f < robot::kFrames; ++f) {
    x += "<body name=\"robot_frame_" + std::to_string(f) + "\" mocap=\"true\"" +
         pose_attrs(X_WB * X_BL[static_cast<std::size_t>(f)]) + ">\n";
    for (const robot::Solid& s : g.solids()) {
      if (s.frame == f && !s.jaw) x += solid_geom(s, s.X_LS);
    }
    x += "</body>\n";
  }
  // The jaws: bodies of their own, which follow the flange at the opening the trajectory gives.
  for (const robot::Solid& s : g.solids()) {
    if (!s.jaw) continue;
    x += "<body name=\"robot_" + s.name + "\" mocap=\"true\"" +
         pose_attrs(X_WB * X_BL[static_cast<std::size_t>(s.frame)] * s.X_LS) + ">\n";
    x += solid_geom(s, Pose::Identity()) + "</body>\n";
  }
  for (const auto& o : scene.objects()) {
    if (!moved.count(o.name)) continue;
    x += "<body name=\"" + escape(o.name) + "\"" + pose_attrs(o.X_WO) + "><freejoint/>";
    x += "<geom name=\"" + escape(o.name) + "\" type=\"box\"" + box_size(o.size) + " mass=\"" +
         num(object_mass(o, st)) + "\"" + kObjectContact + " rgba=\"0.7 0.25 0.2 1\"/></body>\n";
  }
  x += "</worldbody>\n</mujoco>\n";
  return x;
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

Expected<std::unique_ptr<mjModel, ModelDeleter>> load(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "mortar_scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0) {
    return Error(ErrorCode::kInternal, "The physics model could not be prepared (MuJoCo's virtual file system is full).");
  }
  const int i = mj_findFileVFS(vfs.get(), name);
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs->filedata[i]));
  char err[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), err, sizeof err);
  mj_deleteVFS(vfs.get());
  if (!m) return Error(ErrorCode::kInternal, std::string("MuJoCo rejected the physics model: ") + err);
  return std::unique_ptr<mjModel, ModelDeleter>(m);
}

Pose body_pose(const mjData* d, int body) {
  const mjtNum* p = d->xpos + 3 * body;
  const mjtNum* q = d->xquat + 4 * body;
  return make_pose(Vec3(p[0], p[1], p[2]), Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix());
}

void set_free_pose(const mjModel* m, mjData* d, int body, const Pose& X) {
  const int adr = m->jnt_qposadr[m->body_jntadr[body]];
  const int vadr = m->jnt_dofadr[m->body_jntadr[body]];
  const Eigen::Quaterniond q(X.linear());
  const Vec3 p = X.translation();
  mjtNum* qp = d->qpos + adr;
  qp[0] = p.x(); qp[1] = p.y(); qp[2] = p.z();
  qp[3] = q.w(); qp[4] = q.x(); qp[5] = q.y(); qp[6] = q.z();
  for (int k = 0; k < 6; ++k) d->qvel[vadr + k] = 0;
}

std::string mm_or_m(double m) {
  char buf[40];
  if (m < 0.1) {
    std::snprintf(buf, sizeof buf, "%.0f mm", m * 1000);
  } else {
    std::snprintf(buf, sizeof buf, "%.2f m", m);
  }
  return buf;
}

std::string deg(double rad) {
  char buf[32];
  const double d = rad_to_deg(rad);
  std::snprintf(buf, sizeof buf, d < 0.95 ? "%.1f°" : "%.0f°", d);
  return buf;
}

std::string join(const std::vector<std::string>& parts) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == parts.size() ? " and " : ", ") + parts[i];
  }
  return out;
}

}  // namespace

double object_mass(const scene::Object& o, const Settings& settings) {
  if (o.mass && *o.mass > 0) return *o.mass;
  const double volume = o.size.x() * o.size.y() * o.size.z();
  const auto& d = densities();
  for (const std::string* key : {&o.material, &o.type}) {
    if (auto it = d.find(*key); it != d.end()) return it->second * volume;
  }
  return settings.default_density * volume;
}

std::string model_xml(const scene::Scene& scene, const plan::Layout& layout, const Settings& settings) {
  return build_xml(scene, layout, execute::make_geometry(scene), settings);
}

Expected<Result> simulate(const scene::Scene& scene, const plan::Layout& layout,
                          const execute::Trajectory& trajectory, const Settings& st) {
  const auto start_clock = std::chrono::steady_clock::now();
  internal::guard_box_contacts();  // before any model steps: MuJoCo's collider table is global
  const robot::RobotGeometry g = execute::make_geometry(scene);
  auto loaded = load(build_xml(scene, layout, g, st));
  if (!loaded) return loaded.error();
  std::unique_ptr<mjModel, ModelDeleter> model = std::move(*loaded);
  mjModel* m = model.get();
  std::unique_ptr<mjData, DataDeleter> data(mj_makeData(m));
  mjData* d = data.get();

  // Bodies and geoms of the placed objects, and the mocap slots of the robot frames.
  const std::size_t n = layout.placements.size();
  std::vector<int> body(n), geom(n);
  for (std::size_t i = 0; i < n; ++i) {
    body[i] = mj_name2id(m, mjOBJ_BODY, layout.placements[i].object.c_str());
    geom[i] = mj_name2id(m, mjOBJ_GEOM, layout.placements[i].object.c_str());
    if (body[i] < 0 || geom[i] < 0) {
      return Error(ErrorCode::kInternal, "The physics model lacks " + layout.placements[i].object + ".");
    }
  }
  std::array<int, robot::kFrames> mocap{};
  for (int f = 1; f < robot::kFrames; ++f) {
    const int b = mj_name2id(m, mjOBJ_BODY, ("robot_frame_" + std::to_string(f)).c_str());
    mocap[static_cast<std::size_t>(f)] = m->body_mocapid[b];
  }
  struct Jaw {
    int mocap;
    const robot::Solid* solid;
  };
  std::vector<Jaw> jaws;
  for (const robot::Solid& s : g.solids()) {
    if (s.jaw) jaws.push_back({m->body_mocapid[mj_name2id(m, mjOBJ_BODY, ("robot_" + s.name).c_str())], &s});
  }
  const Pose X_WB = scene.robot().X_WB;
  auto set_mocap = [&](int slot, const Pose& X) {
    const Eigen::Quaterniond quat(X.linear());
    mjtNum* p = d->mocap_pos + 3 * slot;
    mjtNum* qq = d->mocap_quat + 4 * slot;
    p[0] = X.translation().x(); p[1] = X.translation().y(); p[2] = X.translation().z();
    qq[0] = quat.w(); qq[1] = quat.x(); qq[2] = quat.y(); qq[3] = quat.z();
  };
  // The arm at q, the jaws at `opening` (0: fully open, as they stand in the geometry).
  auto drive_arm = [&](const robot::Joints& q, double opening = 0.0) {
    const auto X_BL = g.frames(q);
    const double jaw_x = g.gripper().jaw_centre(opening > 0.0 ? opening : g.gripper().max_opening);
    for (const Jaw& j : jaws) {
      Pose X_FS = j.solid->X_LS;
      X_FS.translation().x() = X_FS.translation().x() < 0.0 ? -jaw_x : jaw_x;
      set_mocap(j.mocap, X_WB * X_BL[static_cast<std::size_t>(j.solid->frame)] * X_FS);
    }
    for (int f = 1; f < robot::kFrames; ++f) {
      const Pose X = X_WB * X_BL[static_cast<std::size_t>(f)];
      const Eigen::Quaterniond quat(X.linear());
      mjtNum* p = d->mocap_pos + 3 * mocap[static_cast<std::size_t>(f)];
      mjtNum* qq = d->mocap_quat + 4 * mocap[static_cast<std::size_t>(f)];
      p[0] = X.translation().x(); p[1] = X.translation().y(); p[2] = X.translation().z();
      qq[0] = quat.w(); qq[1] = quat.x(); qq[2] = quat.y(); qq[3] = quat.z();
    }
    return X_WB * X_BL[robot::kFlangeFrame] * g.X_FT();
  };

  // Grasp and release times from the trajectory's dwell segments.
  struct Event {
    double t;
    int placement;
    bool grasp;
  };
  std::vector<Event> events;
  for (const auto& s : trajectory.segments) {
    if (s.kind == execute::SegmentKind::kGrasp) events.push_back({s.start + s.duration, s.placement, true});
    if (s.kind == execute::SegmentKind::kRelease) events.push_back({s.start, s.placement, false});
  }
  std::size_t next_event = 0;
  int carried = -1;
  Pose X_TO = Pose::Identity();
  const int contype = m->geom_contype[geom.empty() ? 0 : geom[0]];
  const int conaffinity = m->geom_conaffinity[geom.empty() ? 0 : geom[0]];

  // Objects waiting for their grasp are held where they stand, contacts off: physics acts on
  // each object from its release (the supply's own stability is not what is checked).
  std::vector<bool> waiting(n, true);
  std::vector<Pose> X_W_wait(n);
  for (std::size_t i = 0; i < n; ++i) {
    X_W_wait[i] = scene.find(layout.placements[i].object)->X_WO;
    m->geom_contype[geom[i]] = 0;
    m->geom_conaffinity[geom[i]] = 0;
  }
  drive_arm(trajectory.empty() ? scene.robot_model().home() : trajectory.at(0));
  mj_forward(m, d);
  const double T = trajectory.duration();
  const double settle_end = T + st.settle;
  const double shake_end = settle_end + (st.disturbance > 0 ? 4 * st.shake : 0.0);
  const double end = shake_end + st.settle;
  const double g0 = 9.81;
  while (d->time < end) {
    const double t = d->time;
    while (next_event < events.size() && events[next_event].t <= t + 1e-12) {
      const Event& e = events[next_event++];
      const auto i = static_cast<std::size_t>(e.placement);
      if (e.grasp) {
        const Pose X_WT = drive_arm(trajectory.at(e.t));
        X_TO = X_WT.inverse(Eigen::Isometry) * X_W_wait[i];
        waiting[i] = false;
        carried = e.placement;
        m->geom_contype[geom[i]] = 0;
        m->geom_conaffinity[geom[i]] = 0;
      } else if (carried == e.placement) {
        const Pose X_WT = drive_arm(trajectory.at(e.t));
        set_free_pose(m, d, body[i], X_WT * X_TO);
        m->geom_contype[geom[i]] = contype;
        m->geom_conaffinity[geom[i]] = conaffinity;
        carried = -1;
      }
    }
    const execute::Segment* now = trajectory.segment_at(std::min(t, T));
    const Pose X_WT = drive_arm(trajectory.at(std::min(t, T)), now ? now->jaw_opening : 0.0);
    if (carried >= 0) set_free_pose(m, d, body[static_cast<std::size_t>(carried)], X_WT * X_TO);
    for (std::size_t i = 0; i < n; ++i) {
      if (waiting[i]) set_free_pose(m, d, body[i], X_W_wait[i]);
    }
    // The shake: gravity tipped sideways, one direction after the other.
    Vec3 grav(0, 0, -g0);
    if (t >= settle_end && t < shake_end) {
      // Each direction a smooth half sine, so the push has no jolt that would add to it.
      const int phase = std::min(3, static_cast<int>((t - settle_end) / st.shake));
      const double a = st.disturbance * g0 * std::sin(kPi * ((t - settle_end) / st.shake - phase));
      const Vec3 dirs[4] = {Vec3(a, 0, 0), Vec3(-a, 0, 0), Vec3(0, a, 0), Vec3(0, -a, 0)};
      grav += dirs[phase];
    }
    m->opt.gravity[0] = grav.x();
    m->opt.gravity[1] = grav.y();
    m->opt.gravity[2] = grav.z();
    mj_step(m, d);
  }
  mj_forward(m, d);

  Result r;
  r.simulated = d->time;
  for (int w = 0; w < mjNWARNING; ++w) r.warnings += d->warning[w].number;
  std::vector<std::string> fell, tipped, slid, moving;
  for (std::size_t i = 0; i < n; ++i) {
    const plan::Placement& p = layout.placements[i];
    const scene::Object* o = scene.find(p.object);
    ObjectResult o_r;
    o_r.name = p.object;
    o_r.planned = p.X_W_to;
    o_r.actual = body_pose(d, body[i]);
    o_r.mass = m->body_mass[body[i]];
    o_r.position_error = position_error(o_r.planned, o_r.actual);
    o_r.angle_error = rotation_error(o_r.planned, o_r.actual);
    const int vadr = m->jnt_dofadr[m->body_jntadr[body[i]]];
    o_r.speed = Vec3(d->qvel[vadr], d->qvel[vadr + 1], d->qvel[vadr + 2]).norm();
    o_r.turn_rate = Vec3(d->qvel[vadr + 3], d->qvel[vadr + 4], d->qvel[vadr + 5]).norm();
    const double drop = o_r.planned.translation().z() - o_r.actual.translation().z();
    const double low = 0.5 * o->size.minCoeff() + 0.01;
    if (drop > low) {
      o_r.verdict = ObjectResult::Verdict::kFell;
      fell.push_back(p.object + " fell " + mm_or_m(drop));
    } else if (o_r.angle_error > st.angle_tol) {
      o_r.verdict = ObjectResult::Verdict::kTipped;
      tipped.push_back(p.object + " tipped by " + deg(o_r.angle_error));
    } else if (o_r.position_error > st.position_tol) {
      o_r.verdict = ObjectResult::Verdict::kSlid;
      slid.push_back(p.object + " slid " + mm_or_m(o_r.position_error));
    } else if (o_r.speed > st.rest_speed || o_r.turn_rate > st.rest_turn) {
      o_r.verdict = ObjectResult::Verdict::kMoving;
      moving.push_back(p.object);
    }
    r.worst_position = std::max(r.worst_position, o_r.position_error);
    r.worst_angle = std::max(r.worst_angle, o_r.angle_error);
    r.objects.push_back(o_r);
  }
  r.position_tol = st.position_tol;
  r.angle_tol = st.angle_tol;
  r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_clock).count();
  r.real_time_factor = r.wall > 0 ? r.simulated / r.wall : 0.0;
  std::vector<std::string> problems;
  for (auto* list : {&fell, &tipped, &slid}) problems.insert(problems.end(), list->begin(), list->end());
  if (!moving.empty()) problems.push_back(join(moving) + (moving.size() == 1 ? " was" : " were") + " still moving");
  char tail[160];
  std::snprintf(tail, sizeof tail, " (%.1f s simulated at %.0f× real time)", r.simulated, r.real_time_factor);
  if (problems.empty()) {
    r.ok = true;
    r.message = "In the physics check, all " + std::to_string(n) + " placed object" + (n == 1 ? "" : "s") +
                " came to rest within " + mm_or_m(st.position_tol) + " and " + deg(st.angle_tol) +
                " of their planned poses" + tail + ".";
  } else {
    const std::size_t bad = fell.size() + tipped.size() + slid.size() + moving.size();
    r.message = "In the physics check, " + join(problems) + "; " +
                (bad == n ? std::string("none of the placed objects stands as planned")
                          : std::to_string(n - bad) + " of " + std::to_string(n) + " stand as planned") +
                tail + ".";
  }
  return r;
}

nlohmann::json result_to_json(const Result& result) {
  using nlohmann::json;
  json objects = json::array();
  for (const auto& o : result.objects) {
    objects.push_back({{"object", o.name},
                       {"verdict", to_string(o.verdict)},
                       {"position_error_m", std::round(o.position_error * 1e6) / 1e6},
                       {"angle_error_deg", std::round(rad_to_deg(o.angle_error) * 1e4) / 1e4},
                       {"speed_m_s", std::round(o.speed * 1e6) / 1e6},
                       {"mass_kg", std::round(o.mass * 1e4) / 1e4},
                       {"pose", pose_to_json(o.actual)}});
  }
  return {{"ok", result.ok},
          {"message", result.message},
          {"simulated_s", std::round(result.simulated * 1e3) / 1e3},
          {"wall_s", std::round(result.wall * 1e3) / 1e3},
          {"real_time_factor", std::round(result.real_time_factor * 10) / 10},
          {"warnings", result.warnings},
          {"tolerance", {{"position_m", result.position_tol}, {"angle_deg", std::round(rad_to_deg(result.angle_tol) * 1e4) / 1e4}}},
          {"worst", {{"position_error_m", std::round(result.worst_position * 1e6) / 1e6},
                     {"angle_error_deg", std::round(rad_to_deg(result.worst_angle) * 1e4) / 1e4}}},
          {"objects", std::move(objects)}};
}

}  // namespace mortar::sim
