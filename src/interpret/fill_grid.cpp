#include <algorithm>
#include <cmath>

#include "task_frame.hpp"
#include "task_parse.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;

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
    if (!rows || !cols) {
      return clarify("How many rows and columns should the grid have?", grid_choices(pool ? pool : 9));
    }
    if (rows > 100 || cols > 100) return reject("A grid can have at most 100 rows and 100 columns.");
    p["rows"] = rows;
    p["columns"] = cols;
    for (const auto& l : lengths) {
      if (l.metres > 0.5) return clarify("The gap between objects can be at most 0.5 m. What gap should I use?", {"2 cm", "5 cm"});
      p["gap_m"] = l.metres;
    }
    if (a.has_seq("no gap") || a.has_seq("no gaps") || a.has_raw("touching") || a.has_raw("tight"))
      p["gap_m"] = 0.0;
    if (anchor) p["anchor"] = anchor->anchor;
  return program(json::array({p}), conf);
}

}  // namespace mortar::interpret::internal
