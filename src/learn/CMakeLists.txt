strider_add_library(learn
  SOURCES fitness.cpp optimize_config.cpp ga.cpp cmaes.cpp optimizer.cpp walk_fitness.cpp get_up_fitness.cpp
  DEPS strider::scenario strider::robot Threads::Threads
  PRIVATE_DEPS yaml-cpp Eigen3::Eigen)
