#include "exceptions.hpp"

#include "exception_words.hpp"

#include <algorithm>

namespace mortar::interpret::internal {

using namespace exception_words;  // NOLINT: the shared words of this reader family
using nlohmann::json;

namespace {

// Every task of the program leaves `exclude` alone: its names go to the task's `exclude`, and a
// left-out object in its `objects` is dropped, or, with `others` given, replaced by one of the
// same kind that the program does not use yet.
void exclude_from_tasks(Interpretation& r, const std::vector<std::string>& exclude, const SceneIndex* others) {
  if (exclude.empty()) return;
  auto left_out = [&](const std::string& n) { return std::find(exclude.begin(), exclude.end(), n) != exclude.end(); };
  auto fix = [&](json& program) {
    std::vector<std::string> used;  // every name the program already puts somewhere or builds on
    for (const auto& op : program) {
      for (const char* k : {"on_top_of", "next_to", "structure", "bottom", "top"}) {
        if (op.contains(k) && op[k].is_string()) used.push_back(op[k].get<std::string>());
      }
      for (const auto& n : op.value("objects", json::array())) used.push_back(n.get<std::string>());
    }
    for (auto& op : program) {
      const std::string name = op.value("op", "");
      if (name != "WALL" && name != "GRID" && name != "LINEAR" && name != "STACK" && name != "PLACE") continue;
      if (op.contains("objects")) {
        json kept = json::array();
        for (const auto& n : op["objects"]) {
          const std::string o = n.get<std::string>();
          if (!left_out(o)) {
            kept.push_back(o);
            continue;
          }
          if (!others) continue;
          for (const auto& other : others->of_type(others->type_of(o))) {
            if (left_out(other) || std::find(used.begin(), used.end(), other) != used.end()) continue;
            kept.push_back(other);
            used.push_back(other);
            break;
          }
        }
        op["objects"] = kept;
      }
      // "stack all the blocks except the red ones": a tower of the group is not built on one
      // it leaves out; another of its kind, not yet used, is the bottom instead
      if (others && op.contains("objects") && op.contains("on_top_of") && op["on_top_of"].is_string() &&
          left_out(op["on_top_of"].get<std::string>()) && !op["objects"].empty()) {
        const std::string base = op["on_top_of"].get<std::string>();
        const std::string kind = others->type_of(op["objects"][0].get<std::string>());
        if (others->type_of(base) == kind) {
          for (const auto& other : others->of_type(kind)) {
            if (left_out(other) || std::find(used.begin(), used.end(), other) != used.end()) continue;
            op["on_top_of"] = other;
            used.push_back(other);
            break;
          }
        }
      }
      json ex = op.value("exclude", json::array());
      for (const auto& n : exclude) ex.push_back(n);
      op["exclude"] = ex;
    }
  };
  fix(r.primitives);
  for (auto& rd : r.readings) fix(rd.primitives);
}

}  // namespace

// "all the cubes except the yellow one" counted 7 cubes: 7 others, the yellow one left out.
void add_exclusions(Interpretation& r, const std::vector<std::string>& exclude, const SceneIndex& idx) {
  exclude_from_tasks(r, exclude, &idx);
}

std::optional<Counted> left_alone(std::string_view text, const SceneIndex& idx) {
  const std::vector<Token> t = tokens(text);
  for (std::size_t k = 1; k + 1 < t.size(); ++k) {
    // "…, not the green", "… but not the red ones", "…, leave the red one where it is"
    // a comma, "but", "and", or the end of a sentence before it ("…. Leave the white one alone.")
    const std::string_view between = text.substr(t[k - 1].end, t[k].begin - t[k - 1].end);
    const bool sentence_end = between.find_first_of(".;!?") != std::string_view::npos;
    const bool after_break = t[k - 1].comma_after || sentence_end || at(t, k - 1, "but") || at(t, k - 1, "and");
    // "don't touch / do not move / don't use the grey one": a negated verb leaves it alone
    const std::size_t verb = at(t, k, "dont") ? k + 1 : at(t, k, "do") && at(t, k + 1, "not") ? k + 2 : 0;
    const bool negated = verb > 0 && (at(t, verb, "touch") || at(t, verb, "move") || at(t, verb, "use") ||
                                      at(t, verb, "shift") || at(t, verb, "take"));
    const bool lead = negated || at(t, k, "not") || at(t, k, "leave") || at(t, k, "keep") || at(t, k, "without");
    if (!after_break || !lead) continue;
    Phrase p;
    std::size_t j = negated ? verb + 1 : k + 1;
    if (!read_left_out(idx, t, j, "", p) || p.less) continue;
    std::size_t e = p.last + 1;
    if (at(t, e, "where") && (at(t, e + 1, "it") || at(t, e + 1, "they")) &&
        (at(t, e + 2, "is") || at(t, e + 2, "are") || at(t, e + 2, "stands") || at(t, e + 2, "stand")))
      e += 3;
    else if (at(t, e, "in") && at(t, e + 1, "place")) e += 2;
    else if (at(t, e, "alone") || at(t, e, "there") || at(t, e, "out")) e += 1;
    if (at(t, k, "leave") && e == p.last + 1) continue;  // "leave the red one on table 2" is a task
    if (e < t.size() && !t[e - 1].comma_after && !at(t, e, "and")) continue;
    Counted out;
    for (const auto& o : idx.scene().objects()) {
      if (!idx.is_movable_type(idx.type_of(o.name))) continue;
      const bool by_colour = std::find(p.colours.begin(), p.colours.end(), o.color) != p.colours.end();
      if (by_colour || std::find(p.names.begin(), p.names.end(), o.name) != p.names.end()) out.exclude.push_back(o.name);
    }
    if (out.exclude.empty()) return std::nullopt;
    std::size_t cut = at(t, k - 1, "but") || at(t, k - 1, "and") ? t[k - 1].begin : t[k - 1].end;
    out.text = std::string(text.substr(0, cut)) + (e < t.size() ? " " + std::string(text.substr(t[e].begin)) : "");
    return out;
  }
  return std::nullopt;
}

namespace {

// "all the cubes in a row on the bench, leave the black one": a count that was the whole group on
// the source becomes the group less the ones left out (a count said as a number stays as said).
void count_without(json& program, const std::vector<std::string>& exclude, const SceneIndex& idx) {
  for (auto& op : program) {
    if (op.contains("objects") || !op.contains("count") || !op["count"].is_number_integer()) continue;
    const std::string type = op.value("object_type", ""), source = op.value("source", "");
    if (type.empty() || source.empty()) continue;
    const auto group = idx.on_support(type, source);
    std::size_t left = 0;
    for (const auto& n : group) left += std::find(exclude.begin(), exclude.end(), n) != exclude.end() ? 1 : 0;
    if (left > 0 && op["count"].get<std::size_t>() == group.size()) op["count"] = group.size() - left;
  }
}

}  // namespace

// "…, leave the red one where it is": the red one is dropped and nothing takes its place.
void leave_out(Interpretation& r, const std::vector<std::string>& exclude, const SceneIndex& idx,
               std::string_view read) {
  exclude_from_tasks(r, exclude, nullptr);
  bool whole_group = false;  // "all the cubes", "every brick": the count was never said as a number
  for (const auto& t : tokens(read)) whole_group = whole_group || t.w == "all" || t.w == "every" || t.w == "each";
  if (!whole_group) return;
  count_without(r.primitives, exclude, idx);
  for (auto& rd : r.readings) count_without(rd.primitives, exclude, idx);
}

}  // namespace mortar::interpret::internal
