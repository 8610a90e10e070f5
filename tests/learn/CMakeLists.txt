strider_add_test(learn
  SOURCES test_optimizer.cpp test_optimize_config.cpp
  DEPS strider::learn yaml-cpp)
