# Every plugin is a folder under its kind; each folder's CMakeLists.txt is a
# skillforge_add_plugin() call, as a third party writes it (gait and simbody also make a static
# library of their internals, which the plugin and its tests link); the common folders are static
# libraries that plugins share.

# skillforge_add_plugin_library(NAME SOURCES <files...> [LIBRARIES <targets...>]): a static library
# that plugins (and the tests of what it holds) link: position-independent, as a shared object
# needs, hidden symbols, so a plugin still exports only its entry points, the project's warnings;
# its folder is its include path, and it sees the SDK and LIBRARIES (both passed on to who links it).
function(skillforge_add_plugin_library name)
  cmake_parse_arguments(LIB "" "" "SOURCES;LIBRARIES" ${ARGN})
  add_library(${name} STATIC ${LIB_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC SkillForge::sdk ${LIB_LIBRARIES})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON
                        CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_compile_options(${name} PRIVATE ${SKILLFORGE_WARNINGS})
endfunction()
add_subdirectory(optimizers/random)
add_subdirectory(optimizers/hc)
add_subdirectory(optimizers/hcr)
add_subdirectory(optimizers/sa)
add_subdirectory(optimizers/ga)
add_subdirectory(optimizers/tabu)
add_subdirectory(optimizers/cmaes)
add_subdirectory(optimizers/de)
add_subdirectory(optimizers/pagmo)  # optional: needs pagmo2
add_subdirectory(optimizers/nlopt)  # optional: needs NLopt
add_subdirectory(executors/common)
add_subdirectory(executors/serial)
add_subdirectory(executors/threads)
add_subdirectory(executors/processes)
add_subdirectory(executors/mpi)  # optional: needs MPI
add_subdirectory(skills/common)
add_subdirectory(skills/step)
add_subdirectory(skills/slot)
add_subdirectory(skills/cpg)
add_subdirectory(skills/gait)
add_subdirectory(simulators/common)
add_subdirectory(simulators/simbody)
add_subdirectory(simulators/simspark)
add_subdirectory(simulators/ode)  # optional: needs libode-dev
add_subdirectory(search/astar)
add_subdirectory(search/greedy)
add_subdirectory(search/arastar)
add_subdirectory(objectives/common)
add_subdirectory(objectives/lua)
add_subdirectory(objectives/side_kick)
add_subdirectory(objectives/forward_kick)
add_subdirectory(objectives/distance_kick)
add_subdirectory(objectives/kick_to_point)
add_subdirectory(objectives/walk)
