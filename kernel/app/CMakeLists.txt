# The skillforge executable: main and one file per subcommand, over every layer.
add_executable(skillforge
  main.cpp
  command_check.cpp
  command_optimize.cpp
  command_plugins.cpp
  command_run.cpp
  command_plan.cpp
  command_fidelity.cpp
  command_view.cpp
  command_calibrate.cpp
  command_compare.cpp
  experiment_options.cpp)
target_link_libraries(skillforge PRIVATE skillforge_tools skillforge_optimization skillforge_planning
                                         skillforge_report skillforge_experiment skillforge_core CLI11::CLI11)
target_compile_options(skillforge PRIVATE ${SKILLFORGE_WARNINGS})
install(TARGETS skillforge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
