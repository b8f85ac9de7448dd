# Tests of the Simbody plugin's internals against Simbody itself. Built like the plugin:
# Debian's Simbody headers must not see -DNDEBUG (docs/platform.md, item 1), so this folder drops it.
find_package(Simbody 3.7 CONFIG REQUIRED)
find_package(Eigen3 3.3 CONFIG REQUIRED)
foreach(config RELEASE RELWITHDEBINFO MINSIZEREL)
  string(REPLACE "-DNDEBUG" "" flags "${CMAKE_CXX_FLAGS_${config}}")
  set(CMAKE_CXX_FLAGS_${config} "${flags}")
endforeach()
set(plugin ${PROJECT_SOURCE_DIR}/plugins/simulators/simbody)
add_executable(skillforge_simbody_tests tree_kinematics_test.cpp
  ${plugin}/nao_system.cpp ${plugin}/tree_kinematics.cpp)
target_include_directories(skillforge_simbody_tests PRIVATE ${plugin} ${Simbody_INCLUDE_DIR})
target_link_libraries(skillforge_simbody_tests PRIVATE SkillForge::sdk skillforge_simulators_common ${Simbody_LIBRARIES} Eigen3::Eigen GTest::gtest_main)
target_compile_definitions(skillforge_simbody_tests PRIVATE EIGEN_NO_DEBUG)
gtest_discover_tests(skillforge_simbody_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
