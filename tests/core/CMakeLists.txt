mortar_test(core_test SOURCES diagnostics_test.cpp pose_test.cpp box_test.cpp utf8_test.cpp json_text_test.cpp atomic_files_test.cpp box_grid_test.cpp DEPENDS mortar::core LABELS unit)
