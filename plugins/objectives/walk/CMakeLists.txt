skillforge_add_plugin(walk KIND objective SOURCES walk_objective.cpp)
