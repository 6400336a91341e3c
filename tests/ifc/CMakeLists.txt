mortar_test(ifc_test SOURCES ifc_test.cpp DEPENDS mortar::ifc IfcPlusPlus::IfcPlusPlus LABELS unit)
