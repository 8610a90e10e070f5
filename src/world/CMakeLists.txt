# world: the world model (self-localisation from vision, the walk's odometry and the gyro; the
# ball) and the field's geometry.
strider_add_library(world
  SOURCES world_model.cpp moving_point.cpp field.cpp
  DEPS strider::robot strider::protocol strider::common Eigen3::Eigen)
