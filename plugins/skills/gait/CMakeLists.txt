find_package(Eigen3 3.3 CONFIG REQUIRED)
# The gait's pattern and the legs' inverse kinematics, a library of their own so that the tests
# link what the plugin runs instead of compiling its sources again.
skillforge_add_plugin_library(skillforge_gait_kinematics SOURCES gait_pattern.cpp leg_kinematics.cpp
                              LIBRARIES Eigen3::Eigen)
skillforge_add_plugin(gait KIND skill SOURCES gait_model.cpp
                      LIBRARIES skillforge_gait_kinematics skillforge_skills_common Eigen3::Eigen)
