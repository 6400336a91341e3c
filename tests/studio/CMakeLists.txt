# The studio's own functions, without a server (the HTTP tests are in tests/server).
mortar_test(studio_test SOURCES errors_test.cpp DEPENDS mortar::studio LABELS unit)
