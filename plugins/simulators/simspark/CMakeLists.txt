# SimSpark's (rcssserver3d's) protocol: S-expressions, length-prefixed frames, the agent's
# perceptors and effectors and the monitor's commands. The simulator plugin that drives a server
# with it (issue #8) is not built yet; the protocol is tested on the official server's captures.
add_library(skillforge_simspark_protocol STATIC sexp.cpp framing.cpp agent_messages.cpp monitor_commands.cpp
            monitor_state.cpp)
target_include_directories(skillforge_simspark_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skillforge_simspark_protocol PUBLIC SkillForge::sdk)
set_target_properties(skillforge_simspark_protocol PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(skillforge_simspark_protocol PRIVATE ${SKILLFORGE_WARNINGS})
