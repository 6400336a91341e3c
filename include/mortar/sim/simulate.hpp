#pragma once
// The physics check (MuJoCo): the scene as a model — supports static, every object the plan
// moves a free body — and the arm following the planned trajectory as kinematic (mocap) bodies
// built from robot::RobotGeometry. Each object is carried kinematically from its grasp to its
// release (its contacts off meanwhile: the trajectory is collision-checked already) and then
// left to physics. After the last release the scene settles, is shaken gently (a sideways
// acceleration of Settings::disturbance in ±x and ±y, as a floor that is not perfectly still
// would do), and settles again; then every placed object must lie within 2 mm and 0.5° of its
// planned pose and be at rest. Objects that slid, tipped or fell are named in a sentence.
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "mortar/core/expected.hpp"
#include "mortar/execute/trajectory.hpp"
#include "mortar/plan/layout.hpp"
#include "mortar/scene/scene.hpp"

namespace mortar::sim {

struct Settings {
  double timestep = 0.004;        // [s]
  // Contact model: elliptic friction cones with a high impedance ratio keep a brick that is
  // pushed sideways (the shake) from creeping as MuJoCo's soft pyramidal cones let it.
  bool elliptic_cones = true;
  double impratio = 10.0;
  int noslip_iterations = 0;
  double settle = 1.0;            // [s] before and after the shake
  double disturbance = 0.1;       // [g] peak sideways acceleration of the shake (0: none)
  double shake = 0.5;             // [s] per direction (+x, −x, +y, −y), each a half sine
  double position_tol = 0.002;    // [m]
  double angle_tol = deg_to_rad(0.5);   // [rad] masonry: every brick within 0.5° of its plan
  double rest_speed = 0.005;      // [m/s] at rest below this …
  double rest_turn = deg_to_rad(2.0);   // [rad/s] … and this
  double friction = 0.7;          // sliding friction of every contact (clay, timber on steel/wood)
  // Density when the scene gives no mass and the material/type is not known [kg/m³].
  double default_density = 1000.0;
};

struct ObjectResult {
  enum class Verdict { kStands, kSlid, kTipped, kFell, kMoving };
  std::string name;
  Verdict verdict = Verdict::kStands;
  Pose planned = Pose::Identity();
  Pose actual = Pose::Identity();
  double position_error = 0.0;  // [m]
  double angle_error = 0.0;     // [rad]
  double speed = 0.0;           // [m/s]
  double turn_rate = 0.0;       // [rad/s]
  double mass = 0.0;            // [kg] as modelled
};
std::string to_string(ObjectResult::Verdict v);

struct Result {
  bool ok = false;
  std::string message;                 // one plain sentence either way
  std::vector<ObjectResult> objects;   // the placed objects, in placement order
  double simulated = 0.0;              // [s] simulated time
  double wall = 0.0;                   // [s] wall-clock time
  double real_time_factor = 0.0;       // simulated / wall
  int warnings = 0;                    // MuJoCo's counted numerical warnings
  double position_tol = 0.0;           // [m] the tolerance every object was held to …
  double angle_tol = 0.0;              // [rad] … and this
  double worst_position = 0.0;         // [m] the largest error of any placed object
  double worst_angle = 0.0;            // [rad]
};

// Runs the check. Errors only when the model cannot be built (kInternal, with MuJoCo's words).
Expected<Result> simulate(const scene::Scene& scene, const plan::Layout& layout,
                          const execute::Trajectory& trajectory, const Settings& settings = {});

// The MJCF text of the model simulate() builds (for inspection and tests).
std::string model_xml(const scene::Scene& scene, const plan::Layout& layout, const Settings& settings = {});

// Mass of a scene object as the model uses it: its `mass`, else its material's or type's density
// times its volume, else Settings::default_density [kg].
double object_mass(const scene::Object& o, const Settings& settings = {});

// {"ok", "message", "simulated_s", "wall_s", "real_time_factor", "warnings",
//  "tolerance": {"position_m", "angle_deg"}, "worst": {"position_error_m", "angle_error_deg"},
//  "objects": [...]}.
nlohmann::json result_to_json(const Result& result);

}  // namespace mortar::sim
