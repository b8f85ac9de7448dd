# Tests of the Simbody plugin's internals (its skillforge_simbody_model library) against Simbody itself. Built like the plugin:
# Debian's Simbody headers must not see -DNDEBUG (docs/platform.md, item 1), so this folder drops it.
find_package(Simbody 3.7 CONFIG REQUIRED)
find_package(Eigen3 3.3 CONFIG REQUIRED)
foreach(config RELEASE RELWITHDEBINFO MINSIZEREL)
  string(REPLACE "-DNDEBUG" "" flags "${CMAKE_CXX_FLAGS_${config}}")
  set(CMAKE_CXX_FLAGS_${config} "${flags}")
endforeach()
add_executable(skillforge_simbody_tests tree_kinematics_test.cpp)
target_link_libraries(skillforge_simbody_tests PRIVATE skillforge_simbody_model GTest::gtest_main)
gtest_discover_tests(skillforge_simbody_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
