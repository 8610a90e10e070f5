strider_add_library(robot
  SOURCES robot_model.cpp kinematics.cpp two_mass.cpp leg_ik.cpp
  DEPS strider::common Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp)
