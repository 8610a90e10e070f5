# control tests: each piece against an independent reference (RK4, closed forms, residuals).
set(STRIDER_CONTROL_TEST_SOURCES
  test_discretisation.cpp
  test_models.cpp
  test_dare.cpp
  test_walk_invariants.cpp
  test_lqg_noise.cpp
)
strider_add_test(control SOURCES ${STRIDER_CONTROL_TEST_SOURCES} DEPS strider::control)
# The joint servo in its own binary: it counts heap allocations (tests/policy/alloc_counter).
strider_add_test(control_joint_servo SOURCES test_joint_servo.cpp ../policy/alloc_counter.cpp DEPS strider::control)
