mortar_module(core
  SOURCES error.cpp diagnostics.cpp pose.cpp box.cpp json_file.cpp json_text.cpp utf8.cpp atomic_files.cpp box_grid.cpp words.cpp
  DEPENDS Eigen3::Eigen nlohmann_json::nlohmann_json)
