find_package(Eigen3 3.3 CONFIG REQUIRED)
# The gait's pattern and the legs' inverse kinematics, a library of their own so that the tests
# link what the plugin runs instead of compiling its sources again (position-independent, as
# the plugin needs).
add_library(skillforge_gait_kinematics STATIC gait_pattern.cpp leg_kinematics.cpp)
target_include_directories(skillforge_gait_kinematics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(skillforge_gait_kinematics PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(skillforge_gait_kinematics PRIVATE Eigen3::Eigen)
target_compile_options(skillforge_gait_kinematics PRIVATE ${SKILLFORGE_WARNINGS})
skillforge_add_plugin(gait KIND skill SOURCES gait_model.cpp
                      LIBRARIES skillforge_gait_kinematics skillforge_skills_common Eigen3::Eigen)
