strider_add_test(estimation_filters
  SOURCES test_attitude_filter.cpp test_lag_filter.cpp test_support_detector.cpp
          test_state_estimator_synthetic.cpp
  DEPS strider::estimation strider::test_allocation_counter)

# The estimator on the real server's recorded perceptions against its exact torso poses.
strider_add_test(estimation_recorded
  SOURCES test_estimator_recorded.cpp
  DEPS strider::estimation strider::protocol strider::robot)

# Kinematics and the estimator against the embedded simulator's ground truth.
strider_add_test(estimation_vs_sim
  SOURCES test_estimator_vs_sim.cpp
  DEPS strider::estimation strider::sim strider::protocol strider::robot)

# One cycle's kinematics: FK + COM + both legs' IK (target <= 5 us), and one estimator step.
strider_add_benchmark(kinematics
  SOURCES bench_kinematics.cpp
  DEPS strider::estimation strider::robot)
