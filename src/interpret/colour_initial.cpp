#include "colour_initial.hpp"

#include <algorithm>
#include <vector>

#include "exception_words.hpp"

namespace mortar::interpret::internal {

using namespace exception_words;  // NOLINT: the shared token words

namespace {

// "colour", "colors", "colour's": the word for colour.
bool colour_noun(const std::string& w) {
  return w == "colour" || w == "color" || w == "colours" || w == "colors" || w == "colourname" || w == "colorname";
}

bool start_verb(const std::string& w) {
  return w == "start" || w == "starts" || w == "begin" || w == "begins" || w == "starting" || w == "beginning";
}

}  // namespace

std::optional<ColourInitial> colours_by_initial(std::string_view text, const SceneIndex& idx) {
  const std::vector<Token> t = tokens(text);
  for (std::size_t i = 1; i + 4 < t.size(); ++i) {
    if (!(at(t, i, "whose") || at(t, i, "with")) || !colour_noun(t[i + 1].w)) continue;
    std::size_t k = i + 2;
    if (at(t, k, "name") || at(t, k, "names")) ++k;
    if (k >= t.size() || !start_verb(t[k].w) || !at(t, k + 1, "with")) continue;
    k += 2;
    if (at(t, k, "the") || at(t, k, "a") || at(t, k, "an")) ++k;
    if (at(t, k, "letter")) ++k;
    if (k >= t.size() || t[k].w.size() != 1) continue;
    const char letter = t[k].w[0];
    const std::string type = type_of_noun(idx, t[i - 1].w);
    if (type.empty()) continue;
    std::vector<std::string> colours;
    for (const auto& n : idx.of_type(type)) {
      std::string c = idx.scene().find(n)->color;
      std::transform(c.begin(), c.end(), c.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
      if (!c.empty() && c[0] == letter && std::find(colours.begin(), colours.end(), c) == colours.end()) colours.push_back(c);
    }
    ColourInitial out;
    out.noun = std::string(text.substr(t[i - 1].begin, t[i - 1].end - t[i - 1].begin));
    if (colours.empty()) {
      out.none_with = std::string(1, letter);
      return out;
    }
    std::string said;
    for (std::size_t c = 0; c < colours.size(); ++c) {
      said += (c == 0 ? "" : c + 1 == colours.size() ? " and " : ", ") + colours[c];
    }
    out.text = std::string(text.substr(0, t[i - 1].begin)) + said + " " + out.noun + std::string(text.substr(t[k].end));
    return out;
  }
  return std::nullopt;
}

}  // namespace mortar::interpret::internal
