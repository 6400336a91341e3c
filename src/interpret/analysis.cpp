#include "analysis.hpp"

#include <algorithm>
#include <sstream>

#include "mentions_bare.hpp"
#include "task_parse.hpp"

namespace mortar::interpret::internal {

namespace {
std::vector<std::string> split_words(std::string_view seq) {
  std::vector<std::string> out;
  std::istringstream in{std::string(seq)};
  std::string t;
  while (in >> t) out.push_back(t);
  return out;
}
}  // namespace

const std::string& Analysis::at(std::size_t i) const {
  static const std::string kEmpty;
  return i < s.words.size() ? s.words[i].w : kEmpty;
}

const std::string& Analysis::raw(std::size_t i) const {
  static const std::string kEmpty;
  return i < s.words.size() ? s.words[i].raw : kEmpty;
}

bool Analysis::has(std::string_view canon) const { return find(canon) < size(); }

bool Analysis::has_raw(std::string_view word) const {
  for (const auto& w : s.words) {
    if (w.raw == word) return true;
  }
  return false;
}

std::size_t Analysis::find(std::string_view canon, std::size_t from) const {
  for (std::size_t i = from; i < size(); ++i) {
    if (s.words[i].w == canon) return i;
  }
  return size();
}

std::size_t Analysis::find_seq(std::string_view seq, std::size_t from) const {
  const auto parts = split_words(seq);
  if (parts.empty()) return size();
  for (std::size_t i = from; i + parts.size() <= size(); ++i) {
    bool ok = true;
    for (std::size_t k = 0; k < parts.size() && ok; ++k) {
      ok = s.words[i + k].w == parts[k] || s.words[i + k].raw == parts[k];
    }
    if (ok) return i;
  }
  return size();
}

bool Analysis::has_seq(std::string_view seq) const { return find_seq(seq) < size(); }

Analysis make_analysis(std::string_view text, const SceneIndex& index, const Context& ctx) {
  Analysis a;
  a.s = analyse(text, index.scene());
  a.index = &index;
  a.ctx = &ctx;
  a.mentions = find_mentions(a.s, index);
  add_bare_attribute_mentions(a.s, index, a.mentions);
  a.in_mention.assign(a.size(), false);
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun) continue;
    // a name's own words are the mention's ("the right tray" names no edge)
    for (std::size_t i = std::min(m.head, m.name_begin); i < m.end && i < a.size(); ++i) a.in_mention[i] = true;
  }
  resolve_place_pronouns(a);
  return a;
}

Interpretation program(nlohmann::json prog, double confidence) {
  Interpretation r;
  r.kind = Interpretation::Kind::kProgram;
  r.primitives = std::move(prog);
  r.confidence = confidence < 0.05 ? 0.05 : (confidence > 0.99 ? 0.99 : confidence);
  return r;
}

Interpretation clarify(std::string question, std::vector<std::string> choices, double confidence) {
  Interpretation r;
  r.kind = Interpretation::Kind::kClarify;
  r.message = std::move(question);
  r.choices = std::move(choices);
  r.confidence = confidence;
  return r;
}

Interpretation reject(std::string reason) {
  Interpretation r;
  r.kind = Interpretation::Kind::kReject;
  r.message = std::move(reason);
  r.confidence = 0.9;
  return r;
}

Interpretation refuse(std::string reason) {
  Interpretation r = reject(std::move(reason));
  r.kind = Interpretation::Kind::kInfeasible;
  return r;
}

