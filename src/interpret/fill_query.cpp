#include "fill_query.hpp"

#include <algorithm>

#include "lexicon.hpp"
#include "structures.hpp"
#include "task_frame.hpp"

namespace mortar::interpret::internal {

using nlohmann::json;

namespace {

// "could you …", "can you please …", "would you …": a request, not a question.
bool polite_request(const Analysis& a) {
  if (a.size() < 2) return false;
  const std::string& r0 = a.raw(0);
  return (r0 == "could" || r0 == "can" || r0 == "would" || r0 == "will") && (a.raw(1) == "you" || a.raw(1) == "u");
}

bool is_question(const Analysis& a) {
  if (a.size() == 0 || polite_request(a)) return false;
  const std::string& r0 = a.raw(0);
  static const char* const kStarts[] = {"how", "what", "which", "is", "are", "will", "would", "does", "do",
                                        "can", "could", "where", "whats", "hows", "whereabouts"};
  for (const char* s : kStarts) {
    if (r0 == s) return true;
  }
  // "count the blue blocks", "tell me how many bricks are left": a question put as a request
  if (r0 == "count" || (r0 == "tell" && a.has_seq("how many"))) return true;
  return a.raw(a.size() - 1) == "?";
}

}  // namespace

bool asks_a_question(const Analysis& a) { return is_question(a); }

namespace {

// The surface a question is about: a table, shelf or pallet after "on", "in", "at"
// ("what's on the shelf", "how many are left on the cart").
std::string surface_of(const Analysis& a) {
  for (const auto& m : a.mentions) {
    const bool one = (m.kind == Mention::Kind::kObject || m.kind == Mention::Kind::kType) && m.names.size() == 1;
    if (!one || is_movable(a, m) || m.begin == 0) continue;
    const std::string& p = a.at(m.begin - 1);
    const std::string& p2 = m.begin >= 2 ? a.at(m.begin - 2) : a.at(a.size());
    if (p == "on" || p == "in" || p == "at" || p == "upon" || p2 == "on" || p2 == "in") return m.names[0];
  }
  return "";
}

// The objects meant by a mention of movable objects ("the cube on the left", "the red
// blocks"): its names, or its kind with the colour said when nothing matched.
std::optional<json> movable_about(const Analysis& a) {
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kPronoun || !is_movable(a, m)) continue;
    if (m.kind == Mention::Kind::kObject && m.names.size() == 1) return json(m.names[0]);
    if (!m.names.empty()) return json{{"by", "objects"}, {"objects", m.names}};
    if (!m.type.empty()) return json{{"by", "type"}, {"type", m.type}};
  }
  return std::nullopt;
}

// What the question is about: a named object, a planned structure, a kind of object.
std::optional<json> about(const Analysis& a) {
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kObject && m.by_name && m.names.size() == 1 && is_movable(a, m)) return json(m.names[0]);
  }
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& w = a.at(i);
    const std::string task = w == "wall" ? "WALL" : w == "grid" ? "GRID" : w == "row" || w == "line" ? "LINEAR"
                             : w == "stack" || a.raw(i) == "tower" || a.raw(i) == "column" || a.raw(i) == "pillar"
                             ? "STACK" : "";
    if (task.empty() || a.in_mention[i]) continue;
    bool planned = false;
    for (const auto& t : a.ctx->plan_tasks) planned = planned || t.op == task;
    if (planned) return json{{"by", "task"}, {"task", task}};
    // "is there room for another course on the wall?": the one that stands
    for (const auto& s : standing_structures(*a.index)) {
      const bool same = (task == "WALL" && s.kind != StandingStructure::Kind::kTower) ||
                        (task == "STACK" && s.kind == StandingStructure::Kind::kTower) ||
                        (task == "LINEAR" && s.kind == StandingStructure::Kind::kRow);
      if (same) return json(s.objects.front());
    }
    return json{{"by", "task"}, {"task", task}};
  }
  for (const auto& m : a.mentions) {
    if (m.kind == Mention::Kind::kType && is_movable(a, m)) return json{{"by", "type"}, {"type", m.type}};
  }
  for (const auto& m : a.mentions) {  // "can the robot reach the high table?"
    if (m.kind == Mention::Kind::kObject && m.names.size() == 1) return json(m.names[0]);
  }
  return std::nullopt;
}

// The colour a question names, as the scene spells it when an object has that very word, else
// the colour it is like ("navy": blue); "" when it names none.
std::string colour_said(const Analysis& a) {
  static const char* const kColours[] = {"red", "blue", "green", "yellow", "orange", "purple", "pink",
                                         "black", "white", "grey", "brown"};
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (const char* c : kColours) {
      if (a.at(i) != c) continue;
      for (const auto& o : a.index->scene().objects()) {
        if (o.color == a.raw(i)) return a.raw(i);
      }
      return c;
    }
  }
  return "";
}

