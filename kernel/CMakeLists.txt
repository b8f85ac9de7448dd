find_package(Boost 1.74 REQUIRED)  # Boost.DLL is header-only
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBCONFIGXX REQUIRED IMPORTED_TARGET libconfig++)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4-c++)  # the C++ build: errors unwind C++ frames
find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(tinyxml2 CONFIG REQUIRED)

# The kernel as a library, so that tests exercise the same code the executable runs.
add_library(skillforge_kernel STATIC
  src/behaviour_file.cpp
  src/behaviour_loader.cpp
  src/sequence_skill.cpp
  src/calibration.cpp
  src/plan_execution.cpp
  src/benchmark_problem.cpp
  src/config_file.cpp
  src/csv.cpp
  src/elf_symbols.cpp
  src/experiment.cpp
  src/file_text.cpp
  src/fidelity.cpp
  src/recording_fidelity.cpp
  src/server_recording.cpp
  src/experiment_json.cpp
  src/experiment_setup.cpp
  src/joint_controller.cpp
  src/lua_objective.cpp
  src/markup.cpp
  src/nearest_name.cpp
  src/objective.cpp
  src/optimization_problem.cpp
  src/plan_job.cpp
  src/plan_replay.cpp
  src/plan_svg.cpp
  src/planning_domain.cpp
  src/planning_problem.cpp
  src/optimize_job.cpp
  src/plugin_library.cpp
  src/replay.cpp
  src/replay_recorder.cpp
  src/viewer_page.cpp
  src/frame_strip.cpp
  src/plugin_objects.cpp
  src/plugin_registry.cpp
  src/plugin_selection.cpp
  src/progress.cpp
  src/run_job.cpp
  src/crash_report.cpp
  src/run_inputs.cpp
  src/run_recorder.cpp
  src/run_report.cpp
  src/run_summary.cpp
  src/settings_json.cpp
  src/simulator_comparison.cpp
  src/path_overlay.cpp
  src/svg_chart.cpp
  src/thesis_config.cpp
  src/trace_writer.cpp
  src/trajectory_plot.cpp)
target_include_directories(skillforge_kernel PUBLIC src)
target_link_libraries(skillforge_kernel
  PUBLIC SkillForge::sdk nlohmann_json::nlohmann_json Eigen3::Eigen
  PRIVATE Boost::headers PkgConfig::LIBCONFIGXX PkgConfig::LUA tinyxml2::tinyxml2 ${CMAKE_DL_LIBS})
target_compile_definitions(skillforge_kernel PRIVATE
  BOOST_DLL_USE_STD_FS  # no boost_filesystem to link
  SKILLFORGE_PLUGIN_RELDIR="${SKILLFORGE_PLUGIN_RELDIR}"
  SKILLFORGE_VIEWER_RELDIR="${SKILLFORGE_VIEWER_RELDIR}")
target_compile_options(skillforge_kernel PRIVATE ${SKILLFORGE_WARNINGS})

add_executable(skillforge
  app/main.cpp
  app/command_check.cpp
  app/command_optimize.cpp
  app/command_plugins.cpp
  app/command_run.cpp
  app/command_plan.cpp
  app/command_fidelity.cpp
  app/command_view.cpp
  app/command_calibrate.cpp
  app/command_compare.cpp
  app/experiment_options.cpp)
target_link_libraries(skillforge PRIVATE skillforge_kernel CLI11::CLI11)
target_compile_options(skillforge PRIVATE ${SKILLFORGE_WARNINGS})
install(TARGETS skillforge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

add_subdirectory(viewer)
set(SKILLFORGE_HAVE_VIEWER ${SKILLFORGE_HAVE_VIEWER} PARENT_SCOPE)
