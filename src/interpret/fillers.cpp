// Fillers, hedges, politeness and spoken step markers around a request (see rambling.hpp).
// Every phrase is data in the tables below; where a word also means something ("right",
// "like", "so"), it is dropped only where it cannot mean it: at the start of a sentence,
// between commas, or at the end.
#include <array>
#include <initializer_list>

#include "rambling.hpp"
#include "text.hpp"

namespace mortar::interpret::internal {

namespace {

using Tokens = std::vector<std::string>;

// Filler words and phrases that mean nothing wherever they stand (tokens as split_tokens
// makes them: "that's" is "that" "'s").
const std::vector<Tokens>& anywhere() {
  static const std::vector<Tokens> k = {
      {"um"}, {"umm"}, {"uh"}, {"uhm"}, {"erm"}, {"er"}, {"err"}, {"ehm"}, {"hmm"}, {"hm"},
      {"maybe"}, {"perhaps"}, {"basically"}, {"literally"}, {"honestly"}, {"innit"},
      {"you", "know"}, {"let", "me", "think"}, {"let", "me", "see"}, {"let", "'s", "see"},
      {"if", "you", "can"}, {"if", "you", "could"}, {"if", "you", "would"}, {"if", "possible"},
      {"if", "you", "don", "'t", "mind"}, {"if", "you", "do", "not", "mind"},
      {"if", "that", "'s", "alright", "with", "you"}, {"if", "that", "'s", "all", "right", "with", "you"},
      {"if", "that", "'s", "ok", "with", "you"}, {"if", "that", "'s", "okay", "with", "you"},
      {"if", "that", "'s", "alright"}, {"if", "that", "'s", "all", "right"}, {"if", "that", "'s", "ok"},
      {"if", "that", "'s", "okay"}, {"if", "that", "'s", "fine"}, {"if", "that", "works"},
      {"when", "you", "get", "a", "moment"}, {"when", "you", "get", "a", "chance"},
      {"when", "you", "get", "a", "minute"}, {"when", "you", "have", "a", "moment"},
      {"when", "you", "have", "a", "minute"}, {"when", "you", "'re", "ready"}, {"when", "you", "are", "ready"},
      {"would", "you", "be", "so", "kind", "as", "to"}, {"would", "you", "kindly"},
      {"be", "a", "dear", "and"}, {"be", "a", "star", "and"}, {"be", "a", "love", "and"},
      {"what", "i", "'d", "like", "you", "to", "do", "is"}, {"what", "i", "would", "like", "you", "to", "do", "is"},
      {"what", "i", "want", "you", "to", "do", "is"}, {"what", "i", "need", "you", "to", "do", "is"},
      {"what", "i", "'d", "like", "is"}, {"what", "i", "want", "is"}, {"what", "i", "need", "is"},
      {"what", "we", "need", "is"}, {"what", "we", "want", "is"},
      {"i", "'d", "like", "you", "to"}, {"i", "would", "like", "you", "to"}, {"i", "want", "you", "to"},
      {"i", "need", "you", "to"}, {"i", "'d", "like", "it", "if", "you", "could"},
      {"i", "'m", "thinking"}, {"i", "am", "thinking"}, {"i", "suppose"}, {"i", "guess"}, {"i", "reckon"},
      {"i", "think"}, {"the", "first", "thing", "is"}, {"nothing", "fancy"},
      {"thanks", "a", "lot", "mate"}, {"thanks", "a", "lot"}, {"thanks", "a", "million"}, {"thanks", "a", "bunch"},
      {"thanks", "mate"}, {"cheers", "mate"}, {"cheers"}, {"first", "off"}, {"first", "of", "all"},
      {"to", "start", "with"}, {"for", "starters"},
  };
  return k;
}

// Words that are fillers only between commas (or a bracket, or the turn's edges): "…, like, …".
const std::vector<Tokens>& between_commas() {
  static const std::vector<Tokens> k = {{"like"}, {"yes"}, {"yeah"}, {"yep"}, {"right"}, {"ok"}, {"okay"},
                                        {"so"}, {"well"}, {"mate"}, {"you", "see"}, {"now"}, {"alright"},
                                        {"see"}, {"look"}, {"listen"}, {"anyway"}, {"oh"}, {"then", "so"}};
  return k;
}

// Words that open a sentence and say nothing: "right, so, …", "okay so …", "hiya! …".
bool opener(const Tokens& t, std::size_t i) {
  static const std::array<const char*, 18> kAlways = {"so", "ok", "okay", "alright", "well", "hiya", "hi", "hey",
                                                      "hello", "oh", "anyway", "yes", "yeah", "listen", "and",
                                                      "right", "look", "now"};
  const std::string& w = t[i];
  const std::string next = i + 1 < t.size() ? t[i + 1] : "";
  for (const char* a : kAlways) {
    if (w != a) continue;
    // "right" and "look" and "now" and "and" only before a pause or another opener: "right side",
    // "now put …" keep their meaning in the words that follow
    if (w == "right" || w == "look" || w == "now" || w == "and")
      return next == "," || next == "!" || next == "so" || next == "then" || next == "ok" || next == "okay";
    return true;
  }
  return false;
}

// Words that close a turn and say nothing: "…, ok?", "…, cheers", "thanks!", "that's it".
const std::vector<Tokens>& closers() {
  static const std::vector<Tokens> k = {{"ok"}, {"okay"}, {"yeah"}, {"yes"}, {"right"}, {"alright"}, {"thanks"},
                                        {"thank", "you"}, {"ta"}, {"mate"}, {"that", "'s", "all", "really"},
                                        {"that", "'s", "all"}, {"that", "'s", "it"}, {"all", "good"},
                                        {"got", "it"}, {"please"}, {"really"}, {"yep"}, {"sound"}};
  return k;
}

bool match_at(const Tokens& t, std::size_t i, const Tokens& p) {
  if (i + p.size() > t.size()) return false;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (t[i + k] != p[k]) return false;
  }
  return true;
}

bool pause(const std::string& w) {
  return w == "," || w == "(" || w == ")" || w == "[" || w == "]" || w == "." || w == "!" || w == ";";
}
bool stop(const std::string& w) { return w == "." || w == "!" || w == "?" || w == ";"; }

// The length of `p` at t[i] with the pauses said inside it ("what I'd like you to do, is"), or 0.
std::size_t match_with_pauses(const Tokens& t, std::size_t i, const Tokens& p) {
  std::size_t j = i;
  for (std::size_t k = 0; k < p.size(); ++k, ++j) {
    while (k > 0 && j < t.size() && t[j] == "," && p[k] != ",") ++j;
    if (j >= t.size() || t[j] != p[k]) return 0;
  }
  return j - i;
}

// Phrase by phrase in the order of the table, so that a hedge inside a lead-in goes first.
void drop_anywhere(Tokens& t) {
  for (const auto& p : anywhere()) {
    for (std::size_t i = 0; i < t.size(); ++i) {
      const std::size_t n = match_with_pauses(t, i, p);
      if (n > 0) t.erase(t.begin() + static_cast<long>(i), t.begin() + static_cast<long>(i + n));
    }
  }
}

void drop_between_commas(Tokens& t) {
  for (std::size_t i = 0; i < t.size(); ++i) {
    for (const auto& p : between_commas()) {
      if (!match_at(t, i, p)) continue;
      const std::size_t e = i + p.size();
      const bool before = i == 0 || pause(t[i - 1]);
      const bool after = e == t.size() || pause(t[e]) || t[e] == "?";
      if (!before || !after) continue;
      // "…, ok?" at the end: the question mark goes with it
      const std::size_t to = (e + 1 == t.size() && t[e] == "?") ? e + 1 : e;
      t.erase(t.begin() + static_cast<long>(i), t.begin() + static_cast<long>(to));
      if (i > 0) --i;
      break;
    }
  }
}

// Openers at the start of each sentence, closers at the end of the turn (with the "?" of
// "ok?": the turn is no question for it).
void trim_sentences(Tokens& t) {
  for (std::size_t s = 0; s < t.size(); ++s) {
    if (s > 0 && !stop(t[s - 1])) continue;
    while (s < t.size() && (opener(t, s) || t[s] == "," || t[s] == "!")) t.erase(t.begin() + static_cast<long>(s));
  }
  for (bool again = true; again;) {
    again = false;
    std::size_t e = t.size();
    while (e > 0 && (pause(t[e - 1]) || t[e - 1] == "?")) --e;
    for (const auto& p : closers()) {
      if (e < p.size() || !match_at(t, e - p.size(), p)) continue;
      const std::size_t b = e - p.size();
      // "…, ok?" and "…, cheers": after a pause; "please" and "thank you" close a turn anyhow
      if (b > 0 && !pause(t[b - 1]) && p[0] != "please" && p[0] != "thank" && p[0] != "thanks") continue;
      t.erase(t.begin() + static_cast<long>(b), t.end());
      again = !t.empty();
      break;
    }
  }
}

// "when that's done", "once you've done that": a step that follows, said as "then".
void then_phrases(Tokens& t) {
  static const std::vector<Tokens> k = {{"when", "that", "'s", "done"}, {"once", "that", "'s", "done"},
                                        {"when", "you", "'ve", "done", "that"}, {"once", "you", "'ve", "done", "that"},
                                        {"when", "you", "'re", "done"}, {"once", "you", "'re", "done"},
                                        {"when", "that", "is", "done"}, {"once", "that", "is", "done"},
                                        {"after", "that", "'s", "done"}};
  for (std::size_t i = 0; i < t.size(); ++i) {
    for (const auto& p : k) {
      if (!match_at(t, i, p)) continue;
      const bool then_before = (i > 0 && t[i - 1] == "then") || (i > 1 && t[i - 2] == "then");
      t.erase(t.begin() + static_cast<long>(i), t.begin() + static_cast<long>(i + p.size()));
      if (!then_before) t.insert(t.begin() + static_cast<long>(i), "then");
      break;
    }
  }
}

// The imperative of a verb said as a past participle after "after you've".
std::string imperative(const std::string& w) {
  static const std::array<std::pair<const char*, const char*>, 14> k = {{
      {"built", "build"}, {"laid", "lay"}, {"made", "make"}, {"put", "put"}, {"set", "set"}, {"placed", "place"},
      {"stacked", "stack"}, {"moved", "move"}, {"lined", "line"}, {"piled", "pile"}, {"arranged", "arrange"},
      {"finished", "finish"}, {"stood", "stand"}, {"shifted", "shift"}}};
  for (const auto& [p, v] : k) {
    if (w == p) return v;
  }
  return "";
}

// "after you've stacked three blocks on table C, put one next to it": the first step first.
void after_you_have(Tokens& t) {
  for (std::size_t i = 0; i + 3 < t.size(); ++i) {
    if (i > 0 && !stop(t[i - 1]) && t[i - 1] != ",") continue;
    if (!(t[i] == "after" || t[i] == "once" || t[i] == "when") || t[i + 1] != "you") continue;
    const std::size_t v = (t[i + 2] == "'ve" || t[i + 2] == "have") ? i + 3 : i + 2;
    const std::string verb = imperative(t[v]);
    if (verb.empty()) continue;
    std::size_t comma = v + 1;
    while (comma < t.size() && t[comma] != "," && !stop(t[comma])) ++comma;
    if (comma >= t.size() || t[comma] != ",") continue;
    t[v] = verb;
    t.insert(t.begin() + static_cast<long>(comma) + 1, "then");
    t.erase(t.begin() + static_cast<long>(i), t.begin() + static_cast<long>(v));
    return;
  }
}

// "two things. one, a wall … two, the planks …": the steps announced and counted aloud.
void counted_steps(Tokens& t) {
  static const std::array<const char*, 5> kCount = {"two", "three", "four", "2", "3"};
  std::size_t at = t.size();
  for (std::size_t i = 0; i + 2 < t.size() && i < 6; ++i) {
    for (const char* c : kCount) {
      if (t[i] == c && t[i + 1] == "things" && (stop(t[i + 2]) || t[i + 2] == ":" || t[i + 2] == ",")) at = i;
    }
  }
  if (at == t.size()) return;
  t.erase(t.begin(), t.begin() + static_cast<long>(at + 3));  // "so, two things."
  static const std::array<const char*, 12> kStep = {"one", "two", "three", "four", "1", "2", "3", "4",
                                                    "first", "second", "third", "fourth"};
  for (std::size_t i = 0; i + 1 < t.size(); ++i) {
    if (i > 0 && !stop(t[i - 1]) && t[i - 1] != ":") continue;
    for (const char* s : kStep) {
      if (t[i] == s && (t[i + 1] == "," || t[i + 1] == ":" || t[i + 1] == ")")) {
        t.erase(t.begin() + static_cast<long>(i), t.begin() + static_cast<long>(i + 2));
        break;
      }
    }
  }
}

// "the orange blocks go on table C", "two planks should go onto bench 2": what goes where, said
// as a request ("put the orange blocks on table C"). Not "go to the cart", a step of its own.
void go_as_put(Tokens& t) {
  static const std::vector<Tokens> kGo = {{"should", "go"}, {"need", "to", "go"}, {"needs", "to", "go"},
                                          {"have", "to", "go"}, {"has", "to", "go"}, {"can", "go"},
                                          {"will", "go"}, {"go"}, {"goes"}};
  for (std::size_t s = 0; s < t.size(); ++s) {
    if (s > 0 && !stop(t[s - 1])) continue;
    for (std::size_t i = s + 1; i < t.size() && !stop(t[i]); ++i) {
      std::size_t len = 0;
      for (const auto& g : kGo) {
        if (len == 0 && match_at(t, i, g)) len = g.size();
      }
      const std::string next = i + len < t.size() ? t[i + len] : "";
      if (len == 0 || !(next == "on" || next == "onto" || next == "in" || next == "into" || next == "to")) continue;
      if (t[s] == "go" || t[s] == "then" || t[s] == "let" || t[s] == "i" || t[s] == "you") break;
      t.erase(t.begin() + static_cast<long>(i), t.begin() + static_cast<long>(i + len));
      t.insert(t.begin() + static_cast<long>(s), "put");
      break;
    }
  }
}

// No empty pauses: ", ," is one comma, none at the start, none before a full stop.
void tidy(Tokens& t) {
  Tokens out;
  for (const auto& w : t) {
    if (w == "," && (out.empty() || out.back() == "," || stop(out.back()) || out.back() == "(" || out.back() == "[" ||
                     out.back() == "you"))  // "could you, put": the pause a dropped filler left
      continue;
    if ((stop(w) || w == ")" || w == "]") && !out.empty() && out.back() == ",") out.pop_back();
    if (stop(w) && !out.empty() && stop(out.back())) continue;
    if (stop(w) && out.empty()) continue;
    out.push_back(w);
  }
  while (!out.empty() && out.back() == ",") out.pop_back();
  t = std::move(out);
}

// A dash that sets off a phrase ("— careful, they're heavy —", " - for the demo - ") as a
// square bracket, so that the phrase is one aside; a lone dash is a pause.
std::string dashes_as_brackets(std::string_view text) {
  std::vector<std::pair<std::size_t, std::size_t>> dashes;  // byte span of each dash
  for (std::size_t i = 0; i < text.size(); ++i) {
    std::size_t len = 0;
    if (text.substr(i, 3) == "\xE2\x80\x94" || text.substr(i, 3) == "\xE2\x80\x93") len = 3;
    else if (text[i] == '-' && (i == 0 || text[i - 1] == ' ')) {
      len = 1;
      while (i + len < text.size() && text[i + len] == '-') ++len;
      if (i + len < text.size() && text[i + len] != ' ') len = 0;  // "-90", "front-left"
    }
    if (len == 0) continue;
    std::size_t j = i + len;
    while (j < text.size() && text[j] == ' ') ++j;
    if (j < text.size() && std::isdigit(static_cast<unsigned char>(text[j]))) continue;  // "- 90 degrees"
    dashes.push_back({i, len});
    i += len - 1;
  }
  if (dashes.empty()) return std::string(text);
  std::string out;
  std::size_t from = 0;
  for (std::size_t k = 0; k < dashes.size(); ++k) {
    out += std::string(text.substr(from, dashes[k].first - from));
    const bool last_alone = k + 1 == dashes.size() && dashes.size() % 2 == 1;
    out += last_alone ? " , " : (k % 2 == 0 ? " [ " : " ] ");
    from = dashes[k].first + dashes[k].second;
  }
  return out + std::string(text.substr(from));
}

}  // namespace

std::vector<std::string> without_fillers(std::string_view text) {
  Tokens t = split_tokens(dashes_as_brackets(text));
  drop_anywhere(t);
  then_phrases(t);
  after_you_have(t);
  counted_steps(t);
  go_as_put(t);
  for (int pass = 0; pass < 2; ++pass) {
    drop_between_commas(t);
    tidy(t);
    trim_sentences(t);
  }
  tidy(t);
  return t;
}

}  // namespace mortar::interpret::internal
