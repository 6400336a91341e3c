#include "edge_qualifier.hpp"

namespace mortar::interpret::internal {

namespace {

// The words a clause may open with before its edge phrase ("and", "but", "all", "keeping it").
bool opener(const std::string& r) {
  return r == "and" || r == "but" || r == "," || r == "all" || r == "with" || r == "them" || r == "it" ||
         r == "keep" || r == "keeping" || r == "so" || r == "set" || r == "sitting" || r == "standing";
}

}  // namespace

bool only_qualifies_an_edge(const Analysis& a) {
  std::size_t i = 0;
  while (i < a.size() && opener(a.raw(i))) ++i;
  if (i >= a.size()) return false;
  const std::string& r = a.raw(i);
  const std::string& nx = a.raw(i + 1);
  const bool edge_phrase = r == "flush" || r == "butted" || r == "abutting" ||
                           ((r == "hard" || r == "tight" || r == "snug" || r == "right") &&
                            (nx == "against" || nx == "up" || nx == "to" || nx == "on")) ||
                           (r == "up" && nx == "against");
  if (!edge_phrase) return false;
  // the phrase names an edge or side of the surface, not another object to move
  return a.has_raw("edge") || a.has_raw("side") || a.has_raw("it") || a.has_raw("end");
}

}  // namespace mortar::interpret::internal
