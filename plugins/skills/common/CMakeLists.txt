find_package(tinyxml2 CONFIG REQUIRED)
# What the skill models share: behaviour XML reading, the tunable-parameter selection and the
# trajectory maths. Linked into each skill plugin (position-independent, as plugins need).
skillforge_add_plugin_library(skillforge_skills_common SOURCES behaviour_xml.cpp tunable_fields.cpp
                              LIBRARIES tinyxml2::tinyxml2)
