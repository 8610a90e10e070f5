# The embedded simulator: the ODE world (only this stage sees ODE, and only in its sources),
# its perceptors and effectors, and the server side of strider-sim.
strider_add_library(sim
  SOURCES world.cpp perceptors.cpp referee.cpp vision.cpp monitor.cpp trainer.cpp trainer_apply.cpp server.cpp
  DEPS strider::common strider::protocol strider::sexp strider::robot strider::world strider::net Eigen3::Eigen
  PRIVATE_DEPS PkgConfig::ODE Threads::Threads)
