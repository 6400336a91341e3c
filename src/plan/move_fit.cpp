#include "move_fit.hpp"

#include <algorithm>
#include <cmath>

#include "surface.hpp"

namespace mortar::plan::internal {

namespace {

constexpr double kOverTol = 0.001;  // [m] beyond a table's edge still counts as on it (as the check)

// The table a placement finally stands on: its task's target when that stands on the floor
// (a brick on a brick has no edge of its own to go past), else nullptr.
const scene::Object* table_under(const Layout& layout, const Placement& p, const scene::Scene& scene) {
  if (p.task < 0 || static_cast<std::size_t>(p.task) >= layout.tasks.size()) return nullptr;
  const scene::Object* t = scene.find(layout.tasks[static_cast<std::size_t>(p.task)].target);
  if (!t || !scene.support_of(t->name).empty()) return nullptr;
  return t;
}

struct Overhang {
  double amount = 0;   // [m] the farthest any corner goes past an edge
  std::string edge;    // left, right, front, back (the table's own frame)
  std::string table;
  std::string object;  // the one that hangs farthest
  double room = 1e9;   // [m] how far the move may go before a corner leaves the top
};

// One placement's footprint against its table's top, after a shift `d_W` of `mag` metres.
void add_overhang(Overhang& o, const std::string& object, const Box& b, const scene::Object& table, const Vec3& d_W,
                  double mag) {
  const Surface s = top_surface(table);
  const Pose X_SW = s.X_WS.inverse();
  const Vec3 d_S = X_SW.linear() * d_W;
  const double h[2] = {s.half_x, s.half_y};
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      const Vec3 l = X_SW * (b.X_WB * Vec3(sx * b.half().x(), sy * b.half().y(), 0.0));
      for (int a = 0; a < 2; ++a) {
        const double over = std::abs(l[a]) - h[a];
        if (over > o.amount) {
          o.amount = over;
          o.edge = a == 0 ? (l.x() < 0 ? "left" : "right") : (l.y() < 0 ? "front" : "back");
          o.table = table.name;
          o.object = object;
        }
        const double start = l[a] - mag * d_S[a];  // where the corner stood before the move
        if (d_S[a] > 1e-9) o.room = std::min(o.room, (h[a] - start) / d_S[a]);
        if (d_S[a] < -1e-9) o.room = std::min(o.room, (-h[a] - start) / d_S[a]);
      }
    }
  }
}

}  // namespace

std::optional<Error> past_table_edge(const Layout& layout, const std::vector<std::size_t>& idx, const Vec3& shift_W,
                                     const std::string& what, const scene::Scene& scene) {
  const double mag = shift_W.norm();
  if (mag < 1e-9) return std::nullopt;
  const Vec3 d_W = shift_W / mag;
  Overhang o;
  for (std::size_t i : idx) {
    const Placement& p = layout.placements[i];
    const scene::Object* table = table_under(layout, p, scene);
    const scene::Object* obj = scene.find(p.object);
    if (table && obj) add_overhang(o, p.object, obj->box_at(p.X_W_to), *table, d_W, mag);
  }
  if (o.amount <= kOverTol) return std::nullopt;
  const double room = std::max(0.0, o.room - kEdgeMargin);
  const std::string way = room >= 0.01 ? "At most " + metres(room) + " that way keeps it on " + o.table + "."
                                       : "It stands at that edge already, so it cannot go that way.";
  // The object that hangs farthest is the subject, so the studio can point at it.
  return Error(ErrorCode::kInfeasible, "Moving " + what + " " + metres(mag) + " would take it past the " + o.edge +
                                           " edge and off " + o.table + ": " + o.object + " would hang " + metres(o.amount) +
                                           " over the " + o.edge + " edge of " + o.table + ". " + way)
      .about(o.object);
}

}  // namespace mortar::plan::internal
