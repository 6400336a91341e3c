# Browser tests: node's test runner drives Debian's Chromium (playwright-core) against the real
# mortar binary. They fail, never skip, when node, Chromium or playwright-core is missing.
find_program(MORTAR_NODE_EXECUTABLE node)
set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
if(MORTAR_NODE_EXECUTABLE)
  add_test(NAME browser_studio
    COMMAND ${MORTAR_NODE_EXECUTABLE} --test --test-concurrency=1 ${CMAKE_CURRENT_SOURCE_DIR}/studio.test.mjs
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  # The 1,000-brick scene: its figures go to screenshots/thousand_bricks_figures.json.
  add_test(NAME browser_studio_scale
    COMMAND ${MORTAR_NODE_EXECUTABLE} --test --test-concurrency=1 ${CMAKE_CURRENT_SOURCE_DIR}/scale.test.mjs
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  # The studio's pose maths (yaw of an ARC's objects): node alone, no browser.
  add_test(NAME browser_pose
    COMMAND ${MORTAR_NODE_EXECUTABLE} --test ${CMAKE_CURRENT_SOURCE_DIR}/pose.test.mjs
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(browser_pose PROPERTIES LABELS browser TIMEOUT 60)
else()
  foreach(name browser_studio browser_studio_scale)
    add_test(NAME ${name}
      COMMAND sh -c "echo 'node was not found: install Node.js (./dev deps) to run the browser tests' >&2; exit 1")
  endforeach()
endif()
# Under ASan+UBSan the binary plans several times slower (the 1,000-brick plan took over 60 s):
# every wait of the pages (harness.mjs `patience`) and the CTest timeout grow by the same factor.
# Not RUN_SERIAL: they assert nothing about time, so they overlap the other tests; one Chromium
# at a time (RESOURCE_LOCK), as each keeps several threads of software rendering busy. A high
# COST starts them first: run one after the other at the end, they left a core idle.
if(MORTAR_SANITIZE)
  set(browser_patience 6)
else()
  set(browser_patience 1)
endif()
math(EXPR browser_timeout "600 * ${browser_patience}")
set_tests_properties(browser_studio browser_studio_scale PROPERTIES
  LABELS browser
  TIMEOUT ${browser_timeout}
  RESOURCE_LOCK chromium
  COST 1000
  ENVIRONMENT "MORTAR_BIN=$<TARGET_FILE:mortar>;MORTAR_SOURCE_DIR=${PROJECT_SOURCE_DIR};MORTAR_ARTIFACTS=${artifacts};MORTAR_CHROMIUM=/usr/bin/chromium;MORTAR_BROWSER_PATIENCE=${browser_patience}")
