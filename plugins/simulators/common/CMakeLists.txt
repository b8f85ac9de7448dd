# What the simulator plugins share: SimSpark's NAO as data (nao_model.hpp).
add_library(skillforge_nao_model STATIC nao_model.cpp)
target_include_directories(skillforge_nao_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skillforge_nao_model PUBLIC SkillForge::sdk)
set_target_properties(skillforge_nao_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(skillforge_nao_model PRIVATE ${SKILLFORGE_WARNINGS})
