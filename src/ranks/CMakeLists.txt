# The processes of a run: MPI (Debian's OpenMPI, libopenmpi-dev) when found, else one process.
strider_add_library(ranks SOURCES ranks.cpp)
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_link_libraries(strider_ranks PRIVATE MPI::MPI_CXX)
  target_compile_definitions(strider_ranks PRIVATE STRIDER_HAVE_MPI)
endif()
