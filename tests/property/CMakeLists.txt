mortar_test(plan_property_test SOURCES plan_property_test.cpp DEPENDS mortar::session LABELS property)
mortar_test(interpret_property_test SOURCES interpret_property_test.cpp DEPENDS mortar::session LABELS property)
