# What the simulator plugins share: SimSpark's NAO as data (nao_model.hpp) and its body frames
# (simspark_frame.hpp).
add_library(skillforge_simulators_common STATIC nao_model.cpp simspark_frame.cpp)
target_include_directories(skillforge_simulators_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skillforge_simulators_common PUBLIC SkillForge::sdk)
set_target_properties(skillforge_simulators_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(skillforge_simulators_common PRIVATE ${SKILLFORGE_WARNINGS})