bool any_raw(const Analysis& a, std::initializer_list<const char*> words) {
  for (const char* w : words) {
    if (a.has_raw(w)) return true;
  }
  return false;
}

std::string ask_of(const Analysis& a) {
  const bool left = a.has_raw("left") || a.has_raw("remaining") || a.has_raw("still") || a.has_raw("spare") ||
                    a.has_seq("not used") || a.has_raw("unused");
  const std::string& r0 = a.raw(0);
  if (a.has_seq("room for") || a.has_seq("space for") || a.has_seq("enough room") || a.has_seq("enough space"))
    return "room_for_more";
  if (a.has_raw("reach") || a.has_raw("reachable")) return "reach";
  if (a.has_raw("fit") || a.has_raw("fits")) return "fits";
  if (a.has_seq("how tall") || a.has_seq("how high") || a.has_raw("height") || a.has_seq("what height")) return "height";
  if (any_raw(a, {"colour", "colours", "color", "colors", "coloured", "colored"})) return "colour";
  if (a.has_seq("how long") || a.has_seq("how wide") || a.has_seq("how big") || a.has_seq("how large") ||
      a.has_seq("how thick") || a.has_seq("how deep") || any_raw(a, {"size", "sizes", "dimensions", "length", "width"}))
    return "size";
  if (a.has_seq("how many") && any_raw(a, {"courses", "layers", "course", "layer", "tiers", "levels"})) return "layers";
  // "which table did you put them on?", "which shelf are the blocks on?": a surface asked for
  bool surface_asked = false;
  for (const auto& m : a.mentions) {
    surface_asked = surface_asked || (m.begin <= 1 && m.head <= 2 && m.kind != Mention::Kind::kPronoun && !is_movable(a, m));
  }
  if (r0 == "where" || r0 == "whereabouts" || ((r0 == "which" || r0 == "what") && surface_asked)) return "where";
  if ((r0 == "is" || r0 == "are") && a.raw(1) == "there" && !a.has_seq("how many")) return "exists";
  if ((r0 == "what" || r0 == "whats" || r0 == "which") && !surface_of(a).empty() && !movable_about(a)) return "contents";
  if (a.raw(0) == "which" || a.has_seq("which ones")) return "which";
  if (a.has_seq("how many") || a.has_seq("how much") || a.has_seq("number of") || r0 == "count")
    return left ? "remaining" : "count";
  return "";
}

// "Is A on B?", "is the red block on top of the blue one?": the object asked about and the one
// it may rest on, or nothing when the question is not of that shape.
std::optional<std::pair<std::string, std::string>> rests_on_question(const Analysis& a) {
  if ((a.raw(0) != "is" && a.raw(0) != "are") || a.raw(1) == "there") return std::nullopt;
  for (std::size_t k = 0; k + 1 < a.mentions.size(); ++k) {
    const Mention& x = a.mentions[k];
    const Mention& y = a.mentions[k + 1];
    if (x.begin > 2 || x.kind == Mention::Kind::kPronoun || x.names.size() != 1 || !is_movable(a, x)) continue;
    std::size_t p = x.end;
    // "is D sitting on E", "is C still on F": words of standing between
    while (p < a.size() && (a.raw(p) == "sitting" || a.raw(p) == "standing" || a.raw(p) == "resting" ||
                            a.raw(p) == "lying" || a.raw(p) == "still" || a.raw(p) == "already" || a.raw(p) == "now" ||
                            a.raw(p) == "placed" || a.raw(p) == "stacked" || a.raw(p) == "right"))
      ++p;
    if (a.at(p) != "on" && a.at(p) != "atop") return std::nullopt;
    if (a.at(p + 1) == "top" && a.at(p + 2) == "of") p += 2;
    if (y.begin != p + 1 && !(y.begin == p + 2 && is_determiner(a.at(p + 1)))) return std::nullopt;
    if (y.kind == Mention::Kind::kPronoun || y.names.size() != 1) return std::nullopt;
    return std::make_pair(x.names[0], y.names[0]);
  }
  return std::nullopt;
}

// The task a structure noun of the question names ("how long is that wall?"), or "".
std::string structure_task(const Analysis& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a.in_mention[i]) continue;
    const std::string& w = a.at(i);
    if (w == "wall") return "WALL";
    if (w == "row" || w == "line") return "LINEAR";
    if (w == "stack" || a.raw(i) == "tower" || a.raw(i) == "column" || a.raw(i) == "pillar") return "STACK";
  }
  return "";
}

