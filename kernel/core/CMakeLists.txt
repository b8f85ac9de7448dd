# The kernel proper: loading plugins (ELF check, Boost.DLL), their registry, selection and checked
# objects; reading configs and checking them against schemas. It knows nothing of experiments.
skillforge_kernel_layer(core
  config_file.cpp
  crash_report.cpp
  csv.cpp
  elf_symbols.cpp
  file_text.cpp
  nearest_name.cpp
  plugin_library.cpp
  plugin_objects.cpp
  plugin_registry.cpp
  plugin_selection.cpp
  settings_json.cpp)
target_link_libraries(skillforge_core
  PUBLIC SkillForge::sdk nlohmann_json::nlohmann_json
  PRIVATE Boost::headers PkgConfig::LIBCONFIGXX ${CMAKE_DL_LIBS})
# Kernel headers are included as "layer/name.hpp", from kernel/: the include says the layer.
target_include_directories(skillforge_core PUBLIC ${PROJECT_SOURCE_DIR}/kernel)
target_compile_definitions(skillforge_core PRIVATE
  BOOST_DLL_USE_STD_FS  # no boost_filesystem to link
  SKILLFORGE_PLUGIN_RELDIR="${SKILLFORGE_PLUGIN_RELDIR}")
