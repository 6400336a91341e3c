mortar_module(scene
  SOURCES scene.cpp scene_io.cpp scene_ranges.cpp zone.cpp zone_io.cpp field_readers.cpp frames.cpp target_io.cpp
  DEPENDS mortar::robot)
