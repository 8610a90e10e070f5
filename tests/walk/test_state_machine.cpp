// Every transition of the walk state machine, the emergency one and the way back to Idle.
#include <gtest/gtest.h>

#include <vector>

#include "strider/walk/state_machine.hpp"

namespace strider::walk {
namespace {

constexpr double kDt = 0.02;

PhaseTimings timings(double ss, double ds, double init) { return {ss, ds, init}; }

EmergencyLimits limits() {
  EmergencyLimits l;
  l.max_torso_tilt_rad = 0.5;
  l.max_com_outside_support_m = 0.03;
  l.max_controller_error_m = 0.06;
  l.settle_tilt_rad = 0.15;
  l.settle_rate_rad_s = 0.5;
  l.settle_time_s = 0.2;   // 10 cycles
  l.crouch_time_s = 0.3;   // 15 cycles
  return l;
}

MachineInput walking(Side first = Side::Left) {
  MachineInput in;
  in.walk_requested = true;
  in.first_support = first;
  in.safety.com_outside_support_m = -0.02;
  return in;
}

MachineInput stopped() {
  MachineInput in = walking();
  in.walk_requested = false;
  return in;
}

// Runs n cycles and returns the states seen.
std::vector<WalkState> run(WalkStateMachine& m, int n, const MachineInput& in) {
  std::vector<WalkState> seen;
  for (int i = 0; i < n; ++i) seen.push_back(m.step(in, kDt).state);
  return seen;
}

// Cycles spent in the current state (counting the one it was entered in) until a transition,
// which may re-enter the same state (a new SingleSupport step).
int count_until_change(WalkStateMachine& m, const MachineInput& in) {
  int n = 0;
  while (!m.step(in, kDt).entered && n < 10000) ++n;
  return n + 1;
}

TEST(WalkStateMachine, IdleWaitsForAWalkRequest) {
  WalkStateMachine m(timings(0.2, 0.0, 0.4), limits());
  for (WalkState s : run(m, 50, stopped())) EXPECT_EQ(s, WalkState::Idle);
  const WalkPhase& p = m.step(walking(Side::Right), kDt);
  EXPECT_EQ(p.state, WalkState::Initialize);
  EXPECT_TRUE(p.entered);
  EXPECT_EQ(p.support, Side::Right);
  EXPECT_EQ(p.time_s, 0.0);
  EXPECT_DOUBLE_EQ(p.duration_s, 0.4);
}

TEST(WalkStateMachine, TimersGiveTheDurations) {
  WalkStateMachine m(timings(0.2, 0.1, 0.4), limits());
  m.step(walking(Side::Left), kDt);
  EXPECT_EQ(count_until_change(m, walking()), 20);  // Initialize: 0.4 s
  EXPECT_EQ(m.phase().state, WalkState::SingleSupport);
  EXPECT_EQ(m.phase().support, Side::Left);
  EXPECT_EQ(m.phase().steps, 1u);
  EXPECT_EQ(count_until_change(m, walking()), 10);  // SingleSupport: 0.2 s
  EXPECT_EQ(m.phase().state, WalkState::DoubleSupport);
  EXPECT_EQ(m.phase().support, Side::Left);         // the stance foot of the step just done
  EXPECT_EQ(count_until_change(m, walking()), 5);   // DoubleSupport: 0.1 s
  EXPECT_EQ(m.phase().state, WalkState::SingleSupport);
  EXPECT_EQ(m.phase().support, Side::Right);        // DoubleSupport -> SingleSupport swaps
  EXPECT_TRUE(m.phase().entered);
  EXPECT_EQ(m.phase().steps, 2u);
}

TEST(WalkStateMachine, ZeroDoubleSupportAlternatesSingleSupports) {
  WalkStateMachine m(timings(0.2, 0.0, 0.1), limits());
  m.step(walking(Side::Right), kDt);
  count_until_change(m, walking());
  Side expected = Side::Right;
  for (int step = 0; step < 6; ++step) {
    ASSERT_EQ(m.phase().state, WalkState::SingleSupport);
    EXPECT_EQ(m.phase().support, expected);
    EXPECT_EQ(count_until_change(m, walking()), 10);
    expected = expected == Side::Left ? Side::Right : Side::Left;
  }
}

TEST(WalkStateMachine, StepPeriodDoesNotDrift) {
  // 0.25 s is 12.5 cycles: the remainder carries, steps take 12 or 13 cycles, 0.25 s on average.
  WalkStateMachine m(timings(0.25, 0.0, 0.1), limits());
  m.step(walking(), kDt);
  count_until_change(m, walking());
  int cycles = 0;
  for (int step = 0; step < 40; ++step) {
    const int n = count_until_change(m, walking());
    EXPECT_TRUE(n == 12 || n == 13) << n;
    cycles += n;
  }
  EXPECT_EQ(cycles, 500);  // 40 * 0.25 s / 0.02 s
}

TEST(WalkStateMachine, StopFinishesTheStepThenIdles) {
  // Without double support: stop in the middle of a step.
  WalkStateMachine m(timings(0.2, 0.0, 0.1), limits());
  m.step(walking(), kDt);
  count_until_change(m, walking());
  run(m, 3, walking());
  const std::vector<WalkState> rest = run(m, 7, stopped());
  for (std::size_t i = 0; i + 1 < rest.size(); ++i) EXPECT_EQ(rest[i], WalkState::SingleSupport);
  EXPECT_EQ(rest.back(), WalkState::Idle);  // cycle 10 of the step: the step is complete

  // With double support: stop lands in Idle after the DoubleSupport.
  WalkStateMachine d(timings(0.2, 0.1, 0.1), limits());
  d.step(walking(), kDt);
  count_until_change(d, walking());
  EXPECT_EQ(count_until_change(d, stopped()), 10);
  EXPECT_EQ(d.phase().state, WalkState::DoubleSupport);
  EXPECT_EQ(count_until_change(d, stopped()), 5);
  EXPECT_EQ(d.phase().state, WalkState::Idle);
}

TEST(WalkStateMachine, StopDuringInitializeReturnsToIdle) {
  WalkStateMachine m(timings(0.2, 0.0, 0.4), limits());
  m.step(walking(), kDt);
  EXPECT_EQ(count_until_change(m, stopped()), 20);
  EXPECT_EQ(m.phase().state, WalkState::Idle);
}

struct Trigger {
  const char* name;
  SafetySignals signals;
  EmergencyCause cause;
};

TEST(WalkStateMachine, EachTriggerEntersEmergencyFromEveryState) {
  const Trigger triggers[] = {
      {"tilt", {0.51, 0.0, -0.02, 0.0}, EmergencyCause::TorsoTilt},
      {"com", {0.0, 0.0, 0.031, 0.0}, EmergencyCause::ComOutsideSupport},
      {"lqg", {0.0, 0.0, -0.02, 0.061}, EmergencyCause::ControllerError},
  };
  // Reach each state, then apply each trigger.
  const std::pair<WalkState, int> reach[] = {
      {WalkState::Idle, 0}, {WalkState::Initialize, 1}, {WalkState::SingleSupport, 8},
      {WalkState::DoubleSupport, 17}};
  for (const Trigger& t : triggers) {
    for (const auto& [state, cycles] : reach) {
      WalkStateMachine m(timings(0.2, 0.1, 0.1), limits());
      run(m, cycles, walking());
      ASSERT_EQ(m.phase().state, state) << state_name(state);
      MachineInput in = walking();
      in.safety = t.signals;
      const WalkPhase& p = m.step(in, kDt);
      EXPECT_EQ(p.state, WalkState::Emergency) << t.name << " from " << state_name(state);
      EXPECT_EQ(p.cause, t.cause) << t.name;
      EXPECT_TRUE(p.entered);
    }
  }
}

TEST(WalkStateMachine, BoundsAreStrict) {
  // Exactly at a bound is still safe.
  const EmergencyLimits l = limits();
  EXPECT_EQ(emergency_cause({0.5, 0.0, 0.03, 0.06}, l), EmergencyCause::None);
  EXPECT_EQ(emergency_cause({0.6, 0.0, 0.1, 0.1}, l), EmergencyCause::TorsoTilt);  // first wins
}

TEST(WalkStateMachine, DisabledLimitsNeverTrigger) {
  EmergencyLimits l = limits();
  l.enabled = false;
  EXPECT_EQ(emergency_cause({3.0, 9.0, 0.3, 1.0}, l), EmergencyCause::None);
  WalkStateMachine m(timings(0.2, 0.0, 0.1), l);
  MachineInput bad = walking();
  bad.safety = {3.0, 9.0, 0.3, 1.0};
  for (int i = 0; i < 50; ++i) EXPECT_NE(m.step(bad, 0.02).state, WalkState::Emergency);
  EXPECT_EQ(m.phase().state == WalkState::SingleSupport || m.phase().state == WalkState::DoubleSupport, true);
  EXPECT_GT(m.phase().steps, 3u);
}

TEST(WalkStateMachine, EmergencyReturnsToIdleOnceSettled) {
  WalkStateMachine m(timings(0.2, 0.0, 0.1), limits());
  run(m, 10, walking());
  MachineInput bad = walking();
  bad.safety.torso_tilt_rad = 0.6;
  m.step(bad, kDt);
  ASSERT_EQ(m.phase().state, WalkState::Emergency);

  // Still tilted (between settle and trigger bounds): stays in Emergency however long.
  MachineInput wobbly = walking();
  wobbly.safety.torso_tilt_rad = 0.3;
  for (WalkState s : run(m, 100, wobbly)) EXPECT_EQ(s, WalkState::Emergency);

  // Settled for 9 cycles, then a break (spinning), then settled again.
  MachineInput calm = walking();
  calm.safety.torso_tilt_rad = 0.05;
  calm.safety.torso_rate_rad_s = 0.1;
  run(m, 9, calm);
  MachineInput spinning = calm;
  spinning.safety.torso_rate_rad_s = 0.8;
  m.step(spinning, kDt);
  EXPECT_EQ(m.settled_s(), 0.0);
  const std::vector<WalkState> seen = run(m, 10, calm);
  for (std::size_t i = 0; i + 1 < seen.size(); ++i) EXPECT_EQ(seen[i], WalkState::Emergency);
  EXPECT_EQ(seen.back(), WalkState::Idle);  // 10 settled cycles = settle_time_s

  // A walk request that is still there starts a new Initialize from Idle.
  EXPECT_EQ(m.step(walking(), kDt).state, WalkState::Initialize);
}

TEST(WalkStateMachine, EmergencyLastsAtLeastTheCrouch) {
  WalkStateMachine m(timings(0.2, 0.0, 0.1), limits());
  MachineInput bad = stopped();
  bad.safety.com_outside_support_m = 0.05;
  m.step(bad, kDt);
  ASSERT_EQ(m.phase().state, WalkState::Emergency);
  MachineInput calm = stopped();
  calm.safety.com_outside_support_m = -0.01;
  // Settled from the first cycle, but the crouch takes 15 cycles (0.3 s).
  EXPECT_EQ(count_until_change(m, calm), 15);
  EXPECT_EQ(m.phase().state, WalkState::Idle);

  // COM outside the polygon (even below the trigger) is not settled.
  WalkStateMachine n(timings(0.2, 0.0, 0.1), limits());
  n.step(bad, kDt);
  MachineInput edge = calm;
  edge.safety.com_outside_support_m = 0.01;
  for (WalkState s : run(n, 50, edge)) EXPECT_EQ(s, WalkState::Emergency);
}

TEST(WalkStateMachine, RejectsBadTimingsAndLimits) {
  EXPECT_THROW(WalkStateMachine(timings(0.0, 0.0, 0.1), limits()), std::invalid_argument);
  EXPECT_THROW(WalkStateMachine(timings(0.2, -0.1, 0.1), limits()), std::invalid_argument);
  EXPECT_THROW(WalkStateMachine(timings(0.2, 0.0, 0.0), limits()), std::invalid_argument);
  EmergencyLimits l = limits();
  l.settle_tilt_rad = 0.6;  // above the trigger: could never settle
  EXPECT_THROW(WalkStateMachine(timings(0.2, 0.0, 0.1), l), std::invalid_argument);
}

}  // namespace
}  // namespace strider::walk
