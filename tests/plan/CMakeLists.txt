mortar_test(plan_test SOURCES planner_test.cpp motion_test.cpp same_surface_test.cpp continue_test.cpp layout_v2_test.cpp other_words_test.cpp layout_test.cpp DEPENDS mortar::plan LABELS unit)
