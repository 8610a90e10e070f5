#include "strider/walk/state_machine.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace strider::walk {

namespace {
// Timers compare with this slack so that N cycles of dt reach N * dt despite rounding.
constexpr double kTimerSlack_s = 1e-9;

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("WalkStateMachine: ") + what);
}
}  // namespace

std::string_view state_name(WalkState s) {
  switch (s) {
    case WalkState::Idle: return "Idle";
    case WalkState::Initialize: return "Initialize";
    case WalkState::SingleSupport: return "SingleSupport";
    case WalkState::DoubleSupport: return "DoubleSupport";
    case WalkState::Emergency: return "Emergency";
  }
  return "unknown";
}

std::string_view cause_name(EmergencyCause c) {
  switch (c) {
    case EmergencyCause::None: return "none";
    case EmergencyCause::TorsoTilt: return "torso tilt";
    case EmergencyCause::ComOutsideSupport: return "COM outside support";
    case EmergencyCause::ControllerError: return "controller error";
  }
  return "unknown";
}

EmergencyCause emergency_cause(const SafetySignals& s, const EmergencyLimits& limits) {
  if (!limits.enabled) return EmergencyCause::None;
  if (s.torso_tilt_rad > limits.max_torso_tilt_rad) return EmergencyCause::TorsoTilt;
  if (s.com_outside_support_m > limits.max_com_outside_support_m) return EmergencyCause::ComOutsideSupport;
  if (s.controller_error_m > limits.max_controller_error_m) return EmergencyCause::ControllerError;
  return EmergencyCause::None;
}

WalkStateMachine::WalkStateMachine(const PhaseTimings& timings, const EmergencyLimits& limits)
    : timings_(timings), limits_(limits) {
  require(timings.single_support_s > 0.0 && std::isfinite(timings.single_support_s), "single_support_s must be > 0");
  require(timings.double_support_s >= 0.0 && std::isfinite(timings.double_support_s), "double_support_s must be >= 0");
  require(timings.initialize_s > 0.0 && std::isfinite(timings.initialize_s), "initialize_s must be > 0");
  require(limits.max_torso_tilt_rad > limits.settle_tilt_rad && limits.settle_tilt_rad > 0.0,
          "need 0 < settle_tilt_rad < max_torso_tilt_rad");
  require(limits.max_com_outside_support_m >= 0.0, "max_com_outside_support_m must be >= 0");
  require(limits.max_controller_error_m > 0.0, "max_controller_error_m must be > 0");
  require(limits.settle_rate_rad_s > 0.0, "settle_rate_rad_s must be > 0");
  require(limits.settle_time_s >= 0.0 && limits.crouch_time_s >= 0.0, "settle and crouch times must be >= 0");
}

double WalkStateMachine::duration_of(WalkState s) const {
  switch (s) {
    case WalkState::Idle: return 0.0;
    case WalkState::Initialize: return timings_.initialize_s;
    case WalkState::SingleSupport: return timings_.single_support_s;
    case WalkState::DoubleSupport: return timings_.double_support_s;
    case WalkState::Emergency: return limits_.crouch_time_s;
  }
  return 0.0;
}

void WalkStateMachine::enter(WalkState s, double time_s) {
  phase_.state = s;
  phase_.time_s = time_s;
  phase_.duration_s = duration_of(s);
  phase_.entered = true;
  if (s == WalkState::SingleSupport) ++phase_.steps;
}

const WalkPhase& WalkStateMachine::step(const MachineInput& in, double dt_s) {
  phase_.entered = false;

  if (phase_.state != WalkState::Emergency) {
    const EmergencyCause cause = emergency_cause(in.safety, limits_);
    if (cause != EmergencyCause::None) {
      phase_.cause = cause;
      settled_s_ = 0.0;
      enter(WalkState::Emergency, 0.0);
      return phase_;
    }
  }

  const double t = phase_.time_s + dt_s;
  const bool timer_done = t >= phase_.duration_s - kTimerSlack_s;
  // The part of this cycle past the timer carries into the next state.
  const double carry = timer_done ? std::max(0.0, t - phase_.duration_s) : 0.0;

  switch (phase_.state) {
    case WalkState::Idle:
      if (in.walk_requested) {
        phase_.support = in.first_support;
        enter(WalkState::Initialize, 0.0);
      }
      return phase_;

    case WalkState::Initialize:
      if (!timer_done) break;
      if (in.walk_requested)
        enter(WalkState::SingleSupport, carry);  // support stays the first support foot
      else
        enter(WalkState::Idle, 0.0);
      return phase_;

    case WalkState::SingleSupport:
      if (!timer_done) break;
      if (timings_.double_support_s > 0.0) {
        enter(WalkState::DoubleSupport, carry);
      } else if (in.walk_requested) {
        phase_.support = other(phase_.support);
        enter(WalkState::SingleSupport, carry);
      } else {
        enter(WalkState::Idle, 0.0);
      }
      return phase_;

    case WalkState::DoubleSupport:
      if (!timer_done) break;
      if (in.walk_requested) {
        phase_.support = other(phase_.support);
        enter(WalkState::SingleSupport, carry);
      } else {
        enter(WalkState::Idle, 0.0);
      }
      return phase_;

    case WalkState::Emergency: {
      const SafetySignals& s = in.safety;
      const bool settled = s.torso_tilt_rad < limits_.settle_tilt_rad &&
                           s.torso_rate_rad_s < limits_.settle_rate_rad_s && s.com_outside_support_m <= 0.0;
      settled_s_ = settled ? settled_s_ + dt_s : 0.0;
      if (timer_done && settled_s_ >= limits_.settle_time_s - kTimerSlack_s) {
        enter(WalkState::Idle, 0.0);
        return phase_;
      }
      phase_.time_s = t;  // Emergency outlasts its crouch timer until settled
      return phase_;
    }
  }
  phase_.time_s = t;
  return phase_;
}

}  // namespace strider::walk
