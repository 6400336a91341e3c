#include "masonry_words.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace mortar::interpret::internal {

namespace {

using nlohmann::json;

bool raw_is(const Analysis& a, std::size_t k, std::initializer_list<std::string_view> ws) {
  for (auto w : ws) {
    if (a.raw(k) == w || a.at(k) == w) return true;
  }
  return false;
}

// Index of the first word (raw or canonical) among `ws`, or size().
std::size_t find_any(const Analysis& a, std::initializer_list<std::string_view> ws, std::size_t from = 0) {
  for (std::size_t k = from; k < a.size(); ++k) {
    if (raw_is(a, k, ws)) return k;
  }
  return a.size();
}

bool starts_with(const std::string& s, std::string_view p) { return s.rfind(p, 0) == 0; }

// "half bricks", "halves", "half bats", "cut bricks", "queen closers": the cut pieces of a bond.
bool says_cut_pieces(const Analysis& a) {
  for (std::size_t k = 0; k < a.size(); ++k) {
    const std::string& r = a.raw(k);
    if (r == "halves" || r == "half-bricks" || r == "halfs" || starts_with(r, "half-bat") || r == "bats" ||
        starts_with(r, "closer"))
      return true;
    if ((r == "half" || r == "cut") && k + 1 < a.size() &&
        (starts_with(a.raw(k + 1), "brick") || starts_with(a.raw(k + 1), "bat") || a.at(k + 1) == "brick"))
      return true;
  }
  return false;
}

bool says_l_shape(const Analysis& a) {
  for (std::size_t k = 0; k < a.size(); ++k) {
    const std::string& r = a.raw(k);
    if (r == "l-shaped" || r == "l-shape" || r == "l-wall" || r == "ell" || r == "l-shaped," || r == "corner" ||
        r == "return" || r == "l-corner")
      return true;
    if (r == "l" && k + 1 < a.size() && raw_is(a, k + 1, {"shaped", "shape", "wall", "corner"})) return true;
  }
  return false;
}

// The number of bricks in the return leg: "3 in the return", "a return of 3", "3 going back",
// "3 on the short leg", "3 round the corner".
std::optional<std::size_t> return_count_at(const Analysis& a) {
  for (std::size_t k = 2; k < a.size(); ++k) {
    if (a.w()[k].is_num && raw_is(a, k - 1, {"of"}) && raw_is(a, k - 2, {"return", "leg"})) return k;
  }
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (!a.w()[k].is_num) continue;
    if (raw_is(a, k + 1, {"course", "courses", "layer", "layers", "m", "mm", "cm", "high"})) continue;
    for (std::size_t j = k + 1; j < a.size() && j <= k + 5; ++j) {
      // another number, "along", "and", "with" between: the number belongs to something else
      if (a.w()[j].is_num || raw_is(a, j, {"along", "and", "with", "long", "course", "courses", "layer", "layers"})) break;
      if (raw_is(a, j, {"return", "returns", "leg", "back", "round", "around"})) return k;
    }
  }
  return std::nullopt;
}

bool says_opening(const Analysis& a) {
  return find_any(a, {"opening", "door", "doorway", "window", "gap", "hole", "passage"}) < a.size();
}

}  // namespace

bool says_masonry(const Analysis& a) {
  return a.has_raw("english") || a.has_raw("flemish") || a.has_raw("stretcher") || a.has_raw("running") ||
         a.has_raw("staggered") || a.has_seq("half bond") || says_cut_pieces(a) || says_l_shape(a) || says_opening(a);
}

std::optional<Interpretation> read_masonry(TaskFrame& f) {
  const Analysis& a = f.a;
  json& p = f.p;
  if (a.has_raw("english")) p["bond"] = "english";
  else if (a.has_raw("flemish")) p["bond"] = "flemish";
  else if (a.has_raw("stretcher") || a.has_raw("stretchers") || says_cut_pieces(a)) p["bond"] = "running";
  if (says_l_shape(a)) {
    json corner = json::object();
    if (auto k = return_count_at(a)) {
      corner["return_per_layer"] = static_cast<int>(a.w()[*k].num);
      // the return's number is no count of the wall's own
      if (f.c.per_layer == static_cast<int>(a.w()[*k].num) && f.c.cross_a == 0) f.c.per_layer = 0;
      if (f.c.total == static_cast<int>(a.w()[*k].num)) f.c.total = 0;
    } else if (f.c.cross_a && f.c.cross_b) {
      // "an L of 4 by 3": along, then the return
      corner["return_per_layer"] = f.c.cross_b;
      if (!f.c.per_layer) f.c.per_layer = f.c.cross_a;
      f.c.cross_a = f.c.cross_b = 0;
    }
    // "4 along (the front)", "4 on the long leg": the main leg's count
    for (std::size_t k = 0; k + 1 < a.size(); ++k) {
      if (!a.w()[k].is_num) continue;
      const std::size_t j = raw_is(a, k + 1, {"brick", "bricks", "block", "blocks"}) ? k + 2 : k + 1;
      if (j < a.size() && raw_is(a, j, {"along", "long", "front", "main"})) {
        f.c.per_layer = static_cast<int>(a.w()[k].num);
        break;
      }
    }
    if (a.has_seq("right end") || a.has_seq("right corner") || a.has_seq("to the right") || a.has_seq("on the right"))
      corner["at"] = "right";
    if (!corner.contains("return_per_layer")) {
      if (f.c.per_layer) corner["return_per_layer"] = std::max(2, f.c.per_layer);
      else return clarify("How many bricks a course should the return leg of the L have (the corner brick included)?",
                          {"3 in the return", "4 in the return"});
    }
    p["corner"] = corner;
    if (!p.contains("bond")) p["bond"] = "running";
  }
  if (says_opening(a)) {
    std::optional<double> width, height;
    std::vector<Length> rest;
    for (const auto& l : f.lengths) {
      // a joint is a few millimetres; an opening's measures are tens of centimetres or more
      if (l.metres < 0.1) {
        rest.push_back(l);
        continue;
      }
      const bool tall = l.end < a.size() && raw_is(a, l.end, {"high", "tall", "height"});
      const bool wide = l.end < a.size() && raw_is(a, l.end, {"wide", "width", "across"});
      const bool near_opening = f.near_word(l, {"opening", "door", "doorway", "window", "gap", "hole", "passage", "wide"}, 4);
      if (!near_opening && !wide) {
        rest.push_back(l);
        continue;
      }
      if (tall && !height) height = l.metres;
      else if (!width) width = l.metres;
      else if (!height) height = l.metres;
      else rest.push_back(l);
    }
    if (!width) {
      return clarify("How wide should the opening be?", {"a 0.9 m opening", "a 0.5 m opening"});
    }
    f.lengths = rest;
    json o = {{"width_m", *width}};
    if (height) o["height_m"] = *height;
    p["opening"] = o;
    if (!p.contains("bond")) p["bond"] = "running";
    // "a lintel over it": the lintel is part of the wall, not the kind of brick it is built of
    if (p.value("object_type", "") == "lintel" || p.value("object_type", "") == "lintels") {
      p.erase("object_type");
      p.erase("source");
    }
  }
  // Masons' cut bricks are cut for a 10 mm joint: that is the joint unless one is said.
  if (p.contains("bond") && !p.contains("joint_gap_m")) p["joint_gap_m"] = 0.01;
  return std::nullopt;
}

}  // namespace mortar::interpret::internal
