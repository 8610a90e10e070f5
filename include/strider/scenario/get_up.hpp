#pragma once
// One get-up trial, the same chain strider-agent runs (motion::MotionStage over the walk): the
// robot is placed, stands (or walks forward) for a while, is knocked over (a push of the torso,
// or the deliberate fall the `fall` steering verb plays), and the motion stage finds it down,
// gets it up and hands it back to the walk. Used by the `get-up` scenario and the get-up
// fitnesses of strider-optimize.

#include <cstdint>
#include <functional>
#include <optional>

#include "strider/motion/motion_stage.hpp"
#include "strider/scenario/scenario.hpp"
#include "strider/scenario/world.hpp"
#include "strider/walk/walk_engine.hpp"

namespace strider::scenario {

struct GetUpTrial {
  motion::FallDirection direction = motion::FallDirection::Front;  // the way it is knocked over
  bool push = true;            // a push of the torso (embedded world only), else the deliberate fall
  double impulse_n_s = 8.0;    // the push
  double before_s = 1.0;       // standing (or walking) before the knock
  bool walking = false;        // walk forward at full speed before the knock (and after the get-up)
  double after_s = 2.0;        // after the hand-back to the walk: it must stay upright this long
  double timeout_s = 15.0;     // from the knock: the trial ends unfinished after this
  double x_m = 0.0, y_m = 0.0, yaw_rad = 0.0;  // where it is placed
  // If set: a fall onto another side ends the trial as soon as it is found (for tuning one get-up).
  motion::LyingOn want = motion::LyingOn::None, or_want = motion::LyingOn::None;
};

struct GetUpOutcome {
  bool fell = false;                 // the motion stage found it down
  motion::LyingOn lying = motion::LyingOn::None;  // how it was first found lying
  bool stood = false;                // the get-up handed back to the walk ...
  bool stayed_up = false;            // ... and the torso stayed upright for after_s
  double time_to_stand_s = 0.0;      // down -> handed back to the walk (when stood)
  std::uint64_t get_ups = 0;         // get-up motions begun
  double progress = 0.0;             // after the fall: the highest COM (over the walk's, 0.26 m) with the torso pointing up, 0..1
  int frozen_cycles = 0;             // cycles with joints under the self-collision freeze
};

// Runs one trial on `world`, with a fresh copy of `walk` (the engine as built, in Idle).
GetUpOutcome run_get_up_trial(ScenarioWorld& world, const walk::WalkEngine& walk, const motion::MotionLibrary& motions,
                              const motion::MotionParams& params, const control::JointServoParams& servo,
                              const GetUpTrial& trial);

// A push may throw the robot onto another side than the one wanted (harder pushes throw it the
// other way): knocks it over until it lies on trial.want (or trial.or_want), at most `attempts`
// times. Attempt k runs on a fresh make_world(seed + 7919 k) with the trial trial_of(k).
struct KnockedOver {
  GetUpOutcome outcome;  // the last attempt's
  int knocks = 0;        // attempts made
};
KnockedOver run_get_up_on_side(const WorldFactory& make_world, std::uint64_t seed, int attempts,
                               const std::function<GetUpTrial(int)>& trial_of, const walk::WalkEngine& walk,
                               const motion::MotionLibrary& motions, const motion::MotionParams& params,
                               const control::JointServoParams& servo);

}  // namespace strider::scenario
