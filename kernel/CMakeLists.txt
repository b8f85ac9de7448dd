find_package(Boost 1.74 REQUIRED)  # Boost.DLL is header-only
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBCONFIGXX REQUIRED IMPORTED_TARGET libconfig++)
find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(tinyxml2 CONFIG REQUIRED)

# The kernel as libraries, one per layer (folder), so that tests exercise the same code the
# executable runs. Dependencies run one way (docs/architecture.md; tests/structure/kernel_layers.sh
# checks them): app -> tools -> optimization, planning -> report -> experiment -> core -> sdk.
function(skillforge_kernel_layer layer)
  add_library(skillforge_${layer} STATIC ${ARGN})
  target_compile_options(skillforge_${layer} PRIVATE ${SKILLFORGE_WARNINGS})
endfunction()
foreach(layer core experiment report planning optimization tools)
  add_subdirectory(${layer})
endforeach()

# Every layer at once, for the tests and benchmarks.
add_library(skillforge_kernel INTERFACE)
target_link_libraries(skillforge_kernel INTERFACE skillforge_tools skillforge_optimization skillforge_planning
                                                  skillforge_report skillforge_experiment skillforge_core)

add_subdirectory(app)
add_subdirectory(viewer)
set(SKILLFORGE_HAVE_VIEWER ${SKILLFORGE_HAVE_VIEWER} PARENT_SCOPE)
