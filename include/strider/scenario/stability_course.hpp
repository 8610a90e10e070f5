#pragma once
// The course of the stability scenario (paper, section 8.3, the stability optimisation scenario
// and its figure): the robot starts at a random point of a square of side 2 m around the field's
// centre with a random heading and walks forward with the walk's tuned command (the GA's X, Y and
// alpha, planning::forward_command; a walk without one takes the full step); when it is outside the
// square and does not face the square's centre (within 15 deg) it turns at a random rate
// |alpha_dot| in [30, 60] deg/s, in either direction, until it faces the centre or is back inside.
// The stability scenario (src/scenario/scenarios/stability.cpp) and the PPO trainer's
// environment (train/stability_env) run it, so both see the same course.
//
// Turn rate to step angle: the footstep planner turns by alpha per two steps
// (footstep_planner.hpp), so alpha = rate * 2 * step_period_s; the walk's forward alpha plus
// this is clamped to the planner's max_step_angle_rad.

#include <cstdint>
#include <random>

#include "strider/common/units.hpp"
#include "strider/planning/footstep_planner.hpp"
#include "strider/planning/walk_params.hpp"
#include "strider/scenario/world.hpp"

namespace strider::scenario {

struct StabilityCourseParams {
  double half_side_m = 1.0;                           // inside: |x|, |y| <= half_side_m (field frame)
  double facing_tolerance_rad = deg_to_rad(15.0);     // facing: |heading error| < this
  double min_turn_rate_rad_s = deg_to_rad(30.0);
  double max_turn_rate_rad_s = deg_to_rad(60.0);
  planning::WalkCommand forward;    // the walk's forward command (planning::forward_command)
  double max_step_angle_rad = 0.0;  // the footstep planner's bound on alpha
  double step_period_s = 0.0;       // single + double support
};

// The paper's course for a walk: the walk's forward command ("walking forward with the best
// parameters found" by the GA: a tuned walk's own X, Y and alpha; else the full step), the
// planner's alpha bound and the step period.
StabilityCourseParams stability_course_params(const planning::WalkPlannerParams& planners);

// Where a stability episode ends, in the scenario and in the trainer alike: the torso centre
// below kStabilityEndHeight_m (the paper's end), or joints under the server's self-collision
// freeze (GroundTruth::frozen_joints; in practice the feet of a turning step overlap, the legs
// stay frozen as long as they do, and a robot standing frozen would collect eq. (11)'s alive
// bonus to the cap). Whether the walk's Emergency ends it too is each caller's option.
inline constexpr double kStabilityEndHeight_m = 0.3;
inline bool stability_fell(const GroundTruth& t) { return t.world_p_torso_m.z() < kStabilityEndHeight_m; }
inline bool stability_frozen(const GroundTruth& t) { return t.frozen_joints > 0; }

// Start pose on the field: torso ground point and heading (0 faces +x).
struct CourseStart {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;
};

class StabilityCourse {
 public:
  explicit StabilityCourse(const StabilityCourseParams& params);
  explicit StabilityCourse(const planning::WalkPlannerParams& planners)
      : StabilityCourse(stability_course_params(planners)) {}

  // A new episode: seeds the course's random generator with `seed` and draws, in this order,
  // x and y uniform in the square and the heading uniform in [-pi, pi). Not turning.
  CourseStart reset(std::uint64_t seed);

  // The walk command for the next cycle from the ground truth now (torso position and heading).
  // Starts a turn (drawing |rate| uniform in [min, max] and then its direction, +-1 with equal
  // probability) when outside the square and not facing its centre; a turn ends once the robot
  // faces the centre or is inside again. Always walks the forward command; a turn adds its
  // alpha to the command's, clamped to +-max_step_angle_rad.
  planning::WalkCommand command(const GroundTruth& truth);

  bool turning() const { return turning_; }
  // The current (or last) turn's own alpha, rate * 2 * step_period_s: before the forward
  // command's alpha is added and the sum clamped.
  double turn_step_angle_rad() const { return alpha_rad_; }
  bool outside(double x_m, double y_m) const;
  bool facing_centre(double x_m, double y_m, double yaw_rad) const;
  const StabilityCourseParams& params() const { return params_; }

 private:
  StabilityCourseParams params_;
  std::mt19937_64 rng_;
  bool turning_ = false;
  double alpha_rad_ = 0.0;
};

}  // namespace strider::scenario
