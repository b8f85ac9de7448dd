# Every plugin is a folder under its kind; each folder's CMakeLists.txt is one
# skillforge_add_plugin() call, exactly as a third party writes it.
add_subdirectory(optimizers/random)
add_subdirectory(executors/serial)
add_subdirectory(skills/common)
add_subdirectory(skills/step)
add_subdirectory(skills/slot)
add_subdirectory(skills/cpg)
add_subdirectory(simulators/simbody)
