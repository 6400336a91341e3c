// Verifies the masons' bonds of issue 14 against their geometry on examples/scenes/masonry_yard.json:
// running bond with half bricks flush at both ends of every course (nothing overhangs), head
// joints as asked, an L-corner whose courses interlock, a door opening of the width asked under a
// lintel with a bearing each side, English bond one brick length thick with queen closers; cut
// pieces found by their size, not their names; and the refusals, in words, when the supply lacks them.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>

#include "plan_fixture.hpp"

namespace mortar::plan::testing {
namespace {

struct Laid {
  std::string name;
  Box box;
};

std::vector<Laid> laid(const Layout& l, const scene::Scene& s) {
  std::vector<Laid> out;
  for (const auto& p : l.placements) out.push_back({p.object, s.find(p.object)->box_at(p.X_W_to)});
  return out;
}

// Courses by the bottom height of their pieces [mm].
std::map<long, std::vector<Laid>> courses(const std::vector<Laid>& v) {
  std::map<long, std::vector<Laid>> c;
  for (const auto& q : v) c[std::lround(q.box.bottom_z() * 1000)].push_back(q);
  return c;
}

// The extent of a box along world axis `ax` (0 = x, 1 = y).
std::pair<double, double> span(const Box& b, int ax) {
  double lo = 1e9, hi = -1e9;
  for (int sx : {-1, 1}) {
    for (int sy : {-1, 1}) {
      const Vec3 p = b.X_WB * Vec3(sx * b.half().x(), sy * b.half().y(), 0);
      lo = std::min(lo, p[ax]);
      hi = std::max(hi, p[ax]);
    }
  }
  return {lo, hi};
}

// The build table runs along world −y (its left edge is at +y): the wall's axis is world y.
constexpr int kAlong = 1;

TEST(Masonry, RunningBondWithHalvesIsFlushAtBothEnds) {
  const auto s = load("masonry_yard.json");
  auto l = apply({}, R"([{"op":"WALL","target":"Build_Table","layers":5,"per_layer":4,"bond":"running","joint_gap_m":0.01}])", s);
  ASSERT_TRUE(l) << l.error().message();
  ASSERT_EQ(l->placements.size(), 22u);
  const auto c = courses(laid(*l, s));
  ASSERT_EQ(c.size(), 5u);
  std::optional<std::pair<double, double>> ends;
  int k = 0;
  for (const auto& [z, pieces] : c) {
    double lo = 1e9, hi = -1e9;
    int halves = 0;
    for (const auto& q : pieces) {
      const auto sp = span(q.box, kAlong);
      lo = std::min(lo, sp.first);
      hi = std::max(hi, sp.second);
      if (sp.second - sp.first < 0.15) ++halves;
    }
    if (!ends) ends.emplace(lo, hi);
    EXPECT_NEAR(lo, ends->first, 0.001) << "course " << k << " does not end flush";
    EXPECT_NEAR(hi, ends->second, 0.001) << "course " << k << " overhangs or falls short";
    EXPECT_EQ(halves, k % 2 == 1 ? 2 : 0) << "course " << k;
    // head joints: 10 mm asked, the courses close within the adjustment allowed
    std::vector<std::pair<double, double>> spans;
    for (const auto& q : pieces) spans.push_back(span(q.box, kAlong));
    std::sort(spans.begin(), spans.end());
    for (std::size_t i = 1; i < spans.size(); ++i) {
      EXPECT_NEAR(spans[i].first - spans[i - 1].second, 0.01, 0.0051) << "course " << k << " joint " << i;
    }
    ++k;
  }
}

TEST(Masonry, LCornerCoursesInterlock) {
  const auto s = load("masonry_yard.json");
  auto l = apply({}, R"([{"op":"WALL","target":"Build_Table","layers":4,"per_layer":4,"bond":"running","joint_gap_m":0.01,"corner":{"return_per_layer":3}}])", s);
  ASSERT_TRUE(l) << l.error().message();
  ASSERT_EQ(l->placements.size(), 28u);
  // The brick over the outer corner runs along the wall in one course and along the return
  // in the next: alternate courses run through the corner.
  const auto c = courses(laid(*l, s));
  std::vector<bool> along;
  double corner_y = -1e9;  // the wall's left end: +y on this table
  for (const auto& q : c.begin()->second) corner_y = std::max(corner_y, span(q.box, kAlong).second);
  for (const auto& [z, pieces] : c) {
    auto it = std::max_element(pieces.begin(), pieces.end(), [](const Laid& a, const Laid& b) {
      return span(a.box, kAlong).second < span(b.box, kAlong).second;
    });
    EXPECT_NEAR(span(it->box, kAlong).second, corner_y, 0.001);
    along.push_back(span(it->box, kAlong).second - span(it->box, kAlong).first > 0.15);
  }
  ASSERT_EQ(along.size(), 4u);
  for (std::size_t i = 1; i < along.size(); ++i) EXPECT_NE(along[i], along[i - 1]) << "course " << i;
}

TEST(Masonry, DoorOpeningUnderALintel) {
  const auto s = load("masonry_yard.json");
  auto l = apply({}, R"([{"op":"WALL","target":"Build_Table","layers":5,"per_layer":8,"bond":"running","joint_gap_m":0.01,"opening":{"width_m":0.9}}])", s);
  ASSERT_TRUE(l) << l.error().message();
  const auto v = laid(*l, s);
  auto lin = std::find_if(v.begin(), v.end(), [](const Laid& q) { return q.name == "lintel_1"; });
  ASSERT_NE(lin, v.end());
  EXPECT_NEAR(lin->box.bottom_z(), 0.75 + 3 * 0.065, 0.001);
  const auto lsp = span(lin->box, kAlong);
  const double mid = (lsp.first + lsp.second) / 2;
  const auto c = courses(v);
  int k = 0;
  for (const auto& [z, pieces] : c) {
    if (k < 3) {
      // the clear gap around the middle is the opening asked
      double left = -1e9, right = 1e9;
      for (const auto& q : pieces) {
        const auto sp = span(q.box, kAlong);
        if (sp.second <= mid) left = std::max(left, sp.second);
        if (sp.first >= mid) right = std::min(right, sp.first);
      }
      EXPECT_NEAR(right - left, 0.9, 0.001) << "course " << k;
      EXPECT_GE(left - lsp.first, 0.1 - 1e-6) << "the lintel bears less than 100 mm";
      EXPECT_GE(lsp.second - right, 0.1 - 1e-6);
    }
    ++k;
  }
}

TEST(Masonry, EnglishBondIsOneBrickThickWithClosers) {
  const auto s = load("masonry_yard.json");
  auto l = apply({}, R"([{"op":"WALL","target":"Build_Table","layers":4,"per_layer":4,"bond":"english","joint_gap_m":0.01}])", s);
  ASSERT_TRUE(l) << l.error().message();
  const auto v = laid(*l, s);
  EXPECT_EQ(std::count_if(v.begin(), v.end(), [](const Laid& q) { return q.name.rfind("closer_", 0) == 0; }), 4);
  double lo = 1e9, hi = -1e9;
  for (const auto& q : v) {
    const auto sp = span(q.box, 0);
    lo = std::min(lo, sp.first);
    hi = std::max(hi, sp.second);
  }
  EXPECT_NEAR(hi - lo, 0.215, 0.001) << "an English-bond wall is a brick length thick";
}

TEST(Masonry, CutPiecesAreFoundBySizeNotName) {
  std::ifstream in(mortar::testing::source_path("examples/scenes/masonry_yard.json"));
  nlohmann::json j = nlohmann::json::parse(in);
  for (auto& o : j["objects"]) {
    const std::string n = o["name"];
    if (n.rfind("half_", 0) == 0) {
      o["name"] = "piece_" + n.substr(5);
      o.erase("label");
    }
  }
  Diagnostics d;
  auto s = scene::parse_scene(j, d);
  ASSERT_TRUE(s) << d.joined();
  auto l = apply({}, R"([{"op":"WALL","target":"Build_Table","layers":2,"per_layer":3,"bond":"running","joint_gap_m":0.01}])", *s);
  ASSERT_TRUE(l) << l.error().message();
  const auto v = laid(*l, *s);
  EXPECT_EQ(std::count_if(v.begin(), v.end(), [](const Laid& q) { return q.name.rfind("piece_", 0) == 0; }), 2);
}

TEST(Masonry, WithoutCutBricksOrALintelItSaysSo) {
  const auto s = load("brick_wall.json");
  auto run = apply({}, R"([{"op":"WALL","source":"Table_1","target":"Table_2","layers":3,"per_layer":3,"bond":"running"}])", s);
  ASSERT_FALSE(run);
  EXPECT_NE(run.error().message().find("half bricks"), std::string::npos) << run.error().message();
  EXPECT_NE(run.error().message().find("stack bond instead"), std::string::npos) << run.error().message();
  auto door = apply({}, R"([{"op":"WALL","source":"Table_1","target":"Table_2","layers":3,"per_layer":3,"opening":{"width_m":0.3}}])", s);
  ASSERT_FALSE(door);
  EXPECT_NE(door.error().message().find("needs a lintel over it"), std::string::npos) << door.error().message();
  auto stack = apply({}, R"([{"op":"WALL","source":"Table_1","target":"Table_2","layers":3,"per_layer":3,"bond":"stack"}])", s);
  EXPECT_TRUE(stack) << stack.error().message();
  auto bed = apply({}, R"([{"op":"WALL","source":"Table_1","target":"Table_2","layers":3,"per_layer":3,"bed_joint_m":0.01}])", s);
  ASSERT_FALSE(bed);
  EXPECT_NE(bed.error().message().find("bed joint"), std::string::npos);
}

}  // namespace
}  // namespace mortar::plan::testing
