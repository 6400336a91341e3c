#include "beyond_reach.hpp"

#include <algorithm>
#include <cstdio>

namespace mortar::interpret::internal {

namespace {

bool names_robot(const std::string& w) { return w == "robot" || w == "arm" || w == "you" || w == "base"; }

// Words that put a place at a distance from something: "behind", "in front of", "left of",
// "away from", "beyond".
bool relation_word(const std::string& w) {
  return w == "behind" || w == "front" || w == "left" || w == "right" || w == "from" || w == "away" ||
         w == "beyond" || w == "past" || w == "beside" || w == "back" || w == "ahead" || w == "of";
}

std::string metres_text(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f m", m);
  return buf;
}

}  // namespace

std::optional<Interpretation> beyond_reach(const Analysis& a) {
  if (!a.index) return std::nullopt;
  const double reach = a.index->scene().robot_model().reach();
  for (const Length& l : find_lengths(a.w())) {
    if (l.metres <= reach) continue;
    // "<length> behind the robot": a relation word, then the robot, within a few words
    bool related = false;
    const std::size_t stop = std::min(a.size(), l.end + 5);
    for (std::size_t j = l.end; j < stop; ++j) {
      const std::string& w = a.raw(j);
      if (names_robot(w)) {
        if (!related) break;
        std::string place;
        for (std::size_t k = l.end; k <= j; ++k) place += " " + a.raw(k);
        const std::string offer = or_list(a.index->supports());
        return refuse("The robot cannot reach a place " + metres_text(l.metres) + place + ": its arm reaches only " +
                      metres_text(reach) + " from its base." +
                      (offer.empty() ? std::string() : " Choose a place within reach, on " + offer + "."));
      }
      related = related || relation_word(w);
      if (!relation_word(w) && w != "the" && w != "to" && w != "in" && w != "of" && w != "my") break;
    }
  }
  return std::nullopt;
}

}  // namespace mortar::interpret::internal
