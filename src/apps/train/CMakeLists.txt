if(NOT STRIDER_TRAIN)
  return()
endif()
add_executable(strider-train main.cpp)
target_link_libraries(strider-train PRIVATE strider::train strider::ranks Boost::program_options)
target_compile_definitions(strider-train PRIVATE
  STRIDER_DEFAULT_ROBOTS="${PROJECT_SOURCE_DIR}/config/robots/nao.yaml"
  STRIDER_DEFAULT_PARAMS="${PROJECT_SOURCE_DIR}/params"
  STRIDER_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_training.py")
