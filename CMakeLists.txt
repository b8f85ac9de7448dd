cmake_minimum_required(VERSION 3.25)
# The version is written once, in the SDK's header (the kernel checks plugins against it).
file(STRINGS sdk/include/skillforge/version.hpp SKILLFORGE_VERSION_LINE REGEX "define SKILLFORGE_SDK_VERSION_STRING")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" SKILLFORGE_VERSION_FROM_HEADER "${SKILLFORGE_VERSION_LINE}")
project(SkillForge VERSION ${SKILLFORGE_VERSION_FROM_HEADER} LANGUAGES CXX
        DESCRIPTION "Optimize and plan soccer skills for simulated NAO humanoids")

# C++17: Simbody 3.7's headers do not compile as C++20 (docs/platform.md, item 2).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
set(SKILLFORGE_SDK_VERSION ${PROJECT_VERSION})
set(SKILLFORGE_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/skillforge/plugins)
set(SKILLFORGE_VIEWER_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/skillforge/viewer)

# The build tree mirrors the install tree, so the kernel finds its plugins the same way in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${SKILLFORGE_PLUGIN_INSTALL_DIR})
file(RELATIVE_PATH SKILLFORGE_PLUGIN_RELDIR
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${SKILLFORGE_PLUGIN_INSTALL_DIR})
file(RELATIVE_PATH SKILLFORGE_VIEWER_RELDIR
     ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}
     ${CMAKE_INSTALL_PREFIX}/${SKILLFORGE_VIEWER_INSTALL_DIR})

option(SKILLFORGE_BUILD_TESTS "Build the tests" ON)
option(SKILLFORGE_BUILD_BENCHMARKS "Build the benchmarks" ON)

# The project's warnings, for the kernel and every plugin alike (skillforge_add_plugin applies
# them too); the tree builds without one, so in-tree they are errors (a third party building
# against the installed SDK gets them as warnings).
option(SKILLFORGE_WARNINGS_AS_ERRORS "Treat the project's warnings as errors" ON)
set(SKILLFORGE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)
if(SKILLFORGE_WARNINGS_AS_ERRORS)
  list(APPEND SKILLFORGE_WARNINGS -Werror)
endif()

add_subdirectory(sdk)
include(sdk/cmake/SkillForgePlugin.cmake)
set(SKILLFORGE_PLUGIN_DIR ${SKILLFORGE_PLUGIN_INSTALL_DIR})  # where in-tree plugins install
add_subdirectory(kernel)
add_subdirectory(plugins)

if(SKILLFORGE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(SKILLFORGE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
