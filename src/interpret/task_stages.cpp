#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "count_of_them.hpp"
#include "kind_memory.hpp"
#include "masonry_words.hpp"
#include "position.hpp"
#include "structures.hpp"
#include "task_frame.hpp"
#include "supply_choice.hpp"
#include "task_parse.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;

namespace {

// The name a reply to the question before picked among `cands` (any, when empty), or "".
std::string pick_answer(const Answer& ans, const std::vector<std::string>& cands) {
  for (const auto& n : ans.names) {
    if (cands.empty() || contains(cands, n)) return n;
  }
  return "";
}


// "the drawing shows a grid" after "today we are laying bricks on table A": the surface the
// last few turns named, when it is one of the candidates.
std::string recent_target(const Analysis& a, const std::vector<std::string>& cands) {
  if (!a.ctx) return "";
  std::size_t seen = 0;
  for (auto t = a.ctx->history.rbegin(); t != a.ctx->history.rend() && seen < 3; ++t, ++seen) {
    Context none;
    none.scene = a.ctx->scene;
    const Analysis past = make_analysis(t->said, *a.index, none);
    for (auto m = past.mentions.rbegin(); m != past.mentions.rend(); ++m) {
      if (m->kind == Mention::Kind::kObject && m->names.size() == 1 && contains(cands, m->names[0])) return m->names[0];
    }
  }
  return "";
}

// A counted word that names no kind of object here ("two pyramids"), or "".
std::string unknown_kind(const Analysis& a) {
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    if (!a.w()[i].is_num || a.in_mention[i + 1]) continue;
    const Word& n = a.w()[i + 1];
    if (n.is_num || n.corrected || n.raw.size() < 3 || !std::isalpha(static_cast<unsigned char>(n.raw[0]))) continue;
    if (is_known_word(n.raw) || !a.index->type_of_word(n.w).empty() || unit_metres(n.w)) continue;
    return n.raw;
  }
  return "";
}

}  // namespace

// A type phrase narrowed to one object by colour, material or label names that object; a
// definite phrase that still means several asks which.
std::optional<Interpretation> narrow_mentions(TaskFrame& f) {
  const auto& idx = *f.a.index;
  const Answer& ans = f.a.answer;
  const Analysis& a = f.a;
  auto& narrowed = f.narrowed;
  narrowed = a.mentions;
  for (auto& m : narrowed) {
    if (m.kind != Mention::Kind::kType || m.names.empty() || !idx.is_movable_type(m.type)) continue;
    const std::size_t all = idx.of_type(m.type).size();
    if (m.names.size() == 1 && !m.plural && m.count <= 1) {
      m.kind = Mention::Kind::kObject;
      m.by_name = true;
    } else if (m.names.size() < all && !m.plural && m.count <= 1 && m.definite &&
               std::any_of(ans.names.begin(), ans.names.end(), [&](const std::string& n) { return contains(m.names, n); })) {
      // the reply to "Which red block do you mean?" picks one
      for (const auto& n : ans.names) {
        if (contains(m.names, n)) {
          m.names = {n};
          break;
        }
      }
      m.kind = Mention::Kind::kObject;
      m.by_name = true;
    } else if (m.names.size() < all && !m.plural && m.count <= 1 && m.definite) {
      std::string phrase;
      for (std::size_t k = m.begin; k <= m.head; ++k) {
        if (is_determiner(a.at(k))) continue;
        phrase += (phrase.empty() ? "" : " ") + a.raw(k);
      }
      return clarify("Which " + phrase + " do you mean: " + or_list(m.names) + "?", m.names);
    } else if (m.names.size() > 1 && !m.plural && m.count == 0 && m.definite && f.op == "PLACE" &&
               !is_supply(idx, idx.scene().support_of(m.names[0])) && pick_answer(ans, m.names).empty()) {
      // "put the cube on the bench" with eight cubes standing about: which one?
      std::vector<std::string> names = m.names;
      if (names.size() > 6) names.resize(6);
      return clarify("Which " + m.type + " do you mean: " + or_list(names) + (m.names.size() > 6 ? ", …?" : "?"), names);
    } else if (m.names.size() == all && !m.plural && m.count == 0 && m.definite && !pick_answer(ans, m.names).empty()) {
      m.names = {pick_answer(ans, m.names)};
      m.kind = Mention::Kind::kObject;
      m.by_name = true;
    } else if (m.names.size() < all && !m.plural && m.count <= 1) {
      m.names.resize(1);
      m.kind = Mention::Kind::kObject;
      m.by_name = true;
    } else if (m.names.size() < all && m.plural && (m.count == 0 || m.count == static_cast<int>(m.names.size()))) {
      // "the red ones", "the six small blocks": the words pick exactly these
      m.kind = Mention::Kind::kObject;
      m.by_name = true;
    }
  }
  return std::nullopt;
}

