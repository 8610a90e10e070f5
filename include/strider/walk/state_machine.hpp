#pragma once
// The walk's state machine (paper, section 7): Idle -> Initialize -> SingleSupport <->
// DoubleSupport -> Idle, each transition triggered by the timer of its state, plus an emergency
// transition driven by the controller's state.
//
//   Idle           standing; waits for a walk request. Walk requested -> Initialize.
//   Initialize     the COM shifts over the first support foot for initialize_s. Timer ->
//                  SingleSupport if walking is still requested, else -> Idle.
//   SingleSupport  one step of single_support_s; `support` is the stance foot. Timer ->
//                  DoubleSupport if double_support_s > 0; else, if walking is requested, a new
//                  SingleSupport on the other foot, otherwise -> Idle.
//   DoubleSupport  double_support_s with both feet down, the ZMP moving to the next support foot
//                  (eq. 7). Timer -> SingleSupport on the other foot if walking is requested,
//                  else -> Idle.
//   Emergency      see below.
// A stop request is honoured only at the end of the current state: a step is never cut short.
//
// Emergency trigger, checked every cycle in every state but Emergency (the first that holds
// is recorded as the cause):
//   TorsoTilt          torso_tilt_rad  >  max_torso_tilt_rad     (estimated torso tilt: angle
//                                                                  between torso z and vertical)
//   ComOutsideSupport  com_outside_support_m  >  max_com_outside_support_m   (signed distance
//                      of the estimated COM's ground projection outside the support polygon:
//                      the hull of both soles, the swinging one at its landing place in
//                      SingleSupport; see support_polygon.hpp)
//   ControllerError    controller_error_m  >  max_controller_error_m   (norm of the LQG's
//                      estimated COM state minus its reference, x and y)
// What the robot then does (the walk tick carries it out): it stops stepping (a swing foot is put
// down where it is), keeps both feet where they are, centres the COM over the middle of the
// feet and lowers it by the emergency crouch depth, arms at their posture, the LQG's integral
// state reset. It leaves Emergency for Idle once at least crouch_time_s has passed and the
// robot has been settled for settle_time_s without a break: torso_tilt_rad < settle_tilt_rad,
// torso_rate_rad_s < settle_rate_rad_s and the COM inside the support polygon
// (com_outside_support_m <= 0). From Idle a still-present walk request starts again.

#include <cstdint>
#include <limits>
#include <string_view>

#include "strider/common/joints.hpp"

namespace strider::walk {

enum class WalkState : std::uint8_t { Idle, Initialize, SingleSupport, DoubleSupport, Emergency };

enum class EmergencyCause : std::uint8_t { None, TorsoTilt, ComOutsideSupport, ControllerError };

std::string_view state_name(WalkState s);
std::string_view cause_name(EmergencyCause c);

struct PhaseTimings {
  double single_support_s = 0.2;  // > 0 (the paper's omnidirectional walk: 0.2 s)
  double double_support_s = 0.0;  // >= 0 (the paper: 0)
  double initialize_s = 0.4;      // > 0
};

struct EmergencyLimits {
  bool enabled = true;  // false: the trigger never holds (the stability trainer's walk, where the
                        // episode ends at the fall instead)
  double max_torso_tilt_rad = 0.5;
  double max_com_outside_support_m = 0.03;
  double max_controller_error_m = 0.1;
  double settle_tilt_rad = 0.15;
  double settle_rate_rad_s = 0.5;
  double settle_time_s = 0.5;
  double crouch_time_s = 0.4;
};

// What the estimator and the controller say about the robot's balance this cycle.
struct SafetySignals {
  double torso_tilt_rad = 0.0;
  double torso_rate_rad_s = 0.0;  // norm of the torso's angular velocity
  double com_outside_support_m = -std::numeric_limits<double>::infinity();
  double controller_error_m = 0.0;
};

struct MachineInput {
  bool walk_requested = false;
  Side first_support = Side::Left;  // read on Idle -> Initialize: the foot the COM moves over
  SafetySignals safety;
};

struct WalkPhase {
  WalkState state = WalkState::Idle;
  Side support = Side::Left;   // stance foot in SingleSupport; the previous one in DoubleSupport;
                               // the first one in Initialize
  double time_s = 0.0;         // time since the state began, in [0, duration_s); Idle and
                               // Emergency (which outlasts its crouch timer) keep counting
  double duration_s = 0.0;     // the state's timer; 0 in Idle; crouch_time_s in Emergency
  bool entered = false;        // true in the first cycle of a state (a new step starts)
  std::uint64_t steps = 0;     // SingleSupport phases begun since construction
  EmergencyCause cause = EmergencyCause::None;  // why the current (or last) Emergency began
};

// The first trigger that holds, or None (always None when the limits are not enabled).
EmergencyCause emergency_cause(const SafetySignals& s, const EmergencyLimits& limits);

class WalkStateMachine {
 public:
  // Throws std::invalid_argument for timings or limits out of range (see the structs).
  WalkStateMachine(const PhaseTimings& timings, const EmergencyLimits& limits);

  // Advances by one cycle of dt_s and returns the phase for this cycle.
  const WalkPhase& step(const MachineInput& in, double dt_s);
  const WalkPhase& phase() const { return phase_; }
  double settled_s() const { return settled_s_; }

 private:
  void enter(WalkState s, double time_s);
  double duration_of(WalkState s) const;

  PhaseTimings timings_;
  EmergencyLimits limits_;
  WalkPhase phase_;
  double settled_s_ = 0.0;
};

}  // namespace strider::walk
