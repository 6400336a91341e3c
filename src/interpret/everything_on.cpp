#include "exceptions.hpp"

#include "exception_words.hpp"
#include "task_frame.hpp"

#include <cctype>
#include <utility>

namespace mortar::interpret::internal {

using namespace exception_words;  // NOLINT: the shared words of this reader family

namespace {

// The words of a name or label as the tokens read them: "Pallet_B" -> pallet, b.
std::vector<std::string> name_tokens(const std::string& name) {
  std::string spaced;
  for (char c : name) spaced.push_back(c == '_' || c == '-' ? ' ' : c);
  std::vector<std::string> out;
  for (const auto& t : tokens(spaced)) out.push_back(t.w);
  return out;
}

// The support whose name or label the tokens spell from k on, and how many tokens it takes.
std::pair<std::string, std::size_t> support_at(const std::vector<Token>& t, std::size_t k, const SceneIndex& idx) {
  for (const auto& s : idx.supports()) {
    const scene::Object* o = idx.scene().find(s);
    for (const std::string& said : {s, o ? o->label : std::string()}) {
      const auto words = name_tokens(said);
      if (words.empty() || k + words.size() > t.size()) continue;
      bool all = true;
      for (std::size_t n = 0; n < words.size() && all; ++n) all = t[k + n].w == words[n];
      if (all) return {s, words.size()};
    }
  }
  return {"", 0};
}

}  // namespace

std::optional<std::string> everything_on_support(std::string_view text, const SceneIndex& idx) {
  const std::vector<Token> t = tokens(text);
  for (std::size_t i = 0; i + 2 < t.size(); ++i) {
    // "everything (that is) on / from / off (the) pallet B", "all of it on the cart"
    if (!at(t, i, "everything")) continue;
    std::size_t k = i + 1;
    if ((at(t, k, "that") || at(t, k, "which")) && at(t, k + 1, "is")) k += 2;
    if (!(at(t, k, "on") || at(t, k, "from") || at(t, k, "off") || at(t, k, "in"))) continue;
    ++k;
    if (at(t, k, "the")) ++k;
    const auto [support, len] = support_at(t, k, idx);
    if (support.empty()) continue;
    std::vector<std::string> kinds;
    for (const auto& ty : idx.movable_types()) {
      if (!idx.on_support(ty, support).empty()) kinds.push_back(ty);
    }
    if (kinds.size() != 1) return std::nullopt;  // two kinds there: "everything" is for the planner to refuse or ask
    return std::string(text.substr(0, t[i].begin)) + "all the " + plural(kinds[0]) + " " +
           std::string(text.substr(t[i + 1].begin));
  }
  return std::nullopt;
}

}  // namespace mortar::interpret::internal
