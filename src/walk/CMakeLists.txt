strider_add_library(walk
  SOURCES command.cpp heading_tracker.cpp steering.cpp state_machine.cpp support_polygon.cpp walk_params.cpp walk_engine.cpp
  DEPS strider::policy strider::control strider::planning strider::estimation strider::robot
       strider::protocol strider::common Eigen3::Eigen)
