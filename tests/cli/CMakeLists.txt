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
# One strict run of tests/cli/run_generalise.py over tests/data/NAME.json (scenes from
# tests/data/SCENES.json, default generalise_scenes): cases marked gap_known are counted, not asserted.
function(mortar_case_set name)
  set(scenes generalise_scenes)
  if(ARGC GREATER 1)
    set(scenes ${ARGV1})
  endif()
  add_test(NAME ${name} COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_generalise.py $<TARGET_FILE:mortar> --strict
           --cases tests/data/${name}.json --scenes tests/data/${scenes}.json)
  set_tests_properties(${name} PROPERTIES LABELS cli TIMEOUT 300)
endfunction()
# Sentences written apart from the interpreter's own cases, by category (generalisation, issue 9);
# the ones marked gap_known are counted, not asserted.
mortar_case_set(generalise_cases)
# Other people's phrasing by kind (colours, continuing, sizes, ordered stacks, exclusions, typos
# and slang, places, sequences) on seven scenes; gap_known ones are counted, not asserted.
mortar_case_set(phrasing_cases)
# GEN-P's own sentences for the planner, session and questions side (issue 9), on the small
# scenes of tests/data/scenes_genp; gap_known ones wait on the interpreter and are counted.
mortar_case_set(genp_cases genp_scenes)
# Structures that stand already, laid at an angle to the world's axes, a tower on a stand:
# continuing them and asking about them.
mortar_case_set(standing_cases)
# A sentence whose clauses share what it names (the table in the second clause, a wish stated
# again in full): read whole rather than asking about the first clause alone.
mortar_case_set(clause_cases)
# Issue 9, fifth round: follow-ups with nothing before them, swaps, two-colour patterns, picking
# by alternation, fraction and layer, offsets for one object, one of what was just built,
# towers on the supply itself, orientation words, a structure repeated elsewhere, site
# shorthand and numbered steps; gap_known ones are counted, not asserted.
mortar_case_set(gen5_cases)
# Session 5's own sentences (issue 9): supplies told apart by colour, rearranging by colour on
# the only table, spacing and contact words, questions answered specifically, second-turn
# refinements, on the scenes of tests/data/scenes_gen5b; gap_known ones are counted.
mortar_case_set(gen5b_cases gen5b_scenes)
# Issue 9, sixth round (a): exclusions and negative selection, selection by place on a table,
# towers built in place, rearranging what already stands when nothing is planned.
mortar_case_set(gen6a_cases gen5b_scenes)

# Issue 9 round 6b: follow-ups that repeat the last structure beside it, in another colour.
mortar_case_set(gen6b_cases gen5b_scenes)

# Issue 9 round 7: a later clause that builds on the objects the clause before placed ("a row of
# 4, then a grey one on top of the last one", "a stack of 3 and the red block on it").
mortar_case_set(gen7_cases gen7_scenes)

# Issue 9 round 8b: which way a row runs ("along the left edge", "a vertical line", studs
# "running front to back" on centres), continuing a standing wall, sizes said every way, reversing
# and turning what was laid, several clauses, refusals, spacing and edges, mixed heights.
mortar_case_set(gen8b_cases gen8b_scenes)

# Issue 14, curves and steps: curved walls, arcs and rings on examples/scenes/curved_site.json,
# pyramids, stairs and racked-back ends on the paper's scene, and refining what they built.
mortar_case_set(curves_cases curves_scenes)

# Issue 14: masons' bonds with cut bricks, an L-corner and a door opening under a lintel, in
# the strict case format (foreman, non-native and terse sentences) on examples/scenes/masonry_yard.json.
mortar_case_set(masonry_cases masonry_scenes)
# The three walls issue 14 names and its English and Flemish bonds, planned, standing in MuJoCo
# within 3 mm and 0.5 degrees, and exported to KRL (slow: one physics check per test, so that -j2
# runs them side by side).
set(wall 0)
foreach(name masonry_cli_running_bond masonry_cli_l_corner masonry_cli_door_and_lintel
             masonry_cli_english_bond masonry_cli_flemish_bond)
  add_test(NAME ${name} COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/masonry_cli.py $<TARGET_FILE:mortar> --case ${wall})
  set_tests_properties(${name} PROPERTIES LABELS "cli;slow" TIMEOUT 900 COST 500)  # started early
  math(EXPR wall "${wall} + 1")
endforeach()

# The building-model path (issue 14): IFC files written by IfcPlusPlus's writer, read through
# `mortar scene from-ifc`, planned and exported.
mortar_test(ifc_cli_test SOURCES ifc_cli_test.cpp DEPENDS nlohmann_json::nlohmann_json IfcPlusPlus::IfcPlusPlus LABELS cli)
target_compile_definitions(ifc_cli_test PRIVATE MORTAR_BIN="$<TARGET_FILE:mortar>")
add_dependencies(ifc_cli_test mortar)

# Issue 9 round 8a: which objects: size words, exclusions, colours by likeness and by group,
# supplies chosen without a needless question, the rest after a turn, standing structures that
# are no supply, towers with a named bottom or order, references by description, questions by
# position (tests/data/scenes_gen8a); gap_known ones are counted, not asserted.
mortar_case_set(gen8a_cases gen8a_scenes)

# Issue 9 round 9b: scene names that collide with grammar and pattern words ("Row A", "Tower 2",
# "Line 3", "Base", lettered blocks, numbered bricks said loosely), colours said by likeness, and
# quantities said in many ways (fractions, alternation, dozens, all but, the rest, more than there
# are) on tests/data/scenes_gen9b; gap_known ones are counted, not asserted.
mortar_case_set(gen9b_cases gen9b_scenes)

