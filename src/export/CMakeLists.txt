mortar_module(export
  SOURCES text.cpp krl.cpp rapid.cpp urscript.cpp checksum.cpp export.cpp krl_writer.cpp rapid_writer.cpp
          urscript_writer.cpp table_writers.cpp
  DEPENDS mortar::session)
