#pragma once
// A first pass over STEP text, before the IFC library reads it: which entity ids the DATA
// section defines, with their type names, and the problems the library passes over quietly
// (a reference to an id that is not defined, an id defined twice, a file cut short).
#include <map>
#include <string>

#include "mortar/core/diagnostics.hpp"

namespace mortar::ifc::internal {

struct StepScan {
  std::map<int, std::string> types;  // id → entity type as written (IFCWALL)
};

// Scans `text`; every problem goes to `diag`, under "#id TYPE" when it is about an entity.
StepScan scan_step(const std::string& text, Diagnostics& diag);

// "#24 IFCLOCALPLACEMENT": how problems name an entity.
std::string entity_label(int id, const std::string& type);

}  // namespace mortar::ifc::internal
