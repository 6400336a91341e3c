#include "continue_ends.hpp"

#include <algorithm>
#include <cmath>

#include "supply.hpp"

namespace mortar::plan::internal {

namespace {

bool left_right(const Structure& st) { return st.along == primitives::Along::kLeftRight; }

// One object's extent along the run, as it is turned on the table.
double run_width(const Structure& st) {
  const double c = std::abs(std::cos(st.yaw)), s = std::abs(std::sin(st.yaw));
  return left_right(st) ? c * st.size.x() + s * st.size.y() : s * st.size.x() + c * st.size.y();
}

std::string edge_word(const Structure& st, bool start) {
  return left_right(st) ? (start ? "left" : "right") : (start ? "front" : "back");
}

struct EndFit {
  double overhang = 0.0;  // [m] past the table's edge (<= 0: it fits)
  int room = 0;           // how many more fit at that end
};

EndFit fit_at(const Structure& st, bool start, int add, const Surface& s) {
  const double half = (left_right(st) ? s.half_x : s.half_y) - kEdgeMargin;
  const double w = run_width(st) / 2;
  const double last = st.u0 + (st.per_layer() - 1) * st.pitch + std::max(st.bond_shift, 0.0);
  const double first = st.u0 + std::min(st.bond_shift, 0.0);
  const double edge = start ? first - w + half : half - (last + w);  // free length at that end
  EndFit f;
  f.overhang = add * st.pitch - edge;
  f.room = std::max(0, static_cast<int>(std::floor(edge / st.pitch + 1e-6)));
  return f;
}

// The structure's length with `add` more at each end in `e`.
double length_with(const Structure& st, int add, const Ends& e) {
  const int n = st.per_layer() + add * (e.start + e.far);
  return (n - 1) * st.pitch + std::abs(st.bond_shift) + run_width(st);
}

std::string n_of(int n, const std::string& word) { return std::to_string(n) + " " + plural(word, n); }

// `asked`: the ends tried; `each`: both of them take `add` (else either would, and neither fits).
Error no_room(const Structure& st, int add, const Surface& s, const Ends& asked, bool each) {
  std::string why;
  for (bool start : {true, false}) {
    if (!(start ? asked.start : asked.far)) continue;
    const EndFit f = fit_at(st, start, add, s);
    if (f.overhang <= 1e-6) continue;
    if (!why.empty()) why += ", and ";
    why += "at the " + edge_word(st, start) + " end it would hang " + metres(f.overhang) + " over the " +
           edge_word(st, start) + " edge";
  }
  std::string room;
  for (bool start : {true, false}) {
    const int r = fit_at(st, start, add, s).room;
    if (r > 0) room += std::string(room.empty() ? "" : " and ") + n_of(r, st.type) + " at the " + edge_word(st, start) + " end";
  }
  const bool both = each && asked.start && asked.far;
  return Error(ErrorCode::kInfeasible,
               std::to_string(add) + " more " + plural(st.type, add) + (both ? " at each end" : "") + " would make the " + st.noun() + " on " +
                   st.support + " " + metres(length_with(st, add, both ? asked : Ends{false, true})) + " long: " + why + " of " + st.support +
                   ". " + (room.empty() ? "There is no room for another " + st.type + " at either end."
                                        : "There is room for " + room + "."))
      .about(st.support);
}

}  // namespace

Expected<Ends> ends_to_grow(const primitives::Continue& c, const Structure& st, int add, const Surface& s) {
  if (st.pitch <= 0) return Ends{false, true};
  Ends e;
  const std::string& w = c.end;
  if (w == "both") {
    e = {true, true};
  } else if (w == "left" || w == "right" || w == "front" || w == "back") {
    const bool lr_word = w == "left" || w == "right";
    if (lr_word != left_right(st)) {
      return Error(ErrorCode::kInfeasible, "The " + st.noun() + " on " + st.support + " runs " +
                                               (left_right(st) ? "left to right" : "front to back") +
                                               ", so it has no " + w + " end. Say its " + edge_word(st, true) +
                                               " or its " + edge_word(st, false) + " end.")
          .about(st.support);
    }
    e.start = w == "left" || w == "front";
    e.far = !e.start;
  } else {
    // no end said: the far one, or the other one when only that one has room
    if (fit_at(st, false, add, s).overhang <= 1e-6) return Ends{false, true};
    if (fit_at(st, true, add, s).overhang <= 1e-6) return Ends{true, false};
    return no_room(st, add, s, Ends{true, true}, false);
  }
  const bool fits = (!e.start || fit_at(st, true, add, s).overhang <= 1e-6) &&
                    (!e.far || fit_at(st, false, add, s).overhang <= 1e-6);
  if (!fits) return no_room(st, add, s, e, true);
  return e;
}

}  // namespace mortar::plan::internal
