skillforge_add_plugin(hc KIND optimizer SOURCES hill_climbing.cpp)
target_include_directories(${SKILLFORGE_LAST_PLUGIN_TARGET} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
