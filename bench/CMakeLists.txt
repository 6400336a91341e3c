# Google Benchmark suites, one executable `mortar_bench`; run by hand:
#   ./mortar_bench --benchmark_counters_tabular=true
# To add a suite, append its file to MORTAR_BENCH_SOURCES and its module to MORTAR_BENCH_DEPENDS.
find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)  # peer library for ik_bench.cpp

set(MORTAR_BENCH_SOURCES
  ik_bench.cpp
  plan_bench.cpp
  execute_bench.cpp
)
set(MORTAR_BENCH_DEPENDS
  mortar::robot
  mortar::session
  mortar::sim
  ${orocos_kdl_LIBRARIES}
)

add_executable(mortar_bench ${MORTAR_BENCH_SOURCES})
target_link_libraries(mortar_bench PRIVATE ${MORTAR_BENCH_DEPENDS} benchmark::benchmark_main)
target_include_directories(mortar_bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_compile_definitions(mortar_bench PRIVATE MORTAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_target_properties(mortar_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
mortar_warnings(mortar_bench)
