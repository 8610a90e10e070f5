strider_add_library(estimation
  SOURCES attitude_filter.cpp support_detector.cpp state_estimator.cpp
  DEPS strider::common Eigen3::Eigen)
