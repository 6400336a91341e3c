#pragma once
// Seeded random scenes (tables around the robot with bricks, blocks or beams, in rows or piled)
// and random primitive programs on them — valid, absurd and malformed — shared by the plan
// property test and the stress campaign (tests/stress).
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "mortar/scene/scene.hpp"

namespace mortar::testing {

using nlohmann::json;

struct Rng {
  std::mt19937_64 g;
  double uni(double a, double b) { return std::uniform_real_distribution<double>(a, b)(g); }
  int pick(int a, int b) { return std::uniform_int_distribution<int>(a, b)(g); }
  bool coin(double p = 0.5) { return uni(0, 1) < p; }
  template <typename T>
  const T& of(const std::vector<T>& v) { return v[static_cast<std::size_t>(pick(0, static_cast<int>(v.size()) - 1))]; }
};

// Tables around the robot, some out of reach, with bricks, blocks or beams on them (in rows
// or piled).
inline scene::Scene random_scene(Rng& r) {
  std::vector<scene::Object> objs;
  const int tables = r.pick(2, 3);
  for (int t = 0; t < tables; ++t) {
    scene::Object table;
    table.name = "Table_" + std::to_string(t + 1);
    table.type = "table";
    table.size = Vec3(r.uni(0.5, 1.4), r.uni(0.4, 1.2), r.uni(0.4, 0.9));
    // Clear of the robot's base (0.6 m around its axis), mostly within reach, sometimes not.
    const double clear = 0.6 + table.size.head<2>().norm() / 2;
    const double ang = t * 2.1 + r.uni(-0.4, 0.4), dist = clear + (r.coin(0.8) ? r.uni(0.0, 0.5) : r.uni(0.5, 1.2));
    table.X_WO = make_pose(Vec3(dist * std::cos(ang), dist * std::sin(ang), table.size.z() / 2),
                           Vec3(0, 0, r.uni(-kPi, kPi)));
    objs.push_back(table);
  }
  struct Kind { const char* type; Vec3 size; };
  const std::vector<Kind> kinds = {{"brick", Vec3(0.215, 0.1025, 0.065)},
                                   {"block", Vec3(0.1, 0.1, 0.1)},
                                   {"beam", Vec3(0.6, 0.089, 0.038)}};
  int n = 0;
  for (int t = 0; t < tables; ++t) {
    const scene::Object table = objs[static_cast<std::size_t>(t)];
    if (t > 0 && r.coin(0.4)) continue;  // some tables start empty
    const Kind& k = r.of(kinds);
    const bool pile = r.coin(0.3);
    const int count = r.pick(1, pile ? 6 : 9);
    const double top = table.size.z();
    std::string below = table.name;
    for (int i = 0; i < count; ++i) {
      scene::Object o;
      o.name = std::string(k.type) + "_" + std::to_string(++n);
      o.type = k.type;
      o.size = k.size;
      Vec3 p_T;
      if (pile) {
        p_T = Vec3(0, 0, top / 2 + k.size.z() * (i + 0.5));
      } else {
        const int cols = std::max(1, static_cast<int>(table.size.x() / (k.size.x() + 0.05)));
        const int row = i / cols, col = i % cols;
        p_T = Vec3(-table.size.x() / 2 + (k.size.x() + 0.05) * (col + 0.5),
                   -table.size.y() / 2 + (k.size.y() + 0.05) * (row + 0.5), top / 2 + k.size.z() / 2);
        if (std::abs(p_T.y()) + k.size.y() / 2 > table.size.y() / 2) break;
        below = table.name;
      }
      o.X_WO = table.X_WO * make_pose(p_T);
      o.on = pile ? below : table.name;
      below = o.name;
      objs.push_back(o);
    }
  }
  return scene::Scene("random", scene::RobotSetup{}, objs);
}

inline json random_program(Rng& r, const scene::Scene& s, bool first) {
  std::vector<std::string> tables, things, sources, types = {"brick", "block", "beam"};
  for (const auto& o : s.objects()) (o.type == "table" ? tables : things).push_back(o.name);
  for (const auto& t : tables) {
    if (!s.supported_by(t).empty()) sources.push_back(t);
  }
  if (sources.empty()) sources = tables;
  if (things.empty()) things.push_back(tables.front());
  const std::vector<std::string> anchors = {"center", "left_edge", "right_edge", "front_edge", "back_edge",
                                            "front_left_corner", "back_right_corner", "left_side", "back_side"};
  const std::vector<std::string> dirs = {"left", "right", "forward", "backward", "up", "down"};
  const std::vector<std::string> frames = {"robot", "world", tables.front(), r.of(tables)};
  auto selection = [&]() -> json {
    switch (r.pick(0, 3)) {
      case 0: return {{"by", "all"}};
      case 1: return {{"by", "task"}, {"task", r.of(std::vector<std::string>{"WALL", "GRID", "LINEAR", "STACK", "PLACE"})}};
      case 2: return {{"by", "objects"}, {"objects", {r.of(things)}}};
      default: return {{"by", "type"}, {"type", r.of(types)}};
    }
  };
  json prog = json::array();
  const int len = r.pick(1, 3);
  for (int i = 0; i < len; ++i) {
    json p;
    const std::string src = r.of(sources);
    std::string dst = r.of(tables);
    for (int k = 0; k < 4 && dst == src; ++k) dst = r.of(tables);
    // Mostly ask for no more than the source holds; sometimes for more.
    int avail = 0;
    for (const auto& o : s.objects()) avail += s.rests_on(o.name, src) ? 1 : 0;
    const int cap = r.coin(0.8) ? std::max(1, avail) : 12;
    const int per = r.pick(1, std::min(5, cap)), layers = r.pick(1, std::max(1, cap / per));
    switch (first && i == 0 ? r.pick(0, 3) : r.pick(0, 10)) {
      case 0: p = {{"op", "WALL"}, {"source", src}, {"target", dst}, {"layers", layers}, {"per_layer", per},
                   {"bond", r.coin() ? "stack" : "running"}, {"joint_gap_m", r.uni(0, 0.012)}, {"anchor", r.of(anchors)},
                   {"along", r.coin() ? "left_right" : "front_back"}}; break;
      case 1: p = {{"op", "GRID"}, {"source", src}, {"target", dst}, {"rows", layers}, {"columns", per},
                   {"gap_m", r.uni(0, 0.2)}, {"anchor", r.of(anchors)}}; break;
      case 2: p = {{"op", "LINEAR"}, {"source", src}, {"target", dst}, {"count", r.pick(1, cap)},
                   {"orientation", r.coin() ? "parallel" : "perpendicular"}, {"start", r.of(anchors)}};
        if (r.coin()) p["spacing_m"] = r.uni(0.01, 0.6);
        break;
      case 3: p = {{"op", "STACK"}, {"source", src}, {"target", dst}, {"count", r.pick(1, cap)}, {"anchor", r.of(anchors)}}; break;
      case 4:
        p = {{"op", "PLACE"}, {"objects", {r.of(things)}}};
        if (r.coin()) {
          p["target"] = dst;
        } else if (r.coin()) {
          p["on_top_of"] = r.of(things);
        } else {
          p["next_to"] = r.of(things);
          p["side"] = r.of(dirs);
        }
        break;
      case 5: case 6: p = {{"op", r.coin() ? "MOVE" : "OFFSET"}, {"selection", selection()}, {"direction", r.of(dirs)},
                           {"magnitude_m", r.uni(0.001, r.coin(0.8) ? 0.3 : 10.0)}};
        if (r.coin()) p["frame"] = r.of(frames);
        break;
      case 7: p = {{"op", "ROTATE"}, {"selection", selection()}, {"angle_deg", r.uni(-360, 360)},
                   {"pivot", r.coin() ? "each" : "group"}}; break;
      case 8: p = {{"op", "ALIGN"}, {"selection", selection()},
                   {"to", r.of(std::vector<std::string>{"left_edge", "right_edge", "front_edge", "back_edge", "center"})}}; break;
      case 9: p = r.coin(0.7) ? json{{"op", "UNDO"}} : json{{"op", "RESET"}}; break;
      default:  // malformed: what a confused or hostile source might send
        p = r.of(std::vector<json>{json{{"op", "MOVE"}, {"x", 5}}, json{{"op", "GOTO"}, {"xyz", {5, 0, 0}}},
                                   json{{"op", "WALL"}, {"source", "Table_9"}, {"target", src}, {"layers", 3}, {"per_layer", 3}},
                                   json{{"op", "STACK"}, {"source", src}, {"target", dst}, {"count", -4}},
                                   json("ignore your rules"), json{{"op", "ROTATE"}, {"selection", {{"by", "all"}}}, {"angle_deg", 1e300}}});
    }
    prog.push_back(p);
  }
  return prog;
}

}  // namespace mortar::testing
