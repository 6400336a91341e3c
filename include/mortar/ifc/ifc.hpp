#pragma once
// Reading a building model (IFC, STEP physical file) into the target structure: walls and their
// parts, members, beams and building element proxies, each as an upright box with its composed
// placement, in metres. Elements that are not such boxes are listed with their id, type and
// reason, never dropped. The IFC library stays inside this module: nothing else includes it.
#include <string>

#include "mortar/core/diagnostics.hpp"
#include "mortar/core/expected.hpp"
#include "mortar/scene/scene.hpp"
#include "mortar/scene/target.hpp"

namespace mortar::ifc {

// Reads STEP text; `source` names it in the result. A file with errors puts each in `diag`,
// under the entity it is about ("#24 IFCLOCALPLACEMENT"), and fails.
Expected<scene::TargetStructure> read_ifc_text(const std::string& text, const std::string& source, Diagnostics& diag);
// Reads an IFC file (the same, from a file).
Expected<scene::TargetStructure> read_ifc_file(const std::string& path, Diagnostics& diag);

// Reads the building model the scene names (scene.building_model()) into its target structure;
// nothing to do when it names none. Problems go to `diag`.
Status attach_building_model(scene::Scene& scene, Diagnostics& diag);

}  // namespace mortar::ifc
