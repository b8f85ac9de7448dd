# Optional: built only where MPI is installed (Debian: libopenmpi-dev openmpi-bin).
enable_language(C)  # FindMPI probes its C interface with the C compiler
find_package(MPI COMPONENTS C QUIET)
if(NOT MPI_C_FOUND)
  message(STATUS "SkillForge: MPI not found (apt install libopenmpi-dev openmpi-bin): the 'mpi' executor plugin is not built")
  return()
endif()
skillforge_add_plugin(mpi KIND executor SOURCES mpi_executor.cpp LIBRARIES MPI::MPI_C skillforge_executors_common)
# The C interface only: Open MPI's deprecated C++ bindings are not linked.
target_compile_definitions(${SKILLFORGE_LAST_PLUGIN_TARGET} PRIVATE OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
