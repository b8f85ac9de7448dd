skillforge_add_plugin(serial KIND executor SOURCES serial_executor.cpp)
