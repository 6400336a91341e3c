mortar_test(session_test SOURCES session_io_test.cpp session_test.cpp utterance_check_test.cpp in_place_test.cpp plan_json_test.cpp DEPENDS mortar::session LABELS unit)
# The utterance check is a private part of the module.
target_include_directories(session_test PRIVATE ${PROJECT_SOURCE_DIR}/src/session)
