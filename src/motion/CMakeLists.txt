# motion: the stage that chooses the motion each cycle (walk, falls, get-up, the head) and keyframe
# motions.
strider_add_library(motion
  SOURCES keyframes.cpp motion_stage.cpp head_control.cpp motion_config.cpp
  DEPS strider::world strider::walk strider::control strider::robot strider::protocol strider::common Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp)
