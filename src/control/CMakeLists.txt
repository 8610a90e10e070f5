# control: discretisation (eq. 6), discrete algebraic Riccati equations, LQG with integral
# action, joint servo. Links planning (dynamics models), robot (the hinges' limits), protocol (the
# servo writes the effector command) and common.
set(STRIDER_CONTROL_SOURCES
  discretisation.cpp
  dare.cpp
  lqg.cpp
  walk_params.cpp
  joint_servo.cpp
)
strider_add_library(control SOURCES ${STRIDER_CONTROL_SOURCES} DEPS strider::planning strider::robot strider::protocol strider::common Eigen3::Eigen)
