find_package(Simbody 3.7 CONFIG REQUIRED)
find_package(Eigen3 3.3 CONFIG REQUIRED)

# The NAO as a Simbody system and its tree kinematics, a library of their own so that the tests of
# the plugin's internals (tests/simbody_internal) link what the plugin runs.
skillforge_add_plugin_library(skillforge_simbody_model SOURCES nao_system.cpp tree_kinematics.cpp
                              LIBRARIES skillforge_simulators_common ${Simbody_LIBRARIES} Eigen3::Eigen)
target_include_directories(skillforge_simbody_model PUBLIC ${Simbody_INCLUDE_DIR})
target_compile_definitions(skillforge_simbody_model PUBLIC EIGEN_NO_DEBUG)
skillforge_add_plugin(simbody KIND simulator
  SOURCES simbody_simulator.cpp contact_detection.cpp velocity_stepper.cpp compliant_contact.cpp foot_pressure.cpp
  LIBRARIES skillforge_simbody_model)
target_include_directories(${SKILLFORGE_LAST_PLUGIN_TARGET} PRIVATE ${Simbody_INCLUDE_DIR})
# Debian's Simbody is built without NDEBUG and some of its classes change layout with it: a
# file compiled with -DNDEBUG against its headers crashes in realizeTopology() (docs/platform.md, item 1).
# Eigen's own asserts are turned off instead, so the solver keeps its speed.
foreach(config RELEASE RELWITHDEBINFO MINSIZEREL)
  string(REPLACE "-DNDEBUG" "" flags "${CMAKE_CXX_FLAGS_${config}}")
  set(CMAKE_CXX_FLAGS_${config} "${flags}")
endforeach()
target_compile_definitions(${SKILLFORGE_LAST_PLUGIN_TARGET} PRIVATE EIGEN_NO_DEBUG)
target_compile_options(${SKILLFORGE_LAST_PLUGIN_TARGET} PRIVATE ${SKILLFORGE_WARNINGS})
