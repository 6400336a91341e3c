mortar_test(cli_test SOURCES cli_test.cpp DEPENDS nlohmann_json::nlohmann_json mortar::core LABELS cli)
target_compile_definitions(cli_test PRIVATE MORTAR_BIN="$<TARGET_FILE:mortar>")
add_dependencies(cli_test mortar)
mortar_test(export_cli_test SOURCES export_cli_test.cpp DEPENDS nlohmann_json::nlohmann_json mortar::core LABELS cli)
target_compile_definitions(export_cli_test PRIVATE MORTAR_BIN="$<TARGET_FILE:mortar>")
add_dependencies(export_cli_test mortar)
mortar_test(hostile_cli_test
  SOURCES hostile_text_cli_test.cpp hostile_scene_cli_test.cpp hostile_export_cli_test.cpp
  DEPENDS nlohmann_json::nlohmann_json mortar::core
  LABELS cli)
target_compile_definitions(hostile_cli_test PRIVATE MORTAR_BIN="$<TARGET_FILE:mortar>")
add_dependencies(hostile_cli_test mortar)
# The scale test: its TIMEOUT is the bound (a quadratic check of 100,000 objects takes minutes).
add_executable(scene_scale_cli_test scene_scale_cli_test.cpp)
target_link_libraries(scene_scale_cli_test PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(scene_scale_cli_test PRIVATE MORTAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MORTAR_BIN="$<TARGET_FILE:mortar>")
mortar_warnings(scene_scale_cli_test)
add_dependencies(scene_scale_cli_test mortar)
# Under the sanitizers everything runs several times slower (about 135 s measured): a wider bound.
if(MORTAR_SANITIZE)
  set(scale_timeout 900)
else()
  set(scale_timeout 120)
endif()
gtest_discover_tests(scene_scale_cli_test PROPERTIES LABELS "cli;slow" TIMEOUT ${scale_timeout} DISCOVERY_TIMEOUT 60)
# Sentences written apart from the interpreter's own cases, by category (generalisation, issue 9);
# the ones marked gap_known are counted, not asserted.
add_test(NAME generalise_cases COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_generalise.py $<TARGET_FILE:mortar> --strict)
set_tests_properties(generalise_cases PROPERTIES LABELS cli TIMEOUT 300)
# Other people's phrasing by kind (colours, continuing, sizes, ordered stacks, exclusions, typos
# and slang, places, sequences) on seven scenes; gap_known ones are counted, not asserted.
add_test(NAME phrasing_cases COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_generalise.py $<TARGET_FILE:mortar>
         --strict --cases tests/data/phrasing_cases.json)
set_tests_properties(phrasing_cases PROPERTIES LABELS cli TIMEOUT 300)
# GEN-P's own sentences for the planner, session and questions side (issue 9), on the small
# scenes of tests/data/scenes_genp; gap_known ones wait on the interpreter and are counted.
add_test(NAME genp_cases COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_generalise.py $<TARGET_FILE:mortar> --strict
         --cases tests/data/genp_cases.json --scenes tests/data/genp_scenes.json)
set_tests_properties(genp_cases PROPERTIES LABELS cli TIMEOUT 300)
# Structures that stand already, laid at an angle to the world's axes, a tower on a stand:
# continuing them and asking about them.
add_test(NAME standing_cases COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_generalise.py $<TARGET_FILE:mortar>
         --strict --cases tests/data/standing_cases.json)
set_tests_properties(standing_cases PROPERTIES LABELS cli TIMEOUT 300)
# A sentence whose clauses share what it names (the table in the second clause, a wish stated
# again in full): read whole rather than asking about the first clause alone.
add_test(NAME clause_cases COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_generalise.py $<TARGET_FILE:mortar>
         --strict --cases tests/data/clause_cases.json)
set_tests_properties(clause_cases PROPERTIES LABELS cli TIMEOUT 300)
# Issue 9, fifth round: follow-ups with nothing before them, swaps, two-colour patterns, picking
# by alternation, fraction and layer, offsets for one object, one of what was just built,
# towers on the supply itself, orientation words, a structure repeated elsewhere, site
# shorthand and numbered steps; gap_known ones are counted, not asserted.
add_test(NAME gen5_cases COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_generalise.py $<TARGET_FILE:mortar>
         --strict --cases tests/data/gen5_cases.json)
set_tests_properties(gen5_cases PROPERTIES LABELS cli TIMEOUT 300)
# Session 5's own sentences (issue 9): supplies told apart by colour, rearranging by colour on
# the only table, spacing and contact words, questions answered specifically, second-turn
# refinements, on the scenes of tests/data/scenes_gen5b; gap_known ones are counted.
add_test(NAME gen5b_cases COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_generalise.py $<TARGET_FILE:mortar> --strict
         --cases tests/data/gen5b_cases.json --scenes tests/data/gen5b_scenes.json)
set_tests_properties(gen5b_cases PROPERTIES LABELS cli TIMEOUT 300)
# Issue 9, sixth round (a): exclusions and negative selection, selection by place on a table,
# towers built in place, rearranging what already stands when nothing is planned.
add_test(NAME gen6a_cases COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_generalise.py $<TARGET_FILE:mortar> --strict
         --cases tests/data/gen6a_cases.json --scenes tests/data/gen5b_scenes.json)
set_tests_properties(gen6a_cases PROPERTIES LABELS cli TIMEOUT 300)

# Issue 9 round 6b: follow-ups that repeat the last structure beside it, in another colour.
add_test(NAME gen6b_cases COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_generalise.py $<TARGET_FILE:mortar> --strict
         --cases tests/data/gen6b_cases.json --scenes tests/data/gen5b_scenes.json)
set_tests_properties(gen6b_cases PROPERTIES LABELS cli TIMEOUT 300)
