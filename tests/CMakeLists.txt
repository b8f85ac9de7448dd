find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# Fixture plugins, broken in the ways a user's plugin can be, in a folder of their own.
set(SKILLFORGE_FIXTURE_PLUGIN_DIR ${CMAKE_CURRENT_BINARY_DIR}/fixture_plugins)
function(add_fixture_plugin file_name source)
  add_library(fixture_${file_name} MODULE fixtures/plugins/${source})
  target_link_libraries(fixture_${file_name} PRIVATE SkillForge::sdk)
  set_target_properties(fixture_${file_name} PROPERTIES PREFIX "" OUTPUT_NAME ${file_name}
                        LIBRARY_OUTPUT_DIRECTORY ${SKILLFORGE_FIXTURE_PLUGIN_DIR})
endfunction()
# Deliberately without --no-undefined: the kernel must catch what the linker was not asked to.
add_fixture_plugin(skillforge_optimizer_unresolved unresolved_symbol.cpp)
add_fixture_plugin(skillforge_optimizer_other_abi other_abi.cpp)
add_fixture_plugin(skillforge_optimizer_other_compiler other_compiler.cpp)
add_fixture_plugin(skillforge_optimizer_not_a_plugin no_entry_points.cpp)
add_fixture_plugin(skillforge_optimizer_misbehaving misbehaving_optimizer.cpp)
add_fixture_plugin(skillforge_objective_nan_objective nan_objective.cpp)
add_fixture_plugin(skillforge_simulator_diverging diverging_simulator.cpp)
set(fixture_targets fixture_skillforge_optimizer_unresolved fixture_skillforge_optimizer_other_abi
    fixture_skillforge_optimizer_other_compiler fixture_skillforge_optimizer_not_a_plugin
    fixture_skillforge_optimizer_misbehaving fixture_skillforge_objective_nan_objective
    fixture_skillforge_simulator_diverging)

# The SimSpark protocol test server, which answers like the recorded rcssserver3d.
add_executable(fake_simspark_server support/fake_simspark_server.cpp)
target_link_libraries(fake_simspark_server PRIVATE skillforge_simspark_protocol)

set(SKILLFORGE_TEST_TEMP_DIR ${CMAKE_CURRENT_BINARY_DIR}/tmp)
configure_file(support/test_paths.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/test_paths.hpp @ONLY)

add_executable(skillforge_tests
  sdk/random_test.cpp
  sdk/settings_test.cpp
  kernel/benchmark_problem_test.cpp
  kernel/config_file_test.cpp
  kernel/nearest_name_test.cpp
  kernel/plugin_defaults_test.cpp
  kernel/svg_chart_test.cpp
  kernel/sequence_skill_test.cpp
  cli/bad_config_test.cpp
  cli/bad_plugin_test.cpp
  cli/optimize_command_test.cpp
  cli/plugins_command_test.cpp
  cli/run_command_test.cpp
  cli/compare_command_test.cpp
  cli/optimize_behaviour_test.cpp
  cli/replay_test.cpp
  cli/objective_plugin_test.cpp
  cli/walking_test.cpp
  skills/bad_behaviour_test.cpp
  skills/slot_model_test.cpp
  skills/step_cpg_model_test.cpp
  skills/gait_kinematics_test.cpp
  behaviours/shipped_behaviours_test.cpp
  optimizers/optimizer_test.cpp
  planning/planning_test.cpp
  planning/planning_clearance_test.cpp
  planning/planning_lattice_test.cpp
  simulation/nao_model_test.cpp
  simulation/simbody_bad_input_test.cpp
  simulation/simbody_determinism_test.cpp
  simulation/simbody_physics_test.cpp
  simulation/fidelity_test.cpp
  simulation/server_recordings_test.cpp
  simulation/server_noisy_runs_test.cpp
  simspark/protocol_test.cpp
  simspark/simspark_backend_test.cpp
  simspark/real_server_test.cpp)
