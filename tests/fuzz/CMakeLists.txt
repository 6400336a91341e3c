# libFuzzer targets, one per parser of outside input (built with -DMORTAR_FUZZ=ON and Clang;
# `./dev fuzz` builds and runs each for a bounded time on its seed corpus in corpus/NAME).
foreach(name scene session utterance llm_reply http ifc)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_compile_definitions(fuzz_${name} PRIVATE MORTAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_scene PRIVATE mortar::scene)
target_link_libraries(fuzz_session PRIVATE mortar::session)
target_link_libraries(fuzz_utterance PRIVATE mortar::interpret mortar::primitives mortar::scene)
target_link_libraries(fuzz_llm_reply PRIVATE mortar::llm)
target_link_libraries(fuzz_http PRIVATE mortar::studio)
target_link_libraries(fuzz_ifc PRIVATE mortar::ifc)