// Who is who: what to pick, where from, where to, on or next to what.
std::optional<Interpretation> assign_roles(TaskFrame& f) {
  const auto& idx = *f.a.index;
  const Analysis& a = f.a;
  auto& movable = f.movable;
  auto& named_movables = f.named_movables;
  auto& src = f.src;
  auto& tgt = f.tgt;
  auto& on_top = f.on_top;
  auto& next_to = f.next_to;
  auto& side = f.side;
  auto& narrowed = f.narrowed;
  for (const auto& m : narrowed) {
    if (m.kind == Mention::Kind::kPronoun) continue;
    const std::string prep = prep_before(a, m);
    const bool mov = is_movable(a, m);
    if (mov && m.kind == Mention::Kind::kMissing) {
      auto cands = m.choices.empty() ? idx.of_type(m.type) : m.choices;
      if (cands.size() > 6) cands.resize(6);
      return clarify("There is no " + m.missing + " here. Which " + m.type + " do you mean: " + or_list(cands) + "?",
                     cands);
    }
    if (mov) {
      if (prep == "on_top_of" || ((prep == "on" || prep == "onto" || prep == "atop" || prep == "over" || prep == "upon") &&
                                  (movable || !named_movables.empty()) && m.kind == Mention::Kind::kObject && m.by_name)) {
        on_top = &m;
        continue;
      }
      if (prep == "next_to" || prep == "beside" || prep == "alongside" || prep == "by" ||
          prep.rfind("side_", 0) == 0 || prep == "behind" || prep == "against") {
        if (movable || !named_movables.empty()) {
          next_to = &m;
          if (prep.rfind("side_", 0) == 0) side = prep.substr(5);
          if (prep == "behind") side = "forward";
          continue;
        }
      }
      if (m.kind == Mention::Kind::kObject && m.by_name) {
        named_movables.push_back(&m);
        if (!movable) movable = &m;
      } else if (!movable) {
        movable = &m;
      }
      continue;
    }
    // a support
    if (prep == "from" || prep == "off" || prep == "out") {
      src = &m;
      continue;
    }
    // "the bricks on Table 1": a relation naming where they are
    const Mention* prev = movable;
    if (prev && prev->end == m.begin - 1 && (prep == "on" || prep == "in" || prep == "at") && !src &&
        m.kind == Mention::Kind::kObject && m.names.size() == 1) {
      const std::string type = !prev->type.empty() ? prev->type : idx.type_of(prev->names[0]);
      // only when some of the objects meant lie there: "put a yellow brick on table 1", where
      // red bricks stand and no yellow one, names where it goes
      const auto there = idx.on_support(type, m.names[0]);
      if (std::any_of(there.begin(), there.end(), [&](const std::string& n) { return contains(prev->names, n); })) {
        src = &m;
        continue;
      }
    }
    if (!tgt) tgt = &m;
    else if (!src && (prep == "on" || prep == "in")) src = tgt, tgt = &m;
  }
  return std::nullopt;
}

