mortar_module(interpret
  SOURCES
    text.cpp
    numbers.cpp
    lexicon.cpp
    guard.cpp
    references.cpp
    analysis.cpp
    sizes.cpp
    task_parse.cpp
    refine_parse.cpp
    followup.cpp
    builtin.cpp
  DEPENDS mortar::primitives)
