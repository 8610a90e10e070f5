#pragma once
// The GA-tuned walk as it was tuned and as the shipped residual policies were trained on it:
// open loop (no heading tracker), no turn shortening, the largest step angle of 20 deg, the
// tuned trims of the command (a lateral step and a step angle against its drift) and the
// controller-error trigger of then (0.06 m). It falls within a minute on the stability course:
// the tests of what ends an episode stand on it.
#include "strider/common/units.hpp"
#include "strider/walk/walk_engine.hpp"

namespace strider::testing {

inline void make_open_loop_as_tuned(walk::WalkEngineConfig& c) {
  c.machine.heading.enabled = false;
  c.machine.emergency.limits.max_controller_error_m = 0.06;
  planning::FootstepParams& f = c.walk.planners.footsteps;
  f.turn_shortening_angle_rad = 0.0;
  f.max_step_angle_rad = deg_to_rad(20.0);
  f.max_step_length_m = 0.1;
  c.walk.planners.default_command.step_width_m = -0.029382876134343778;
  c.walk.planners.default_command.step_angle_rad = deg_to_rad(-0.88161455895795315);
}

}  // namespace strider::testing
