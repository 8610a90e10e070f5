# control tests: each piece against an independent reference (RK4, closed forms, residuals).
set(STRIDER_CONTROL_TEST_SOURCES
  test_discretisation.cpp
  test_models.cpp
  test_dare.cpp
  test_walk_invariants.cpp
  test_lqg_noise.cpp
  test_walk_params.cpp
  test_lqg_frames.cpp
)
strider_add_test(control SOURCES ${STRIDER_CONTROL_TEST_SOURCES} DEPS strider::control)
# The joint servo in its own binary: it counts heap allocations (tests/support/allocation_counter).
strider_add_test(control_joint_servo SOURCES test_joint_servo.cpp DEPS strider::control strider::test_allocation_counter)
# Per-cycle calls of planning and control without heap allocation: this binary compiles those
# sources itself with Eigen's malloc guard (EIGEN_RUNTIME_NO_MALLOC) and counts operator new.
strider_add_test(control_cycle_allocation
  SOURCES test_cycle_allocation.cpp
          ${PROJECT_SOURCE_DIR}/src/planning/dynamics_model.cpp
          ${PROJECT_SOURCE_DIR}/src/planning/footstep_planner.cpp
          ${PROJECT_SOURCE_DIR}/src/planning/zmp_planner.cpp
          ${PROJECT_SOURCE_DIR}/src/planning/swing_planner.cpp
          ${PROJECT_SOURCE_DIR}/src/planning/sinusoid_planner.cpp
          ${PROJECT_SOURCE_DIR}/src/planning/hip_planner.cpp
          ${PROJECT_SOURCE_DIR}/src/control/discretisation.cpp
          ${PROJECT_SOURCE_DIR}/src/control/dare.cpp
          ${PROJECT_SOURCE_DIR}/src/control/lqg.cpp
  DEPS strider::common Eigen3::Eigen strider::test_allocation_counter)
if(TARGET test_control_cycle_allocation)
  target_compile_definitions(test_control_cycle_allocation PRIVATE EIGEN_RUNTIME_NO_MALLOC)
endif()
