find_package(tinyxml2 CONFIG REQUIRED)
# What the skill models share: behaviour XML reading, the tunable-parameter selection and the
# trajectory maths. Linked into each skill plugin (position-independent, as plugins need).
add_library(skillforge_skills_common STATIC behaviour_xml.cpp tunable_fields.cpp)
target_include_directories(skillforge_skills_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(skillforge_skills_common PUBLIC SkillForge::sdk tinyxml2::tinyxml2)
set_target_properties(skillforge_skills_common PROPERTIES POSITION_INDEPENDENT_CODE ON
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(skillforge_skills_common PRIVATE ${SKILLFORGE_WARNINGS})
