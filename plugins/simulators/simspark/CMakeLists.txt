# SimSpark (rcssserver3d): its protocol (S-expressions, frames, perceptors, effectors, monitor
# commands and state) as a library tested on the official server's captures, and the simulator
# plugin that drives a running server with it (docs/simspark.md).
add_library(skillforge_simspark_protocol STATIC sexp.cpp framing.cpp agent_messages.cpp monitor_commands.cpp
            monitor_state.cpp tcp_connection.cpp)
target_include_directories(skillforge_simspark_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skillforge_simspark_protocol PUBLIC SkillForge::sdk)
set_target_properties(skillforge_simspark_protocol PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(skillforge_simspark_protocol PRIVATE ${SKILLFORGE_WARNINGS})

skillforge_add_plugin(simspark KIND simulator SOURCES simspark_simulator.cpp server_process.cpp
                      LIBRARIES skillforge_simspark_protocol)
