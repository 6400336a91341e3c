// Asides and self-corrections in a spoken turn (see rambling.hpp). A correction names what it
// replaces by its kind: a number replaces the number said last ("three, no, make that four"), a
// surface the surface said last ("on bench 1, sorry, bench 2"), an object the object said last
// ("on the green one, I mean the yellow one"); "the other way round" swaps the last two objects.
#include "rambling.hpp"

#include <algorithm>
#include <optional>

#include "analysis.hpp"
#include "numbers.hpp"
#include "text.hpp"

namespace mortar::interpret::internal {

namespace {

using Tokens = std::vector<std::string>;

std::string join(const Tokens& t, std::size_t b, std::size_t e) {
  std::string out;
  for (std::size_t i = b; i < e && i < t.size(); ++i) out += (out.empty() ? "" : " ") + t[i];
  return out;
}

bool pause(const std::string& w) { return w == "," || w == "(" || w == ")" || w == "[" || w == ";"; }

// The length of the correction marker at t[i] ("no, make that", "sorry,", "I mean", "or
// rather", "actually make it"), or 0 when none starts there.
std::size_t marker_at(const Tokens& t, std::size_t i) {
  if (i == 0) return 0;
  const bool after_pause = pause(t[i - 1]);
  std::size_t j = i;
  bool trigger = false;
  for (;;) {
    const std::string w = j < t.size() ? t[j] : "";
    const std::string n = j + 1 < t.size() ? t[j + 1] : "";
    if (w == ",") {
      ++j;
      continue;
    }
    if ((w == "no" || w == "nope") && (after_pause || trigger) &&
        (n == "," || n == "wait" || n == "sorry" || n == "make" || n == "actually" || n == "i" || n == "scratch")) {
      trigger = true, j += 1;
    } else if ((w == "sorry" || w == "oops" || w == "correction") && (after_pause || trigger)) {
      trigger = true, j += 1;
    } else if (w == "wait" && trigger) {
      j += 1;
    } else if (w == "i" && (n == "mean" || n == "meant") && (after_pause || trigger)) {
      trigger = true, j += 2;
    } else if (w == "or" && n == "rather") {
      trigger = true, j += 2;
    } else if (w == "rather" && after_pause && n != "than") {
      trigger = true, j += 1;
    } else if (w == "actually" && (after_pause || trigger)) {
      trigger = true, j += 1;
    } else if (w == "make" && n == "that") {
      trigger = true, j += 2;
    } else if (w == "make" && n == "it" && trigger) {
      j += 2;
    } else {
      break;
    }
  }
  return trigger && j < t.size() ? j - i : 0;
}

bool place_word(const std::string& w) { return w == "on" || w == "onto" || w == "to" || w == "in" || w == "at"; }

bool movable(const Analysis& a, const Mention& m) {
  const std::string t = !m.type.empty() ? m.type : a.index->type_of(m.names.empty() ? "" : m.names[0]);
  return a.index->is_movable_type(t);
}

struct Span {
  std::size_t b = 0, e = 0;
};

// The last number said before word `np` that counts or measures (not the 2 of "bench 2").
std::optional<Span> last_number(const Analysis& a, std::size_t np) {
  for (std::size_t k = np; k-- > 0;) {
    if (!a.w()[k].is_num) continue;
    bool in_name = false;
    for (const auto& m : a.mentions) {
      if (k >= m.begin && k < m.end && m.kind != Mention::Kind::kPronoun && !movable(a, m)) in_name = true;
    }
    if (!in_name) return Span{k, k + 1};
  }
  return std::nullopt;
}

std::string words(const Analysis& a, std::size_t b, std::size_t e) {
  std::string out;
  for (std::size_t i = b; i < e && i < a.size(); ++i) out += (out.empty() ? "" : " ") + a.raw(i);
  return out;
}

// What stands after the replaced words: the rest of the first saying, or of the correction
// when it says them again ("5 cm left, no, 10 cm": "cm left"; "4 in a row, no, 3 in a line").
std::string after_replacement(const Analysis& a, Span first_rest, Span said_rest) {
  const std::string m = words(a, first_rest.b, first_rest.e), r = words(a, said_rest.b, said_rest.e);
  if (r.empty()) return m;
  if (m.empty()) return r;
  if (m.rfind(r, 0) == 0) return m;
  if (a.raw(first_rest.b) == a.raw(said_rest.b)) return r;
  return m + " " + r;
}

// The turn with the correction at marker [i, j) applied, or none when it names nothing that
// was said before it.
std::optional<std::string> apply_correction(const Tokens& t, std::size_t i, std::size_t j, const SceneIndex& index,
                                            const Context& ctx) {
  std::size_t pe = i;
  while (pe > 0 && pause(t[pe - 1])) --pe;
  const std::string said = join(t, 0, pe);
  const Analysis first = make_analysis(said, index, ctx);
  // the correction after a comma, so that no word of it runs into the words before
  const Analysis a = make_analysis(said + " , " + join(t, j, t.size()), index, ctx);
  const std::size_t np = first.size();
  if (np == 0 || a.size() <= np + 1 || a.raw(np) != ",") return std::nullopt;
  for (std::size_t k = 0; k < np; ++k) {
    if (a.raw(k) != first.raw(k)) return std::nullopt;
  }
  const bool prep = place_word(a.raw(np + 1));
  const std::size_t h = prep ? np + 2 : np + 1;
  // "the other way round": the last two objects change places
  if (a.raw(h) == "the" && a.raw(h + 1) == "other" && a.raw(h + 2) == "way") {
    std::vector<Span> objs;
    for (const auto& m : a.mentions) {
      if (m.end <= np && m.kind != Mention::Kind::kPronoun && movable(a, m)) objs.push_back({m.begin, m.end});
    }
    if (objs.size() < 2) return std::nullopt;
    const Span x = objs[objs.size() - 2], y = objs.back();
    std::size_t rest = h + 3;
    if (a.raw(rest) == "round" || a.raw(rest) == "around") ++rest;
    return words(a, 0, x.b) + " " + words(a, y.b, y.e) + " " + words(a, x.e, y.b) + " " + words(a, x.b, x.e) + " " +
           words(a, y.e, np) + " " + words(a, rest, a.size());
  }
  Span old, head;
  // "… into a tower on table B, a tower of three I mean": the size said again of the structure
  static const std::vector<std::string> kStructures = {"tower", "stack", "pile", "wall", "row", "line", "grid"};
  const auto structure = [&](std::size_t k) {
    return std::find(kStructures.begin(), kStructures.end(), a.raw(k)) != kStructures.end();
  };
  if ((a.raw(h) == "a" || a.raw(h) == "an") && structure(h + 1) && a.raw(h + 2) == "of") {
    std::size_t k = np;
    while (k > 0 && a.raw(k - 1) != a.raw(h + 1)) --k;
    if (k == 0 || a.raw(k) == "of") return std::nullopt;  // said without its size before
    return words(a, 0, k) + " " + words(a, h + 2, a.size()) + " " + words(a, k, np);
  }
  const std::size_t hd = a.raw(h) == "the" ? h + 1 : h;
  if (is_direction(a.at(hd)) || a.raw(hd) == "front" || a.raw(hd) == "back") {
    // "20 cm to the right, no sorry, to the left": the last direction said
    std::size_t k = np;
    while (k > 0 && !(is_direction(a.at(k - 1)) || a.raw(k - 1) == "front" || a.raw(k - 1) == "back")) --k;
    if (k == 0) return std::nullopt;
    return words(a, 0, k - 1) + " " + a.raw(hd) + " " + words(a, k, np) + " " + words(a, hd + 1, a.size());
  }
  if (a.w()[h].is_num && !prep) {
    const auto n = last_number(a, np);
    if (!n) return std::nullopt;
    old = *n, head = {h, h + 1};
  } else {
    const Mention* said_again = nullptr;
    for (const auto& m : a.mentions) {
      if (!said_again && m.begin >= h && m.begin <= h + 1 && m.kind != Mention::Kind::kPronoun) said_again = &m;
    }
    if (!said_again) return std::nullopt;
    const Mention* before = nullptr;
    for (const auto& m : a.mentions) {
      if (m.end <= np && m.kind != Mention::Kind::kPronoun && movable(a, m) == movable(a, *said_again)) before = &m;
    }
    if (!before) return std::nullopt;
    old = {before->begin, before->end}, head = {h, said_again->end};
    if (prep && old.b > 0 && place_word(a.raw(old.b - 1))) old.b -= 1, head.b = np + 1;
  }
  return words(a, 0, old.b) + " " + words(a, head.b, head.e) + " " +
         after_replacement(a, {old.e, np}, {head.e, a.size()});
}

// "the orange blocks (all six of them) go on table C", "the cubes, both of them, …": a count
// said of the objects just named counts them ("six of the orange blocks").
Tokens count_of_them(Tokens t) {
  for (std::size_t i = 1; i + 3 < t.size(); ++i) {
    if (!(t[i - 1] == "(" || t[i - 1] == "[" || t[i - 1] == ",")) continue;
    const std::size_t n = t[i] == "all" ? i + 1 : i;
    const bool number = n < t.size() && (is_decimal(t[n]) || number_word(t[n]).has_value() || t[n] == "both");
    if (!number || n + 2 >= t.size() || t[n + 1] != "of" || t[n + 2] != "them") continue;
    const std::size_t e = n + 3;
    if (e < t.size() && !(t[e] == ")" || t[e] == "]" || t[e] == ",")) continue;
    std::size_t b = i - 1;  // the phrase the count is said of starts at its determiner
    while (b > 0 && i - b < 6 && t[b] != "the" && t[b] != "these" && t[b] != "those") --b;
    if (t[b] != "the" && t[b] != "these" && t[b] != "those") continue;
    const std::string count = t[n] == "both" ? "2" : t[n];
    Tokens out(t.begin(), t.begin() + static_cast<long>(b));
    out.push_back(count);
    out.push_back("of");
    out.insert(out.end(), t.begin() + static_cast<long>(b), t.begin() + static_cast<long>(i - 1));
    out.insert(out.end(), t.begin() + static_cast<long>(e < t.size() ? e + 1 : e), t.end());
    return out;
  }
  return t;
}

// Brackets, round or (for dashes) square: an aside that names nothing here and counts nothing
// is dropped; one that corrects becomes a phrase between commas; any other stays as typed (a
// dashed one without its dashes, as the words were always read).
Tokens without_asides(const Tokens& t, const SceneIndex& index, const Context& ctx) {
  Tokens out;
  for (std::size_t i = 0; i < t.size(); ++i) {
    const bool round = t[i] == "(", square = t[i] == "[";
    if (t[i] == "]") continue;
    if (!round && !square) {
      out.push_back(t[i]);
      continue;
    }
    const std::string close = round ? ")" : "]";
    std::size_t e = i + 1;
    while (e < t.size() && t[e] != close && t[e] != "(" && t[e] != "[") ++e;
    const Analysis inner = make_analysis(join(t, i + 1, e), index, ctx);
    const bool corrects = marker_at(t, i + 1) > 0;  // "(sorry, table 2)"
    bool says = corrects;
    // "— careful with the white ones —", "(mind, they're heavy)": a warning says nothing to do
    static const std::vector<std::string> kWarning = {"careful", "mind", "watch", "note", "remember", "btw",
                                                      "they", "it", "that", "these", "those", "for"};
    const bool warning = i + 1 < e && std::find(kWarning.begin(), kWarning.end(), t[i + 1]) != kWarning.end();
    for (const auto& w : inner.w()) says = says || w.is_num;
    for (const auto& m : inner.mentions) says = says || (m.kind != Mention::Kind::kPronoun && m.kind != Mention::Kind::kMissing);
    says = says && !(warning && !corrects);
    const bool closed = e < t.size() && t[e] == close;
    if (corrects) out.push_back(",");
    else if (says && round) out.push_back("(");
    for (std::size_t k = i + 1; k < e && says; ++k) out.push_back(t[k]);
    if (corrects) out.push_back(",");
    else if (says && round && closed) out.push_back(")");
    if (!says) out.push_back(",");
    i = closed ? e : e - 1;
  }
  return out;
}

bool stop(const std::string& w) { return w == "." || w == "!" || w == "?" || w == ";"; }

bool is_movable_mention(const Analysis& a, const Mention& m) {
  return m.kind != Mention::Kind::kPronoun && m.kind != Mention::Kind::kMissing && movable(a, m);
}

// "the blue ones, put the blue blocks on table C", "so the orange ones, I'd like them stacked
// …": a phrase said first to name what a sentence is about. Said again in the sentence, it
// goes; taken up by "them" or "it", it stands there instead.
Tokens topic_first(Tokens t, const SceneIndex& index, const Context& ctx) {
  for (std::size_t s = 0; s < t.size(); ++s) {
    if (s > 0 && !stop(t[s - 1])) continue;
    std::size_t c = s;
    while (c < t.size() && t[c] != "," && !stop(t[c])) ++c;
    std::size_t e = c + 1;
    while (e < t.size() && !stop(t[e])) ++e;
    if (c >= t.size() || t[c] != "," || c == s || e == c + 1) continue;
    // a topic is a short noun phrase: "the blue ones", "those two planks"
    static const std::vector<std::string> kLead = {"the", "those", "these", "all", "both"};
    if (c - s > 6 || std::find(kLead.begin(), kLead.end(), t[s]) == kLead.end()) continue;
    const Analysis topic = make_analysis(join(t, s, c), index, ctx);
    if (topic.mentions.size() != 1 || !is_movable_mention(topic, topic.mentions[0]) ||
        topic.mentions[0].begin != 0 || topic.mentions[0].end != topic.size())
      continue;
    const Analysis rest = make_analysis(join(t, c + 1, e), index, ctx);
    bool own = false;
    for (const auto& m : rest.mentions) own = own || is_movable_mention(rest, m);
    std::size_t pronoun = e;
    for (std::size_t k = c + 1; k < e && pronoun == e; ++k) {
      if (t[k] == "them" || t[k] == "it" || t[k] == "they") pronoun = k;
    }
    if (!own && pronoun == e) continue;
    Tokens out(t.begin(), t.begin() + static_cast<long>(s));
    for (std::size_t k = c + 1; k < t.size(); ++k) {
      if (k == pronoun && !own) out.insert(out.end(), t.begin() + static_cast<long>(s), t.begin() + static_cast<long>(c));
      else out.push_back(t[k]);
    }
    t = std::move(out);
  }
  return t;
}

// "put the green cube, the one next to the red one, on the red cube": a phrase that only says
// again which object was meant.
Tokens without_appositions(Tokens t) {
  for (std::size_t i = 1; i + 2 < t.size(); ++i) {
    if (t[i - 1] != ",") continue;
    const bool one = (t[i] == "the" || t[i] == "that") && (t[i + 1] == "one" || t[i + 1] == "ones");
    const bool which = (t[i] == "which" || t[i] == "that") && (t[i + 1] == "is" || t[i + 1] == "are" || t[i + 1] == "'s");
    if (!one && !which) continue;
    std::size_t e = i + 2;
    while (e < t.size() && t[e] != "," && !stop(t[e])) ++e;
    if (e + 1 >= t.size() || t[e] != ",") continue;  // the place must follow
    t.erase(t.begin() + static_cast<long>(i), t.begin() + static_cast<long>(e + 1));
  }
  return t;
}

// "Put the blue cube on the yellow one. Just the blue one, not the others.": a sentence that
// only names again what was named before, with no verb, number or place of its own.
Tokens without_restated_sentences(const Tokens& t, const SceneIndex& index, const Context& ctx) {
  static const std::vector<std::string> kOnly = {"just", "only", "not", "the", "others", "other", "rest", "nothing",
                                                 "else", ",", "and", "that", "'s", "all", "one", "ones", "no"};
  if (t.size() < 2 || std::none_of(t.begin(), t.end() - 1, stop)) return t;  // one sentence: nothing to restate
  Tokens out;
  std::vector<std::string> named;
  for (std::size_t s = 0; s < t.size();) {
    std::size_t e = s;
    while (e < t.size() && !stop(t[e])) ++e;
    const Analysis a = make_analysis(join(t, s, e), index, ctx);
    bool again = s > 0 && !a.mentions.empty();
    std::vector<bool> covered(a.size(), false);
    for (const auto& m : a.mentions) {
      for (std::size_t k = m.begin; k < m.end && k < a.size(); ++k) covered[k] = true;
    }
    for (std::size_t k = 0; k < a.size() && again; ++k) {
      if (covered[k]) continue;
      again = std::find(kOnly.begin(), kOnly.end(), a.raw(k)) != kOnly.end();
    }
    for (const auto& m : a.mentions) {
      if (!again) break;
      if (m.kind == Mention::Kind::kPronoun || a.raw(m.head) == "others") continue;  // "not the others"
      again = is_movable_mention(a, m) &&
              std::all_of(m.names.begin(), m.names.end(),
                          [&](const std::string& n) { return std::find(named.begin(), named.end(), n) != named.end(); });
    }
    for (const auto& m : a.mentions) named.insert(named.end(), m.names.begin(), m.names.end());
    if (!again) out.insert(out.end(), t.begin() + static_cast<long>(s), t.begin() + static_cast<long>(std::min(e + 1, t.size())));
    s = e + 1;
  }
  return out;
}

}  // namespace

// "…, a tower of three I mean": the marker said after what it corrects goes before it.
Tokens marker_first(Tokens t) {
  for (std::size_t i = 2; i + 1 < t.size() + 1; ++i) {
    if (!(t[i - 2] == "i" && (t[i - 1] == "mean" || t[i - 1] == "meant"))) continue;
    if (i < t.size() && !stop(t[i])) continue;
    std::size_t b = i - 2;
    while (b > 0 && !pause(t[b - 1]) && !stop(t[b - 1])) --b;
    if (b == 0 || !pause(t[b - 1]) || b == i - 2) continue;
    Tokens out(t.begin(), t.begin() + static_cast<long>(b));
    out.insert(out.end(), {"i", "mean"});
    out.insert(out.end(), t.begin() + static_cast<long>(b), t.begin() + static_cast<long>(i - 2));
    out.insert(out.end(), t.begin() + static_cast<long>(i), t.end());
    return out;
  }
  return t;
}

std::string plain_request(std::string_view text, const SceneIndex& index, const Context& ctx) {
  const Tokens typed = split_tokens(text);
  Tokens t = marker_first(without_asides(count_of_them(without_fillers(text)), index, ctx));
  t = without_restated_sentences(without_appositions(topic_first(t, index, ctx)), index, ctx);
  for (int round = 0; round < 4; ++round) {
    std::optional<std::string> fixed;
    for (std::size_t i = 1; i < t.size() && !fixed; ++i) {
      if (const std::size_t n = marker_at(t, i)) fixed = apply_correction(t, i, i + n, index, ctx);
    }
    if (!fixed) break;
    t = split_tokens(*fixed);
  }
  while (!t.empty() && t.back() == ",") t.pop_back();
  if (t.empty() || t == typed) return std::string(text);
  return join(t, 0, t.size());
}

}  // namespace mortar::interpret::internal
