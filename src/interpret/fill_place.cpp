#include <algorithm>
#include <cmath>

#include "spacing.hpp"
#include "task_frame.hpp"
#include "task_parse.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;

// PLACE: objects by name or count, on top of or next to another, or on a surface.
Interpretation fill_place(TaskFrame& f) {
  const auto& idx = *f.a.index;
  const Analysis& a = f.a;
  auto& movable = f.movable;
  auto& named_movables = f.named_movables;
  auto& on_top = f.on_top;
  auto& next_to = f.next_to;
  auto& side = f.side;
  auto& type = f.type;
  auto& source = f.source;
  auto& target = f.target;
  auto& target_cands = f.target_cands;
  auto& anchor = f.anchor;
  auto& c = f.c;
  auto& p = f.p;
  auto& available = f.available;
  auto& explicit_count = f.explicit_count;
  auto& conf = f.conf;
    json q = {{"op", "PLACE"}};
    if (!named_movables.empty()) {
      json objs = json::array();
      for (const auto* m : named_movables) {  // an object named twice is put down once
        for (const auto& n : m->names) {
          if (std::find(objs.begin(), objs.end(), n) == objs.end()) objs.push_back(n);
        }
      }
      q["objects"] = objs;
    } else {
      q["source"] = source;
      q["object_type"] = type;
      int count = explicit_count ? explicit_count : c.total;
      if (!count && movable && movable->plural) count = available, conf -= 0.08;
      if (!count) count = 1;
      q["count"] = count;
    }
    if (on_top) {
      if (on_top->kind == Mention::Kind::kMissing) {
        auto cands = idx.of_type(on_top->type);
        return clarify("There is no " + on_top->missing + " here. Which one do you mean: " + or_list(cands) + "?", cands);
      }
      const std::string base = on_top->names[0];
      if (!explicit_count && !c.total && movable && movable->plural && q.contains("count") &&
          idx.type_of(base) == type && a.has("stack")) {
        // "stack the blocks on the green block": the green one is one of them and stays where it
        // stands, the others go on it as a tower
        std::string table = idx.scene().support_of(base);
        while (!table.empty() && idx.is_movable_type(idx.type_of(table))) table = idx.scene().support_of(table);
        json st = {{"op", "STACK"}, {"count", q["count"]}, {"bottom", base}, {"object_type", type}};
        if (!table.empty()) st["target"] = table;
        if (!source.empty()) st["source"] = source;
        return program(json::array({st}), conf);
      }
      q["on_top_of"] = base;
    } else if (next_to) {
      if (next_to->kind == Mention::Kind::kMissing) {
        auto cands = idx.of_type(next_to->type);
        return clarify("There is no " + next_to->missing + " here. Which one do you mean: " + or_list(cands) + "?", cands);
      }
      q["next_to"] = next_to->names[0];
      // "so that they touch", "right up against it", "with 2 cm between them": the clear gap
      if (const auto sp = read_spacing(a, f.lengths)) q["gap_m"] = sp->kind == SpacingHit::Kind::kTouching ? 0.0 : sp->metres;
      else if (a.has_raw("against") || a.has_raw("touching")) q["gap_m"] = 0.0;
      else if (f.lengths.size() == 1 && !side.empty()) q["gap_m"] = f.lengths[0].metres;  // "20 cm left of it"
      if (is_compass(side)) {
        // "north of block 5": the side of the support's frame that points that way
        std::string sup = idx.scene().support_of(next_to->names[0]);
        for (const auto& t : a.ctx->plan_tasks) {
          if (contains(t.objects, next_to->names[0]) && !t.target.empty()) sup = t.target;
        }
        while (!sup.empty() && idx.is_movable_type(idx.type_of(sup))) sup = idx.scene().support_of(sup);
        const auto* so = sup.empty() ? nullptr : idx.scene().find(sup);
        const double yaw = so ? std::atan2(so->X_WO.linear()(1, 0), so->X_WO.linear()(0, 0)) : 0.0;
        const double want = side == "east" ? 0.0 : side == "north" ? M_PI / 2 : side == "west" ? M_PI : side == "south" ? -M_PI / 2 : 99;
        if (want < 10) {
          const double rel = std::remainder(want - yaw, 2 * M_PI);  // angle in the support's frame
          const int q4 = static_cast<int>(std::lround(rel / (M_PI / 2)));
          if (std::fabs(rel - q4 * M_PI / 2) < 0.05) {
            side = q4 == 0 ? "right" : q4 == 1 ? "forward" : (q4 == 2 || q4 == -2) ? "left" : "backward";
          }
        }
      }
      if (!side.empty()) q["side"] = side;
    } else {
      if (target.empty()) {
        if (target_cands.size() == 1) target = target_cands[0];
        else return clarify("Where should I put them: " + or_list(target_cands) + "?", target_cands);
      }
      q["target"] = target;
      if (anchor) q["anchor"] = anchor->anchor;
    }
    p = q;
  return program(json::array({p}), conf);
}

}  // namespace mortar::interpret::internal
