# The official server's twin on ODE 0.16 (docs/twin.md): optional, it needs Debian's libode-dev
# (scripts/install-deps.sh installs it).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE QUIET IMPORTED_TARGET ode)
if(NOT ODE_FOUND)
  message(WARNING "SkillForge: the ode simulator (the server's twin) is not built: apt install libode-dev")
  return()
endif()
skillforge_add_plugin(ode KIND simulator SOURCES ode_simulator.cpp server_world.cpp server_nao.cpp
                      LIBRARIES PkgConfig::ODE skillforge_simulators_common)
target_compile_options(${SKILLFORGE_LAST_PLUGIN_TARGET} PRIVATE ${SKILLFORGE_WARNINGS})
