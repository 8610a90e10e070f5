#pragma once
// The --walk flag: a fixed velocity command, the steering datagram's "walk VX VY TURN_RATE"
// (walk/steering.hpp) given on the command line as "VX VY TURN_RATE":
//   VX         forward, in [-1, 1]: a fraction of the walk's longest step (1: its fastest forward
//              speed, walk.footstep.max_step_length_m of the walk file)
//   VY         sideways (left +), in [-1, 1]: a fraction of walk.footstep.max_step_width_m
//   TURN_RATE  rad/s, counter-clockwise +, at most what the largest step angle gives
//              (walk.footstep.max_step_angle_deg every two steps)
// The walk holds the heading and turns at the rate closed-loop (walk/heading_tracker.hpp): no
// trims. Fields are separated by spaces, tabs or commas.

#include <stdexcept>
#include <string_view>

#include "strider/planning/footstep_planner.hpp"
#include "strider/walk/steering.hpp"

namespace strider::agent {

// A mistake on the command line: one line naming the flag, the value and what is allowed.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws UsageError, e.g. "--walk TURN_RATE = 3 rad/s is outside [-2.29, 2.29] rad/s
// (walk.footstep.max_step_angle_deg = 28 deg every 2 steps of 0.107 s in params/walk.yaml)",
// naming `walk_file`, the file the limits came from.
walk::SteeringMessage parse_walk_flag(std::string_view text, const planning::FootstepParams& limits,
                                      double step_period_s, std::string_view walk_file);

}  // namespace strider::agent
