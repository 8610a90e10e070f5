add_executable(strider-optimize main.cpp)
target_link_libraries(strider-optimize PRIVATE strider::learn strider::ranks)
target_compile_definitions(strider-optimize PRIVATE
  STRIDER_DEFAULT_ROBOTS="${PROJECT_SOURCE_DIR}/config/robots/nao.yaml"
  STRIDER_DEFAULT_PARAMS="${PROJECT_SOURCE_DIR}/params")