// Places said by reference ("to its left", "on top") and the side of a "next to".
void place_references(TaskFrame& f) {
  const Analysis& a = f.a;
  auto& movable = f.movable;
  auto& named_movables = f.named_movables;
  auto& on_top = f.on_top;
  auto& next_to = f.next_to;
  auto& side = f.side;
  auto& its_mention = f.its_mention;
  auto& op = f.op;
  // A type word naming a support ("the table") used as both: a later target stays target.
  // "to its left", "on its right side": beside the object placed last
  // "its left", "on top": the object placed last, as a mention at word k (false when none).
  auto refer_to_last_placed = [&](std::size_t k) {
    const std::string n = antecedent(*a.ctx);
    if (n.empty()) return false;
    its_mention.kind = Mention::Kind::kObject;
    its_mention.names = {n};
    its_mention.by_name = true;
    its_mention.begin = k;
    its_mention.head = k;
    its_mention.end = k + 1;
    return true;
  };
  if (!next_to && !on_top && (movable || !named_movables.empty())) {
    for (std::size_t k = 1; k + 1 < a.size(); ++k) {
      if (a.raw(k) != "its" || !(a.at(k - 1) == "to" || a.at(k - 1) == "on" || a.at(k - 1) == "at")) continue;
      const std::string& d = a.at(k + 1);
      if (d != "left" && d != "right" && d != "front" && d != "back" && d != "side") continue;
      if (!refer_to_last_placed(k)) break;
      next_to = &its_mention;
      side = d == "front" ? "backward" : d == "back" ? "forward" : d == "side" ? "" : d;
      break;
    }
  }
  // "add one more brick on top": on top of the object placed last
  if (!next_to && !on_top && (movable || !named_movables.empty()) && op == "PLACE") {
    for (std::size_t k = 1; k < a.size(); ++k) {
      if (a.at(k) != "top" || a.at(k - 1) != "on" || a.at(k + 1) == "of") continue;
      if (!refer_to_last_placed(k)) break;
      on_top = &its_mention;
      break;
    }
  }
  // "next to brick 3 on the left", "beside it, on its right"
  if (next_to && side.empty()) {
    for (std::size_t k = next_to->end; k < a.size() && k < next_to->end + 4; ++k) {
      const std::string& d = a.at(k);
      const std::string& pv = a.at(k - 1);
      if (!(pv == "the" || pv == "its" || pv == "on" || pv == "to" || a.raw(k - 1) == "its")) continue;
      if (a.at(k + 1) == "edge" || a.at(k + 1) == "corner" || a.at(k + 1) == "of") break;
      if (d == "left" || d == "right") { side = d; break; }
      if (d == "front") { side = "backward"; break; }
      if (d == "back" || d == "behind") { side = "forward"; break; }
    }
  }
  // "stack block 1 on block 3", "line brick 2 up next to brick 1": a placement on or by an object.
  if (op != "PLACE" && (on_top || next_to) && !named_movables.empty()) op = "PLACE";
  if (op == "STACK" && on_top) op = "PLACE";  // "stack three bricks on brick 9"

}

