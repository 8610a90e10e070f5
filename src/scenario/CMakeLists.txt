strider_add_library(scenario
  SOURCES metrics.cpp run_log.cpp embedded_world.cpp server_world.cpp scenario.cpp stability_course.cpp
  DEPS strider::walk strider::sim strider::net strider::robot strider::protocol strider::common Eigen3::Eigen
  PRIVATE_DEPS Threads::Threads)
