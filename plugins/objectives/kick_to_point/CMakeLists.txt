skillforge_add_plugin(kick_to_point KIND objective SOURCES kick_to_point.cpp)
