#include "draft.hpp"

#include <utility>

#include "unreadable.hpp"

namespace mortar::interpret::internal {

namespace {

// The user's words for a field of a primitive ("primitives[0].count" -> "how many").
std::string part_of(const std::string& path) {
  const std::size_t dot = path.rfind('.');
  std::string field = dot == std::string::npos ? path : path.substr(dot + 1);
  if (const std::size_t b = field.find('['); b != std::string::npos) field.resize(b);
  static const std::pair<const char*, const char*> kParts[] = {
      {"count", "how many objects to use"}, {"target", "where they should go"},
      {"source", "where to take them from"}, {"objects", "which objects you mean"},
      {"exclude", "which objects to leave out"}, {"layers", "how many courses"},
      {"per_layer", "how many objects a course has"}, {"rows", "how many rows"}, {"columns", "how many columns"},
      {"direction", "which way"}, {"magnitude_m", "how far"}, {"angle_deg", "how far to turn"},
      {"selection", "which objects to change"}, {"on_top_of", "what they go on"}, {"next_to", "what they go beside"}};
  for (const auto& [f, words] : kParts) {
    if (field == f) return words;
  }
  return "";
}

}  // namespace

std::string unreadable_message(const Diagnostics& diag) {
  std::string part;
  for (const auto& d : diag.items()) {
    if (d.severity == Diagnostic::Severity::kError && part.empty()) part = part_of(d.path);
  }
  if (part.empty()) {
    return "I could not read a step I can plan from those words. Please say what to build or move, with how many "
           "objects and where they go.";
  }
  return "I could not make out " + part + " in what you said. Please say that part again another way.";
}

namespace {

// A program a filler built that the schema or the scene rejects: the interpreter's own
// mistake, so the user hears that it was understood but not turned into a checkable step.
interpret::Interpretation unusable(const Diagnostics& diag) {
  interpret::Interpretation bad;
  bad.kind = interpret::Interpretation::Kind::kReject;
  bad.message = unreadable_message(diag);
  bad.confidence = 0.2;
  return bad;
}

}  // namespace

interpret::Interpretation finish(const Draft& d, const scene::Scene* scene) {
  interpret::Interpretation out;
  out.kind = d.kind;
  out.message = d.message;
  out.choices = d.choices;
  out.confidence = d.confidence;
  out.backend = d.backend;
  if (d.kind != Draft::Kind::kProgram) return out;
  if (!scene) {
    out.kind = Draft::Kind::kReject;
    out.message = "There is no scene loaded, so there is nothing to plan with.";
    return out;
  }
  Diagnostics diag;
  if (d.readings.empty()) {
    auto prog = primitives::parse_program(d.primitives, *scene, diag);
    if (!prog) return unusable(diag);
    out.program = std::move(*prog);
    return out;
  }
  for (const auto& r : d.readings) {
    auto prog = primitives::parse_program(r.primitives, *scene, diag);
    if (!prog) return unusable(diag);
    out.readings.push_back({std::move(*prog), r.says});
  }
  // The first reading is also the program, for a caller that does not weigh readings.
  out.program = out.readings.front().program;
  return out;
}

}  // namespace mortar::interpret::internal
