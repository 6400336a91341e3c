#include "standing_refs.hpp"

#include <algorithm>
#include <cctype>

#include "numbers.hpp"
#include "structures.hpp"
#include "text.hpp"
#include "mortar/core/words.hpp"

namespace mortar::interpret::internal {

namespace {

using Tokens = std::vector<std::string>;

bool at(const Tokens& t, std::size_t k, std::string_view w) { return k < t.size() && t[k] == w; }

std::string join(const Tokens& t, std::size_t from, std::size_t to) {
  std::string out;
  for (std::size_t k = from; k < to && k < t.size(); ++k) out += (out.empty() ? "" : " ") + t[k];
  return out;
}

// The support named at token k ("table 2", "table_2", "the wall table"): its name and the
// tokens it takes, or "".
std::string support_at(const SceneIndex& idx, const Tokens& t, std::size_t k, std::size_t& len) {
  const std::size_t start = k;
  if (at(t, k, "the")) ++k;
  for (const auto& name : idx.supports()) {
    const auto* o = idx.scene().find(name);
    std::vector<Tokens> forms = {split_tokens(lower_case(name))};
    std::string spaced = lower_case(name);
    std::replace(spaced.begin(), spaced.end(), '_', ' ');
    forms.push_back(split_tokens(spaced));
    if (o && !o->label.empty()) forms.push_back(split_tokens(lower_case(o->label)));
    for (const auto& f : forms) {
      if (f.empty() || k + f.size() > t.size()) continue;
      if (std::equal(f.begin(), f.end(), t.begin() + static_cast<long>(k))) {
        len = k + f.size() - start;
        return name;
      }
    }
  }
  return "";
}

// The structures that stand on work tables (walls, towers, rows of two or more).
std::vector<StandingStructure> built(const SceneIndex& idx) {
  std::vector<StandingStructure> out;
  for (const auto& s : standing_structures(idx)) {
    if (s.objects.size() >= 2) out.push_back(s);
  }
  return out;
}

// The supports of `type` (a table's type) other than `not_this`.
std::vector<std::string> others_of_type(const SceneIndex& idx, const std::string& type, const std::string& not_this) {
  std::vector<std::string> out;
  for (const auto& n : idx.supports()) {
    if (n != not_this && idx.type_of(n) == type) out.push_back(n);
  }
  return out;
}

bool structure_noun(const std::string& w) {
  return w == "wall" || w == "tower" || w == "stack" || w == "row" || w == "structure" || w == "bricks" ||
         w == "blocks" || w == "stuff";
}

// "Table 2 is the one with the wall on it; … the other one": the other one named.
std::optional<std::string> the_other_one(const SceneIndex& idx, const Tokens& t) {
  for (std::size_t k = 0; k + 4 < t.size(); ++k) {
    std::size_t len = 0;
    const std::string named = support_at(idx, t, k, len);
    if (named.empty() || !at(t, k + len, "is") || !at(t, k + len + 1, "the") || !at(t, k + len + 2, "one")) continue;
    std::size_t e = k + len + 3;
    while (e < t.size() && t[e] != ";" && t[e] != "," && t[e] != "." && t[e] != "so") ++e;
    const auto others = others_of_type(idx, idx.type_of(named), named);
    if (e >= t.size() || others.size() != 1) return std::nullopt;
    Tokens rest(t.begin() + static_cast<long>(e + 1), t.end());
    for (std::size_t j = 0; j + 2 < rest.size() + 1; ++j) {
      if (at(rest, j, "the") && at(rest, j + 1, "other") &&
          (at(rest, j + 2, "one") || at(rest, j + 2, idx.type_of(named)))) {
        rest.erase(rest.begin() + static_cast<long>(j), rest.begin() + static_cast<long>(j + 3));
        rest.insert(rest.begin() + static_cast<long>(j), others[0]);
        return join(Tokens(t.begin(), t.begin() + static_cast<long>(k)), 0, k) + (k ? " " : "") + join(rest, 0, rest.size());
      }
    }
    return std::nullopt;
  }
  return std::nullopt;
}

// "the table without the wall", "the table with nothing on it", "the empty table": the one
// support of that type with no structure on it, while another has one.
std::optional<std::string> the_bare_one(const SceneIndex& idx, const Tokens& t) {
  const auto standing = built(idx);
  if (standing.empty()) return std::nullopt;
  for (std::size_t k = 0; k + 2 < t.size(); ++k) {
    if (!at(t, k, "the")) continue;
    std::size_t e = 0;
    std::string type;
    if (at(t, k + 1, "empty") || at(t, k + 1, "free") || at(t, k + 1, "clear") || at(t, k + 1, "bare")) {
      type = idx.type_of_word(t[k + 2]);
      e = k + 3;
    } else if (!(type = idx.type_of_word(t[k + 1])).empty() &&
               (at(t, k + 2, "without") || (at(t, k + 2, "with") && (at(t, k + 3, "no") || at(t, k + 3, "nothing"))))) {
      e = k + 3;
      if (at(t, e, "no") || at(t, e, "nothing")) ++e;
      if (at(t, e, "the") || at(t, e, "a")) ++e;
      if (at(t, e, "on")) e += at(t, e + 1, "it") ? 2 : 1;
      else if (e < t.size() && structure_noun(t[e])) ++e;
      else continue;
      if (at(t, e, "on") && at(t, e + 1, "it")) e += 2;
    } else {
      continue;
    }
    if (type.empty()) continue;
    std::vector<std::string> bare;
    for (const auto& n : idx.supports()) {
      if (idx.type_of(n) != type) continue;
      const bool has = std::any_of(standing.begin(), standing.end(), [&](const auto& s) { return s.support == n; });
      if (!has) bare.push_back(n);
    }
    if (bare.size() != 1 || others_of_type(idx, type, bare[0]).empty()) continue;
    return join(t, 0, k) + (k ? " " : "") + bare[0] + " " + join(t, e, t.size());
  }
  return std::nullopt;
}

// The standing structure a phrase at token k means: "the wall (on table 2)", "the one on
// table 2"; the only one when no support is said. `len` takes the words.
const StandingStructure* structure_at(const SceneIndex& idx, const std::vector<StandingStructure>& s, const Tokens& t,
                                      std::size_t k, std::size_t& len) {
  std::size_t j = k;
  if (at(t, j, "the")) ++j;
  if (!(at(t, j, "one") || (j < t.size() && structure_noun(t[j])))) return nullptr;
  ++j;
  const std::size_t noun_end = j;
  std::string on;
  if (at(t, j, "on") || at(t, j, "at") || at(t, j, "over")) {
    std::size_t l = 0;
    on = support_at(idx, t, j + 1, l);
    if (!on.empty()) j += 1 + l;
  }
  len = j - k;
  const StandingStructure* found = nullptr;
  for (const auto& x : s) {
    if (!on.empty() && x.support != on) continue;
    if (found) return nullptr;  // two of them: which one is not said
    found = &x;
  }
  if (!found && !on.empty() && s.size() == 1) {
    // "a copy of the wall on table 1" with the one wall elsewhere: table 1 is where the copy goes
    len = noun_end - k;
    return &s[0];
  }
  return found;
}

// "a second wall on table 1, same as the one on table 2", "make a copy of the wall on table
// 1": a wall of the standing one's courses on the other surface named.
std::optional<std::string> copy_of_standing(const SceneIndex& idx, const Tokens& t) {
  const auto standing = built(idx);
  for (std::size_t k = 0; k + 2 < t.size(); ++k) {
    std::size_t from = k, len = 0;
    if (at(t, k, "same") && at(t, k + 1, "as")) from = k + 2;
    else if (at(t, k, "like") || at(t, k, "matching")) from = k + 1;
    else if (at(t, k, "copy") && at(t, k + 1, "of")) from = k + 2;
    else continue;
    const StandingStructure* s = structure_at(idx, standing, t, from, len);
    if (!s || s->kind != StandingStructure::Kind::kWall) continue;
    std::string target;
    for (std::size_t j = 0; j < t.size() && target.empty(); ++j) {
      std::size_t l = 0;
      const std::string n = support_at(idx, t, j, l);
      if (!n.empty() && n != s->support && (at(t, j - 1, "on") || at(t, j - 1, "onto") || at(t, j - 1, "to"))) target = n;
    }
    if (target.empty()) continue;
    return "build a wall of " + std::to_string(s->layers) + " courses of " + std::to_string(s->per_layer) + " " +
           s->type + "s on " + target;
  }
  return std::nullopt;
}

// "take two bricks off the top of the wall and put them on table 1", "lift the top course off
// the wall onto table 1": the topmost objects by name, top first.
std::optional<std::string> off_the_top(const SceneIndex& idx, const Tokens& t) {
  const auto standing = built(idx);
  static const char* const kVerbs[] = {"take", "lift", "remove", "grab", "pull", "move", "get"};
  for (std::size_t k = 0; k + 4 < t.size(); ++k) {
    if (std::none_of(std::begin(kVerbs), std::end(kVerbs), [&](const char* v) { return t[k] == v; })) continue;
    std::size_t j = k + 1;
    int n = 0;
    bool course = false;
    if (auto v = number_word(t[j]); v && *v >= 1) n = static_cast<int>(*v), ++j;
    else if (!t[j].empty() && std::all_of(t[j].begin(), t[j].end(), ::isdigit)) n = std::stoi(t[j]), ++j;
    else if (at(t, j, "the") && at(t, j + 1, "top") &&
             (at(t, j + 2, "course") || at(t, j + 2, "row") || at(t, j + 2, "layer")))
      course = true, j += 3;
    else continue;
    if (n > 0 && j < t.size() && !idx.type_of_word(t[j]).empty()) ++j;
    if (!(at(t, j, "off") || at(t, j, "from"))) continue;
    ++j;
    if (at(t, j, "of")) ++j;
    if (at(t, j, "the") && at(t, j + 1, "top") && at(t, j + 2, "of")) j += 3;
    std::size_t len = 0;
    const StandingStructure* s = structure_at(idx, standing, t, j, len);
    if (!s) continue;
    j += len;
    std::vector<std::string> names = s->objects;
    const auto& scene = idx.scene();
    std::stable_sort(names.begin(), names.end(), [&](const std::string& a, const std::string& b) {
      return scene.find(a)->X_WO.translation().z() > scene.find(b)->X_WO.translation().z() + 1e-6;
    });
    if (course) {
      const double top = scene.find(names[0])->X_WO.translation().z();
      std::erase_if(names, [&](const std::string& x) { return scene.find(x)->X_WO.translation().z() < top - 0.01; });
    } else {
      if (n > static_cast<int>(names.size())) return std::nullopt;
      names.resize(static_cast<std::size_t>(n));
    }
    // "… and put them on table 1": the place the rest of the sentence names
    if (at(t, j, "and") && j + 2 < t.size() && (at(t, j + 2, "them") || at(t, j + 2, "it") || at(t, j + 2, "those")))
      j += 3;
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i)
      list += (i == 0 ? "" : i + 1 == names.size() ? " and " : ", ") + names[i];
    return join(t, 0, k) + (k ? " " : "") + "put " + list + " " + join(t, j, t.size());
  }
  return std::nullopt;
}

}  // namespace

std::optional<std::string> standing_reference(std::string_view text, const SceneIndex& index) {
  const Tokens t = split_tokens(lower_case(text));
  if (auto r = the_other_one(index, t)) return r;
  if (auto r = the_bare_one(index, t)) return r;
  if (auto r = copy_of_standing(index, t)) return r;
  if (auto r = off_the_top(index, t)) return r;
  return std::nullopt;
}

}  // namespace mortar::interpret::internal
