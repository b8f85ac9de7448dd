find_package(Eigen3 3.3 CONFIG REQUIRED)
skillforge_add_plugin(cmaes KIND optimizer SOURCES cmaes.cpp LIBRARIES Eigen3::Eigen)
target_include_directories(${SKILLFORGE_LAST_PLUGIN_TARGET} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
