// libFuzzer target: building models (IFC STEP text). Any bytes → the STEP pre-scan → the
// IfcPlusPlus reader → the target structure. It must never crash, throw or trip a sanitizer;
// a model it reads must write out as a target structure that reads back the same.
#include <cstdint>
#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "mortar/ifc/ifc.hpp"
#include "mortar/scene/target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mortar;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Diagnostics diag;
  const auto t = ifc::read_ifc_text(text, "fuzz.ifc", diag);
  if (!t) return 0;
  Diagnostics again;
  const auto back = scene::parse_target_structure(scene::target_structure_to_json(*t), "target_structure", again);
  if (!back || back->elements.size() != t->elements.size() || back->unmapped.size() != t->unmapped.size()) {
    std::abort();  // a target structure read must write out and read back
  }
  return 0;
}
