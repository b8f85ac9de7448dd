# Optional: built only where pagmo2 is installed (Debian: libpagmo-dev).
find_package(Pagmo CONFIG QUIET)
if(NOT Pagmo_FOUND)
  message(STATUS "SkillForge: pagmo2 not found (apt install libpagmo-dev): the 'pagmo' optimizer plugin is not built")
  return()
endif()
find_package(Threads REQUIRED)
skillforge_add_plugin(pagmo KIND optimizer SOURCES pagmo_bridge.cpp pagmo_algorithms.cpp
                      LIBRARIES Pagmo::pagmo Threads::Threads)
target_include_directories(${SKILLFORGE_LAST_PLUGIN_TARGET} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
set(SKILLFORGE_HAVE_PAGMO_PLUGIN TRUE PARENT_SCOPE)
