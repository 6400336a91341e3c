#include <algorithm>
#include <cmath>
#include <optional>

#include "task_frame.hpp"
#include "task_parse.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;

namespace {

// "a 60 cm by 40 cm patch of pavers": two lengths joined by "by" or "x" are the area; the
// whole objects that fit in it, with the gap between them, give columns and rows.
struct Area {
  int columns = 0, rows = 0;
  std::size_t begin = 0, end = 0;
};
std::optional<Area> area_of(const TaskFrame& f, double gap) {
  const auto& ls = f.lengths;
  const auto of_type = f.a.index->of_type(f.type);
  if (of_type.empty()) return std::nullopt;
  const auto* o = f.a.index->scene().find(of_type.front());
  const auto& w = f.a.w();
  for (std::size_t k = 0; k < ls.size(); ++k) {
    // "45 by 35 cm": the first number takes the unit of the second
    const std::size_t b = ls[k].begin;
    if (b >= 2 && (f.a.at(b - 1) == "by" || f.a.at(b - 1) == "x") && w[b - 2].is_num && ls[k].end == b + 2 &&
        w[b].is_num && w[b].num > 0 && (k == 0 || ls[k - 1].end <= b - 2)) {
      Area out;
      const double first = w[b - 2].num * ls[k].metres / w[b].num;
      out.columns = static_cast<int>(std::floor((first + gap + 1e-9) / (o->size.x() + gap)));
      out.rows = static_cast<int>(std::floor((ls[k].metres + gap + 1e-9) / (o->size.y() + gap)));
      out.begin = b - 2;
      out.end = ls[k].end;
      return out;
    }
    if (k + 1 >= ls.size() || ls[k + 1].begin != ls[k].end + 1) continue;
    const std::string& join = f.a.at(ls[k].end);
    if (join != "by" && join != "x") continue;
    Area out;
    out.columns = static_cast<int>(std::floor((ls[k].metres + gap + 1e-9) / (o->size.x() + gap)));
    out.rows = static_cast<int>(std::floor((ls[k + 1].metres + gap + 1e-9) / (o->size.y() + gap)));
    out.begin = ls[k].begin;
    out.end = ls[k + 1].end;
    return out;
  }
  return std::nullopt;
}

}  // namespace

// GRID: rows and columns, gap, anchor.
Interpretation fill_grid(TaskFrame& f) {
  const Answer& ans = f.a.answer;
  const Analysis& a = f.a;
  auto& type = f.type;
  auto& lengths = f.lengths;
  auto& anchor = f.anchor;
  auto& c = f.c;
  auto& p = f.p;
  auto& available = f.available;
  auto& explicit_count = f.explicit_count;
  auto& conf = f.conf;
    p["object_type"] = type;
    int rows = c.rows, cols = c.columns;
    if (c.cross_a) {
      rows = c.cross_a;
      cols = c.cross_b;
    }
    if (ans.rows) rows = ans.rows, cols = ans.columns;
    int total = explicit_count ? explicit_count : c.total;
    const int pool = total ? total : available;
    if (rows && !cols && pool && pool % rows == 0) cols = pool / rows, conf -= 0.08;
    if (cols && !rows && pool && pool % cols == 0) rows = pool / cols, conf -= 0.08;
    if (!rows && !cols && pool) {
      const int r = static_cast<int>(std::lround(std::sqrt(pool)));
      if (r * r == pool) rows = cols = r, conf -= total ? 0.05 : 0.12;
    }
    std::optional<Area> area;
    if (!rows && !cols && (area = area_of(f, 0.02))) {
      if (area->rows < 1 || area->columns < 1)
        return refuse("Not one " + type + " fits in that area. Give a larger area, or a number of rows and columns.");
      rows = area->rows;
      cols = area->columns;
      p["gap_m"] = 0.02;
    }
    if (!rows || !cols) {
      return clarify("How many rows and columns should the grid have?", grid_choices(pool ? pool : 9));
    }
    if (rows > 100 || cols > 100) return refuse("A grid can have at most 100 rows and 100 columns.");
    p["rows"] = rows;
    p["columns"] = cols;
    for (const auto& l : lengths) {
      if (area && l.begin >= area->begin && l.end <= area->end) continue;  // the area, no gap
      if (l.metres > 0.5) return clarify("The gap between objects can be at most 0.5 m. What gap should I use?", {"2 cm", "5 cm"});
      p["gap_m"] = l.metres;
    }
    if (a.has_seq("no gap") || a.has_seq("no gaps") || a.has_raw("touching") || a.has_raw("tight"))
      p["gap_m"] = 0.0;
    if (anchor) p["anchor"] = anchor->anchor;
  return program(json::array({p}), conf);
}

}  // namespace mortar::interpret::internal
