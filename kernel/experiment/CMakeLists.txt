# The thesis's experiment protocol and what it runs: behaviour files, the joint controller, the
# sequence skill, the objective a config selects (a plugin), traces.
skillforge_kernel_layer(experiment
  behaviour_file.cpp
  behaviour_loader.cpp
  experiment.cpp
  experiment_json.cpp
  experiment_setup.cpp
  joint_controller.cpp
  objective.cpp
  run_summary.cpp
  sequence_skill.cpp
  trace_writer.cpp)
target_link_libraries(skillforge_experiment
  PUBLIC skillforge_core
  PRIVATE tinyxml2::tinyxml2)
