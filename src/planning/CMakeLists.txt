# planning: the dynamics models (eqs. 2-5) and the five planners of section 5 (footstep, ZMP,
# swing, sinusoid, hip). Links common only.
strider_add_library(planning
  SOURCES dynamics_model.cpp footstep_planner.cpp zmp_planner.cpp swing_planner.cpp
          sinusoid_planner.cpp hip_planner.cpp walk_params.cpp
  DEPS strider::common Eigen3::Eigen)
