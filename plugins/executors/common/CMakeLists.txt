# What the executor plugins share: an evaluation and a work item as bytes (evaluation_message.hpp),
# for the mpi executor's ranks and the processes executor's children.
skillforge_add_plugin_library(skillforge_executors_common SOURCES evaluation_message.cpp)
