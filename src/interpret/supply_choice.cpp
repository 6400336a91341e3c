#include "supply_choice.hpp"

#include <algorithm>

#include "structures.hpp"

namespace mortar::interpret::internal {

bool says_any_supply(const Analysis& a) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::string& r = a.raw(i);
    const std::string& next = a.raw(i + 1);
    if (r == "mix" || r == "mixed" || r == "mixing" || r == "whatever" || r == "whatever's" || r == "whichever" ||
        r == "anything" || r == "handy")
      return true;
    // "any bricks will do", "any colour", "any of them", "any will do"
    if (r == "any" && (next == "will" || next == "colour" || next == "color" || next == "colours" || next == "of" ||
                       next == "is" || next == "ones" || !a.index->type_of_word(a.at(i + 1)).empty()))
      return true;
    // "it doesn't matter which", "no matter", "don't care"
    if ((r == "matter" || r == "care") && i > 0 &&
        (a.raw(i - 1) == "doesn't" || a.raw(i - 1) == "don't" || a.raw(i - 1) == "not" || a.raw(i - 1) == "no" ||
         a.raw(i - 1) == "dont" || a.raw(i - 1) == "doesnt"))
      return true;
    if (r == "either" && (next == "one" || next == "is" || next == "will" || next == "supply" || i + 1 == a.size()))
      return true;
  }
  return false;
}

std::vector<std::string> without_standing(const SceneIndex& idx, const std::string& type,
                                          std::vector<std::string> cands) {
  std::vector<std::string> built;
  for (const auto& s : standing_structures(idx)) {
    if (s.type == type && s.objects.size() >= 2 && !is_supply(idx, s.support)) built.push_back(s.support);
  }
  std::vector<std::string> rest = cands;
  std::erase_if(rest, [&](const std::string& c) { return contains(built, c); });
  return rest.empty() ? cands : rest;
}

namespace {

// How many objects the filled program takes (0 when it does not say).
int objects_needed(const nlohmann::json& prims) {
  int n = 0;
  for (const auto& p : prims) {
    if (p.contains("objects")) return 0;
    if (p.contains("layers") && p.contains("per_layer")) n += p["layers"].get<int>() * p["per_layer"].get<int>();
    else if (p.contains("rows") && p.contains("columns")) n += p["rows"].get<int>() * p["columns"].get<int>();
    else if (p.contains("count") && p["count"].is_number_integer()) n += p["count"].get<int>();
    else return 0;
  }
  return n;
}

}  // namespace

Interpretation ask_supply_or_count(const TaskFrame& f, Interpretation r, const Interpretation& question,
                                   const std::vector<std::string>& cands) {
  std::size_t have = 0;
  for (const auto& c : cands) have += f.a.index->on_support(f.type, c).size();
  if (r.kind != Interpretation::Kind::kProgram || !r.primitives.is_array()) {
    // "lay out 20 bricks in a grid": a count said outright that all of them cannot give
    if (f.explicit_count > 0 && static_cast<std::size_t>(f.explicit_count) > have) {
      return refuse("There are only " + std::to_string(have) + " " + plural(f.type) + " here, and " +
                    std::to_string(f.explicit_count) + " are asked for. Ask for at most " + std::to_string(have) + ".");
    }
    return question;
  }
  const int need = objects_needed(r.primitives);
  std::size_t most = 0;  // the most one supply holds
  for (const auto& c : cands) most = std::max(most, f.a.index->on_support(f.type, c).size());
  // one supply would do: which one is for the user to say; none alone would: from several, or
  // the planner's refusal in numbers when all of them hold too few
  if (need == 0 || static_cast<std::size_t>(need) <= most) return question;
  for (auto& p : r.primitives) p.erase("source");
  return r;
}

}  // namespace mortar::interpret::internal
