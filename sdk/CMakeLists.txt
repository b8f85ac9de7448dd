# The SDK: header-only interfaces and value types, plus the CMake package third parties use.
add_library(skillforge_sdk INTERFACE)
add_library(SkillForge::sdk ALIAS skillforge_sdk)
target_include_directories(skillforge_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(skillforge_sdk INTERFACE cxx_std_17)
set_target_properties(skillforge_sdk PROPERTIES EXPORT_NAME sdk)

include(CMakePackageConfigHelpers)
set(SKILLFORGE_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/SkillForge)

install(DIRECTORY include/skillforge DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS skillforge_sdk EXPORT SkillForgeTargets)
install(EXPORT SkillForgeTargets NAMESPACE SkillForge:: DESTINATION ${SKILLFORGE_CMAKE_INSTALL_DIR})
configure_package_config_file(cmake/SkillForgeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/SkillForgeConfig.cmake
  INSTALL_DESTINATION ${SKILLFORGE_CMAKE_INSTALL_DIR}
  PATH_VARS SKILLFORGE_PLUGIN_INSTALL_DIR CMAKE_INSTALL_BINDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/SkillForgeConfigVersion.cmake
  VERSION ${SKILLFORGE_SDK_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/SkillForgeConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/SkillForgeConfigVersion.cmake
  cmake/SkillForgePlugin.cmake
  DESTINATION ${SKILLFORGE_CMAKE_INSTALL_DIR})
