mortar_test(interpret_test
  SOURCES interpret_cases_test.cpp interpreter_test.cpp text_numbers_test.cpp scientific_numbers_test.cpp readme_table_test.cpp
          stages_test.cpp order_and_pointing_test.cpp boundary_test.cpp masonry_words_test.cpp names_colours_quantities_test.cpp rambling_test.cpp
          choosing_objects_test.cpp
  DEPENDS mortar::interpret mortar::scene
  LABELS unit)
# The unit tests of the tokenizer and number parser use the module's private headers.
target_include_directories(interpret_test PRIVATE ${PROJECT_SOURCE_DIR}/src/interpret)
