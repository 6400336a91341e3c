#pragma once
// Building models for the tests, written with IfcPlusPlus's own STEP writer: a wall of bricks
// as an IfcWall aggregating IfcBuildingElementPart bricks, and a row of IfcBeam studs lying
// along x. Lengths in millimetres unless the test asks for metres.
#include <ifcpp/IFC4/include/IfcAxis2Placement3D.h>
#include <ifcpp/IFC4/include/IfcBeam.h>
#include <ifcpp/IFC4/include/IfcBuildingElementPart.h>
#include <ifcpp/IFC4/include/IfcCartesianPoint.h>
#include <ifcpp/IFC4/include/IfcCircleProfileDef.h>
#include <ifcpp/IFC4/include/IfcDirection.h>
#include <ifcpp/IFC4/include/IfcDoor.h>
#include <ifcpp/IFC4/include/IfcExtrudedAreaSolid.h>
#include <ifcpp/IFC4/include/IfcGeometricRepresentationContext.h>
#include <ifcpp/IFC4/include/IfcGloballyUniqueId.h>
#include <ifcpp/IFC4/include/IfcLabel.h>
#include <ifcpp/IFC4/include/IfcLengthMeasure.h>
#include <ifcpp/IFC4/include/IfcLocalPlacement.h>
#include <ifcpp/IFC4/include/IfcPositiveLengthMeasure.h>
#include <ifcpp/IFC4/include/IfcProductDefinitionShape.h>
#include <ifcpp/IFC4/include/IfcProfileTypeEnum.h>
#include <ifcpp/IFC4/include/IfcReal.h>
#include <ifcpp/IFC4/include/IfcRectangleProfileDef.h>
#include <ifcpp/IFC4/include/IfcRelAggregates.h>
#include <ifcpp/IFC4/include/IfcSIPrefix.h>
#include <ifcpp/IFC4/include/IfcSIUnit.h>
#include <ifcpp/IFC4/include/IfcShapeRepresentation.h>
#include <ifcpp/IFC4/include/IfcUnitEnum.h>
#include <ifcpp/IFC4/include/IfcWall.h>
#include <ifcpp/model/BuildingModel.h>
#include <ifcpp/writer/WriterSTEP.h>

#include <array>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace mortar::testing {

// A model being written: every entity made through it is inserted.
class IfcBuilder {
 public:
  explicit IfcBuilder(bool millimetres = true) : model_(std::make_shared<BuildingModel>()) {
    model_->initIfcModel();
    for (const auto& [id, e] : model_->getMapIfcEntities()) {
      const auto unit = dynamic_pointer_cast<IfcSIUnit>(e);
      if (unit && unit->m_UnitType && unit->m_UnitType->m_enum == IfcUnitEnum::ENUM_LENGTHUNIT && millimetres) {
        unit->m_Prefix = std::make_shared<IfcSIPrefix>(IfcSIPrefix::ENUM_MILLI);
      }
    }
    scale_ = millimetres ? 1.0 : 0.001;
  }

  template <typename T>
  std::shared_ptr<T> add() {
    auto e = std::make_shared<T>();
    model_->insertEntity(e);
    return e;
  }

  // A length given in mm, in the model's unit.
  double len(double mm) const { return mm * scale_; }

  std::shared_ptr<IfcCartesianPoint> point(double x, double y, double z) {
    auto p = add<IfcCartesianPoint>();
    for (double v : {x, y, z}) p->m_Coordinates.push_back(std::make_shared<IfcLengthMeasure>(len(v)));
    return p;
  }
  std::shared_ptr<IfcDirection> direction(double x, double y, double z) {
    auto d = add<IfcDirection>();
    for (double v : {x, y, z}) d->m_DirectionRatios.push_back(std::make_shared<IfcReal>(v));
    return d;
  }
  // A local placement at (x, y, z) mm with axes z = `axis`, x = `ref` (none: the defaults).
  std::shared_ptr<IfcLocalPlacement> placement(std::array<double, 3> at, std::shared_ptr<IfcLocalPlacement> rel_to = nullptr,
                                               std::shared_ptr<IfcDirection> axis = nullptr,
                                               std::shared_ptr<IfcDirection> ref = nullptr) {
    auto a = add<IfcAxis2Placement3D>();
    a->m_Location = point(at[0], at[1], at[2]);
    a->m_Axis = axis;
    a->m_RefDirection = ref;
    auto lp = add<IfcLocalPlacement>();
    lp->m_RelativePlacement = a;
    lp->m_PlacementRelTo = rel_to;
    return lp;
  }
  // A body: the rectangle x × y (mm, centred) extruded `depth` mm along its z.
  std::shared_ptr<IfcProductDefinitionShape> box_body(double x, double y, double depth) {
    auto profile = add<IfcRectangleProfileDef>();
    profile->m_ProfileType = std::make_shared<IfcProfileTypeEnum>(IfcProfileTypeEnum::ENUM_AREA);
    profile->m_XDim = std::make_shared<IfcPositiveLengthMeasure>(len(x));
    profile->m_YDim = std::make_shared<IfcPositiveLengthMeasure>(len(y));
    return body_of(profile, depth);
  }
  std::shared_ptr<IfcProductDefinitionShape> round_body(double radius, double depth) {
    auto profile = add<IfcCircleProfileDef>();
    profile->m_ProfileType = std::make_shared<IfcProfileTypeEnum>(IfcProfileTypeEnum::ENUM_AREA);
    profile->m_Radius = std::make_shared<IfcPositiveLengthMeasure>(len(radius));
    return body_of(profile, depth);
  }
  template <typename T>
  std::shared_ptr<T> element(const std::wstring& guid, std::shared_ptr<IfcLocalPlacement> at,
                             std::shared_ptr<IfcProductDefinitionShape> body, const std::wstring& name = L"") {
    auto e = add<T>();
    e->m_GlobalId = std::make_shared<IfcGloballyUniqueId>(guid);
    if (!name.empty()) e->m_Name = std::make_shared<IfcLabel>(name);
    e->m_ObjectPlacement = at;
    e->m_Representation = body;
    return e;
  }
  void aggregate(std::shared_ptr<IfcObjectDefinition> whole, std::vector<std::shared_ptr<IfcObjectDefinition>> parts) {
    auto rel = add<IfcRelAggregates>();
    rel->m_GlobalId = std::make_shared<IfcGloballyUniqueId>(L"rel" + std::to_wstring(++guids_));
    rel->m_RelatingObject = std::move(whole);
    rel->m_RelatedObjects = std::move(parts);
  }

