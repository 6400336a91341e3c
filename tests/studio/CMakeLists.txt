# The studio module, one test file per public header (tests/studio/<file>_test.cpp); the
# cross-module HTTP suites (the real binary, access rules, export over the API) are in tests/server.
mortar_test(studio_test SOURCES errors_test.cpp views_test.cpp preview_test.cpp DEPENDS mortar::studio LABELS unit)
# Studio::handle without HTTP, and the Server over real loopback HTTP.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB_CLIENT REQUIRED IMPORTED_TARGET cpp-httplib)
mortar_test(studio_api_test SOURCES studio_test.cpp DEPENDS mortar::studio LABELS server)
mortar_test(studio_server_test SOURCES server_test.cpp DEPENDS mortar::studio PkgConfig::HTTPLIB_CLIENT LABELS server)