namespace {

// The supplies among `cands` that hold the objects a mention picks by colour, material or
// label (fewer than all of that kind), or nothing when the mention names the whole kind.
std::optional<std::vector<std::string>> supplies_holding(const SceneIndex& idx, const Mention& m,
                                                         const std::string& type,
                                                         const std::vector<std::string>& cands) {
  if (m.kind == Mention::Kind::kPronoun || m.kind == Mention::Kind::kMissing || m.names.empty())
    return std::nullopt;
  if (m.names.size() >= idx.of_type(type).size()) return std::nullopt;
  std::vector<std::string> held;
  for (const auto& c : cands) {
    const auto on = idx.on_support(type, c);
    for (const auto& n : m.names) {
      if (std::find(on.begin(), on.end(), n) != on.end()) {
        held.push_back(c);
        break;
      }
    }
  }
  if (held.empty()) return std::nullopt;
  return held;
}

// "a wall seven bricks long" on a table shorter than that: the refusal, so the user is not
// asked for a supply first. Nothing when no "N <kind>s long" is said or it fits.
std::optional<Interpretation> too_long_for_target(const TaskFrame& f, const std::string& type) {
  if ((f.op != "WALL" && f.op != "LINEAR") || !f.tgt || f.tgt->names.size() != 1) return std::nullopt;
  const auto& scene = f.a.index->scene();
  const auto* table = scene.find(f.tgt->names[0]);
  const auto of = f.a.index->of_type(type);
  if (!table || of.empty() || !scene.find(of.front())) return std::nullopt;
  for (std::size_t i = 0; i + 2 < f.a.size(); ++i) {
    const Word& w = f.a.w()[i];
    if (!w.is_num || w.num < 2 || f.a.at(i + 1) != type || f.a.raw(i + 2) != "long") continue;
    const auto* o = scene.find(of.front());
    const double need = w.num * std::max(o->size.x(), o->size.y());
    const double room = std::max(table->size.x(), table->size.y());
    if (need <= room) return std::nullopt;
    const int most = static_cast<int>(room / std::max(o->size.x(), o->size.y()));
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "A %s %d %s long does not fit on %s: it is %.2f m long, and %s is only %.2f m by %.2f m. Ask "
                  "for at most %d, or build it on a larger table.",
                  f.op == "WALL" ? "wall" : "row", static_cast<int>(w.num), plural(type).c_str(), table->name.c_str(), need, table->name.c_str(),
                  table->size.x(), table->size.y(), most);
    return refuse(buf);
  }
  return std::nullopt;
}

}  // namespace

// "the blue blocks from the right tray" when every blue block lies elsewhere: the words point at
// nothing, so say where the ones meant are instead of taking them from there.
std::optional<Interpretation> none_on_named_source(const TaskFrame& f, const std::string& source) {
  const auto& idx = *f.a.index;
  const Mention* m = f.movable;
  if (!m || m->names.empty() || m->kind == Mention::Kind::kPronoun || m->kind == Mention::Kind::kMissing) return std::nullopt;
  // only a supply said as one: "from / off / out of (the) …"
  std::size_t b = std::min({f.src->begin, f.src->head, f.src->name_begin});
  if (b > 0 && f.a.at(b - 1) == "the") --b;  // the mention may or may not hold its article
  const std::string& before = b > 0 ? f.a.raw(b - 1) : f.a.raw(f.a.size());
  if (!(before == "from" || before == "off" || (before == "of" && b > 1 && f.a.raw(b - 2) == "out"))) return std::nullopt;
  std::vector<std::string> where;
  for (const auto& n : m->names) {
    const std::string support = idx.scene().find(n) ? idx.scene().find(n)->on : "";
    if (idx.scene().rests_on(n, source)) return std::nullopt;
    if (!support.empty() && !contains(where, support)) where.push_back(support);
  }
  std::string said;
  for (std::size_t i = m->begin; i < m->end; ++i) said += (said.empty() ? "" : " ") + f.a.raw(i);
  if (said.starts_with("the ")) said = said.substr(4);
  return refuse("There are no " + said + " on " + source + (where.empty() ? "." : "; the ones you mean are on " + or_list(where) + ".") +
                " Say which ones to take from " + source + ", or take them from where they are.");
}

