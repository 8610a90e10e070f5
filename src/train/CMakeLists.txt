# The PPO trainer (optional: STRIDER_TRAIN, needs libtorch).
if(NOT STRIDER_TRAIN)
  return()
endif()
strider_add_library(train
  SOURCES ppo_config.cpp gae.cpp ppo.cpp stability_env.cpp
  DEPS strider::ranks strider::scenario strider::walk strider::policy strider::common Eigen3::Eigen ${TORCH_LIBRARIES}
  PRIVATE_DEPS Threads::Threads)
