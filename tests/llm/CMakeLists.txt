find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
mortar_test(llm_test
  SOURCES prompt_test.cpp guard_test.cpp protocol_test.cpp transport_test.cpp llm_test.cpp masonry_llm_test.cpp llm_model_test.cpp
  DEPENDS mortar::llm mortar::session
  LABELS unit)
mortar_test(llm_server_test
  SOURCES llm_server_test.cpp
  DEPENDS mortar::llm mortar::session PkgConfig::HTTPLIB
  LABELS server)
mortar_test(llm_property_test
  SOURCES llm_property_test.cpp
  DEPENDS mortar::llm mortar::session
  LABELS property)