// What kind of object, and which supply it comes from.
std::optional<Interpretation> resolve_source(TaskFrame& f) {
  const auto& idx = *f.a.index;
  const Answer& ans = f.a.answer;
  auto& movable = f.movable;
  auto& named_movables = f.named_movables;
  auto& src = f.src;
  auto& tgt = f.tgt;
  auto& type = f.type;
  auto& source = f.source;
  auto& conf = f.conf;
  auto& op = f.op;
  if (movable) type = !movable->type.empty() ? movable->type : idx.type_of(movable->names[0]);
  if (type.empty() && !ans.type.empty()) type = ans.type;

  if (src) {
    if (src->kind == Mention::Kind::kMissing) {
      std::vector<std::string> cands = src->type.empty() ? idx.supports() : idx.of_type(src->type);
      if (cands.empty()) cands = idx.supports();
      source = pick_answer(f.a.answer, cands);
      if (source.empty()) {
        return clarify("There is no " + src->missing + " here. Which " + (src->type.empty() ? std::string("one") : src->type) +
                           " do you mean: " + or_list(cands) + "?", cands);
      }
    } else if (src->names.size() == 1) {
      source = src->names[0];
      if (auto r = none_on_named_source(f, source)) return r;
    } else {
      std::vector<std::string> cands;
      for (const auto& n : src->names) {
        if (type.empty() || !idx.on_support(type, n).empty()) cands.push_back(n);
      }
      if (cands.size() == 1) {
        source = cands[0];
      } else {
        if (cands.empty()) cands = src->names;
        source = pick_answer(f.a.answer, cands);
        if (source.empty()) return clarify("Which one should I take them from: " + or_list(cands) + "?", cands);
      }
    }
  }
  if (type.empty()) {
    // "stack up two pyramids": a kind of object this scene does not have is refused by name
    if (const std::string u = unknown_kind(f.a); !u.empty()) {
      std::vector<std::string> kinds;
      for (const auto& t : idx.movable_types()) kinds.push_back(plural(t));
      return refuse("There are no " + u + " here; I can use " + or_list(kinds) + ".");
    }
    // What lies on the source, else the most common movable type in the scene.
    std::vector<std::string> cands;
    for (const auto& t : idx.movable_types()) {
      if (source.empty() || !idx.on_support(t, source).empty()) cands.push_back(t);
    }
    if (cands.size() > 1 && (op == "WALL" || f.a.has("layer"))) {
      // a wall or courses are laid in bricks or blocks, not in pavers or studs
      std::vector<std::string> masonry;
      for (const auto& t : cands) {
        if (t == "brick" || t == "block" || t == "cinderblock") masonry.push_back(t);
      }
      if (masonry.size() == 1) cands = masonry;
    }
    if (cands.size() > 1 && op != "PLACE") {
      // a stack, row or grid needs two or more: a kind with a single object (a tray) builds none
      std::vector<std::string> several;
      for (const auto& t : cands) {
        if (idx.of_type(t).size() > 1) several.push_back(t);
      }
      if (!several.empty()) cands = several;
    }
    if (cands.size() > 1) cands = kind_just_used(*f.a.ctx, idx, cands);
    if (cands.size() == 1) {
      type = cands[0];
    } else if (cands.empty()) {
      return refuse("There is nothing here I can pick up and place.");
    } else {
      std::vector<std::string> pl;
      for (const auto& t : cands) pl.push_back(plural(t));
      return clarify("Which objects should I use: " + or_list(pl) + "?", pl);
    }
    conf -= 0.03;
  }
  if (source.empty() && (named_movables.empty() || op != "PLACE")) {
    std::vector<std::string> cands = idx.sources_of(type);
    if (cands.size() > 1 && movable) {
      // "the red bricks", "the yellow ones": a colour or material already says which supply
      // (or supplies) hold them; the attribute filter takes them from wherever they lie.
      if (auto held = supplies_holding(idx, *movable, type, cands)) {
        if (held->size() == 1) source = held->front();
        if (held->size() != 1) return std::nullopt;
      }
    }
    if (!source.empty()) return std::nullopt;
    if (tgt && tgt->kind == Mention::Kind::kObject && tgt->names.size() == 1 && cands.size() > 1) {
      cands.erase(std::remove(cands.begin(), cands.end(), tgt->names[0]), cands.end());
    }
    if (!tgt || tgt->kind != Mention::Kind::kObject || tgt->names.size() != 1 || !contains(cands, tgt->names[0]))
      cands = without_standing(idx, type, cands);  // a wall standing elsewhere is no supply
    if (cands.size() == 1) {
      source = cands[0];
    } else if (cands.empty()) {
      return refuse("There are no " + plural(type) + " in this scene to pick up.");
    } else if (op == "WALL" && says_masonry(f.a)) {
      return std::nullopt;  // whole and cut bricks (and a lintel) from whichever supply holds them
    } else if (says_any_supply(f.a)) {
      return std::nullopt;  // "any bricks will do": from whichever supplies hold them
    } else {
      source = pick_answer(f.a.answer, cands);
      if (auto r = too_long_for_target(f, type); r && source.empty()) return r;
      if (source.empty()) {
        // asked after the filler, unless all of them together hold too few (supply_choice.hpp)
        f.supply_question = clarify("Where should I take the " + plural(type) + " from: " + or_list(cands) + "?", cands);
        f.supply_cands = cands;
      }
    }
  }

  return std::nullopt;
}

