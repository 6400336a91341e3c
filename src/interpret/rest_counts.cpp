#include "exceptions.hpp"

#include "exception_words.hpp"

#include <algorithm>

namespace mortar::interpret::internal {

using namespace exception_words;  // NOLINT: the shared words of this reader family

std::optional<std::string> standing_as_all(std::string_view text, const Context& ctx, const SceneIndex& idx) {
  if (!ctx.plan_tasks.empty()) return std::nullopt;
  const std::vector<Token> t = tokens(text);
  for (std::size_t i = 0; i + 2 < t.size(); ++i) {
    std::size_t k = i, first = i;
    std::string lead = "all the ";
    if (at(t, k, "respace") || (at(t, k, "space") && at(t, k + 1, "out"))) {
      // "respace the blocks along the back edge": the objects that stand, in a row again
      k += at(t, k, "space") ? 2 : 1;
      lead = "put all the ";
    } else if (at(t, k, "the")) {
      // "the (whole) row of blocks" with nothing planned: the ones that stand in one
      ++k;
      if (at(t, k, "whole") || at(t, k, "entire")) ++k;
      if (!(at(t, k, "row") || at(t, k, "line")) || !at(t, k + 1, "of")) continue;
      k += 2;
    } else {
      continue;
    }
    if (at(t, k, "the")) ++k;
    if (k >= t.size() || type_of_noun(idx, t[k].w).empty()) continue;
    std::string out = std::string(text.substr(0, t[first].begin)) + lead +
                      std::string(text.substr(t[k].begin, t[k].end - t[k].begin));
    if (lead.starts_with("put")) out += " in a row";
    return out + std::string(text.substr(t[k].end));
  }
  return std::nullopt;
}

namespace {

// "(the rest of the) small red (ones)": colour and size words from token k on, k past them.
void read_rest_modifiers(const SceneIndex& idx, const std::vector<Token>& t, std::size_t& k,
                         std::vector<std::string>& colours, std::optional<SizeWord>& size) {
  while (k < t.size()) {
    if (const auto sz = size_word(t[k].w)) size = sz;
    else if (is_colour(idx, t[k].w)) colours.push_back(scene_colour(idx, t[k].w));
    else break;
    ++k;
  }
}

}  // namespace

namespace {

// "whatever is left", "what's left", "whatever remains", "the leftovers", "the other half": the
// text with "the rest" in their place.
std::string rest_said_plainly(std::string_view text) {
  const std::vector<Token> t = tokens(text);
  for (std::size_t i = 0; i < t.size(); ++i) {
    std::size_t last = 0;
    const bool what = at(t, i, "whatever") || at(t, i, "what");
    if (what && (at(t, i + 1, "is") || at(t, i + 1, "remains")) && at(t, i + 2, "left")) last = i + 2;
    else if (what && (at(t, i + 1, "remains") || at(t, i + 1, "remain"))) last = i + 1;
    else if ((at(t, i, "whatevers") || at(t, i, "whats")) && at(t, i + 1, "left")) last = i + 1;
    else if (at(t, i, "the") && (at(t, i + 1, "leftovers") || (at(t, i + 1, "other") && at(t, i + 2, "half"))))
      last = at(t, i + 1, "other") ? i + 2 : i + 1;
    else continue;
    return std::string(text.substr(0, t[i].begin)) + "the rest" + std::string(text.substr(t[last].end));
  }
  return std::string(text);
}

// The objects earlier accepted turns put something on ("stack B on A": A).
std::vector<std::string> built_on(const Context& ctx) {
  std::vector<std::string> out;
  for (const auto& turn : ctx.history) {
    if (turn.status != "ok" || !turn.primitives.is_array()) continue;
    for (const auto& p : turn.primitives) {
      if (p.is_object() && p.contains("on_top_of") && p["on_top_of"].is_string()) out.push_back(p["on_top_of"].get<std::string>());
    }
  }
  return out;
}

}  // namespace

std::optional<Counted> rest_as_count(std::string_view said, const Context& ctx, const SceneIndex& idx) {
  if (ctx.plan_tasks.empty()) return std::nullopt;
  const std::string plain = rest_said_plainly(said);
  const std::string_view text = plain;
  const std::vector<Token> t = tokens(text);
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    // "the rest (of them / of the (small) bricks / ones)", "the remaining (red) ones / bricks",
    // "the other ones", "the others"
    if (!at(t, i, "the")) continue;
    std::size_t last = i + 1;
    std::string type;
    std::vector<std::string> colours;
    std::optional<SizeWord> size;
    auto noun_at = [&](std::size_t k) {
      if (k >= t.size()) return false;
      if (at(t, k, "ones")) return last = k, true;
      if (!(type = type_of_noun(idx, t[k].w)).empty()) return last = k, true;
      return false;
    };
    if (at(t, i + 1, "rest")) {
      if (at(t, i + 2, "of") && at(t, i + 3, "them")) last = i + 3;
      else if (at(t, i + 2, "of") && at(t, i + 3, "the")) {
        std::size_t k = i + 4;
        read_rest_modifiers(idx, t, k, colours, size);
        if (!noun_at(k)) continue;
      }
    } else if (at(t, i + 1, "remaining") || at(t, i + 1, "leftover") || at(t, i + 1, "other")) {
      std::size_t k = i + 2;
      read_rest_modifiers(idx, t, k, colours, size);
      if (!noun_at(k)) continue;
      if (at(t, i + 1, "other") && !at(t, k, "ones") && (k >= t.size() || t[k].w.back() != 's')) continue;
    } else if (at(t, i + 1, "others")) {
      last = i + 1;
    } else {
      continue;
    }
    const PlannedTask& before = ctx.plan_tasks.back();
    if (type.empty() && !before.objects.empty()) type = idx.type_of(before.objects.front());
    if (type.empty()) return std::nullopt;
    std::vector<std::string> used;
    for (const auto& pt : ctx.plan_tasks) used.insert(used.end(), pt.objects.begin(), pt.objects.end());
    // rearranged where they stood: the others standing there are the rest
    const bool in_place = !before.target.empty() && std::any_of(before.objects.begin(), before.objects.end(),
        [&](const std::string& n) { return idx.scene().rests_on(n, before.target); });
    const auto of_type = idx.of_type(type);
    const auto sized = size ? pick_by_size(idx.scene(), of_type, *size, 0) : of_type;
    Counted out;
    for (const auto& base : built_on(ctx)) {
      // "stack B on A", then "the rest": A, built on, is no more one of the rest than B
      const bool kind = std::find(of_type.begin(), of_type.end(), base) != of_type.end();
      if (kind && std::find(used.begin(), used.end(), base) == used.end()) {
        used.push_back(base);
        out.exclude.push_back(base);
      }
    }
    int left = 0;
    for (const auto& n : of_type) {
      if (std::find(used.begin(), used.end(), n) != used.end()) continue;
      const bool there = !in_place && !before.target.empty() && idx.scene().rests_on(n, before.target);
      const auto* o = idx.scene().find(n);
      const bool picked = std::find(sized.begin(), sized.end(), n) != sized.end() &&
                          (colours.empty() || std::find(colours.begin(), colours.end(), o->color) != colours.end());
      if (there) continue;  // already there
      if (!picked) {
        out.exclude.push_back(n);
        continue;
      }
      ++left;
    }
    if (left == 0) return std::nullopt;
    std::string said;  // "the rest of the red bricks": "6 red bricks", the colour still says which
    for (const auto& c : colours) said += c + " ";
    out.text = std::string(text.substr(0, t[i].begin)) + std::to_string(left) + " " + said + type +
               (left == 1 ? "" : "s") + std::string(text.substr(t[last].end));
    return out;
  }
  return std::nullopt;
}

}  // namespace mortar::interpret::internal
