#pragma once
// The model's length unit (IfcProject → IfcUnitAssignment): an IfcSIUnit METRE with its prefix,
// or a conversion-based unit (inch, foot) through its factor. Lengths in the model are numbers
// in that unit.
#include <optional>
#include <string>

#include "mortar/core/diagnostics.hpp"

class BuildingModel;

namespace mortar::ifc::internal {

struct LengthUnit {
  std::string name;     // MILLIMETRE, METRE, INCH, …
  double metres = 1.0;  // one unit in metres
};

// The unit; a model with no project, or no length unit in it, is an error in `diag`.
std::optional<LengthUnit> length_unit(const BuildingModel& model, Diagnostics& diag);

// UTF-8 of the library's wide text.
std::string narrow(const std::wstring& w);

}  // namespace mortar::ifc::internal
