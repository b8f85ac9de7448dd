# What the executor plugins share: an evaluation and a work item as bytes (evaluation_message.hpp),
# for the mpi executor's ranks and the processes executor's children.
add_library(skillforge_executors_common STATIC evaluation_message.cpp)
target_include_directories(skillforge_executors_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skillforge_executors_common PUBLIC SkillForge::sdk)
set_target_properties(skillforge_executors_common PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(skillforge_executors_common PRIVATE ${SKILLFORGE_WARNINGS})
