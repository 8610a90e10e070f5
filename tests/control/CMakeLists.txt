# control tests: each piece against an independent reference (RK4, closed forms, residuals).
set(STRIDER_CONTROL_TEST_SOURCES
  test_discretisation.cpp
)
strider_add_test(control SOURCES ${STRIDER_CONTROL_TEST_SOURCES} DEPS strider::control)
