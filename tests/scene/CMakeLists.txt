mortar_test(scene_test SOURCES scene_io_test.cpp mesh_test.cpp scene_ranges_test.cpp zone_io_test.cpp frames_test.cpp scene_test.cpp zone_test.cpp target_test.cpp DEPENDS mortar::scene LABELS unit)
# The range checks are a private part of the module.
target_include_directories(scene_test PRIVATE ${PROJECT_SOURCE_DIR}/src/scene)
