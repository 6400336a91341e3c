#include "position.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;

namespace {

std::string edge_side(const Analysis& a, std::size_t i) {
  const std::string& w = a.at(i);
  if (w == "left" || w == "right" || w == "front" || w == "back") return w;
  if (a.raw(i) == "rear" || a.raw(i) == "far") return "back";
  return "";
}

// A length that ends a few words before `at` ("5 cm in from the", "100 mm from the").
const Length* length_before(const Analysis& a, const std::vector<Length>& lengths, std::size_t at) {
  for (const auto& l : lengths) {
    if (l.end > at || l.end + 5 < at) continue;
    bool from = false;
    for (std::size_t k = l.end; k < at; ++k) from = from || a.raw(k) == "from" || a.raw(k) == "off";
    if (from) return &l;
  }
  return nullptr;
}

bool flush_before(const Analysis& a, std::size_t at) {
  for (std::size_t k = at > 5 ? at - 5 : 0; k < at; ++k) {
    const std::string& r = a.raw(k);
    if (r == "flush" || r == "against" || r == "touching" || r == "abutting" || r == "tight" || r == "close" ||
        r == "snug" || r == "hard" || r == "butted" || r == "hugging")
      return true;
  }
  return false;
}

void set_axis(json& pos, const std::string& side, double offset) {
  const bool x = side == "left" || side == "right";
  json e = {{"edge", side}};
  if (offset > 0) e["offset_m"] = offset;
  pos[x ? "x" : "y"] = e;
}

// "in the back left corner, 3 cm in from both edges" / "… from each side" / "… from the corner":
// the same clear gap from both edges of the corner named.
void both_edges_of_corner(const Analysis& a, const std::vector<Length>& lengths, PositionHit& hit) {
  const auto an = find_anchor(a);
  if (!an || an->anchor.size() < 7 || an->anchor.substr(an->anchor.size() - 7) != "_corner") return;
  const std::size_t u = an->anchor.find('_');
  const std::string fb = an->anchor.substr(0, u);
  const std::string lr = an->anchor.substr(u + 1, an->anchor.find('_', u + 1) - u - 1);
  for (std::size_t i = 1; i < a.size(); ++i) {
    const std::string& r = a.raw(i);
    const bool sides = a.at(i) == "edge" || a.at(i) == "side" || r == "edges" || r == "sides" || r == "walls";
    const bool pair = a.raw(i - 1) == "both" || a.raw(i - 1) == "each" || a.raw(i - 1) == "either" ||
                      (a.raw(i - 1) == "the" && (r == "edges" || r == "sides"));
    const bool corner = a.at(i) == "corner" && a.raw(i - 1) == "the" && i > an->end;
    if (!((sides && pair) || corner)) continue;
    const Length* l = length_before(a, lengths, i - 1);
    if (!l) continue;
    set_axis(hit.position, lr, l->metres);
    set_axis(hit.position, fb, l->metres);
    for (std::size_t k = l->begin; k < l->end; ++k) hit.length_words.push_back(k);
    return;
  }
}

}  // namespace

std::optional<PositionHit> read_position(const Analysis& a, const std::vector<Length>& lengths) {
  PositionHit hit;
  std::string last_edge;  // "parallel to the back edge, set 5 cm in from it"
  for (std::size_t i = 1; i < a.size(); ++i) {
    // "the left end of the bench": a long bench's ends are its left and right edges
    const bool end = a.raw(i) == "end" && (edge_side(a, i - 1) == "left" || edge_side(a, i - 1) == "right");
    if (a.at(i) != "edge" && a.at(i) != "side" && !end) continue;
    const std::string side = edge_side(a, i - 1);
    if (side.empty()) continue;
    if (a.at(i) == "side" && !flush_before(a, i - 1)) continue;  // "close to the back side": its edge
    last_edge = side;
    std::size_t at = i - 1;
    while (at > 0 && (a.at(at - 1) == "the" || a.w()[at - 1].possessive || a.in_mention[at - 1])) --at;
    if (const Length* l = length_before(a, lengths, at)) {
      set_axis(hit.position, side, l->metres);
      for (std::size_t k = l->begin; k < l->end; ++k) hit.length_words.push_back(k);
    } else if (flush_before(a, at)) {
      set_axis(hit.position, side, 0.0);
    }
  }
  for (std::size_t i = 1; i < a.size() && !last_edge.empty(); ++i) {  // "… in from it"
    if (!(a.raw(i) == "it" || a.raw(i) == "that") || a.raw(i - 1) != "from") continue;
    if (const Length* l = length_before(a, lengths, i)) {
      set_axis(hit.position, last_edge, l->metres);
      for (std::size_t k = l->begin; k < l->end; ++k) hit.length_words.push_back(k);
    }
  }
  both_edges_of_corner(a, lengths, hit);
  for (std::size_t i = 0; i < a.size(); ++i) {  // "centred left to right", "centred front to back"
    const std::string& r = a.raw(i);
    if (r != "centred" && r != "centered" && r != "centre" && r != "center") continue;
    if (a.has_seq("left to right") || a.has_seq("side to side")) hit.position["x"] = {{"edge", "center"}};
    if (a.has_seq("front to back") || a.has_seq("back to front")) hit.position["y"] = {{"edge", "center"}};
  }
  if (hit.position.empty()) return std::nullopt;
  return hit;
}

}  // namespace mortar::interpret::internal