std::string or_list(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

std::vector<Length> object_lengths(const Analysis& a) {
  std::vector<Length> out;
  for (std::size_t i = 0; i + 2 < a.size() + 1; ++i) {
    const bool one = a.raw(i) == "a" || a.raw(i) == "an";
    if (!a.w()[i].is_num && !one) continue;
    const std::string type = a.index->type_of_word(a.at(i + 1));
    const std::string& unit = a.raw(i + 2);
    const bool width = unit == "width" || unit == "widths" || unit == "wide";
    const bool length = unit == "length" || unit == "lengths";
    const bool height = unit == "height" || unit == "heights";
    if (type.empty() || !(width || length || height)) continue;
    const auto names = a.index->of_type(type);
    if (names.empty()) continue;
    const auto* o = a.index->scene().find(names[0]);
    const double n = one ? 1.0 : a.w()[i].num;
    const double side = height ? o->size.z() : width ? std::min(o->size.x(), o->size.y()) : std::max(o->size.x(), o->size.y());
    out.push_back({n * side, i, i + 3});
  }
  return out;
}

std::optional<AmountHit> find_amount(const Analysis& a) {
  // Longest phrases first.
  static const std::pair<const char*, const char*> kPhrases[] = {
      {"a tiny bit", "tiny"},        {"tiny bit", "tiny"},          {"a wee bit", "slightly"},
      {"a little bit", "a_bit"},     {"little bit", "a_bit"},       {"a fair bit", "somewhat"},
      {"a good bit", "somewhat"},    {"quite a bit", "somewhat"},   {"a long way", "a_lot"},
      {"a great deal", "a_lot"},     {"a good deal", "a_lot"},      {"a fair amount", "somewhat"},
      {"a small amount", "slightly"}, {"a hair", "tiny"},           {"a smidge", "tiny"},
      {"a smidgen", "tiny"},         {"a fraction", "tiny"},        {"a touch", "slightly"},
      {"a tad", "slightly"},         {"a little", "slightly"},      {"a bit", "a_bit"},
      {"a lot", "a_lot"},            {"a ways", "a_lot"},           {"hair", "tiny"},
      {"smidge", "tiny"},            {"tiny", "tiny"},              {"barely", "tiny"},
      {"minimally", "tiny"},         {"marginally", "tiny"},        {"slightly", "slightly"},
      {"slight", "slightly"},        {"touch", "slightly"},         {"tad", "slightly"},
      {"little", "slightly"},        {"bit", "a_bit"},              {"somewhat", "somewhat"},
      {"moderately", "somewhat"},    {"some", "somewhat"},          {"lots", "a_lot"},
      {"much", "a_lot"},             {"significantly", "a_lot"},    {"considerably", "a_lot"},
      {"substantially", "a_lot"},    {"way", "a_lot"},              {"far", "a_lot"},
      {"loads", "a_lot"},            {"plenty", "a_lot"},
  };
  for (const auto& [phrase, amount] : kPhrases) {
    const std::size_t i = a.find_seq(phrase);
    if (i >= a.size()) continue;
    const std::size_t n = split_words(phrase).size();
    // "far" / "way" only as amounts when not "far edge" / "way back"... keep simple:
    const std::string next = a.at(i + n);
    if ((std::string_view(phrase) == "far" || std::string_view(phrase) == "way") &&
        (next == "edge" || next == "side" || next == "corner" || next == "end")) {
      continue;
    }
    if (std::string_view(phrase) == "far" && i > 0 && (a.at(i - 1) == "how" || a.at(i - 1) == "as")) continue;
    // "all the way to the right edge" is a place, not an amount
    if (std::string_view(phrase) == "way" && i > 0 && a.at(i - 1) == "the") continue;
    if (std::string_view(phrase) == "some" && next != "more" && !is_direction(next) && next != "to") continue;
    if (std::string_view(phrase) == "way" && !(next == "more" || is_direction(next) || next == "to" ||
                                               next == "back" || next == "over" || next == "further"))
      continue;
    return AmountHit{amount, i, i + n};
  }
  return std::nullopt;
}

std::optional<AnchorHit> find_anchor(const Analysis& a) {
  auto dir_of = [&](std::size_t i) -> std::string {
    const std::string& w = a.at(i);
    const std::string& r = a.raw(i);
    if (w == "left" || w == "right" || w == "front" || w == "back") return w;
    if (r == "far" || r == "rear" || r == "backside" || r == "top") return r == "top" ? "back" : "back";
    if (r == "near" || r == "nearest" || r == "bottom") return "front";
    if (w == "forward") return "back";
    return "";
  };
  auto is_start_word = [&](std::size_t i) {
    const std::string& r = a.raw(i);
    return r == "starting" || r == "start" || r == "starts" || r == "begin" || r == "beginning" ||
           r == "begins" || r == "from";
  };
  auto start_before = [&](std::size_t b) {
    for (std::size_t k = b; k > 0 && k + 4 > b; --k) {
      if (is_start_word(k - 1)) return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& w = a.at(i);
    const std::string& r = a.raw(i);
    if (w == "corner") {
      if (i < a.in_mention.size() && a.in_mention[i]) continue;  // "the brick in the back left corner"
      std::string fb, lr;
      std::size_t b = i;
      for (std::size_t k = i; k > 0 && k + 4 > i; --k) {
        const std::string d = dir_of(k - 1);
        if ((d == "front" || d == "back") && fb.empty()) {
          fb = d;
          b = k - 1;
        } else if ((d == "left" || d == "right") && lr.empty()) {
          lr = d;
          b = k - 1;
        }
      }
      // "the left corner at the back", "the corner at the front right"
      std::size_t e = i + 1;
      for (std::size_t k = i + 1; k < a.size() && k < i + 6 && (fb.empty() || lr.empty()); ++k) {
        const std::string& x = a.at(k);
        if (x == "," || x == "and" || x == "of" || is_punct(x)) break;
        const std::string d = (x == "at" || x == "in" || x == "on" || x == "the" || x == "toward") ? "" : dir_of(k);
        if ((d == "front" || d == "back") && fb.empty()) fb = d, e = k + 1;
        else if ((d == "left" || d == "right") && lr.empty()) lr = d, e = k + 1;
        else if (!(x == "at" || x == "in" || x == "on" || x == "the" || x == "toward")) break;
      }
      if (!fb.empty() && !lr.empty()) return AnchorHit{fb + "_" + lr + "_corner", b, std::max(e, i + 1), start_before(b)};
      continue;
    }
    if (w == "edge" || w == "side" || r == "half" || r == "end" || r == "part") {
      if (i == 0) continue;
      if (i < a.in_mention.size() && a.in_mention[i]) continue;
      const std::string d = dir_of(i - 1);
      if (d.empty()) continue;
      const std::string kind = w == "edge" || r == "end" ? "edge" : "side";
      return AnchorHit{d + "_" + kind, i - 1, i + 1, start_before(i - 1)};
    }
    if (w == "center") {
      // "on 90 mm centres", "400 on centre", "centre to centre": a spacing, no place
      const bool pitch = r == "centres" || r == "centers" || a.at(i + 1) == "to" ||
                         (i >= 2 && a.raw(i - 1) == "on" && (a.w()[i - 2].is_num || unit_metres(a.at(i - 2))));
      if (pitch) continue;
      // "centre it" as a verb is an ALIGN, handled by the refinement parser; here any mention
      return AnchorHit{"center", i, i + 1, start_before(i)};
    }
  }
  // "on the left of Table 2", "at the back", "from the left"
  for (std::size_t i = 1; i < a.size(); ++i) {
    const std::string d = dir_of(i);
    if (d.empty() || a.at(i - 1) != "the") continue;
    if (i < a.in_mention.size() && a.in_mention[i]) continue;  // "the brick on the left": which one
    if (i < 2) continue;
    const std::string& prep = a.at(i - 2);
    const std::string& next = a.at(i + 1);
    if (next == "edge" || next == "side" || next == "corner") continue;
    const bool ok_prep = prep == "on" || prep == "at" || prep == "in" || prep == "from" ||
                         prep == "along" || prep == "toward" || prep == "over" || prep == "near" ||
                         prep == "by" || a.raw(i - 2) == "nearer";
    if (!ok_prep) continue;
    // "to the left of brick 2" is a side of an object, not an anchor.
    const bool start = start_before(i - 1) || prep == "from";
    // "in the front left of Table 3", "at the back-right": a corner without the word
    {
      std::size_t k = i + 1;
      if (a.at(k) == "-") ++k;
      const std::string d2 = dir_of(k);
      const bool fb1 = d == "front" || d == "back", fb2 = d2 == "front" || d2 == "back";
      const std::string& after = a.at(k + 1);
      if (!d2.empty() && fb1 != fb2 && !(k < a.in_mention.size() && a.in_mention[k]) &&
          (after.empty() || after == "of" || after == "," || after == "and" || is_punct(after) ||
           after == "on" || after == "please" || a.raw(k + 1) == "area" || a.raw(k + 1) == "part" ||
           a.raw(k + 1) == "region" || a.raw(k + 1) == "section" || a.raw(k + 1) == "quarter" ||
           a.raw(k + 1) == "zone")) {
        const std::string fb = fb1 ? d : d2, lr = fb1 ? d2 : d;
        return AnchorHit{fb + "_" + lr + "_corner", i - 2, k + 1, start};
      }
    }
    return AnchorHit{d + (start ? "_edge" : "_side"), i - 2, i + 1, start};
  }
  return std::nullopt;
}

const PastTurn* last_program_turn(const Context& ctx) {
  for (auto it = ctx.history.rbegin(); it != ctx.history.rend(); ++it) {
    if (it->status == "ok" && it->primitives.is_array() && !it->primitives.empty()) return &*it;
    if (it->status == "ok") return nullptr;
  }
  return nullptr;
}

std::string default_support(const Context& ctx, const nlohmann::json& selection) {
  const std::string task = selection.is_object() && selection.contains("task") ? selection["task"].get<std::string>() : "";
  for (auto it = ctx.plan_tasks.rbegin(); it != ctx.plan_tasks.rend(); ++it) {
    if ((task.empty() || it->op == task) && !it->target.empty()) return it->target;
  }
  if (!ctx.plan_tasks.empty() && !ctx.plan_tasks.back().target.empty()) return ctx.plan_tasks.back().target;
  // From the conversation: the target of the most recent task primitive.
  for (auto it = ctx.history.rbegin(); it != ctx.history.rend(); ++it) {
    if (it->status != "ok" || !it->primitives.is_array()) continue;
    for (auto p = it->primitives.rbegin(); p != it->primitives.rend(); ++p) {
      if (p->is_object() && p->contains("target") && (*p)["target"].is_string()) {
        if (task.empty() || p->value("op", "") == task) return (*p)["target"].get<std::string>();
      }
    }
  }
  for (auto it = ctx.history.rbegin(); it != ctx.history.rend(); ++it) {
    if (it->status != "ok" || !it->primitives.is_array()) continue;
    for (auto p = it->primitives.rbegin(); p != it->primitives.rend(); ++p) {
      if (p->is_object() && p->contains("target") && (*p)["target"].is_string())
        return (*p)["target"].get<std::string>();
    }
  }
  return "";
}

}  // namespace mortar::interpret::internal
