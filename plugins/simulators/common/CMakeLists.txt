# What the simulator plugins share: SimSpark's NAO as data (nao_model.hpp) and its body frames
# (simspark_frame.hpp).
skillforge_add_plugin_library(skillforge_simulators_common SOURCES nao_model.cpp simspark_frame.cpp)
