skillforge_add_plugin(ga KIND optimizer SOURCES genetic_algorithm.cpp)
target_include_directories(${SKILLFORGE_LAST_PLUGIN_TARGET} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
