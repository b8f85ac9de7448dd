find_package(PkgConfig REQUIRED)
pkg_check_modules(LUA_OBJECTIVE REQUIRED IMPORTED_TARGET lua5.4-c++)  # the C++ build: errors unwind C++ frames
skillforge_add_plugin(lua KIND objective SOURCES lua_objective.cpp
                      LIBRARIES PkgConfig::LUA_OBJECTIVE skillforge_objectives_common)
