#include "compass_corner.hpp"

namespace mortar::interpret::internal {

namespace {

// The world direction of "north-east", "south west", "northeast" … before "corner"; zero if none.
Vec3 compass_of_corner(const Analysis& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.at(i) != "corner") continue;
    Vec3 d = Vec3::Zero();
    for (std::size_t k = i; k > 0 && k + 4 > i; --k) {
      const std::string r = a.raw(k - 1) + " " + a.at(k - 1);  // "north east" is merged into one word
      auto has = [&](const char* w) { return r.find(w) != std::string::npos; };
      if (has("north")) d.y() = 1;
      if (has("south")) d.y() = -1;
      if (has("east")) d.x() = 1;
      if (has("west")) d.x() = -1;
    }
    if (d.x() != 0 && d.y() != 0) return d;
  }
  return Vec3::Zero();
}

}  // namespace

void anchor_compass_corner(const TaskFrame& f, Interpretation& r) {
  if (r.kind != Interpretation::Kind::kProgram) return;
  const Vec3 d = compass_of_corner(f.a);
  if (d.isZero()) return;
  for (auto& p : r.primitives) {
    const std::string target = p.value("target", "");
    const auto* t = target.empty() ? nullptr : f.a.index->scene().find(target);
    if (!t || p.contains("on_top_of") || p.contains("beside")) continue;
    const Mat3 R = t->X_WO.linear();
    const std::string lr = d.dot(R.col(0)) > 0 ? "right" : "left";
    const std::string fb = d.dot(R.col(1)) > 0 ? "back" : "front";
    p["anchor"] = fb + "_" + lr + "_corner";
    return;
  }
}

}  // namespace mortar::interpret::internal
