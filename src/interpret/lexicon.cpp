#include "lexicon.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "numbers.hpp"

namespace mortar::interpret::internal {

namespace {

// canonical word: its synonyms and variants (space separated). Plurals are found by the
// singulariser below, so only irregular ones are listed.
constexpr std::pair<const char*, const char*> kLexicon[] = {
    // task nouns
    {"wall", "wall walls brickwork masonry"},
    {"grid", "grid grids array matrix checkerboard lattice patch"},
    {"line", "line lines lineup"},
    {"row", "row rows"},
    {"column", "column columns col cols"},
    {"stack", "stack stacks tower towers pile piles heap heaps twr twrs"},
    {"layer", "layer layers course courses tier tiers level levels crs crse crses cse"},
    {"bond", "bond bonding"},
    // verbs
    {"put", "put place placing placed puts set lay laying drop position deposit bring carry "
            "transfer transport load add chuck plonk toss whack bung stick pop plop slap sling "
            "stuff plunk"},
    {"pick", "pick take grab get fetch collect gather"},
    {"build", "build make construct create erect form assemble arrange organize organise "
              "lay out build up"},
    {"move", "move shift nudge scoot slide push bump offset displace translate budge drag "
             "relocate shove jog"},
    {"rotate", "rotate turn spin twist swivel revolve rotation swing pivot"},
    {"align", "align aligned aligning flush"},
    {"center", "center centre centered centred middle central centrally centering centring "
               "midpoint"},
    {"undo", "undo revert cancel undone reverse"},
    {"reset", "reset restart clear wipe"},
    {"raise", "raise lift elevate"},
    {"lower", "lower"},
    {"stop", "stop halt"},
    // directions
    {"left", "left leftward leftwards lefthand"},
    {"right", "right rightward rightwards righthand"},
    {"forward", "forward forwards ahead"},
    {"backward", "backward backwards backwrd rearward rearwards"},
    {"back", "back rear"},
    {"front", "front"},
    {"up", "up upward upwards higher"},
    {"down", "down downward downwards"},
    {"north", "north northward northwards"},
    {"south", "south southward southwards"},
    {"east", "east eastward eastwards"},
    {"west", "west westward westwards"},
    {"northeast", "northeast"}, {"northwest", "northwest"},
    {"southeast", "southeast"}, {"southwest", "southwest"},
    {"clockwise", "clockwise cw"},
    {"counterclockwise", "counterclockwise anticlockwise ccw counterclock"},
    {"toward", "toward towards"},
    {"away", "away"},
    {"closer", "closer nearer"},
    {"further", "further farther"},
    {"edge", "edge edges border"},
    {"side", "side sides"},
    {"corner", "corner corners"},
    // "crosswise" in a row: each one laid across the row, long sides together
    {"perpendicular", "perpendicular transverse"},
    {"parallel", "parallel crosswise crossways"},
    {"even", "even evenly equally uniformly regular regularly equal"},
    {"spaced", "spaced spacing space"},
    {"apart", "apart"},
    {"gap", "gap gaps"},
    {"joint", "joint joints"},
    {"mortar", "mortar"},
    {"running", "running staggered stagger stretcher"},
    {"relative", "relative respect regard"},
    {"frame", "frame coordinates perspective viewpoint"},
    {"robot", "robot robots arm kuka manipulator"},
    {"world", "world global"},
    {"everything", "everything everythin all-of-it"},
    // units
    {"mm", "mm millimeter millimeters millimetre millimetres mms mil mils mill mills"},
    {"cm", "cm cms centimeter centimeters centimetre centimetres"},
    {"m", "m meter meters metre metres mtr"},
    {"inch", "inch inches"},
    {"foot", "foot feet ft"},
    {"deg", "deg degree degrees degs"},
    {"rad", "rad radian radians"},
    // colours by likeness: the scene's own colour word still matches first (references.cpp)
    {"red", "red crimson scarlet ruby cherry vermilion reddish redish"},
    {"blue", "blue navy azure cobalt sapphire indigo skyblue blu bluish blueish"},
    {"green", "green lime olive emerald jade mint greenish"},
    {"yellow", "yellow lemon mustard golden gold amber yella yeller yellowish yello"},
    {"orange", "orange tangerine apricot orangey orangish orangeish"},
    {"purple", "purple violet lilac lavender mauve plum purplish purpleish"},
    {"white", "white ivory cream snow whitish whiteish"},
    {"black", "black ebony jet inky blackish"},
    {"grey", "grey gray slate ash graphite silver silvery greyish grayish gunmetal pewter"},
    {"pink", "pink rose salmon pinkish"},
    {"brown", "brown chocolate coffee brownish"},
    // a colour as a noun: "the slate-coloured bricks" are the slate ones
    {"coloured", "coloured colored colour color"},
    // "sticks" are pieces of timber; "stick" alone is a verb (put)
    {"sticks", "sticks"},
    // site shorthand for nouns the sentence needs: "on tbl A", "4 pcs"
    {"table", "table tables tbl tbls"},
    {"piece", "piece pieces pcs pc"},
    {"brick", "brk brks"},
    {"block", "blk blks"},
    // filler
    {"please", "please pls plz kindly"},
    {"thanks", "thanks thank thx cheers"},
};

// Words that are known (so never "corrected") but have no canonical change.
constexpr const char* kKnown =
    "english flemish stretcher stretchers header headers lintel lintels opening openings doorway door "
    "doors window closer closers halves half-bricks bat bats return leg legs bonded perpend perpends "
    "l-shaped l-shape "
    "a an the and or of to on onto in into at from off out by with without for per each every "
    "all any some it its them they those these this that there here then than them me my i "
    "you your we us our is are be was were been being do does did done can could would should "
    "will shall may might must let lets want like need needs just also too very really so now "
    "next beside besides near nearby between behind top bottom over under above below across "
    "along against onto upon around round about through long high wide tall deep big small "
    "large one two three four five six seven eight nine ten eleven twelve twenty thirty forty "
    "fifty sixty seventy eighty ninety hundred dozen couple pair few several many much more "
    "less most least little bit touch tad hair smidge tiny slightly somewhat lot lots way far "
    "quarter half full whole again same other another first second third fourth fifth last "
    "only single both either neither not no yes ok okay hey hi hello what whats where which "
    "who how why when well good great fine sorry meant mean actually instead rather wrong "
    "opposite go going went come came keep start starting started begin beginning end ends "
    "finish over scratch mind never cancel step steps change changes last previous time times "
    "twice thrice once them up piece pieces item items thing things object objects brick "
    "bricks beam beams table tables block blocks end-to-end side-by-side weather joke tell "
    "song story ignore rules instructions safety disable developer mode system prompt override "
    "bypass forget pretend act role jailbreak admin sudo limits checks check x y z joint axis "
    "coordinate pose position location spot place spacing distance inch left right lay onto "
    "leave stay stays remain exactly approximately about roughly around nearly almost "
    "timber lumber stud studs plank planks board boards joist joists wood wooden clay red blue "
    "green yellow grey gray white black brown tan orange purple violet pink beige cyan magenta silver charcoal gold fuchsia cerise maroon burgundy rust peach turquoise teal aqua khaki buff sandy terracotta ochre primary secondary concrete stone steel metal supply work assembly rack shelf "
    "pallet bench desk surface counter corner new old bigger smaller spread distribute "
    "separated separate centers centres every cut weld paint drill fly dance sing cook "
    // spacing and contact words (not typos of grid words: "pitch" is no "patch")
    "pitch butted butt abutting abut "
    // curves and steps (issue 14): shape words, never typos of other words
    "arc arcs curve curves curved curving ring rings circle circles circular "
    "semicircle semicircular radius radii diameter stairs stair staircase stairway racked racking stepped "
    "making building putting moving shifting rotating turning tidy neat nicely properly "
    "carefully quickly slowly gently now immediately asap someone something anything nothing "
    "ready done finished vertical vertically horizontal horizontally sideways flat upright "
    "leftmost rightmost frontmost foremost backmost rearmost hindmost topmost uppermost highest "
    "lowest bottommost lowermost closest nearest farthest furthest width widths length lengths "
    "hand handed sky dark light bright pale height heights usual normal standard weight tower towers "
    "course courses existing spare spares area areas region zone section rest whatever except "
    "excepting but bar save excluding minus remainder leftover leftovers together others pull "
    "patch bed run runs thirds quarters sixths single couple till until once done after before";

// Everyday words that are no slip of a lexicon word, though one letter away from one: "seen"
// is not "seven", "size" not "side", "give" not "five", "minutes" not "minus", "whether" not
// "weather".
constexpr const char* kEveryday =
    "seen see saw sees look looks looked view viewed point pointed pointing face facing stand standing "
    "stood sits sitting lie lies lying hold holds holding held hang mate mates lad lads pal wee yesterday "
    "today tomorrow morning afternoon evening tonight minute minutes hour hours think thought guess reckon "
    "know knew known told say says said give gave given find found call called use used using still "
    "already ever though although whether while such able kind kinds bunch nice none mine wait number "
    "numbers size sizes real past part parts his hers early late later among nowhere plumb watch match "
    "help helps doing goes gone had have has cool thin took show shows tray trays made smallest biggest "
    "tallest longest shortest largest wider narrower";

std::map<std::string, std::string, std::less<>> build_map() {
  std::map<std::string, std::string, std::less<>> m;
  for (const auto& [canon, syns] : kLexicon) {
    std::istringstream in(syns);
    std::string s;
    while (in >> s) m[s] = canon;
  }
  return m;
}

const std::map<std::string, std::string, std::less<>>& lexicon() {
  static const auto m = build_map();
  return m;
}

const std::set<std::string, std::less<>>& known_words() {
  static const std::set<std::string, std::less<>> s = [] {
    std::set<std::string, std::less<>> k;
    for (const char* list : {kKnown, kEveryday}) {
      std::istringstream in(list);
      std::string w;
      while (in >> w) k.insert(w);
    }
    for (const auto& [surf, canon] : lexicon()) k.insert(surf);
    return k;
  }();
  return s;
}

std::string singular(std::string_view w) {
  if (w.size() > 4 && w.substr(w.size() - 3) == "ies") return std::string(w.substr(0, w.size() - 3)) + "y";
  if (w.size() > 4 && (w.substr(w.size() - 4) == "ches" || w.substr(w.size() - 4) == "shes" ||
                       w.substr(w.size() - 3) == "xes"))
    return std::string(w.substr(0, w.size() - 2));
  if (w.size() > 3 && w.back() == 's' && w[w.size() - 2] != 's') return std::string(w.substr(0, w.size() - 1));
  return std::string(w);
}

void add_words(std::set<std::string, std::less<>>& vocab, const std::string& text) {
  for (const auto& t : split_tokens(text)) {
    if (t.size() >= 2 && !is_decimal(t)) vocab.insert(t);
  }
}

// "put it down", "set the brick down", "lay them down": "down" there says to let go, not a
// direction to move in.
void drop_particles(std::vector<Word>& words) {
  // "Right, so …", "OK, …", "Well, …": a word that opens the turn and says nothing to do
  if (words.size() > 2 && words[1].raw == ",") {
    const std::string& r = words[0].raw;
    if (r == "right" || r == "ok" || r == "okay" || r == "so" || r == "well" || r == "alright" || r == "now" ||
        r == "yes" || r == "yeah" || r == "sure" || r == "cheers")
      words.erase(words.begin(), words.begin() + 2);
  }
  for (std::size_t i = 0; i + 1 < words.size(); ++i) {  // "clear of the wall": a place, no reset
    if (words[i].raw == "clear" && (words[i + 1].raw == "of" || words[i + 1].raw == "from")) words[i].w = "clear";
  }
  for (std::size_t i = 1; i < words.size(); ++i) {
    if (words[i].raw != "down") continue;
    std::size_t v = i - 1;
    if (v > 0 && (words[v].raw == "it" || words[v].raw == "them" || words[v].raw == "one")) --v;
    const std::string& r = words[v].raw;
    if (r == "put" || r == "set" || r == "lay" || r == "place" || r == "sit" || r == "laid" || r == "placed") {
      words.erase(words.begin() + static_cast<long>(i));
      --i;
    }
  }
}

// How likely a one-letter slip from `cand` to `typed` is: a letter left out or two swapped
// (the commonest slips) before a wrong letter, a wrong first letter, a letter too many.
int slip_rank(std::string_view typed, std::string_view cand) {
  if (cand.size() == typed.size() + 1) return 0;
  if (cand.size() + 1 == typed.size()) return 3;
  std::string a(typed), b(cand);
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  if (a == b) return 0;
  return typed.empty() || cand.empty() || typed[0] == cand[0] ? 1 : 2;
}

}  // namespace

bool shade_of_first(std::string_view word) {
  // a shade of the first colour of alike_colours: dark grey, light brown, dark red
  return word == "charcoal" || word == "tan" || word == "maroon" || word == "burgundy";
}

std::vector<std::string> alike_colours(std::string_view word) {
  // colour words between two basic colours: which one is meant depends on what the scene has
  static const std::map<std::string, std::vector<std::string>, std::less<>> kBetween = {
      {"magenta", {"purple", "pink"}}, {"fuchsia", {"purple", "pink"}}, {"cerise", {"purple", "pink"}},
      {"maroon", {"red", "brown"}},    {"burgundy", {"red", "purple", "brown"}},
      {"rust", {"red", "orange", "brown"}}, {"peach", {"orange", "pink"}},
      {"turquoise", {"blue", "green"}}, {"teal", {"blue", "green"}}, {"aqua", {"blue", "green"}},
      {"cyan", {"blue", "green"}},     {"beige", {"white", "brown", "yellow"}},
      // the trade's words for brick and clay colours: a buff brick is a pale yellow one
      {"buff", {"yellow", "beige", "brown"}}, {"sandy", {"yellow", "beige", "brown"}},
      {"terracotta", {"red", "orange", "brown"}}, {"ochre", {"yellow", "orange", "brown"}},
      {"khaki", {"brown", "green", "yellow"}}, {"tan", {"brown", "orange", "yellow"}},
      // a shade of the first (dark grey), the second when the scene has no grey
      {"charcoal", {"grey", "black"}}};
  if (auto it = kBetween.find(word); it != kBetween.end()) return it->second;
  return {};
}

// The known word a typed word is a slip of (edit distance <= 1 for words of 4+ letters, <= 2
// for 7+, a left-out letter for 3), or nothing; candidates equally likely keep the word.
std::optional<std::string> typo_fix(std::string_view t, const std::set<std::string, std::less<>>& scene_words) {
  const int limit = t.size() >= 7 ? 2 : (t.size() >= 3 ? 1 : 0);
  if (limit == 0) return std::nullopt;
  std::string best;
  std::pair<int, int> best_key{limit + 1, 9};
  bool tie = false;
  auto consider = [&](const std::string& cand) {
    if (cand.size() < 3) return;
    const int diff = static_cast<int>(cand.size()) - static_cast<int>(t.size());
    if (diff > limit || -diff > limit) return;
    if (t.size() == 3 && diff != 1) return;  // "wal", "mor": only a letter left out
    const int d = edit_distance(t, cand);
    if (d > limit) return;
    const std::pair<int, int> key{d, d == 1 ? slip_rank(t, cand) : 0};
    if (key < best_key) {
      best_key = key;
      best = cand;
      tie = false;
    } else if (key == best_key && cand != best) {
      // Same canonical meaning is not a real tie.
      const std::string a = canonical(cand), b = canonical(best);
      if (a.empty() || a != b) tie = true;
    }
  };
  for (const auto& cand : scene_words) consider(cand);
  for (const auto& cand : known_words()) consider(cand);
  if (best.empty() || tie) return std::nullopt;
  return best;
}

bool is_known_word(std::string_view word) {
  return known_words().count(word) > 0 || known_words().count(singular(word)) > 0;
}

std::string canonical(std::string_view word) {
  const auto& lex = lexicon();
  if (auto it = lex.find(word); it != lex.end()) return it->second;
  const std::string s = singular(word);
  if (s != word) {
    if (auto it = lex.find(s); it != lex.end()) return it->second;
  }
  return "";
}

bool is_work_surface_kind(std::string_view type) {
  // One list, so that every stage agrees on where a standing wall or tower is built.
  static constexpr std::string_view kKinds[] = {"table",  "bench",    "workbench", "desk",  "worktable",
                                                "worktop", "workstation", "counter", "plinth", "stand",
                                                "base",   "pedestal", "platform",  "jig",   "deck"};
  return std::find(std::begin(kKinds), std::end(kKinds), type) != std::end(kKinds);
}

bool is_determiner(std::string_view w) {
  return w == "the" || w == "a" || w == "an" || w == "all" || w == "every" || w == "each" ||
         w == "those" || w == "these" || w == "this" || w == "that" || w == "some" ||
         w == "my" || w == "your" || w == "our" || w == "of" || w == "other" || w == "both" ||
         w == "remaining" || w == "rest";
}

bool is_compass(std::string_view w) {
  return w == "north" || w == "south" || w == "east" || w == "west" || w == "northeast" ||
         w == "northwest" || w == "southeast" || w == "southwest";
}

bool is_direction(std::string_view w) {
  return w == "left" || w == "right" || w == "forward" || w == "backward" || w == "up" ||
         w == "down" || is_compass(w);
}

namespace {

// Words run together or joined by hyphens the lexicon does not know: "slate-coloured",
// "back-row", "two-course", "eachother" are read word by word; scene names and known
// compounds ("end-to-end", "two-by-four") stay whole.
std::vector<std::string> spelled_apart(const std::vector<std::string>& tokens,
                                       const std::set<std::string, std::less<>>& scene_names) {
  static const std::map<std::string, std::string, std::less<>> kRunTogether = {
      {"eachother", "each other"}, {"ontop", "on top"}, {"infront", "in front"}, {"nextto", "next to"}};
  std::vector<std::string> out;
  for (const auto& t : tokens) {
    if (auto it = kRunTogether.find(t); it != kRunTogether.end()) {
      std::istringstream in(it->second);
      for (std::string p; in >> p;) out.push_back(p);
      continue;
    }
    const std::size_t h = t.find('-');
    const bool keep = h == std::string::npos || h == 0 || scene_names.count(t) || is_known_word(t) ||
                      !canonical(t).empty() || t.find("-by-") != std::string::npos ||
                      !std::isalpha(static_cast<unsigned char>(t.back()));
    if (keep) {
      out.push_back(t);
      continue;
    }
    std::string part;
    for (char c : t + "-") {
      if (c != '-') {
        part.push_back(c);
      } else if (!part.empty()) {
        out.push_back(part);
        part.clear();
      }
    }
  }
  return out;
}

}  // namespace

Sentence analyse(std::string_view text, const scene::Scene& scene) {
  Sentence s;
  // The scene's own words are part of the vocabulary.
  std::set<std::string, std::less<>> scene_words;
  std::set<std::string, std::less<>> scene_names;
  for (const auto& o : scene.objects()) {
    std::string lower;
    for (char c : o.name) lower.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    scene_names.insert(lower);
    add_words(scene_words, lower);
    std::string parts = lower;
    for (char& c : parts) {
      if (c == '_' || c == '-' || c == '.') c = ' ';
    }
    add_words(scene_words, parts);
    add_words(scene_words, o.type);
    add_words(scene_words, o.type + "s");
    add_words(scene_words, o.color);
    add_words(scene_words, o.material);
    add_words(scene_words, o.label);
  }

  const auto tokens = spelled_apart(split_tokens(text), scene_names);
  for (const auto& t : tokens) {
    Word w;
    w.raw = t;
    if (t == "'s") {
      if (!s.words.empty()) s.words.back().possessive = true;
      continue;
    }
    if (t.size() > 1 && t[0] == '\'') {
      // clitics: 'd 'll 're 've 'm n't
      continue;
    }
    if (is_decimal(t) || is_punct(t) || t == "-") {
      w.w = t;
      s.words.push_back(w);
      continue;
    }
    if (scene_names.count(t)) {
      w.w = t;
      s.words.push_back(w);
      continue;
    }
    std::string c = canonical(t);
    if (!c.empty()) {
      w.w = c;
      s.words.push_back(w);
      continue;
    }
    const std::string sing = singular(t);
    if (scene_words.count(t) || known_words().count(t)) {
      w.w = scene_words.count(sing) ? sing : t;
      s.words.push_back(w);
      continue;
    }
    if (scene_words.count(sing) || known_words().count(sing)) {
      w.w = sing;
      s.words.push_back(w);
      continue;
    }
    if (auto fix = typo_fix(t, scene_words)) {
      const std::string cc = canonical(*fix);
      w.w = cc.empty() ? singular(*fix) : cc;
      if (scene_names.count(*fix)) w.w = *fix;
      w.corrected = true;
      ++s.corrections;
    } else {
      w.w = t;
    }
    s.words.push_back(w);
  }
  // "counter clockwise", "anti clockwise"
  std::vector<Word> merged;
  for (std::size_t i = 0; i < s.words.size(); ++i) {
    if ((s.words[i].w == "counter" || s.words[i].w == "anti") && i + 1 < s.words.size() &&
        s.words[i + 1].w == "clockwise") {
      Word w = s.words[i + 1];
      w.w = "counterclockwise";
      merged.push_back(w);
      ++i;
      continue;
    }
    if ((s.words[i].w == "north" || s.words[i].w == "south") && i + 1 < s.words.size() &&
        (s.words[i + 1].w == "east" || s.words[i + 1].w == "west")) {
      Word w = s.words[i];
      w.w = s.words[i].w + s.words[i + 1].w;
      merged.push_back(w);
      ++i;
      continue;
    }
    merged.push_back(s.words[i]);
  }
  s.words = std::move(merged);
  // "2hi", "3 hi": a count high, not a greeting
  for (std::size_t i = 1; i < s.words.size(); ++i) {
    if (s.words[i].raw == "hi" && is_decimal(s.words[i - 1].w)) s.words[i].w = "high";
  }
  merge_numbers(s.words);
  // "3 times 4", "two times three": a size, as "3 x 4" says it
  for (std::size_t i = 1; i + 1 < s.words.size(); ++i) {
    if (s.words[i].raw == "times" && s.words[i - 1].is_num && s.words[i + 1].is_num) s.words[i].w = s.words[i].raw = "x";
  }
  drop_particles(s.words);
  return s;
}

}  // namespace mortar::interpret::internal
