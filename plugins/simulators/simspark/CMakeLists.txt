# SimSpark (rcssserver3d): a client library (the protocol's S-expressions, frames, perceptors,
# effectors, monitor commands and state, tested on the official server's captures; and running a
# server of one's own: finding its installation, its settings, its process, an agent's session)
# and the simulator plugin that drives a server with it (docs/simspark.md).
find_package(Threads REQUIRED)
skillforge_add_plugin_library(skillforge_simspark_protocol
  SOURCES sexp.cpp framing.cpp agent_messages.cpp monitor_commands.cpp monitor_state.cpp tcp_connection.cpp
          server_installation.cpp server_process.cpp server_launcher.cpp server_session.cpp
  LIBRARIES skillforge_simulators_common Threads::Threads)

skillforge_add_plugin(simspark KIND simulator SOURCES simspark_simulator.cpp
                      LIBRARIES skillforge_simspark_protocol skillforge_simulators_common)
target_compile_options(${SKILLFORGE_LAST_PLUGIN_TARGET} PRIVATE ${SKILLFORGE_WARNINGS})
