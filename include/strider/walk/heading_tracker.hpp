#pragma once
// Closed-loop turning: the walk's heading follows the commanded turn rate, measured by the IMU.
//
// The footstep planner turns the feet by the step angle alpha every two steps, relative to the
// support foot (footstep_planner.hpp); the leg IK realises that angle, but the robot turns by
// less: the stance foot slips in yaw under the swinging leg and the closing step lands short of
// parallel (docs/walk_tracking.md has the measurements). The tracker closes the loop:
//
//   psi_ref(t)  = psi_ref(t - dt) + omega_cmd * dt        while stepping; psi_ref = psi otherwise
//   e_k         = wrap(psi_ref - psi) every cycle, |e_k| <= max_error (psi_ref pulled back)
//   e           = mean of e_k over the last pair of steps  at each step start
//   I          += integral_gain * e * T_step              at each step start, |I| <= max_integral
//   alpha       = alpha_cmd + clamp(heading_gain * e + I, +-max_correction)   to the planner
//
// psi is the robot's measured heading: the mean yaw of both soles in the attitude filter's world
// frame (integrated gyro; SimSpark's gyro has no noise and no bias). Within a pair of steps it
// moves as a staircase (the opening step turns one foot, the closing step the other) and the
// soles wobble with the swing; the mean over one pair removes both. The integral absorbs the
// walk's steady loss (a fraction of the commanded turn), the proportional term what a change of
// command or a disturbance leaves. The correction is bounded: a walk that falls when it turns
// harder than it is told is better served by turning less. Pure code, no allocation.

#include <array>
#include <cstddef>

#include "strider/common/params.hpp"

namespace strider::walk {

struct HeadingTrackerParams {
  bool enabled = true;
  double heading_gain = 0.5;          // step angle per rad of heading error (1 = all in one pair)
  double integral_gain_per_s = 1.0;   // step angle per rad of heading error and second
  double max_error_rad = 0.35;        // the reference stays this close to the measurement
  double max_integral_rad = 0.28;     // bound on the integral's share of the step angle
  double max_correction_rad = 0.28;   // bound on the whole correction of the step angle
};

void declare_block(params::Block& block, HeadingTrackerParams& p);

class HeadingTracker {
 public:
  explicit HeadingTracker(const HeadingTrackerParams& params = {}) : params_(params) {}

  // Not stepping: the reference is the measurement and the integral is kept (the walk's loss is
  // the walk's, not the episode's) unless clear_integral.
  void hold(double measured_heading_rad, bool clear_integral = false);
  // One cycle of stepping at the commanded turn rate, with this cycle's measured heading.
  void advance(double turn_rate_rad_s, double measured_heading_rad, double dt_s);
  // At a step start: the step angle for the footstep planner (before its limits), from the
  // command's own alpha; step_s is the step's period (the error is averaged over two of them).
  double step_angle(double commanded_alpha_rad, double step_s, double dt_s);

  double reference_rad() const { return reference_rad_; }
  double error_rad() const { return error_rad_; }
  double integral_rad() const { return integral_rad_; }
  const HeadingTrackerParams& params() const { return params_; }

 private:
  static constexpr std::size_t kWindow = 128;  // cycles: a pair of steps of up to 1.28 s

  HeadingTrackerParams params_;
  double reference_rad_ = 0.0;
  double error_rad_ = 0.0;     // the averaged error of the last step start
  double integral_rad_ = 0.0;
  std::array<double, kWindow> errors_{};  // e_k, ring buffer
  std::size_t next_ = 0;
  std::size_t filled_ = 0;
};

}  // namespace strider::walk
