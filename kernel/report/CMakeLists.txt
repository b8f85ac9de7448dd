# What runs leave to look at: SVG charts and plots, replays and their recorder, the viewer page,
# frame strips, run reports.
skillforge_kernel_layer(report
  frame_strip.cpp
  markup.cpp
  path_overlay.cpp
  replay.cpp
  replay_recorder.cpp
  run_report.cpp
  svg_chart.cpp
  trajectory_plot.cpp
  viewer_page.cpp)
target_link_libraries(skillforge_report PUBLIC skillforge_experiment)
target_compile_definitions(skillforge_report PRIVATE SKILLFORGE_VIEWER_RELDIR="${SKILLFORGE_VIEWER_RELDIR}")
