find_package(Eigen3 3.3 CONFIG REQUIRED)
skillforge_add_plugin(gait KIND skill SOURCES gait_model.cpp gait_pattern.cpp leg_kinematics.cpp
                      LIBRARIES skillforge_skills_common Eigen3::Eigen)
