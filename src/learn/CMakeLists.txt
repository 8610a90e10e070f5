strider_add_library(learn
  SOURCES fitness.cpp optimize_config.cpp ga.cpp cmaes.cpp optimizer.cpp
  DEPS Threads::Threads
  PRIVATE_DEPS yaml-cpp Eigen3::Eigen)
