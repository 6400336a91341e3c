find_package(fcl 0.7 REQUIRED)
mortar_module(execute
  SOURCES blend.cpp clearance_map.cpp collision.cpp collision_mesh.cpp path.cpp timing.cpp trajectory.cpp
  DEPENDS mortar::plan fcl)
