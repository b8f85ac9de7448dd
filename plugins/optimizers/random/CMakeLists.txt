skillforge_add_plugin(random KIND optimizer SOURCES random_search.cpp)
