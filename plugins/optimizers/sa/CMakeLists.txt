skillforge_add_plugin(sa KIND optimizer SOURCES simulated_annealing.cpp)
target_include_directories(${SKILLFORGE_LAST_PLUGIN_TARGET} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
