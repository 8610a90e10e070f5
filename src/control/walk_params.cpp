#include "strider/control/walk_params.hpp"

namespace strider::control {

void declare_block(params::Block& b, LqgParams& p) {
  using namespace strider::params;
  b.reals("state_weight", p.state_weight,
          {.def = {1.0, 0.1, 1.0, 0.1}, .min = 1e-9, .max = 1e9,
           .doc = "Q on [x_c, x_c', theta_to, theta_to'] errors (LIPM models use the first two)."});
  b.reals("integral_weight", p.integral_weight,
          {.def = {1.0, 1.0}, .min = 1e-9, .max = 1e9,
           .doc = "Q on the integrated x_c and theta_to errors (LIPM models use the first)."});
  b.reals("input_weight", p.input_weight,
          {.def = {1.0, 1e-4}, .min = 1e-12, .max = 1e9,
           .doc = "R on the ZMP and torso angular acceleration corrections."});
  b.reals("process_noise_variance", p.process_noise_variance,
          {.def = {1e-6, 1e-4, 1e-6, 1e-4}, .min = 1e-16, .max = 1.0,
           .doc = "Kalman W, per cycle: [m^2, (m/s)^2, rad^2, (rad/s)^2]: how far the robot departs from the model."});
  b.reals("measurement_noise_variance", p.measurement_noise_variance,
          {.def = {1e-6, 1e-4, 1e-6, 1e-4}, .min = 1e-16, .max = 1.0,
           .doc = "Kalman V: [m^2, (m/s)^2, rad^2, (rad/s)^2]: FK + IMU measurement noise (the paper's Fig. 4 uses 6.25e-4)."});
}

void declare_params(params::Block& root, WalkParams& p) {
  params::Block walk = root.block("walk", "Walking engine: planners (section 5) and LQG (section 4).");
  planning::declare_block(walk, p.planners);
  params::Block lqg = walk.block("lqg", "LQG controller with integral action, per axis.");
  declare_block(lqg, p.lqg);
  lqg.boolean("enabled", p.lqg_enabled,
              {.def = true,
               .doc = "The LQG corrects the planned COM and torso lean (walk_machine.lqg_output bounds it); false sends "
                      "the planned references to IK (open loop). Tuned with the walk."});
}

}  // namespace strider::control
