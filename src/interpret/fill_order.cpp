#include "fill_order.hpp"

#include <algorithm>

#include "size_order.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;

namespace {

enum class Mark { kNone, kBottom, kMiddle, kTop };

struct Item {
  std::string name;
  std::size_t begin = 0, end = 0;  // the words of its mention
  Mark mark = Mark::kNone;
};

// Named movable objects in the order they are said; "either X or Y" keeps X.
std::vector<Item> named_items(const TaskFrame& f) {
  const Analysis& a = f.a;
  std::vector<Item> out;
  bool either = false;
  std::vector<bool> from_group;  // the item came from a mention of several ("the small ones")
  for (std::size_t mi = 0; mi < f.narrowed.size(); ++mi) {
    const Mention& m = f.narrowed[mi];
    if (m.kind != Mention::Kind::kObject || !m.by_name || !is_movable(a, m)) continue;
    if (m.begin > 0 && a.raw(m.begin - 1) == "either") either = true;
    if (either && m.begin > 0 && a.raw(m.begin - 1) == "or") {
      either = false;
      continue;
    }
    for (const auto& n : m.names) {
      auto it = std::find_if(out.begin(), out.end(), [&](const Item& x) { return x.name == n; });
      if (it == out.end()) {
        out.push_back({n, m.begin, m.end, Mark::kNone});
        from_group.push_back(m.names.size() > 1);
        continue;
      }
      if (m.names.size() != 1) continue;
      const auto k = static_cast<std::size_t>(it - out.begin());
      if (from_group[k]) {
        // "the small ones with red at the bottom": the red one is where it is said by itself
        out.erase(it);
        from_group.erase(from_group.begin() + static_cast<long>(k));
        out.push_back({n, m.begin, m.end, Mark::kNone});
        from_group.push_back(false);
        continue;
      }
      // "yellow, then red, then yellow": said again, another one of that colour
      if (mi >= a.mentions.size() || a.mentions[mi].begin != m.begin) continue;
      for (const auto& other : a.mentions[mi].names) {
        if (std::none_of(out.begin(), out.end(), [&](const Item& x) { return x.name == other; })) {
          out.push_back({other, m.begin, m.end, Mark::kNone});
          from_group.push_back(false);
          break;
        }
      }
    }
  }
  return out;
}

// "bottom to top", "top down", "from the bottom up": the order of the list, no position.
bool order_phrase(const Analysis& a, std::size_t k) {
  const std::string& r = a.raw(k);
  const std::string& nx = a.raw(k + 1);
  const std::string& pv = k > 0 ? a.raw(k - 1) : a.raw(a.size());
  if (r == "bottom" || r == "top") {
    if (nx == "to" || nx == "up" || nx == "down" || nx == "upwards" || nx == "downwards" || nx == "first") return true;
    if (pv == "to" && k >= 2 && (a.raw(k - 2) == "bottom" || a.raw(k - 2) == "top")) return true;
    if (pv == "the" && k >= 2 && a.raw(k - 2) == "from") return true;  // "from the bottom: green, …"
  }
  return false;
}

// "first the white, then …, last the purple": a position word just before a name.
Mark mark_before(const Analysis& a, std::size_t begin) {
  for (std::size_t back = 1; back <= 2 && back <= begin; ++back) {
    const std::string& r = a.raw(begin - back);
    if (r == "first" || r == "where") return Mark::kBottom;  // "a tower where the black one is"
    if (r == "last" || r == "lastly" || r == "finally") return Mark::kTop;
    if (r != "the" && r != "then" && r != ",") break;
  }
  return Mark::kNone;
}

// The position word in [from, to): bottom, middle or top of the tower.
Mark mark_in(const Analysis& a, std::size_t from, std::size_t to) {
  for (std::size_t k = from; k < to && k < a.size(); ++k) {
    const std::string& r = a.raw(k);
    if (order_phrase(a, k)) {
      ++k;
      continue;
    }
    if (mark_before(a, to) != Mark::kNone && k + 2 >= to) break;  // it belongs to the next name
    if (a.at(k + 1) == "of" && r != "top") continue;  // "in the middle of the bench" is a place
    if (r == "bottom" || r == "base" || r == "first" || r == "lowest" || r == "underneath") return Mark::kBottom;
    if (r == "middle" || r == "between") return Mark::kMiddle;
    if ((r == "top" && a.at(k + 1) != "of") || r == "last" || r == "topmost") return Mark::kTop;
  }
  return Mark::kNone;
}

// x above y, from "x on y", "x on top of y", "x on it" (it: the item before x).
std::vector<std::pair<std::size_t, std::size_t>> relations(const Analysis& a, const std::vector<Item>& items) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    std::size_t k = items[i].end;
    const std::string& p = a.at(k);
    const bool on = p == "on" || p == "onto" || p == "atop" || p == "above" || p == "over";
    const bool under = p == "under" || p == "beneath" || p == "below" || p == "underneath";
    if (!on && !under) continue;
    if (a.at(k + 1) == "top" && a.at(k + 2) == "of") k += 2;
    const std::string& nx = a.raw(k + 1);
    if (on && (nx == "it" || nx == "that" || nx == "them") && i > 0) {
      out.push_back({i, i - 1});
      continue;
    }
    for (std::size_t j = 0; j < items.size(); ++j) {
      if (j == i || items[j].begin < k + 1 || items[j].begin > k + 2) continue;
      if (on) out.push_back({i, j});
      else out.push_back({j, i});
      break;
    }
    // "x on y" where y was said before ("blue on yellow"): any item whose mention follows
    for (std::size_t j = 0; j < i && on; ++j) {
      if (a.raw(k + 1) == a.raw(items[j].begin) || a.raw(k + 2) == a.raw(items[j].begin)) {
        if (items[j].name != items[i].name) out.push_back({i, j});
      }
    }
  }
  return out;
}

