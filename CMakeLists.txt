cmake_minimum_required(VERSION 3.25)
project(SkillForge VERSION 0.6.0 LANGUAGES CXX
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

set(SKILLFORGE_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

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
