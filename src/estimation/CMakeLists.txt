strider_add_library(estimation
  SOURCES attitude_filter.cpp support_detector.cpp state_estimator.cpp
  DEPS strider::common strider::protocol strider::robot Eigen3::Eigen)
