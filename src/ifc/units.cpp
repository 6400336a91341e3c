#include "units.hpp"

#include <cmath>

#include <ifcpp/IFC4/include/IfcConversionBasedUnit.h>
#include <ifcpp/IFC4/include/IfcLabel.h>
#include <ifcpp/IFC4/include/IfcLengthMeasure.h>
#include <ifcpp/IFC4/include/IfcMeasureWithUnit.h>
#include <ifcpp/IFC4/include/IfcProject.h>
#include <ifcpp/IFC4/include/IfcRatioMeasure.h>
#include <ifcpp/IFC4/include/IfcReal.h>
#include <ifcpp/IFC4/include/IfcSIPrefix.h>
#include <ifcpp/IFC4/include/IfcSIUnit.h>
#include <ifcpp/IFC4/include/IfcSIUnitName.h>
#include <ifcpp/IFC4/include/IfcUnitAssignment.h>
#include <ifcpp/IFC4/include/IfcUnitEnum.h>
#include <ifcpp/model/BuildingModel.h>

#include "step_scan.hpp"

namespace mortar::ifc::internal {

namespace {

struct Prefix {
  IfcSIPrefix::IfcSIPrefixEnum e;
  const char* word;
  double factor;
};
constexpr Prefix kPrefixes[] = {
    {IfcSIPrefix::ENUM_KILO, "KILO", 1e3},   {IfcSIPrefix::ENUM_HECTO, "HECTO", 1e2},
    {IfcSIPrefix::ENUM_DECA, "DECA", 1e1},   {IfcSIPrefix::ENUM_DECI, "DECI", 1e-1},
    {IfcSIPrefix::ENUM_CENTI, "CENTI", 1e-2}, {IfcSIPrefix::ENUM_MILLI, "MILLI", 1e-3},
    {IfcSIPrefix::ENUM_MICRO, "MICRO", 1e-6},
};

bool is_length(const IfcNamedUnit& u) {
  return u.m_UnitType && u.m_UnitType->m_enum == IfcUnitEnum::ENUM_LENGTHUNIT;
}

// An SI length unit: metres with a prefix; nullopt (with a problem) for anything else.
std::optional<LengthUnit> si_length(const IfcSIUnit& u, Diagnostics& diag) {
  const std::string where = entity_label(u.m_entity_id, u.className());
  if (!u.m_Name || u.m_Name->m_enum != IfcSIUnitName::ENUM_METRE) {
    diag.add(where, "is the length unit but is not METRE");
    return std::nullopt;
  }
  if (!u.m_Prefix) return LengthUnit{"METRE", 1.0};
  for (const auto& p : kPrefixes) {
    if (u.m_Prefix->m_enum == p.e) return LengthUnit{std::string(p.word) + "METRE", p.factor};
  }
  diag.add(where, "has a prefix for a length unit mortar does not take (use MILLI, CENTI, DECI or none)");
  return std::nullopt;
}

std::optional<double> measure_value(const shared_ptr<IfcValue>& v) {
  if (const auto l = dynamic_pointer_cast<IfcLengthMeasure>(v)) return l->m_value;
  if (const auto r = dynamic_pointer_cast<IfcRatioMeasure>(v)) return r->m_value;
  if (const auto r = dynamic_pointer_cast<IfcReal>(v)) return r->m_value;
  return std::nullopt;
}

std::optional<LengthUnit> converted_length(const IfcConversionBasedUnit& u, Diagnostics& diag) {
  const std::string where = entity_label(u.m_entity_id, u.className());
  const auto& f = u.m_ConversionFactor;
  const auto value = f ? measure_value(f->m_ValueComponent) : std::nullopt;
  const auto base = f ? dynamic_pointer_cast<IfcSIUnit>(f->m_UnitComponent) : nullptr;
  if (!value || !base || !(*value > 0) || !std::isfinite(*value)) {
    diag.add(where, "its ConversionFactor must be a positive length in an SI length unit");
    return std::nullopt;
  }
  auto si = si_length(*base, diag);
  if (!si) return std::nullopt;
  std::string name = u.m_Name ? narrow(u.m_Name->m_value) : "";
  for (auto& c : name) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return LengthUnit{name.empty() ? "CONVERTED" : name, *value * si->metres};
}

}  // namespace

std::string narrow(const std::wstring& w) {
  std::string out;
  for (wchar_t wc : w) {
    auto c = static_cast<std::uint32_t>(wc);
    if (c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) c = 0xFFFD;
    if (c < 0x80) {
      out += static_cast<char>(c);
    } else if (c < 0x800) {
      out += static_cast<char>(0xC0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else if (c < 0x10000) {
      out += static_cast<char>(0xE0 | (c >> 12));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (c & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (c >> 18));
      out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (c & 0x3F));
    }
  }
  return out;
}

std::optional<LengthUnit> length_unit(const BuildingModel& model, Diagnostics& diag) {
  shared_ptr<IfcProject> project;
  for (const auto& [id, e] : model.getMapIfcEntities()) {
    if ((project = dynamic_pointer_cast<IfcProject>(e))) break;
  }
  if (!project) {
    diag.add("", "has no IfcProject, so no units: every IFC model has one");
    return std::nullopt;
  }
  if (!project->m_UnitsInContext) {
    diag.add(entity_label(project->m_entity_id, project->className()),
             "has no UnitsInContext: the model's length unit is not said");
    return std::nullopt;
  }
  for (const auto& unit : project->m_UnitsInContext->m_Units) {
    if (const auto si = dynamic_pointer_cast<IfcSIUnit>(unit); si && is_length(*si)) return si_length(*si, diag);
    if (const auto cu = dynamic_pointer_cast<IfcConversionBasedUnit>(unit); cu && is_length(*cu)) return converted_length(*cu, diag);
  }
  const auto& ua = *project->m_UnitsInContext;
  diag.add(entity_label(ua.m_entity_id, ua.className()), "has no LENGTHUNIT: the model's length unit is not said");
  return std::nullopt;
}

}  // namespace mortar::ifc::internal
