# Optimization: the optimize and run jobs, the problem they pose to an optimizer, benchmark
# problems, the run directory (log, journal, inputs), progress.
skillforge_kernel_layer(optimization
  benchmark_problem.cpp
  optimization_problem.cpp
  optimize_job.cpp
  progress.cpp
  run_inputs.cpp
  run_job.cpp
  run_recorder.cpp
  thesis_config.cpp)
target_link_libraries(skillforge_optimization PUBLIC skillforge_report skillforge_experiment Eigen3::Eigen)