// Order bottom to top: by marks (mention order within each), then each "x above y" moves x
// to just above y until all hold.
std::vector<std::string> order_items(std::vector<Item> items, const std::vector<std::pair<std::size_t, std::size_t>>& rel,
                                     bool top_down) {
  std::vector<std::size_t> ord(items.size());
  for (std::size_t i = 0; i < ord.size(); ++i) ord[i] = i;
  auto rank = [&](std::size_t i) {
    const Mark m = items[i].mark;
    return m == Mark::kBottom ? 0 : m == Mark::kTop ? 2 : 1;
  };
  if (top_down) std::reverse(ord.begin(), ord.end());
  std::stable_sort(ord.begin(), ord.end(), [&](std::size_t x, std::size_t y) { return rank(x) < rank(y); });
  for (std::size_t pass = 0; pass < items.size() * items.size() + 1; ++pass) {
    bool moved = false;
    for (const auto& [x, y] : rel) {
      auto px = std::find(ord.begin(), ord.end(), x), py = std::find(ord.begin(), ord.end(), y);
      if (px > py) continue;
      ord.erase(px);
      py = std::find(ord.begin(), ord.end(), y);
      ord.insert(py + 1, x);
      moved = true;
    }
    if (!moved) break;
  }
  std::vector<std::string> out;
  for (auto i : ord) out.push_back(items[i].name);
  return out;
}

// "two towers: red, orange and yellow in one, green, blue and purple in the other": the items
// split where "in one", "in the other" (or ";") close a group; one tower each, bottom first.
std::optional<nlohmann::json> several_towers(const Analysis& a, const std::vector<Item>& items) {
  if (!(a.has_raw("towers") || a.has_raw("stacks") || a.has_raw("piles"))) return std::nullopt;
  std::vector<std::size_t> ends;  // the words that close a group
  for (std::size_t k = 1; k < a.size(); ++k) {
    const std::string& r = a.raw(k);
    if ((r == "one" && (a.raw(k - 1) == "in" || a.raw(k - 1) == "for" || a.raw(k - 1) == "on")) ||
        (r == "other" && a.raw(k - 1) == "the") || r == ";")
      ends.push_back(k);
  }
  if (ends.empty()) return std::nullopt;
  nlohmann::json prog = nlohmann::json::array();
  std::size_t from = 0;
  std::vector<std::string> group;
  auto close = [&]() {
    if (group.size() >= 2) {
      for (const auto& p : tower_program(group, "", "")) prog.push_back(p);
    }
    group.clear();
  };
  for (const auto& it : items) {
    while (from < ends.size() && it.begin > ends[from]) {
      close();
      ++from;
    }
    group.push_back(it.name);
  }
  close();
  if (prog.size() < 2) return std::nullopt;
  return prog;
}

// "from the crate blocks", "out of the spare ones": where the named ones come from, not all of them.
bool said_as_source(const Analysis& a, const Mention& m) {
  if (prep_before(a, m) == "from") return true;
  for (std::size_t k = m.begin; k >= 2 && k + 3 > m.begin; --k) {
    if (a.raw(k - 1) == "of" && a.raw(k - 2) == "out") return true;
  }
  return false;
}

}  // namespace

std::vector<std::string> free_objects(const Analysis& a, const std::string& type, const std::string& support,
                                      const std::vector<std::string>& skip) {
  const auto& scene = a.index->scene();
  std::vector<std::string> out;
  for (const auto& n : a.index->on_support(type, support)) {
    if (contains(skip, n)) continue;
    bool covered = false;
    for (const auto& o : scene.objects()) covered = covered || scene.support_of(o.name) == n;
    if (!covered) out.push_back(n);
  }
  return out;
}

json tower_program(const std::vector<std::string>& names, const std::string& target, const std::string& anchor) {
  json prog = json::array();
  if (!target.empty()) {
    json first = {{"op", "PLACE"}, {"objects", json::array({names[0]})}, {"target", target}};
    if (!anchor.empty()) first["anchor"] = anchor;
    prog.push_back(first);
  }
  if (names.size() > 1) {
    json rest = json::array();
    for (std::size_t k = 1; k < names.size(); ++k) rest.push_back(names[k]);
    prog.push_back({{"op", "PLACE"}, {"objects", rest}, {"on_top_of", names[0]}});
  }
  return prog;
}

