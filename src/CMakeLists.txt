# Stages in data-flow order; a stage may link only stages listed before it (see README.md).
set(STRIDER_STAGES common ranks sexp protocol net robot world estimation planning control policy walk motion behaviour agent sim
                   scenario learn train apps)
foreach(stage IN LISTS STRIDER_STAGES)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