  std::string step() {
    model_->initFileHeader(L"mortar_test.ifc");
    std::stringstream out;
    WriterSTEP writer;
    writer.writeModelToStream(out, model_);
    return out.str();
  }

 private:
  std::shared_ptr<IfcProductDefinitionShape> body_of(std::shared_ptr<IfcProfileDef> profile, double depth) {
    auto solid = add<IfcExtrudedAreaSolid>();
    solid->m_SweptArea = std::move(profile);
    auto pos = add<IfcAxis2Placement3D>();
    pos->m_Location = point(0, 0, 0);
    solid->m_Position = pos;
    solid->m_ExtrudedDirection = direction(0, 0, 1);
    solid->m_Depth = std::make_shared<IfcPositiveLengthMeasure>(len(depth));
    auto rep = add<IfcShapeRepresentation>();
    rep->m_ContextOfItems = model_->getIfcGeometricRepresentationContext3D();
    rep->m_RepresentationIdentifier = std::make_shared<IfcLabel>(L"Body");
    rep->m_RepresentationType = std::make_shared<IfcLabel>(L"SweptSolid");
    rep->m_Items.push_back(solid);
    auto shape = add<IfcProductDefinitionShape>();
    shape->m_Representations.push_back(rep);
    return shape;
  }

  std::shared_ptr<BuildingModel> model_;
  double scale_ = 1.0;
  int guids_ = 0;
};

// A wall of `courses` × `per_course` bricks (215 × 102.5 × 65 mm, head joints `joint` mm), an
// IfcWall at (2000, 1000, 0) mm aggregating one IfcBuildingElementPart per brick placed
// relative to it. With `door`, an IfcDoor stands beside it (mortar does not build doors).
inline std::string brick_wall_ifc(int courses = 3, int per_course = 3, double joint = 0.0, bool millimetres = true,
                                  bool door = false) {
  IfcBuilder b(millimetres);
  auto wall_at = b.placement({2000, 1000, 0});
  auto wall = b.element<IfcWall>(L"wall", wall_at, nullptr, L"Wall A");
  std::vector<std::shared_ptr<IfcObjectDefinition>> parts;
  for (int k = 0; k < courses; ++k) {
    for (int i = 0; i < per_course; ++i) {
      auto at = b.placement({107.5 + i * (215.0 + joint), 0, k * 65.0}, wall_at);
      parts.push_back(b.element<IfcBuildingElementPart>(L"brick" + std::to_wstring(k * per_course + i), at,
                                                        b.box_body(215, 102.5, 65), L"brick"));
    }
  }
  b.aggregate(wall, parts);
  if (door) b.element<IfcDoor>(L"door", b.placement({3000, 1000, 0}), nullptr, L"Door");
  return b.step();
}

// A row of `count` studs 900 × 89 × 38 mm lying along x, 150 mm apart on centres along y: each
// an IfcBeam extruded along its own z, which its placement turns to the model's x. With
// `round_one`, one more beam of round section (not a box: listed as unmapped).
inline std::string beam_row_ifc(int count = 5, bool round_one = false) {
  IfcBuilder b;
  for (int i = 0; i < count; ++i) {
    auto at = b.placement({0, i * 150.0, 0}, nullptr, b.direction(1, 0, 0), b.direction(0, 1, 0));
    b.element<IfcBeam>(L"beam" + std::to_wstring(i), at, b.box_body(89, 38, 900), L"stud");
  }
  if (round_one) b.element<IfcBeam>(L"round", b.placement({0, -500, 0}), b.round_body(40, 900), L"pole");
  return b.step();
}

}  // namespace mortar::testing