std::optional<Interpretation> ordered_tower(TaskFrame& f) {
  const Analysis& a = f.a;
  std::vector<Item> items = named_items(f);
  if (items.empty()) return std::nullopt;
  if (auto towers = several_towers(a, items)) return program(*towers, f.conf - 0.08);
  bool marked = false;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const std::size_t to = i + 1 < items.size() ? items[i + 1].begin : a.size();
    items[i].mark = mark_before(a, items[i].begin);
    if (items[i].mark == Mark::kNone) items[i].mark = mark_in(a, items[i].end, to);
    marked = marked || items[i].mark != Mark::kNone;
  }
  // "pile the cubes into one tower, black at the bottom": all of the kind, some placed by name
  const Mention* all = nullptr;
  for (const auto& m : f.narrowed) {
    // ("a tower from the crate blocks: the orange one at the bottom, …" takes those it names)
    if (m.kind == Mention::Kind::kType && m.plural && m.count == 0 && is_movable(a, m) &&
        m.type == a.index->type_of(items[0].name) && !said_as_source(a, m))
      all = &m;
  }
  if (items.size() < 2 && !(all && marked)) return std::nullopt;
  const auto rel = relations(a, items);
  if (!(f.op == "STACK" || marked || (rel.size() >= 2 && items.size() >= 3))) return std::nullopt;
  // "purple at the top, then yellow, then green": the list read from the top when only its first
  // one has a place in the tower, and that place is the top
  bool first_on_top = items.size() >= 3 && items[0].mark == Mark::kTop && rel.empty();
  for (std::size_t i = 1; i < items.size(); ++i) first_on_top = first_on_top && items[i].mark == Mark::kNone;
  const bool top_down = a.has_seq("top down") || a.has_seq("from the top") || a.has_seq("top to bottom") ||
                        a.has_seq("top first") || first_on_top;
  std::vector<std::string> names = order_items(items, rel, top_down);
  if (const int by_size = size_order(a); by_size != 0) sort_by_size(a, names, by_size);
  // "four cubes …, anything in between": others of the kind fill the middle
  const std::string type = a.index->type_of(names[0]);
  const std::string support = a.index->scene().support_of(names[0]);
  int want = 0;
  for (const auto& m : f.narrowed) {
    if (m.kind == Mention::Kind::kType && m.count > static_cast<int>(names.size()) && is_movable(a, m)) want = m.count;
  }
  if (want == 0 && all) want = static_cast<int>(free_objects(a, type, support, {}).size());
  if (want > 0) {
    auto spare = free_objects(a, type, support, names);
    const bool top_named = std::any_of(items.begin(), items.end(), [](const Item& it) { return it.mark == Mark::kTop; });
    auto at = top_named ? names.end() - 1 : names.end();
    for (std::size_t k = 0; k < spare.size() && static_cast<int>(names.size()) < want; ++k) at = names.insert(at, spare[k]) + 1;
    if (static_cast<int>(names.size()) < want) {
      return refuse("There are only " + std::to_string(names.size()) + " " + plural(type) + " free to stack, not " +
                    std::to_string(want) + ".");
    }
  }
  // Where the tower goes: a named surface other than where the bottom stands, or a place on it.
  std::string target;
  std::string anchor = f.anchor ? f.anchor->anchor : find_anchor(a) ? find_anchor(a)->anchor : "";
  if (const auto an = find_anchor(a)) {
    // "white at the top", "black on the bottom" say where in the tower, not where on the table
    bool tower_word = false;  // "the front right corner" right after a name is a place on the table
    for (std::size_t k = an->begin; k <= an->end && k < a.size(); ++k) {
      const std::string& r = a.raw(k);
      tower_word = tower_word || r == "top" || r == "bottom" || r == "base" || r == "middle";
    }
    for (const auto& it : items) {
      if (tower_word && an->begin >= it.end && an->begin <= it.end + 2) anchor.clear();
    }
    for (std::size_t k = an->begin; k < an->end + 1 && k < a.size(); ++k) {
      if (order_phrase(a, k)) anchor.clear();  // "from the top down" is the order of the list
    }
  }
  for (const auto& m : f.narrowed) {
    if (m.kind == Mention::Kind::kObject && m.names.size() == 1 && !is_movable(a, m)) target = m.names[0];
  }
  if (target == support && anchor.empty()) target.clear();
  if (all && !target.empty() && target != support) {
    // all of a kind to another surface, one named at the bottom or the top: a STACK that says so
    nlohmann::json st = {{"op", "STACK"}, {"target", target}, {"object_type", type},
                         {"count", static_cast<int>(names.size())}};
    for (const auto& it : items) {
      if (it.mark == Mark::kBottom) st["bottom"] = it.name;
      if (it.mark == Mark::kTop) st["top"] = it.name;
    }
    if (!anchor.empty()) st["anchor"] = anchor;
    return program(nlohmann::json::array({st}), f.conf - 0.05);
  }
  if (!anchor.empty() && target.empty()) target = support;
  return program(tower_program(names, target, anchor), f.conf - 0.05);
}

}  // namespace mortar::interpret::internal
