#pragma once
// Walking to a pose on the field: the behaviour strider-agent --formation runs until a soccer
// behaviour takes over. From the world model's pose it asks the walk for a velocity, as the
// steering datagram does (walk/steering.hpp: VX, VY fractions of the fastest speeds, a turn rate):
//   unsure     the pose unknown or its SD above max_sd_m: stand (the head's scan re-fixes it);
//   far        more than near_m away: turn towards the target and walk to it, slower while the
//              heading is off, passing the players the world model knows on the way (a player
//              within avoid_m of the straight path in the next avoid_ahead_m turns the heading
//              aside, to the side of the path it is not on);
//   near       within near_m: walk sideways / forwards onto it while turning to the facing;
//   there      within arrive_m (leaving again beyond leave_m) and facing within face_tol_rad:
//              stand. The facing: towards the ball when the world model knows it, else the pose's.
// Pure; allocation-free.

#include "strider/walk/steering.hpp"
#include "strider/world/world_model.hpp"

namespace strider::behaviour {

struct GoToPoseParams {
  double max_sd_m = 0.5;
  double near_m = 1.0;
  double arrive_m = 0.15;
  double leave_m = 0.35;
  double face_tol_rad = 0.15;
  double turn_gain_per_s = 1.5;     // turn rate per rad of heading error
  double max_turn_rad_s = 1.0;
  double forward_gain_per_m = 1.0;  // VX per metre ahead (near)
  // A backward VX is a fraction of the walk's fastest backward speed: VX per metre behind is the
  // forward gain times this, for the same speed per metre (the walk's fastest forward speed over
  // its fastest backward one; about the default walk's here, the agent sets its walk's).
  double backward_vx_scale = 2.2;
  double side_gain_per_m = 1.5;     // VY per metre to the side (near)
  double max_side = 0.6;
  double avoid_m = 0.55;            // keep this far from other players' centres while walking far
  double avoid_ahead_m = 2.0;       // ... looking this far along the path
};

struct GoToPose {
  walk::SteeringMessage message;    // Walk or Stop
  bool arrived = false;             // standing on the pose, facing
};

// The steering VX for a move asked in forward-step units: a backward one scaled by
// backward_vx_scale (VX < 0 is a fraction of the walk's slower backward speed), within [-1, 1].
double walk_vx(double vx, double backward_vx_scale);

class PoseFollower {
 public:
  explicit PoseFollower(const GoToPoseParams& p = {}) : p_(p) {}
  // `target` field frame; its theta is the facing when no ball is known.
  GoToPose step(const world::WorldState& s, const world::Pose2& target);
  // The same with the facing given (field frame, rad), whatever the ball.
  GoToPose step(const world::WorldState& s, const world::Pose2& target, double facing_rad);

 private:
  // The heading to walk instead of `bearing` (towards a target `dist` away) to pass the nearest
  // known player in the way.
  double avoiding_bearing(const world::WorldState& s, double bearing, double dist) const;

  GoToPoseParams p_;
  bool on_spot_ = false;  // the arrive/leave hysteresis
};

}  // namespace strider::behaviour
