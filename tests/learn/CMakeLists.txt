strider_add_test(learn
  SOURCES test_optimizer.cpp test_optimize_config.cpp
  DEPS strider::learn yaml-cpp)
strider_add_test(learn_walk_fitness
  SOURCES test_walk_fitness.cpp
  DEPS strider::learn strider::robot)
