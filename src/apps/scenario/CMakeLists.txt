add_executable(strider-scenario main.cpp)
target_link_libraries(strider-scenario PRIVATE strider::scenario Boost::program_options)
target_compile_definitions(strider-scenario PRIVATE
  STRIDER_DEFAULT_ROBOTS="${PROJECT_SOURCE_DIR}/config/robots/nao.yaml"
  STRIDER_DEFAULT_PARAMS="${PROJECT_SOURCE_DIR}/params"
  STRIDER_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_run.py"
  STRIDER_COMPARE_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_policy_comparison.py")
