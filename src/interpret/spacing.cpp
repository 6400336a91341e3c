#include "spacing.hpp"

namespace mortar::interpret::internal {

bool is_pitch_word(const Analysis& a, std::size_t k) {
  const std::string& r = a.raw(k);
  return r == "centres" || r == "centers" || r == "centre" || r == "center" || r == "pitch" || r == "oc" ||
         r == "o.c." || r == "c/c" || r == "cc" || (r == "c" && a.raw(k + 1) == "/" && a.raw(k + 2) == "c");
}

bool is_gap_word(const Analysis& a, std::size_t k) {
  const std::string& r = a.raw(k);
  return a.at(k) == "apart" || a.at(k) == "gap" || r == "between" || r == "clear" || a.at(k) == "spaced";
}

namespace {

bool near(const Analysis& a, std::size_t b, std::size_t e, bool (*pred)(const Analysis&, std::size_t)) {
  const std::size_t lo = b > 3 ? b - 3 : 0;
  for (std::size_t k = lo; k < e + 3 && k < a.size(); ++k) {
    if (pred(a, k)) return true;
  }
  return false;
}

// "400 on centre", "300 apart", "100 between them": a whole number with no unit.
std::optional<SpacingHit> bare_spacing(const Analysis& a, const std::vector<Length>& lengths) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Word& w = a.w()[i];
    if (!w.is_num || w.num < 20 || w.num > 2000 || a.in_mention[i]) continue;
    bool in_length = false;
    for (const auto& l : lengths) in_length = in_length || (i >= l.begin && i < l.end);
    if (in_length) continue;
    const std::string& nx = a.at(i + 1);
    if (!a.index->type_of_word(nx).empty() || nx == "deg" || nx == "layer" || nx == "row") continue;
    const bool pitch = is_pitch_word(a, i + 1) || is_pitch_word(a, i + 2) || (i > 0 && is_pitch_word(a, i - 1));
    const bool gap = is_gap_word(a, i + 1) || (i > 0 && is_gap_word(a, i - 1));
    if (!pitch && !gap) continue;
    return SpacingHit{pitch ? SpacingHit::Kind::kPitch : SpacingHit::Kind::kGap, w.num / 1000.0, i, i + 1};
  }
  return std::nullopt;
}

}  // namespace

bool says_butt_jointed(const Analysis& a) {
  for (std::size_t k = 0; k < a.size(); ++k) {
    const std::string& r = a.raw(k);
    if (r == "butted" || r.rfind("butt-", 0) == 0 || (r == "butt" && a.raw(k + 1) != "of")) return true;
  }
  return a.has_seq("no gaps") || a.has_seq("without gaps") || a.has_seq("without any gaps");
}

namespace {

// A gap of zero: "touching", "no gaps", "butted up", "butt-jointed", "without any gap".
bool says_touching(const Analysis& a) {
  for (std::size_t k = 0; k < a.size(); ++k) {
    const std::string& r = a.raw(k);
    if (r == "touching" || r == "butted" || r == "butting" || r == "abutting" || r.rfind("butt-", 0) == 0 ||
        (r == "butt" && (a.raw(k + 1) == "jointed" || a.raw(k + 1) == "joined" || a.raw(k + 1) == "joints" ||
                         a.raw(k + 1) == "up" || a.raw(k + 1) == "together")))
      return true;
  }
  return a.has_seq("no gap") || a.has_seq("no gaps") || a.has_seq("without gaps") || a.has_seq("without a gap") ||
         a.has_seq("without any gap") || a.has_seq("without any gaps") || a.has_seq("zero gap") ||
         a.has_seq("so that they touch") || a.has_seq("so they touch");
}

}  // namespace

bool gap_with_a_size(const Analysis& a) {
  for (std::size_t k = 0; k < a.size(); ++k) {
    if (a.at(k) != "gap") continue;
    // "make the gaps 3 cm", "widen their gap": the gaps of a row already planned
    const std::string& before = k > 0 ? a.raw(k - 1) : a.raw(a.size());
    if (before == "the" || before == "those" || before == "these" || before == "its" || before == "their") continue;
    const std::size_t lo = k > 3 ? k - 3 : 0;
    for (std::size_t j = lo; j < k + 4 && j < a.size(); ++j) {
      if (j != k && a.w()[j].is_num && !a.in_mention[j]) return true;
    }
  }
  return false;
}

std::optional<SpacingHit> read_spacing(const Analysis& a, const std::vector<Length>& lengths) {
  for (const auto& l : lengths) {
    if (near(a, l.begin, l.end, is_pitch_word)) return SpacingHit{SpacingHit::Kind::kPitch, l.metres, l.begin, l.end};
    if (near(a, l.begin, l.end, is_gap_word)) return SpacingHit{SpacingHit::Kind::kGap, l.metres, l.begin, l.end};
  }
  if (auto b = bare_spacing(a, lengths)) return b;
  if (says_touching(a)) return SpacingHit{SpacingHit::Kind::kTouching, 0.0, 0, 0};
  return std::nullopt;
}

}  // namespace mortar::interpret::internal
