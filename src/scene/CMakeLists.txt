mortar_module(scene
  SOURCES scene.cpp scene_io.cpp mesh.cpp scene_ranges.cpp zone.cpp zone_io.cpp field_readers.cpp frames.cpp target_io.cpp
  DEPENDS mortar::robot)
# Mesh files (STL, OBJ, PLY) for objects that are not boxes: Debian's libassimp-dev.
find_package(assimp REQUIRED)
target_link_libraries(mortar_scene PRIVATE assimp::assimp)