target_include_directories(skillforge_tests PRIVATE support cli skills simulation optimizers ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(skillforge_tests PRIVATE skillforge_kernel skillforge_simspark_protocol skillforge_simulators_common
                      skillforge_gait_kinematics GTest::gtest_main)
target_compile_definitions(skillforge_tests PRIVATE SKILLFORGE_EXE="$<TARGET_FILE:skillforge>"
                           SKILLFORGE_FAKE_SIMSPARK_SERVER="$<TARGET_FILE:fake_simspark_server>"
                           SKILLFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(skillforge_tests skillforge skillforge_optimizer_random skillforge_executor_serial
                 skillforge_skill_slot skillforge_skill_step skillforge_skill_cpg skillforge_skill_gait skillforge_simulator_simbody
                 skillforge_optimizer_hc skillforge_optimizer_hcr skillforge_optimizer_sa skillforge_optimizer_ga
                 skillforge_optimizer_tabu skillforge_optimizer_cmaes skillforge_optimizer_de skillforge_executor_threads skillforge_executor_processes
                 skillforge_search_astar skillforge_search_greedy skillforge_search_arastar skillforge_objective_kick_to_point skillforge_objective_walk
                 skillforge_objective_lua skillforge_objective_side_kick skillforge_objective_forward_kick
                 skillforge_objective_distance_kick
                 skillforge_simulator_simspark fake_simspark_server
                 ${fixture_targets})
# An optional plugin (its library may be missing): its tests run where it is built, with
# SKILLFORGE_HAVE_<WHAT>_PLUGIN defined, and are skipped with a note where it is not.
function(skillforge_tests_use_optional_plugin target what note)
  if(TARGET ${target})
    target_compile_definitions(skillforge_tests PRIVATE SKILLFORGE_HAVE_${what}_PLUGIN)
    add_dependencies(skillforge_tests ${target})
  else()
    message(STATUS "SkillForge: ${note}")
  endif()
endfunction()
skillforge_tests_use_optional_plugin(skillforge_simulator_ode ODE "the twin's tests are skipped (libode-dev is not installed)")
skillforge_tests_use_optional_plugin(skillforge_optimizer_nlopt NLOPT "the NLopt bridge's tests are skipped (NLopt is not installed)")
skillforge_tests_use_optional_plugin(skillforge_optimizer_pagmo PAGMO "the pagmo bridge's tests are skipped (pagmo2 is not installed)")
if(TARGET skillforge_executor_mpi)
  add_dependencies(skillforge_tests skillforge_executor_mpi)
endif()
if(TARGET skillforge_viewer)
  add_dependencies(skillforge_tests skillforge_viewer)  # the replay tests write pages
endif()
gtest_discover_tests(skillforge_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

add_subdirectory(simbody_internal)

add_test(NAME structure.include_boundaries
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/structure/include_boundaries.sh ${PROJECT_SOURCE_DIR})
add_test(NAME structure.kernel_layers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/structure/kernel_layers.sh ${PROJECT_SOURCE_DIR})
add_test(NAME examples.third_party_optimizer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/examples/third_party_optimizer.sh
                 ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/third_party)
set_tests_properties(examples.third_party_optimizer PROPERTIES TIMEOUT 600)

# The optimizer benchmark still runs and spends exactly its budget (a tiny grid; quality is
# measured by the benchmark itself, docs/benchmarks.md).
if(TARGET skillforge_bench_optimizers)
  add_test(NAME bench.optimizers_runs_a_small_grid
           COMMAND skillforge_bench_optimizers --seeds 1 --budget 120 --dimensions 3 --threads 1
                   --out ${CMAKE_CURRENT_BINARY_DIR}/tmp/optimizer-bench)
endif()

# The mpi executor under real mpirun: 3 ranks on this machine (needs libopenmpi-dev openmpi-bin).
find_program(SKILLFORGE_MPIRUN mpirun)
if(TARGET skillforge_executor_mpi AND SKILLFORGE_MPIRUN)
  add_test(NAME mpi.three_ranks_match_serial_survive_a_dead_rank
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/mpi_executor_test.sh $<TARGET_FILE:skillforge>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/mpi ${SKILLFORGE_FIXTURE_PLUGIN_DIR})
  set_tests_properties(mpi.three_ranks_match_serial_survive_a_dead_rank PROPERTIES TIMEOUT 600)
else()
  message(WARNING "SkillForge: the MPI test is not registered: no mpi executor plugin or no mpirun")
endif()

# The replay page in Debian's Chromium, headless, offline (needs the viewer: scripts/install-deps.sh).
if(SKILLFORGE_HAVE_VIEWER)
  add_test(NAME viewer.page_in_headless_chromium
           COMMAND ${SKILLFORGE_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer_page_test.mjs $<TARGET_FILE:skillforge>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/tmp/viewer ${PROJECT_SOURCE_DIR}/kernel/viewer)
  set_tests_properties(viewer.page_in_headless_chromium PROPERTIES TIMEOUT 300)
else()
  message(WARNING "SkillForge: the viewer's browser test is not registered: the viewer is not built")
endif()

