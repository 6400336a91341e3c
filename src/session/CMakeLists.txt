mortar_module(session
  SOURCES session.cpp utterance_check.cpp plan_json.cpp session_io.cpp
  DEPENDS mortar::plan mortar::interpret mortar::execute)
