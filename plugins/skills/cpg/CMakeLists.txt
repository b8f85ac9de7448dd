skillforge_add_plugin(cpg KIND skill SOURCES cpg_model.cpp LIBRARIES skillforge_skills_common)
