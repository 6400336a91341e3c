#include "picked_groups.hpp"

#include <algorithm>
#include <cctype>
#include <utility>

namespace mortar::interpret::internal {

using namespace exception_words;  // NOLINT: the shared words of this reader family

namespace {

// The supply a phrase names after "of/on/off/from (the)" at token k, or "" (with k past it).
std::string support_after(const std::vector<Token>& t, std::size_t& k, const SceneIndex& idx) {
  if (!(at(t, k, "of") || at(t, k, "on") || at(t, k, "off") || at(t, k, "from") || at(t, k, "in"))) return "";
  std::size_t j = k + 1;
  if (at(t, j, "the")) ++j;
  if (j >= t.size()) return "";
  for (const auto& s : idx.supports()) {
    std::string lower;
    for (char c : s) lower.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    if (t[j].w == lower) return k = j, s;
  }
  const std::string ty = idx.type_of_word(t[j].w);
  if (ty.empty() || idx.is_movable_type(ty)) return "";
  std::string found;
  for (const auto& s : idx.supports()) {
    if (idx.type_of(s) != ty) continue;
    if (!found.empty()) return "";  // two pallets: which one is for the sentence to say
    found = s;
  }
  if (!found.empty()) k = j;
  return found;
}

// A picked group: "every other brick (on the cart)", "every second block", "alternate bricks",
// "the top layer of the pallet", "the top layer bricks". `chosen` are the objects meant, `pool`
// all those they were chosen from (the others stay where they stand).
struct Picked {
  std::size_t first = 0, last = 0;
  std::string type, support;
  std::vector<std::string> pool, chosen;
};

std::vector<std::string> movables_on(const SceneIndex& idx, const std::string& type, const std::string& support) {
  std::vector<std::string> out;
  for (const auto& ty : idx.movable_types()) {
    if (!type.empty() && ty != type) continue;
    for (const auto& n : support.empty() ? idx.of_type(ty) : idx.on_support(ty, support)) out.push_back(n);
  }
  return out;
}

std::optional<Picked> top_layer(const std::vector<Token>& t, std::size_t i, const SceneIndex& idx) {
  // "the top layer / row / course of the pallet", "the top layer bricks", "the upper layer"
  if (!(at(t, i, "top") || at(t, i, "upper") || at(t, i, "uppermost"))) return std::nullopt;
  static const char* const kLayer[] = {"layer", "course", "row", "tier", "level"};
  bool layer = false;
  for (const char* w : kLayer) layer = layer || at(t, i + 1, w);
  if (!layer) return std::nullopt;
  // "the top course of the wall": the wall's own course, which continuing it completes
  for (std::size_t j = i + 2; j < i + 5 && j < t.size(); ++j) {
    if (at(t, j, "wall") || at(t, j, "tower")) return std::nullopt;
  }
  Picked p;
  p.first = i > 0 && at(t, i - 1, "the") ? i - 1 : i;
  std::size_t k = i + 2;
  p.last = i + 1;
  if (k < t.size() && !(p.type = type_of_noun(idx, t[k].w)).empty()) p.last = k++;
  if (at(t, k, "of") && k + 1 < t.size() && !type_of_noun(idx, t[k + 1].w).empty()) {
    p.type = type_of_noun(idx, t[k + 1].w);  // "the top layer of bricks"
    p.last = k + 1;
    k += 2;
  }
  std::size_t s = k;
  p.support = support_after(t, s, idx);
  if (!p.support.empty()) p.last = s;
  p.pool = movables_on(idx, p.type, p.support);
  if (p.pool.empty()) return std::nullopt;
  double top = -1e9;
  for (const auto& n : p.pool) top = std::max(top, idx.scene().find(n)->box().top_z());
  for (const auto& n : p.pool) {
    if (idx.scene().find(n)->box().top_z() > top - 0.01) p.chosen.push_back(n);
  }
  if (p.type.empty()) p.type = idx.type_of(p.chosen.front());
  return p;
}

std::optional<Picked> alternation(const std::vector<Token>& t, std::size_t i, const SceneIndex& idx) {
  // "every other brick", "every second one", "alternate bricks", "every 2nd block", "every
  // third brick": the first, then each step-th one after it
  static const std::pair<const char*, std::size_t> kSteps[] = {
      {"other", 2}, {"second", 2}, {"2nd", 2}, {"third", 3}, {"3rd", 3}, {"fourth", 4}, {"4th", 4}, {"fifth", 5}, {"5th", 5}};
  std::size_t k = i, step = 0;
  for (const auto& [w, n] : kSteps) {
    if (at(t, i, "every") && at(t, i + 1, w)) k = i + 2, step = n;
  }
  if (step == 0 && (at(t, i, "alternate") || at(t, i, "alternating"))) k = i + 1, step = 2;
  if (step == 0) return std::nullopt;
  if (at(t, k, "one") && at(t, k + 1, "of")) k += 2;
  if (at(t, k, "the")) ++k;
  Phrase coloured;  // "every other blue block": by turns among the blue ones
  read_kept_colours(idx, t, k, coloured);
  Picked p;
  p.first = i;
  if (k >= t.size() || (p.type = type_of_noun(idx, t[k].w)).empty()) return std::nullopt;
  p.last = k++;
  std::size_t s = k;
  p.support = support_after(t, s, idx);
  if (!p.support.empty()) p.last = s;
  p.pool = movables_on(idx, p.type, p.support);
  std::vector<std::string> turns = p.pool;
  if (!coloured.colours_kept.empty()) {
    std::erase_if(turns, [&](const std::string& n) {
      const scene::Object* o = idx.scene().find(n);
      return !o || std::find(coloured.colours_kept.begin(), coloured.colours_kept.end(), o->color) == coloured.colours_kept.end();
    });
  }
  for (std::size_t n = 0; n < turns.size(); n += step) p.chosen.push_back(turns[n]);
  if (p.chosen.empty()) return std::nullopt;
  return p;
}

}  // namespace

std::optional<Counted> count_picked(std::string_view text, const std::vector<Token>& t, const SceneIndex& idx) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    auto p = top_layer(t, i, idx);
    if (!p) p = alternation(t, i, idx);
    if (!p) continue;
    Counted out;
    for (const auto& n : p->pool) {
      if (std::find(p->chosen.begin(), p->chosen.end(), n) == p->chosen.end()) out.exclude.push_back(n);
    }
    std::string noun = p->type + (p->chosen.size() == 1 ? "" : "s");
    if (!p->support.empty()) noun += " from " + p->support;
    out.text = std::string(text.substr(0, t[p->first].begin)) + std::to_string(p->chosen.size()) + " " + noun +
               std::string(text.substr(t[p->last].end));
    return out;
  }
  return std::nullopt;
}

}  // namespace mortar::interpret::internal
