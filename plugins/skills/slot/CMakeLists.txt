skillforge_add_plugin(slot KIND skill SOURCES slot_model.cpp LIBRARIES skillforge_skills_common)