// Which surface the arrangement stands on.
std::optional<Interpretation> resolve_target(TaskFrame& f) {
  const auto& idx = *f.a.index;
  const Analysis& a = f.a;
  auto& tgt = f.tgt;
  auto& on_top = f.on_top;
  auto& next_to = f.next_to;
  auto& type = f.type;
  auto& source = f.source;
  auto& target = f.target;
  auto& target_cands = f.target_cands;
  auto& conf = f.conf;
  auto& op = f.op;
  // "the pallet bricks": the supply they come from, named as where they are, is no target
  if (tgt && tgt->names.size() == 1 && tgt->names[0] == source && is_supply(idx, source)) tgt = nullptr;
  std::string support_type = tgt && !tgt->type.empty() ? tgt->type : "";
  for (const auto& n : idx.supports()) {
    if (n == source) continue;
    if (!support_type.empty() && idx.type_of(n) != support_type) continue;
    target_cands.push_back(n);
  }
  if (target_cands.empty()) {
    for (const auto& n : idx.supports()) {
      if (n != source) target_cands.push_back(n);
    }
  }
  const bool needs_target = !(op == "PLACE" && (on_top || next_to));
  const std::string what = op == "WALL" ? "build the wall" : op == "GRID" ? "lay out the grid"
                         : op == "LINEAR" ? "line them up" : op == "STACK" ? "build the stack"
                         : "put them";
  if (tgt) {
    if (tgt->kind == Mention::Kind::kMissing) {
      std::vector<std::string> all = tgt->type.empty() ? idx.supports() : idx.of_type(tgt->type);
      if (all.empty()) all = idx.supports();
      target = pick_answer(f.a.answer, all);
      if (target.empty())
        return clarify("There is no " + tgt->missing + " here. Which " + (tgt->type.empty() ? std::string("one") : tgt->type) +
                           " do you mean: " + or_list(all) + "?",
                       all);
    } else if (tgt->names.size() == 1) {
      target = tgt->names[0];
    } else {
      std::vector<std::string> cands;
      for (const auto& n : tgt->names) {
        if (n != source) cands.push_back(n);
      }
      if (cands.size() == 1) {
        target = cands[0];
        conf -= 0.02;
      } else {
        target = pick_answer(f.a.answer, cands);
        if (target.empty())
          return clarify("Which " + (tgt->type.empty() ? std::string("one") : tgt->type) + " should I " + what +
                             " on: " + or_list(cands) + "?",
                         cands);
      }
    }
  } else if (needs_target) {
    if (const std::string where = unknown_destination(a); !where.empty()) {
      return clarify("There is no " + where + " here. Where should I " + what + ": " + or_list(target_cands) + "?",
                     target_cands);
    }
    // Supplies (pallets, carts, bins, racks holding objects) are no place to build; with no
    // other surface the objects are rearranged on the one they stand on (CONTRACT §2).
    std::vector<std::string> work;
    for (const auto& n : target_cands) {
      if (!is_supply(idx, n)) work.push_back(n);
    }
    if (work.empty() && !source.empty() && !is_supply(idx, source)) {
      target = source;
      conf -= 0.05;
    } else if (target_cands.empty() && !source.empty()) {
      target = source;
      conf -= 0.08;
    } else if (target_cands.size() == 1) {
      target = target_cands[0];
      conf -= 0.03;
    } else if (work.size() == 1) {
      target = work[0];
      conf -= 0.05;
    } else {
      target = pick_answer(f.a.answer, target_cands);
      const bool elsewhere = a.has_raw("else") || a.has_raw("elsewhere") || a.has_raw("other") ||
                             a.has_raw("another") || a.has_raw("different");
      if (target.empty() && op != "PLACE" && !elsewhere) target = recent_target(f.a, target_cands);
      if (target.empty()) {
        if (target_cands.empty()) return refuse("There is no other table or surface here to put them on.");
        return clarify("Where should I " + what + ": " + or_list(target_cands) + "?", target_cands);
      }
    }
  }
  if (!source.empty() && source == target) {
    // Rearranging on the surface they stand on; ask only when another work surface is free.
    std::vector<std::string> others;
    for (const auto& n : target_cands) {
      if (n != source && !is_supply(idx, n)) others.push_back(n);
    }
    // "arrange the cubes … on table 2" said of the cubes that stand on table 2: there, as said
    // ("a wall on table 1" of bricks that happen to lie there still asks)
    const bool named_there = tgt && tgt->kind != Mention::Kind::kMissing && tgt->names.size() == 1 && f.movable &&
                             f.movable->definite;
    if (others.empty() || named_there) return std::nullopt;
    std::vector<std::string> choices = others;
    choices.insert(choices.begin(), source);
    target = pick_answer(f.a.answer, choices);
    if (target.empty()) {
      return clarify("The " + plural(type) + " are already on " + source + ". Should I " + what + " there, among them, or on " +
                         or_list(others) + "?",
                     choices);
    }
  }

  return std::nullopt;
}

