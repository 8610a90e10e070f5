#pragma once
// Head control: where the camera looks. The vision perceptor sees a 120 deg cone; the head yaw
// reaches +-120 deg. Without a ball estimate (or when the pose is unsure) the head scans side to
// side for landmarks; with one it tracks the ball, and every scan_every_s it sweeps once for
// landmarks so that the pose stays fixed, unless the ball is within near_ball_m (a ball at the
// feet is played, and looking down at it the camera still sees the landmarks ahead and the lines;
// an unsure pose sweeps anyway). Pure: a function of time and the world state.

#include "strider/world/world_model.hpp"

namespace strider::motion {

struct HeadParams {
  double scan_amplitude_rad = 1.57;   // yaw sweep +-90 deg
  double scan_period_s = 4.0;         // one sweep left-right-left
  double scan_pitch_rad = -0.15;      // looking slightly down while scanning
  double scan_every_s = 6.0;          // with a ball: a sweep this often ...
  double unsure_sd_m = 0.3;           // ... and at once when the position is this unsure
  double near_ball_m = 1.5;           // no routine sweep with the ball this near
  double max_yaw_rad = 1.9;           // tracking stays within +-110 deg
  double camera_height_m = 0.5;       // for the pitch towards the ball
};

struct HeadTarget {
  double yaw_rad = 0.0;
  double pitch_rad = 0.0;
  bool tracking = false;  // looking at the ball (else scanning)
};

HeadTarget head_target(const world::WorldState& s, double time_s, const HeadParams& p = {});

}  // namespace strider::motion
