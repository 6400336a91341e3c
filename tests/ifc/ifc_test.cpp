// The IFC reader (mortar::ifc) against models written by IfcPlusPlus's own writer: a wall of 9
// bricks as an IfcWall with aggregated parts, a row of 5 beams turned by their placements,
// both units, elements it cannot map listed, and broken files named by entity.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "ifc_models.hpp"
#include "mortar/ifc/ifc.hpp"

namespace mortar {
namespace {

scene::TargetStructure read_ok(const std::string& text) {
  Diagnostics diag;
  auto t = ifc::read_ifc_text(text, "model.ifc", diag);
  EXPECT_TRUE(t) << (t ? "" : t.error().message());
  return t ? *t : scene::TargetStructure{};
}

std::string read_error(const std::string& text) {
  Diagnostics diag;
  auto t = ifc::read_ifc_text(text, "broken.ifc", diag);
  EXPECT_FALSE(t) << "a broken file was read";
  return t ? std::string() : t.error().message();
}

TEST(IfcReader, WallOfNineBricksIsItsPartsInThreeCourses) {
  const auto t = read_ok(testing::brick_wall_ifc());
  ASSERT_EQ(t.elements.size(), 9u);
  EXPECT_EQ(t.length_unit, "MILLIMETRE");
  EXPECT_DOUBLE_EQ(t.metres_per_unit, 0.001);
  for (const auto& e : t.elements) {
    EXPECT_EQ(e.ifc_type, "IfcBuildingElementPart");
    EXPECT_EQ(e.name, "brick");
    EXPECT_FALSE(e.part_of.empty()) << e.id << " should be a part of the wall";
    EXPECT_NEAR(e.size.x(), 0.215, 1e-9);
    EXPECT_NEAR(e.size.y(), 0.1025, 1e-9);
    EXPECT_NEAR(e.size.z(), 0.065, 1e-9);
  }
  const auto courses = scene::courses_of(t);
  ASSERT_EQ(courses.size(), 3u);
  for (const auto& c : courses) EXPECT_EQ(c.size(), 3u);
  // The first brick: the wall's placement (2 m, 1 m) composed with the brick's (107.5 mm along),
  // the box centre half its 65 mm up.
  const Vec3 p = t.elements[0].X_MO.translation();
  EXPECT_NEAR(p.x(), 2.1075, 1e-9);
  EXPECT_NEAR(p.y(), 1.0, 1e-9);
  EXPECT_NEAR(p.z(), 0.0325, 1e-9);
  const Vec3 top = t.elements[courses[2][0]].X_MO.translation();
  EXPECT_NEAR(top.z(), 2 * 0.065 + 0.0325, 1e-9);
  EXPECT_TRUE(t.unmapped.empty());
}

TEST(IfcReader, MetresAndMillimetresGiveTheSameBoxes) {
  const auto mm = read_ok(testing::brick_wall_ifc(1, 2, 10.0, true));
  const auto m = read_ok(testing::brick_wall_ifc(1, 2, 10.0, false));
  EXPECT_EQ(m.length_unit, "METRE");
  ASSERT_EQ(mm.elements.size(), 2u);
  ASSERT_EQ(m.elements.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_LT((mm.elements[i].X_MO.translation() - m.elements[i].X_MO.translation()).norm(), 1e-9);
    EXPECT_LT((mm.elements[i].size - m.elements[i].size).norm(), 1e-9);
  }
  // The 10 mm head joint is kept: centres 225 mm apart.
  EXPECT_NEAR(mm.elements[1].X_MO.translation().x() - mm.elements[0].X_MO.translation().x(), 0.225, 1e-9);
}

TEST(IfcReader, BeamsExtrudedAlongTheirAxisLieAlongX) {
  const auto t = read_ok(testing::beam_row_ifc(5, true));
  ASSERT_EQ(t.elements.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    const auto& e = t.elements[i];
    EXPECT_EQ(e.ifc_type, "IfcBeam");
    EXPECT_NEAR(e.size.x(), 0.9, 1e-9) << e.id;
    EXPECT_NEAR(e.size.y(), 0.089, 1e-9) << e.id;
    EXPECT_NEAR(e.size.z(), 0.038, 1e-9) << e.id;
    EXPECT_NEAR(std::abs(e.X_MO.linear()(0, 0)), 1.0, 1e-9) << e.id << " should lie along x";
    EXPECT_NEAR(e.X_MO.translation().x(), 0.45, 1e-9);
    EXPECT_NEAR(e.X_MO.translation().y(), 0.15 * static_cast<double>(i), 1e-9);
  }
  EXPECT_EQ(scene::courses_of(t).size(), 1u);
  // The round one is listed by id and type with the reason, not dropped.
  ASSERT_EQ(t.unmapped.size(), 1u);
  EXPECT_EQ(t.unmapped[0].ifc_type, "IfcBeam");
  EXPECT_TRUE(std::regex_match(t.unmapped[0].id, std::regex("#[0-9]+")));
  EXPECT_NE(t.unmapped[0].reason.find("IfcCircleProfileDef"), std::string::npos) << t.unmapped[0].reason;
}

TEST(IfcReader, ADoorIsListedAsNotMapped) {
  const auto t = read_ok(testing::brick_wall_ifc(1, 1, 0.0, true, true));
  EXPECT_EQ(t.elements.size(), 1u);
  ASSERT_EQ(t.unmapped.size(), 1u);
  EXPECT_EQ(t.unmapped[0].ifc_type, "IfcDoor");
  EXPECT_NE(t.unmapped[0].reason.find("walls"), std::string::npos);
}

TEST(IfcReader, TheTargetStructureRoundTripsThroughJson) {
  const auto t = read_ok(testing::beam_row_ifc(5, true));
  Diagnostics diag;
  const auto back = scene::parse_target_structure(scene::target_structure_to_json(t), "target_structure", diag);
  ASSERT_TRUE(back) << diag.joined();
  ASSERT_EQ(back->elements.size(), t.elements.size());
  EXPECT_EQ(back->unmapped.size(), t.unmapped.size());
  for (std::size_t i = 0; i < t.elements.size(); ++i) {
    EXPECT_EQ(back->elements[i].id, t.elements[i].id);
    EXPECT_LT((back->elements[i].X_MO.translation() - t.elements[i].X_MO.translation()).norm(), 1e-9);
    EXPECT_LT((back->elements[i].size - t.elements[i].size).norm(), 1e-12);
  }
}

// A line of the written file replaced, to break it one way.
std::string with_line(const std::string& text, const std::string& type, const std::string& replacement) {
  const std::regex line("#([0-9]+)= " + type + "\\(([^;]*)\\);");
  std::smatch m;
  EXPECT_TRUE(std::regex_search(text, m, line)) << "no " << type << " line to break";
  return m.prefix().str() + "#" + m[1].str() + "= " + replacement + ";" + m.suffix().str();
}

TEST(IfcReader, AReferenceToAMissingEntityNamesTheEntity) {
  const std::string text = testing::brick_wall_ifc(1, 1);
  const auto msg = read_error(with_line(text, "IFCLOCALPLACEMENT", "IFCLOCALPLACEMENT($,#9999)"));
  EXPECT_TRUE(std::regex_search(msg, std::regex("broken\\.ifc:#[0-9]+ IFCLOCALPLACEMENT: refers to #9999, which the file does not define")))
      << msg;
}

TEST(IfcReader, AnUnknownEntityTypeIsNamed) {
  std::string text = testing::brick_wall_ifc(1, 1);
  text = std::regex_replace(text, std::regex("IFCWALL\\("), "IFCWALLX(", std::regex_constants::format_first_only);
  const auto msg = read_error(text);
  EXPECT_TRUE(std::regex_search(msg, std::regex("#[0-9]+ IFCWALLX: IFCWALLX is not an entity of the IFC4 schema"))) << msg;
}

TEST(IfcReader, AZeroDirectionNamesTheDirection) {
  // The beam's axis, (1, 0, 0), made a zero vector.
  const std::string text = testing::beam_row_ifc(1);
  const std::regex axis("#([0-9]+)= IFCDIRECTION\\(\\(1\\.0*,0\\.0*,0\\.0*\\)\\);");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, axis));
  const auto msg = read_error(m.prefix().str() + "#" + m[1].str() + "= IFCDIRECTION((0.,0.,0.));" + m.suffix().str());
  EXPECT_TRUE(std::regex_search(msg, std::regex("#[0-9]+ IfcDirection: is a zero vector"))) << msg;
}

