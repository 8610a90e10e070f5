#pragma once
// One kick trial, the chain strider-agent runs (motion::MotionStage over the walk): the robot is
// placed and stands, the ball is put at rest before its kicking foot, the stage plays the kick
// and hands back to the walk, and the ball is watched until it lies still. Used by the `kick`
// scenario and the kick fitness of strider-optimize.

#include "strider/common/joints.hpp"
#include "strider/motion/motion_stage.hpp"
#include "strider/scenario/world.hpp"
#include "strider/walk/walk_engine.hpp"

namespace strider::scenario {

struct KickTrial {
  Side foot = Side::Left;
  // The ball's centre from the kicking foot's centre, in the robot's heading frame (x forward, y
  // left; the right foot's trial mirrors y): the toe is 0.08 m ahead of the foot's centre, the
  // ball's radius 0.042 m.
  double ball_ahead_m = 0.15, ball_inside_m = 0.0;  // inside: towards the other foot
  double before_s = 0.5;   // standing after the walk's start-up, before the ball is placed
  // Walking forward (fraction of the fastest) this long first, then stopped: the ball is placed
  // once the walk stands and the kick asked for every cycle until it begins, as a player kicks.
  double walk_s = 0.0, walk_vx = 0.3;
  double after_s = 4.0;    // after the hand-back to the walk: the ball rolls out, the robot stands
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;  // where the robot is placed
};

struct KickOutcome {
  bool kicked = false;        // the kick motion ran (the stage took the request)
  bool fell = false;          // the motion stage found the robot down
  bool stood = false;         // handed back to the walk and upright to the end
  double distance_m = 0.0;    // the ball's travel from where it was placed to where it lay at the end
  double forward_m = 0.0;     // ... along the robot's heading at the kick
  double direction_rad = 0.0; // the travel's direction from that heading (counter-clockwise +)
  double max_speed_m_s = 0.0; // the ball's fastest, from the truth's positions
  double duration_s = 0.0;    // the kick motion, request to hand-back
};

// Runs one trial on `world` with a fresh copy of `walk` (the engine as built, in Idle).
KickOutcome run_kick_trial(ScenarioWorld& world, const walk::WalkEngine& walk, const motion::MotionLibrary& motions,
                           const motion::MotionParams& params, const control::JointServoParams& servo,
                           const KickTrial& trial);

}  // namespace strider::scenario
