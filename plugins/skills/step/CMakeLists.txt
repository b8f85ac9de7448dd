skillforge_add_plugin(step KIND skill SOURCES step_model.cpp LIBRARIES skillforge_skills_common)
