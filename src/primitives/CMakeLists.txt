# The schema file is the one definition of the vocabulary; it is compiled in so the binary
# needs no data files at run time.
set(MORTAR_SCHEMA_FILE ${PROJECT_SOURCE_DIR}/schema/primitives.schema.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${MORTAR_SCHEMA_FILE})
file(READ ${MORTAR_SCHEMA_FILE} MORTAR_SCHEMA_TEXT)
configure_file(schema_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/schema_text.cpp @ONLY)

mortar_module(primitives
  SOURCES json_schema.cpp operations.cpp primitives.cpp ${CMAKE_CURRENT_BINARY_DIR}/schema_text.cpp
  DEPENDS mortar::scene)
