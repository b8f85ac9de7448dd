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

skillforge_add_benchmark(simulator simulator_bench.cpp PLUGINS skillforge_simulator_simbody skillforge_simulator_simspark skillforge_skill_slot)
if(TARGET skillforge_simulator_ode)
  add_dependencies(skillforge_bench_simulator skillforge_simulator_ode)
endif()
skillforge_add_benchmark(planner planner_bench.cpp PLUGINS skillforge_search_astar skillforge_search_greedy skillforge_search_arastar)

# bench/optimizers: a plain program (not Google Benchmark): it measures quality, not speed.
# pagmo2 and NLopt are its optional peers.
find_package(Pagmo CONFIG QUIET)
find_package(NLopt CONFIG QUIET)
find_package(CLI11 CONFIG REQUIRED)
find_package(fmt CONFIG REQUIRED)
add_executable(skillforge_bench_optimizers optimizers/optimizers_bench.cpp optimizers/cells.cpp
               optimizers/report.cpp optimizers/skillforge_contestants.cpp)
target_link_libraries(skillforge_bench_optimizers PRIVATE skillforge_kernel CLI11::CLI11 fmt::fmt)
target_compile_definitions(skillforge_bench_optimizers PRIVATE
  SKILLFORGE_PLUGIN_DIR="${PROJECT_BINARY_DIR}/${SKILLFORGE_PLUGIN_INSTALL_DIR}")
add_dependencies(skillforge_bench_optimizers skillforge_optimizer_random skillforge_optimizer_hc
                 skillforge_optimizer_hcr skillforge_optimizer_sa skillforge_optimizer_ga
                 skillforge_optimizer_tabu skillforge_optimizer_cmaes skillforge_optimizer_de)
if(TARGET skillforge_optimizer_nlopt)  # the NLopt bridge plugin, beside NLopt called directly
  add_dependencies(skillforge_bench_optimizers skillforge_optimizer_nlopt)
  target_compile_definitions(skillforge_bench_optimizers PRIVATE SKILLFORGE_BENCH_WITH_NLOPT_PLUGIN)
endif()
if(Pagmo_FOUND)
  target_sources(skillforge_bench_optimizers PRIVATE optimizers/pagmo_contestants.cpp
                 ${PROJECT_SOURCE_DIR}/plugins/optimizers/pagmo/pagmo_algorithms.cpp)
  target_include_directories(skillforge_bench_optimizers PRIVATE ${PROJECT_SOURCE_DIR}/plugins/optimizers/pagmo)
  target_link_libraries(skillforge_bench_optimizers PRIVATE Pagmo::pagmo)
  target_compile_definitions(skillforge_bench_optimizers PRIVATE SKILLFORGE_BENCH_WITH_PAGMO)
else()
  target_sources(skillforge_bench_optimizers PRIVATE optimizers/no_pagmo.cpp)
  message(STATUS "SkillForge: bench/optimizers without pagmo2 (apt install libpagmo-dev)")
endif()
if(NLopt_FOUND)
  target_sources(skillforge_bench_optimizers PRIVATE optimizers/nlopt_contestants.cpp)
  if(TARGET NLopt::nlopt_cxx)
    target_link_libraries(skillforge_bench_optimizers PRIVATE NLopt::nlopt_cxx)
  else()
    target_link_libraries(skillforge_bench_optimizers PRIVATE NLopt::nlopt)
  endif()
  target_compile_definitions(skillforge_bench_optimizers PRIVATE SKILLFORGE_BENCH_WITH_NLOPT)
else()
  target_sources(skillforge_bench_optimizers PRIVATE optimizers/no_nlopt.cpp)
  message(STATUS "SkillForge: bench/optimizers without NLopt (apt install libnlopt-cxx-dev)")
endif()

# The simspark backend on the official server (needs rcssserver3d installed to run).
add_executable(skillforge_bench_simspark simspark_bench.cpp)
target_link_libraries(skillforge_bench_simspark PRIVATE skillforge_kernel skillforge_simspark_protocol CLI11::CLI11)
target_compile_definitions(skillforge_bench_simspark PRIVATE
  SKILLFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SKILLFORGE_PLUGIN_DIR="${PROJECT_BINARY_DIR}/${SKILLFORGE_PLUGIN_INSTALL_DIR}")
target_compile_options(skillforge_bench_simspark PRIVATE ${SKILLFORGE_WARNINGS})
add_dependencies(skillforge_bench_simspark skillforge_simulator_simspark skillforge_skill_slot)

# The planner on many generated problems (a plain program: a table, and A* checked against
# uniform-cost search).
add_executable(skillforge_bench_planner_problems planner_problems.cpp)
target_include_directories(skillforge_bench_planner_problems PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(skillforge_bench_planner_problems PRIVATE skillforge_kernel CLI11::CLI11)
target_compile_definitions(skillforge_bench_planner_problems PRIVATE
  SKILLFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SKILLFORGE_PLUGIN_DIR="${PROJECT_BINARY_DIR}/${SKILLFORGE_PLUGIN_INSTALL_DIR}")
target_compile_options(skillforge_bench_planner_problems PRIVATE ${SKILLFORGE_WARNINGS})
add_dependencies(skillforge_bench_planner_problems skillforge_search_astar skillforge_search_greedy skillforge_search_arastar)