// "how many spare blocks are there?": the objects of that kind (and colour) no standing
// structure is built of; nothing when the words name a surface or no kind.
std::optional<json> spare_ones(const Analysis& a, const json& about) {
  if (!a.has_raw("spare") || !about.is_object() || about.value("by", "") != "type" || about.contains("colour"))
    return std::nullopt;
  const std::string type = about.value("type", "");
  std::vector<std::string> built;
  for (const auto& s : standing_structures(*a.index)) {
    if (s.type == type) built.insert(built.end(), s.objects.begin(), s.objects.end());
  }
  if (built.empty()) return std::nullopt;
  json names = json::array();
  for (const auto& n : a.index->of_type(type)) {
    if (std::find(built.begin(), built.end(), n) == built.end()) names.push_back(n);
  }
  return json{{"by", "objects"}, {"objects", names}};
}

}  // namespace

std::optional<Interpretation> read_query(const Analysis& a) {
  if (!a.ctx || !is_question(a)) return std::nullopt;
  if (const auto on = rests_on_question(a)) {
    // answered yes or no, with where it stands when not (plan/query_scene.cpp)
    const json q = {{"op", "QUERY"}, {"ask", "where"}, {"about", on->first}, {"on", on->second}};
    return program(json::array({q}), 0.85 - 0.06 * a.s.corrections);
  }
  const std::string ask = ask_of(a);
  if (ask.empty()) return std::nullopt;
  json q = {{"op", "QUERY"}, {"ask", ask}};
  const bool of_objects = ask == "colour" || ask == "size" || ask == "exists" || ask == "where";
  if (auto ab = of_objects ? movable_about(a) : about(a)) q["about"] = *ab;
  if (const std::string task = structure_task(a); ask == "size" && !task.empty()) {
    q["about"] = json{{"by", "task"}, {"task", task}};  // "how long is the wall?": the whole of it
  }
  if ((ask == "count" || ask == "remaining" || ask == "which") && q.contains("about")) {
    // "how many yellow bricks are there?": the colour said keeps only those of that colour
    const std::string colour = colour_said(a);
    if (!colour.empty() && q["about"].is_object() && q["about"].value("by", "") == "type") q["about"]["colour"] = colour;
    if (!colour.empty() && q["about"].is_object() && q["about"].value("by", "") == "objects") {
      std::string type;
      for (const auto& m : a.mentions) {
        if (m.kind != Mention::Kind::kPronoun && is_movable(a, m) && !m.names.empty() && type.empty())
          type = !m.type.empty() ? m.type : a.index->type_of(m.names.front());
      }
      if (!type.empty()) q["about"] = json{{"by", "type"}, {"type", type}, {"colour", colour}};
    }
    // "how many bricks does the wall have?": a standing structure's objects, course by course
    if (ask == "count" && q["about"].is_string()) {
      bool structure_word = false;
      for (std::size_t i = 0; i < a.size(); ++i) {
        const std::string& w = a.raw(i);
        structure_word = structure_word || w == "wall" || w == "tower" || w == "column" || w == "stack" || w == "pillar";
      }
      if (structure_word) q["ask"] = "layers";
    }
  }
  if (ask == "exists") {
    // "is there a navy cube?": its kind and colour, so that none alike answers no
    const std::string colour = colour_said(a);
    for (const auto& m : a.mentions) {
      if (m.kind == Mention::Kind::kPronoun || !is_movable(a, m) || colour.empty()) continue;
      const std::string type = !m.type.empty() ? m.type : a.index->type_of(m.names.front());
      q["about"] = json{{"by", "type"}, {"type", type}, {"colour", colour}};
      break;
    }
  }
  if (ask == "where" && q.contains("about") && q["about"].is_object() && q["about"].value("by", "") == "type") {
    q.erase("about");  // "which table did you put the bricks on": the last task's
  }
  // "what's on the shelf", "how many are left on the cart", "is there a navy cube on the table"
  const std::string on = surface_of(a);
  if (ask == "remaining" && on.empty() && q.contains("about") && q["about"].is_object()) {
    if (auto spare = spare_ones(a, q["about"]); spare && !(*spare)["objects"].empty()) q["about"] = *spare;
  }
  if (ask == "contents") q.erase("about");
  if (!on.empty() && ask != "reach" && ask != "where" && !(q.contains("about") && q["about"] == json(on))) q["on"] = on;
  if (ask == "room_for_more") {
    // "room for another course", "space for two more"
    int n = 1;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (a.w()[i].is_num && a.w()[i].num >= 1 && a.w()[i].num <= 200) n = static_cast<int>(a.w()[i].num);
    }
    q[a.has("layer") ? "layers" : "count"] = n;
  }
  return program(json::array({q}), 0.85 - 0.06 * a.s.corrections);
}

}  // namespace mortar::interpret::internal