TEST(IfcReader, APointWithoutCoordinatesNamesThePoint) {
  const std::string text = testing::brick_wall_ifc(1, 1);
  // The wall's placement point is the first point after the model's own.
  const std::regex wall_point("#([0-9]+)= IFCCARTESIANPOINT\\(\\(2000\\.[0-9]*,1000\\.[0-9]*,0\\.[0-9]*\\)\\);");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, wall_point));
  const auto msg = read_error(m.prefix().str() + "#" + m[1].str() + "= IFCCARTESIANPOINT(());" + m.suffix().str());
  EXPECT_TRUE(std::regex_search(msg, std::regex("#" + m[1].str() + " IfcCartesianPoint: has 0 coordinates"))) << msg;
}

TEST(IfcReader, ACutShortFileAndNotAFileAreRefused) {
  const std::string text = testing::brick_wall_ifc(1, 1);
  EXPECT_NE(read_error(text.substr(0, text.size() / 2)).find("cut short"), std::string::npos);
  EXPECT_NE(read_error("hello, I am not a model").find("has no DATA section"), std::string::npos);
  EXPECT_NE(read_error("").find("has no DATA section"), std::string::npos);
}

TEST(IfcReader, AModelWithoutALengthUnitIsRefused) {
  const std::string text = testing::brick_wall_ifc(1, 1);
  const auto msg = read_error(with_line(text, "IFCUNITASSIGNMENT", "IFCUNITASSIGNMENT(())"));
  EXPECT_NE(msg.find("has no LENGTHUNIT"), std::string::npos) << msg;
}

}  // namespace
}  // namespace mortar
