strider_add_library(walk
  SOURCES command.cpp steering.cpp state_machine.cpp support_polygon.cpp walk_params.cpp
  DEPS strider::policy strider::planning strider::common Eigen3::Eigen)
