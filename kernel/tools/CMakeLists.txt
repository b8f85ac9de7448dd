# Checking the model against the server: calibration of planning domains, fidelity, recorded
# server runs, noisy server runs, simulator comparison.
skillforge_kernel_layer(tools
  calibration.cpp
  fidelity.cpp
  noisy_runs.cpp
  recording_fidelity.cpp
  server_recording.cpp
  simulator_comparison.cpp)
target_link_libraries(skillforge_tools PUBLIC skillforge_optimization skillforge_planning)
