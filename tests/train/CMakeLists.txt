if(NOT STRIDER_TRAIN)
  return()
endif()
strider_add_test(train
  SOURCES test_ppo_core.cpp test_ppo_learning.cpp test_stability_env.cpp
  DEPS strider::train)
