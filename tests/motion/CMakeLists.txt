strider_add_test(motion
  SOURCES test_keyframes.cpp
  DEPS strider::motion)
