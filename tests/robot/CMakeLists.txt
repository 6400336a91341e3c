mortar_test(robot_kinematics_test
  SOURCES kr60_3_test.cpp kinematics_test.cpp robots_test.cpp registry_test.cpp description_test.cpp
          geometry_test.cpp geometry_pairs_test.cpp
  DEPENDS mortar::robot
  LABELS unit)

# Seeded FK → IK → FK round trips; MORTAR_PROPERTY_SAMPLES sets the sample count.
mortar_test(robot_ik_property_test
  SOURCES ik_property_test.cpp
  DEPENDS mortar::robot
  LABELS property)

# Forward kinematics against an independent KDL chain built from the spec's URDF joint table.
# KDL is a required test dependency (./dev installs it): a missing peer must fail, not skip.
find_package(orocos_kdl REQUIRED)
mortar_test(robot_kdl_test
  SOURCES kdl_agreement_test.cpp
  DEPENDS mortar::robot ${orocos_kdl_LIBRARIES}
  LABELS unit)
target_include_directories(robot_kdl_test SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