// Lengths, the anchor, the sizes, and how many objects are at hand.
void read_layout_words(TaskFrame& f) {
  const auto& idx = *f.a.index;
  const Analysis& a = f.a;
  auto& movable = f.movable;
  auto& next_to = f.next_to;
  auto& type = f.type;
  auto& source = f.source;
  auto& target = f.target;
  auto& lengths = f.lengths;
  auto& anchor = f.anchor;
  auto& c = f.c;
  auto& p = f.p;
  auto& available = f.available;
  auto& explicit_count = f.explicit_count;
  auto& op = f.op;
  lengths = find_lengths(a.w());
  const std::vector<Length> all_lengths = lengths;
  if (auto pos = read_position(a, lengths)) {
    // the lengths of "5 cm in from the back edge" are an offset, no gap or spacing
    f.position = pos->position;
    std::vector<Length> rest;
    for (const auto& l : lengths) {
      if (std::find(pos->length_words.begin(), pos->length_words.end(), l.begin) == pos->length_words.end())
        rest.push_back(l);
    }
    lengths = rest;
  }
  anchor = find_anchor(a);
  // "next to X" / "to the left of X" is a side of an object, not an anchor of the target.
  if (anchor && next_to && anchor->end + 2 >= next_to->begin && anchor->begin < next_to->begin) anchor.reset();
  // "from the left edge of the table" with a source "from": an anchor only when not a source
  c = read_sizes(a, op, all_lengths);
  p = {{"op", op}};
  if (!source.empty()) p["source"] = source;
  if (!target.empty()) p["target"] = target;
  available = source.empty() ? 0 : static_cast<int>(idx.on_support(type, source).size());
  if (source.empty() && movable && movable->kind != Mention::Kind::kPronoun &&
      movable->names.size() > 1)
    available = static_cast<int>(movable->names.size());  // picked by colour from several supplies
  explicit_count = movable && movable->count > 0 ? movable->count : 0;
  if (!explicit_count && movable && movable->kind == Mention::Kind::kObject && movable->names.size() > 1)
    explicit_count = static_cast<int>(movable->names.size());
  if (movable && movable->count == 0) {
    // "red bricks, four of them": the number said after the group
    const int n = count_of_them(a, movable->end);
    if (n > 0 && (movable->names.empty() || n <= static_cast<int>(movable->names.size()))) explicit_count = n;
  }

}

}  // namespace mortar::interpret::internal
