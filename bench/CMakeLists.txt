# Benchmarks: speed and quality measured on purpose, never as timed tests (docs/benchmarks.md).
find_package(benchmark CONFIG REQUIRED)

# skillforge_add_benchmark(NAME SOURCE PLUGINS <plugin targets it loads>...)
function(skillforge_add_benchmark name source)
  cmake_parse_arguments(BENCH "" "" "PLUGINS" ${ARGN})
  add_executable(skillforge_bench_${name} ${source})
  target_link_libraries(skillforge_bench_${name} PRIVATE skillforge_kernel benchmark::benchmark)
  target_compile_definitions(skillforge_bench_${name} PRIVATE
    SKILLFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SKILLFORGE_PLUGIN_DIR="${PROJECT_BINARY_DIR}/${SKILLFORGE_PLUGIN_INSTALL_DIR}")
  add_dependencies(skillforge_bench_${name} ${BENCH_PLUGINS})
endfunction()

skillforge_add_benchmark(simulator simulator_bench.cpp PLUGINS skillforge_simulator_simbody skillforge_skill_slot)
skillforge_add_benchmark(planner planner_bench.cpp PLUGINS skillforge_search_astar skillforge_search_greedy)
