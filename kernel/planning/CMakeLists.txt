# Planning: domains, the planning problem, plan jobs, plan execution with replanning, and the
# plan's pictures.
skillforge_kernel_layer(planning
  obstacle_enclosure.cpp
  plan_lattice_table.cpp
  plan_execution.cpp
  plan_job.cpp
  plan_replay.cpp
  plan_svg.cpp
  planning_domain.cpp
  planning_problem.cpp)
target_link_libraries(skillforge_planning PUBLIC skillforge_report skillforge_experiment)
