# What the thesis's objective plugins share: eq. 3.2's bell and the shape of its kick objectives
# (thesis_fitness.hpp), header-only.
add_library(skillforge_objectives_common INTERFACE)
target_include_directories(skillforge_objectives_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skillforge_objectives_common INTERFACE SkillForge::sdk)
