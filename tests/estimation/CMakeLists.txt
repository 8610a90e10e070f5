strider_add_test(estimation_filters
  SOURCES test_attitude_filter.cpp test_lag_filter.cpp test_support_detector.cpp
          test_state_estimator_synthetic.cpp
  DEPS strider::estimation)
