// The IFC reader: STEP text → IfcPlusPlus model → the target structure.
#include <algorithm>
#include <cmath>
#include <exception>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <ifcpp/IFC4/include/IfcBeam.h>
#include <ifcpp/IFC4/include/IfcBuildingElementPart.h>
#include <ifcpp/IFC4/include/IfcBuildingElementProxy.h>
#include <ifcpp/IFC4/include/IfcElement.h>
#include <ifcpp/IFC4/include/IfcLabel.h>
#include <ifcpp/IFC4/include/IfcMember.h>
#include <ifcpp/IFC4/include/IfcRelAggregates.h>
#include <ifcpp/IFC4/include/IfcWall.h>
#include <ifcpp/model/BuildingModel.h>
#include <ifcpp/reader/ReaderSTEP.h>

#include "element_box.hpp"
#include "mortar/ifc/ifc.hpp"
#include "step_scan.hpp"
#include "units.hpp"

namespace mortar::ifc {

namespace {

using internal::entity_label;

constexpr double kMaxTilt = deg_to_rad(0.5);  // an element tilted more than this is not laid upright
constexpr std::size_t kMostLibraryMessages = 20;

// The library tells its problems through a callback: errors are kept, with the entity they name.
struct LibraryMessages {
  std::vector<std::string> errors;
  static void collect(void* self, shared_ptr<StatusCallback::Message> m) {
    if (!m || m->m_message_type != StatusCallback::MESSAGE_TYPE_ERROR) return;
    auto& me = *static_cast<LibraryMessages*>(self);
    if (me.errors.size() >= kMostLibraryMessages) return;
    std::string text = internal::narrow(m->m_message_text);
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    if (m->m_entity) text = entity_label(m->m_entity->m_entity_id, m->m_entity->className()) + ": " + text;
    me.errors.push_back(std::move(text));
  }
};

// The element kinds mortar maps; walls with parts are their parts.
bool mapped_kind(const std::shared_ptr<IfcElement>& e) {
  return dynamic_pointer_cast<IfcWall>(e) || dynamic_pointer_cast<IfcBuildingElementPart>(e) ||
         dynamic_pointer_cast<IfcMember>(e) || dynamic_pointer_cast<IfcBeam>(e) ||
         dynamic_pointer_cast<IfcBuildingElementProxy>(e);
}

std::string element_name(const IfcElement& e) {
  if (e.m_ObjectType && !e.m_ObjectType->m_value.empty()) return internal::narrow(e.m_ObjectType->m_value);
  if (e.m_Name && !e.m_Name->m_value.empty()) return internal::narrow(e.m_Name->m_value);
  return "";
}

// Which element each element is a part of (IfcRelAggregates), by entity id.
std::map<int, int> parts_of(const std::map<int, shared_ptr<BuildingEntity>>& entities) {
  std::map<int, int> whole;
  for (const auto& [id, e] : entities) {
    const auto rel = dynamic_pointer_cast<IfcRelAggregates>(e);
    if (!rel || !rel->m_RelatingObject) continue;
    for (const auto& part : rel->m_RelatedObjects) {
      if (part) whole[part->m_entity_id] = rel->m_RelatingObject->m_entity_id;
    }
  }
  return whole;
}

void read_elements(const std::map<int, shared_ptr<BuildingEntity>>& entities, double scale, Diagnostics& diag,
                   scene::TargetStructure& out) {
  const std::map<int, int> whole = parts_of(entities);
  std::set<int> has_parts;
  for (const auto& [part, w] : whole) {
    const auto it = entities.find(part);
    if (it != entities.end() && dynamic_pointer_cast<IfcElement>(it->second)) has_parts.insert(w);
  }
  for (const auto& [id, entity] : entities) {
    const auto element = dynamic_pointer_cast<IfcElement>(entity);
    if (!element) continue;
    const std::string ref = "#" + std::to_string(id), type = element->className();
    if (!mapped_kind(element)) {
      out.unmapped.push_back({ref, type, "mortar builds walls and their parts, members, beams and building element proxies"});
      continue;
    }
    if (dynamic_pointer_cast<IfcWall>(element) && has_parts.count(id)) continue;  // built as its parts
    const auto box = internal::product_box(element, scale, diag);
    if (!box.box) {
      if (!box.reason.empty()) out.unmapped.push_back({ref, type, box.reason});
      continue;
    }
    const auto up = internal::upright(*box.box, kMaxTilt);
    if (!up) {
      out.unmapped.push_back({ref, type, "it is tilted more than 0.5° from upright; mortar lays objects level"});
      continue;
    }
    scene::TargetElement el;
    el.id = ref;
    el.ifc_type = type;
    el.name = element_name(*element);
    if (const auto w = whole.find(id); w != whole.end() && has_parts.count(w->second)) el.part_of = "#" + std::to_string(w->second);
    el.size = up->size;
    el.X_MO = up->X_MB;
    out.elements.push_back(std::move(el));
  }
}

}  // namespace

Expected<scene::TargetStructure> read_ifc_text(const std::string& text, const std::string& source, Diagnostics& diag) {
  const std::size_t before = diag.size();
  const internal::StepScan scan = internal::scan_step(text, diag);
  if (diag.size() != before) return Error(ErrorCode::kBadInput, diag.joined(source));
  auto model = std::make_shared<BuildingModel>();
  LibraryMessages messages;
  ReaderSTEP reader;
  reader.setMessageCallBack(&messages, &LibraryMessages::collect);
  model->setMessageCallBack(&messages, &LibraryMessages::collect);
  try {
    std::string copy = text;  // the library edits its input in place
    reader.loadModelFromString(copy, model);
  } catch (const std::exception& e) {
    diag.add("", std::string("could not be read as IFC: ") + e.what());
    return Error(ErrorCode::kBadInput, diag.joined(source));
  }
  for (const auto& m : messages.errors) diag.add("", m);
  // An entity the file defines that the library did not take is one it does not know.
  const auto& entities = model->getMapIfcEntities();
  for (const auto& [id, type] : scan.types) {
    if (!entities.count(id)) diag.add(entity_label(id, type), type + " is not an entity of the IFC4 schema this reader knows");
  }
  if (diag.size() != before) return Error(ErrorCode::kBadInput, diag.joined(source));
  scene::TargetStructure out;
  out.source = source;
  const auto unit = internal::length_unit(*model, diag);
  if (!unit) return Error(ErrorCode::kBadInput, diag.joined(source));
  out.length_unit = unit->name;
  out.metres_per_unit = unit->metres;
  read_elements(entities, unit->metres, diag, out);
  if (diag.size() != before) return Error(ErrorCode::kBadInput, diag.joined(source));
  return out;
}

Expected<scene::TargetStructure> read_ifc_file(const std::string& path, Diagnostics& diag) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    diag.add("", "cannot be opened (is the path right?)");
    return Error(ErrorCode::kBadInput, diag.joined(path));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return read_ifc_text(text.str(), path, diag);
}

Status attach_building_model(scene::Scene& scene, Diagnostics& diag) {
  if (scene.building_model().empty()) return Ok{};
  auto t = read_ifc_file(scene.building_model(), diag);
  if (!t) return t.error();
  scene.set_target_structure(std::move(*t));
  return Ok{};
}

}  // namespace mortar::ifc
