#include "positional.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include "mortar/core/words.hpp"

namespace mortar::interpret::internal {

namespace {

// Where `name` lies in the frame of what it stands on (the first support of another type down
// its chain, e.g. the table under a pile), else in the world.
Vec3 local_position(const scene::Scene& scene, const std::string& name) {
  const auto* o = scene.find(name);
  const Vec3 p = o->X_WO.translation();
  for (const auto& s : scene.support_chain(name)) {
    const auto* so = scene.find(s);
    if (so && lower_case(so->type) != lower_case(o->type)) return so->X_WO.inverse() * p;
  }
  return p;
}

}  // namespace

// Value to minimise for a positional key: left/right/front/back in the support's frame, top/
// bottom by height, closest/farthest by horizontal distance from the robot base.
double positional_value(const scene::Scene& scene, const std::string& name, const std::string& key) {
  const Vec3 p = local_position(scene, name);
  const Vec3 w = scene.find(name)->X_WO.translation();
  const Vec3 r = scene.robot().X_WB.translation();
  if (key == "left") return p.x();
  if (key == "right") return -p.x();
  if (key == "front") return p.y();
  if (key == "back") return -p.y();
  if (key == "bottom") return w.z();
  if (key == "top") return -w.z();
  if (key == "middle") return std::hypot(p.x(), p.y());  // nearest the centre of its support
  const double d = std::hypot(w.x() - r.x(), w.y() - r.y());
  return key == "closest" ? d : -d;
}

// The positional key a word names: "leftmost", "the left brick", "the closest", or "".
std::string positional_key(const Word& p, bool adjective_ok) {
  const std::string& r = p.raw;
  if (r == "leftmost") return "left";
  if (r == "rightmost") return "right";
  if (r == "frontmost" || r == "foremost") return "front";
  if (r == "backmost" || r == "rearmost" || r == "hindmost") return "back";
  if (r == "topmost" || r == "uppermost" || r == "highest") return "top";
  if (r == "lowest" || r == "bottommost" || r == "lowermost") return "bottom";
  if (r == "closest" || r == "nearest") return "closest";
  if (r == "middle" || r == "centre" || r == "center" || r == "central" || r == "midmost") return adjective_ok ? "middle" : "";
  if (r == "farthest" || r == "furthest" || r == "farthermost" || r == "furthermost") return "farthest";
  if (!adjective_ok) return "";
  if (p.w == "left" || p.w == "right" || p.w == "front" || p.w == "back" || p.w == "top" || p.w == "bottom")
    return p.w;
  return "";
}

// "(the blocks on the left half) of the sorting table": the words after "half" that name what
// the objects stand on, so the mention takes them in; returns the index past them.
std::size_t past_support_words(const scene::Scene& scene, const std::vector<Word>& w, std::size_t k,
                               const std::string& name) {
  if (k >= w.size() || w[k].w != "of") return k;
  std::size_t j = k + 1;
  if (j < w.size() && w[j].w == "the") ++j;
  const auto chain = scene.support_chain(name);
  if (chain.empty()) return k;
  const auto* sup = scene.find(chain.back());
  const std::string words = " " + lower_case(sup->label) + " " + lower_case(sup->type) + " " + lower_case(sup->name) + " ";
  const std::size_t start = j;
  while (j < w.size() && words.find(" " + w[j].w + " ") != std::string::npos) ++j;
  return j > start ? j : k;
}

// The objects of `names` at the extreme of every key in turn (ties within 1 cm kept), or the
// `count` most extreme by the first key when a count is given ("the two leftmost bricks").
std::vector<std::string> pick_extreme(const scene::Scene& scene, std::vector<std::string> names,
                                      const std::vector<std::string>& keys, int count) {
  if (names.empty() || keys.empty()) return names;
  if (count > 1) {
    std::stable_sort(names.begin(), names.end(), [&](const std::string& x, const std::string& y) {
      for (const auto& k : keys) {
        const double a = positional_value(scene, x, k), b = positional_value(scene, y, k);
        if (std::abs(a - b) > 0.01) return a < b;
      }
      return false;
    });
    if (static_cast<std::size_t>(count) < names.size()) names.resize(static_cast<std::size_t>(count));
    return names;
  }
  for (const auto& k : keys) {
    double best = 1e18;
    for (const auto& n : names) best = std::min(best, positional_value(scene, n, k));
    std::vector<std::string> keep;
    for (const auto& n : names) {
      if (positional_value(scene, n, k) <= best + 0.01) keep.push_back(n);
    }
    names = keep;
  }
  return names;
}

}  // namespace mortar::interpret::internal
