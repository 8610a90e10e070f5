add_executable(strider-optimize main.cpp)
target_link_libraries(strider-optimize PRIVATE strider::learn)
target_compile_definitions(strider-optimize PRIVATE
  STRIDER_DEFAULT_ROBOTS="${PROJECT_SOURCE_DIR}/config/robots/nao.yaml"
  STRIDER_DEFAULT_PARAMS="${PROJECT_SOURCE_DIR}/params")
# MPI (Debian's OpenMPI, libopenmpi-dev) spreads the evaluations over ranks; optional.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  target_link_libraries(strider-optimize PRIVATE MPI::MPI_CXX)
  target_compile_definitions(strider-optimize PRIVATE STRIDER_HAVE_MPI)
endif()
