# motion: the stage that chooses the motion each cycle (walk, falls, get-up) and keyframe motions.
strider_add_library(motion
  SOURCES keyframes.cpp motion_stage.cpp
  DEPS strider::walk strider::control strider::robot strider::protocol strider::common Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp)