# Issue 9 round 9c: continuing what stands (a half-built course, a tower, "another row", "make it
# one higher"), rows along edges and on centres on the only table, ordered stacks in place
# (bottom up, top down, by size, flipped), refusals in the user's terms, and objects left alone
# after a full stop or by a negated verb ("Don't move the grey one.") (tests/data/scenes_gen9c);
# gap_known ones are counted, not asserted.
mortar_case_set(gen9c_cases gen9c_scenes)

# Issue 9 round 9a: several tasks in one turn ("first …, then …", "and", full stops, a task and
# its refinement, a task and a question, all or none) and rambling turns (fillers, politeness,
# self-corrections, asides, restatements) on the scenes of tests/data/scenes_gen9a; gap_known
# ones are counted, not asserted.
mortar_case_set(gen9a_cases gen9a_scenes)

# Issue 9 round 9d: refinements across turns in the table's, the robot's, the compass's and
# another table's frame (parts of the plan, repeats, undo, turns, course changes, refusals), sizes
# said many ways, grids and several towers, on the turned scenes of tests/data/scenes_gen9d;
# gap_known ones are counted, not asserted.
mortar_case_set(gen9d_cases gen9d_scenes)

# Issue 9 session 9, fixer D: spacing said as gaps, bare numbers, "butt-jointed" and with a
# kind picked by size; edge phrases as a clause of the task before ("…, flush with the front
# edge, …"); counts said after the group ("bricks, three of them"); one tower told level by
# level; "stacked"/"piled" with no verb; standing structures as a supply of last resort; typed
# slips of "another" (tests/data/gen9s9d_cases.json).
mortar_case_set(gen9s9d_cases gen9s9d_scenes)
# Issue 9 session 9, fixer A: rearranging on the surface the objects stand on (a tower moved
# with its standing base, a row moved flush to an edge as it stands) and refinements across
# turns (taking back the object just placed, one more on top of or beside the last one, the
# kind just used), on the scenes of tests/data/scenes_gen9a.
mortar_case_set(gen9s9a_cases gen9a_scenes)
# Issue 9 session 9 (c): refusals of real tasks are `infeasible` and said in the user's terms
# (does not fit, too few, past the table's edge, beyond the arm's reach, a single long piece said
# to run the way it cannot), sizes said in pairs and by height with a standing wall left alone,
# exclusions by size and colour, building words ("put up a wall") that ask how big, and questions
# about what the plan leaves on a supply; on scenes of tests/data (gen9s9c_scenes.json).
mortar_case_set(gen9s9c_cases gen9s9c_scenes)
# Issue 9 session 9, fixer B: sequences (a later clause said without a verb or with a bare "one",
# a course on top of what an earlier clause laid, a clause adding to a standing structure, a
# "take … to the corner, then …"), statements and negated commands that plan nothing, a person
# as the place ("hand me …": ask), and site shorthand ("x3", "+1", "200 gaps", "gap 5 cm",
# "butt jointed", "stacked") on the scenes of gen9a and gen9c; gap_known ones are counted.
mortar_case_set(gen9s9b_cases gen9s9b_scenes)
# Issue 9 session 10, fixer C: choosing objects by what was said (trade and group colour words:
# buff, terracotta, primary), a group said in no order taken top of a pile first, a label every
# object of a kind shares read as the kind ("quarter blocks"), stack heights said as "N high" or
# "to about 20 cm" in the chosen objects' height, fractions of a size group, "all the X and two Y",
# and "the rest" leaving out what was built on (tests/data/gen9s10c_cases.json).
mortar_case_set(gen9s10c_cases gen9s10c_scenes)
# Scene names that are also shell or SQL words ("the drop table" is Drop_Table) are names, not
# commands; SQL and shell text is still refused, in a scene with such names too.
mortar_case_set(lead10_cases lead10_scenes)
# Issue 9 session 10, fixer A: ordered stacks and several objects named at once ("D on C and C on
# E" planned in an order that works, block A that is no article, "them all", a group that says
# which of alike objects, more on top of a tower just built, a topic said first), sequences whose
# later step rests on an earlier one ("…, then set the red one on it", "on top of the pile"), and
# words that point at nothing asking which (tests/data/scenes_gen9s10a and the gen9a desk).
mortar_case_set(gen9s10a_cases gen9s10a_scenes)
# Issue 9 session 10, fixer D: where things go: the middle of an edge ("the bottom centre",
# Language-Table's top and bottom), a corner's "N in from both edges", the ends of a bench as
# its left and right edges, "end to end" as touching, an evenly spaced row closer together along
# the edge it was asked at before it is turned, lettered blocks beside the article "a", "back
# from the edge" as away from it, "toward the right-hand end" as a way to move, and a row laid in
# front of or behind a group of objects (tests/data/gen9s10d_cases.json, gen9s10d_scenes.json).
mortar_case_set(gen9s10d_cases gen9s10d_scenes)
# Issue 9 session 10, fixer B: building on what stands. A row or wall grown at a named end ("on
# the left end", "at both ends") or at the end with room, courses said around what stands ("we
# got it to two, take it to three", "as many as the spares make"), more on a tower by height or
# by the surface it stands on, and questions about a structure's length and the spare objects.
mortar_case_set(gen9s10b_cases gen9s10b_scenes)
