mortar_test(export_test
  SOURCES krl_test.cpp export_test.cpp robots_export_test.cpp rapid_test.cpp urscript_test.cpp
  DEPENDS mortar::export
  LABELS unit)
