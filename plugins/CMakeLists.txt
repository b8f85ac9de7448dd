# Every plugin is a folder under its kind; each folder's CMakeLists.txt is one
# skillforge_add_plugin() call, exactly as a third party writes it.
add_subdirectory(optimizers/random)
add_subdirectory(executors/serial)
