#include "step_scan.hpp"

#include <cctype>
#include <set>
#include <vector>

namespace mortar::ifc::internal {

namespace {

constexpr std::size_t kMostProblems = 20;  // beyond this a broken file's list says how many more

// One "#id=TYPE(...)" statement of the DATA section.
struct Statement {
  int id = -1;
  std::string type;
  std::vector<int> refs;
};

bool starts_with_nocase(const std::string& text, std::size_t at, const char* word) {
  for (std::size_t k = 0; word[k]; ++k) {
    if (at + k >= text.size() || std::toupper(static_cast<unsigned char>(text[at + k])) != word[k]) return false;
  }
  return true;
}

// Reads a decimal number at `i` (advancing it); -1 when there is none or it is too long.
int read_id(const std::string& s, std::size_t& i) {
  long v = 0;
  std::size_t digits = 0;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
    if (++digits > 9) return -1;
    v = v * 10 + (s[i++] - '0');
  }
  return digits ? static_cast<int>(v) : -1;
}

// Parses one statement's text (comments and strings already out of the way); false when it is
// not of the form #id = TYPE(...).
bool parse_statement(const std::string& s, Statement& st) {
  std::size_t i = 0;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  if (i >= s.size() || s[i] != '#') return false;
  ++i;
  st.id = read_id(s, i);
  if (st.id < 0) return false;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  if (i >= s.size() || s[i] != '=') return false;
  ++i;
  while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
  while (i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_')) st.type += s[i++];
  if (st.type.empty() || i >= s.size() || s[i] != '(') return false;
  for (; i < s.size(); ++i) {
    if (s[i] != '#') continue;
    std::size_t j = i + 1;
    const int ref = read_id(s, j);
    if (ref >= 0) st.refs.push_back(ref);
    i = j - 1;
  }
  return true;
}

}  // namespace

std::string entity_label(int id, const std::string& type) { return "#" + std::to_string(id) + " " + type; }

StepScan scan_step(const std::string& text, Diagnostics& diag) {
  StepScan out;
  std::size_t problems = 0, more = 0;
  auto problem = [&](const std::string& path, const std::string& message) {
    if (problems++ < kMostProblems) diag.add(path, message); else ++more;
  };
  // The DATA section: after "DATA;" outside strings and comments.
  std::size_t i = 0;
  bool in_data = false, ended = false;
  std::string current;  // the statement being read, strings blanked
  std::vector<Statement> statements;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      const std::size_t end = text.find("*/", i + 2);
      i = end == std::string::npos ? text.size() : end + 2;
      continue;
    }
    if (c == '\'') {  // a string: '' is a quote inside it
      ++i;
      while (i < text.size() && !(text[i] == '\'' && (i + 1 >= text.size() || text[i + 1] != '\''))) {
        i += text[i] == '\'' ? 2 : 1;
      }
      ++i;
      if (in_data) current += "''";
      continue;
    }
    if (!in_data) {
      if (starts_with_nocase(text, i, "DATA") && (i == 0 || !std::isalnum(static_cast<unsigned char>(text[i - 1])))) {
        std::size_t j = i + 4;
        while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
        if (j < text.size() && text[j] == ';') {
          in_data = true;
          i = j + 1;
          continue;
        }
      }
      ++i;
      continue;
    }
    if (c == ';') {
      std::size_t k = 0;
      while (k < current.size() && std::isspace(static_cast<unsigned char>(current[k]))) ++k;
      if (starts_with_nocase(current, k, "ENDSEC")) {
        ended = true;
        break;
      }
      Statement st;
      if (parse_statement(current, st)) {
        statements.push_back(std::move(st));
      } else if (k < current.size()) {
        problem("", "the DATA section has a line that is not '#id = TYPE(...)': \"" + current.substr(k, 60) + "\"");
      }
      current.clear();
      ++i;
      continue;
    }
    current += c;
    ++i;
  }
  if (!in_data) {
    diag.add("", "has no DATA section: it is not an IFC file in STEP form (ISO 10303-21)");
    return out;
  }
  if (!ended) problem("", "ends inside its DATA section (no ENDSEC): the file is cut short");
  for (const auto& st : statements) {
    auto [it, fresh] = out.types.emplace(st.id, st.type);
    if (!fresh) problem(entity_label(st.id, st.type), "#" + std::to_string(st.id) + " is defined twice (also as " + it->second + ")");
  }
  for (const auto& st : statements) {
    std::set<int> told;
    for (int ref : st.refs) {
      if (!out.types.count(ref) && told.insert(ref).second) {
        problem(entity_label(st.id, st.type), "refers to #" + std::to_string(ref) + ", which the file does not define");
      }
    }
  }
  if (more) diag.add("", "and " + std::to_string(more) + " more problems");
  return out;
}

}  // namespace mortar::ifc::internal
