find_package(Threads REQUIRED)
skillforge_add_plugin(threads KIND executor SOURCES thread_executor.cpp LIBRARIES Threads::Threads)
