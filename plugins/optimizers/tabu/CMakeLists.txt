skillforge_add_plugin(tabu KIND optimizer SOURCES tabu_search.cpp)
target_include_directories(${SKILLFORGE_LAST_PLUGIN_TARGET} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
