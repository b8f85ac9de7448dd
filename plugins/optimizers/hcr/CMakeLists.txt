skillforge_add_plugin(hcr KIND optimizer SOURCES hill_climbing_random.cpp)
target_include_directories(${SKILLFORGE_LAST_PLUGIN_TARGET} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
