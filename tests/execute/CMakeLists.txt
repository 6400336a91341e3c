mortar_test(execute_test
  SOURCES collision_test.cpp self_collision_test.cpp zones_test.cpp trajectory_test.cpp jaw_test.cpp
          bounds_property_test.cpp clearance_map_test.cpp timing_test.cpp joint_axes_test.cpp
  DEPENDS mortar::execute
  LABELS unit)
# clearance_map_test, timing_test and joint_axes_test test private headers of the execution layer.
target_include_directories(execute_test PRIVATE ${PROJECT_SOURCE_DIR}/src/execute)

# Seeded random cells and programs; MORTAR_PROPERTY_SAMPLES sets the count (default 12).
mortar_test(execute_property_test
  SOURCES property_test.cpp jaw_property_test.cpp
  DEPENDS mortar::execute
  LABELS property)

# The execution layer inside Session::run and the plan JSON.
mortar_test(execute_session_test
  SOURCES session_integration_test.cpp
  DEPENDS mortar::session
  LABELS unit)
