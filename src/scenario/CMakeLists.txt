strider_add_library(scenario
  SOURCES metrics.cpp run_log.cpp embedded_world.cpp server_world.cpp stability_course.cpp random_steering.cpp
          registry.cpp report.cpp get_up.cpp kick.cpp
          scenarios/runner.cpp scenarios/omni.cpp scenarios/max_speed.cpp scenarios/stability.cpp
          scenarios/straight.cpp scenarios/turn.cpp scenarios/command_tracking.cpp scenarios/controller_noise.cpp
          scenarios/push.cpp scenarios/models.cpp scenarios/get_up.cpp scenarios/kick.cpp
  DEPS strider::motion strider::walk strider::sim strider::net strider::robot strider::protocol strider::common Eigen3::Eigen
  PRIVATE_DEPS Threads::Threads)
# The scenarios' internal headers (scenarios/runner.hpp, scenarios/scenarios.hpp).
target_include_directories(strider_scenario PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
