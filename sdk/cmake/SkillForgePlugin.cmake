# skillforge_add_plugin(NAME KIND <kind> SOURCES <files...> [LIBRARIES <targets...>])
#
# Builds a plugin as a shared object named skillforge_<kind>_<NAME>.so, the name under which the
# kernel looks for it. <kind> is one of: simulator skill optimizer search executor objective.
# The plugin sees only the SDK (and what it links itself), exports only its entry points, and
# fails to link if a symbol is unresolved, instead of failing when the kernel loads it. It is
# compiled with the project's warnings (-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor),
# as errors when SKILLFORGE_WARNINGS_AS_ERRORS is ON (CI sets it).
# `cmake --install` puts it in SKILLFORGE_PLUGIN_DIR, the installed kernel's plugin folder.
function(skillforge_add_plugin name)
  cmake_parse_arguments(PLUGIN "" "KIND;OUTPUT_DIRECTORY" "SOURCES;LIBRARIES" ${ARGN})
  set(kinds simulator skill optimizer search executor objective)
  if(NOT PLUGIN_KIND IN_LIST kinds)
    message(FATAL_ERROR "skillforge_add_plugin(${name}): KIND must be one of: ${kinds}")
  endif()
  if(NOT PLUGIN_SOURCES)
    message(FATAL_ERROR "skillforge_add_plugin(${name}): SOURCES is empty")
  endif()
  set(target skillforge_${PLUGIN_KIND}_${name})
  add_library(${target} MODULE ${PLUGIN_SOURCES})
  target_link_libraries(${target} PRIVATE SkillForge::sdk ${PLUGIN_LIBRARIES})
  target_compile_features(${target} PRIVATE cxx_std_17)
  target_compile_options(${target} PRIVATE
    $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor>
    $<$<AND:$<BOOL:${SKILLFORGE_WARNINGS_AS_ERRORS}>,$<CXX_COMPILER_ID:GNU,Clang>>:-Werror>)
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME ${target}
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(PLUGIN_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PLUGIN_OUTPUT_DIRECTORY})
  endif()
  target_link_options(${target} PRIVATE "LINKER:--no-undefined")
  if(SKILLFORGE_PLUGIN_DIR)
    install(TARGETS ${target} LIBRARY DESTINATION ${SKILLFORGE_PLUGIN_DIR})
  endif()
  set(SKILLFORGE_LAST_PLUGIN_TARGET ${target} PARENT_SCOPE)
endfunction()
