#pragma once
// The --walk flag: a fixed walk command per step, as the footstep planner takes it
// (planning/footstep_planner.hpp), given as "X Y ALPHA_DEG":
//   X          step length in m (forward +), |X| <= walk.footstep.max_step_length_m
//   Y          step width in m (left +),     |Y| <= walk.footstep.max_step_width_m
//   ALPHA_DEG  step angle in deg (counter-clockwise +; the robot turns by it every two steps),
//              |ALPHA_DEG| <= walk.footstep.max_step_angle_deg
// (limits from the walk file: params/walk.yaml or --walk-params). Fields are separated by spaces,
// tabs or commas.

#include <stdexcept>
#include <string_view>

#include "strider/planning/footstep_planner.hpp"

namespace strider::agent {

// A mistake on the command line: one line naming the flag, the value and what is allowed.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws UsageError, e.g. "--walk X = 0.2 m is outside [-0.1, 0.1] m (walk.footstep.max_step_length_m
// in params/walk.yaml)", naming `walk_file`, the file the limits came from.
planning::WalkCommand parse_walk_flag(std::string_view text, const planning::FootstepParams& limits,
                                      std::string_view walk_file);

}  // namespace strider::agent
