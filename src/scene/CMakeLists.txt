mortar_module(scene
  SOURCES scene.cpp scene_io.cpp scene_ranges.cpp frames.cpp
  DEPENDS mortar::robot)
