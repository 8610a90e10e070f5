add_executable(strider-sim main.cpp)
target_link_libraries(strider-sim PRIVATE strider::sim Boost::program_options)
# The robot description the server loads unless --robots names another file.
target_compile_definitions(strider-sim PRIVATE STRIDER_DEFAULT_ROBOTS="${PROJECT_SOURCE_DIR}/config/robots/nao.yaml")
