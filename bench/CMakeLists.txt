# Benchmarks: speed and quality measured on purpose, never as timed tests (docs/benchmarks.md).
find_package(benchmark CONFIG REQUIRED)

add_executable(skillforge_bench_simulator simulator_bench.cpp)
target_link_libraries(skillforge_bench_simulator PRIVATE skillforge_kernel benchmark::benchmark)
target_compile_definitions(skillforge_bench_simulator PRIVATE
  SKILLFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SKILLFORGE_PLUGIN_DIR="${PROJECT_BINARY_DIR}/${SKILLFORGE_PLUGIN_INSTALL_DIR}")
add_dependencies(skillforge_bench_simulator skillforge_simulator_simbody skillforge_skill_slot)

add_executable(skillforge_bench_planner planner_bench.cpp)
target_link_libraries(skillforge_bench_planner PRIVATE skillforge_kernel benchmark::benchmark)
target_compile_definitions(skillforge_bench_planner PRIVATE
  SKILLFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SKILLFORGE_PLUGIN_DIR="${PROJECT_BINARY_DIR}/${SKILLFORGE_PLUGIN_INSTALL_DIR}")
add_dependencies(skillforge_bench_planner skillforge_search_astar skillforge_search_greedy)
