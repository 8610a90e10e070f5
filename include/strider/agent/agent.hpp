#pragma once
// strider-agent's session with a server: connect, create the robot (scene), init, then every
// cycle decode the perception, run the tick (agent_tick.hpp: steering, walking engine), beam in
// BeforeKickOff, and answer. Everything the cycle needs is allocated before the first perception.

#include <array>
#include <csignal>
#include <cstdint>
#include <optional>
#include <stdexcept>

#include "strider/agent/agent_config.hpp"
#include "strider/agent/agent_tick.hpp"
#include "strider/agent/cycle_log.hpp"
#include "strider/agent/debug_drawing.hpp"
#include "strider/motion/motion_stage.hpp"
#include "strider/walk/state_machine.hpp"

namespace strider::agent {

// A failure that ends the session other than a network error (net::NetError): one line.
class AgentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SessionLimits {
  std::optional<std::int64_t> cycles;  // stop cleanly after this many answered perceptions
  std::optional<double> seconds;       // stop cleanly after this much server time
  // Set (to the signal's number) by a SIGTERM / SIGINT handler: the session finishes the cycle
  // in progress and returns. A connection failure after it is set also ends the session
  // cleanly (the server may be going away too).
  const volatile std::sig_atomic_t* interrupt = nullptr;
};

// The time from a perception's arrival to the answer's send, over a session: a histogram of
// 50 us bins up to 50 ms (fixed size: the cycle allocates nothing).
class ThinkTimes {
 public:
  static constexpr double kBin_s = 50e-6;
  static constexpr std::size_t kBins = 1000;
  void add(double seconds);
  double max_s() const { return max_s_; }
  // The q-quantile (0..1), the upper edge of its bin; 0 without samples.
  double quantile_s(double q) const;

 private:
  std::array<std::int64_t, kBins + 1> bins_{};  // the last one: beyond kBins x kBin_s
  std::int64_t count_ = 0;
  double max_s_ = 0.0;
};

struct SessionSummary {
  std::int64_t cycles = 0;            // perceptions answered
  std::int64_t decode_failures = 0;   // perceptions that did not decode (answered without commands)
  std::size_t frames_skipped = 0;     // older perceptions dropped by keep_newest
  // Sync mode: perceptions read and left unanswered after the init, while the server ran its
  // first cycles without waiting (server.sync_catch_up_s); only the newest was answered.
  std::int64_t sync_passed_over = 0;
  // The last decoded perception, to tell at a glance whether the robot ended up standing:
  double torso_tilt_rad = 0.0;   // angle between the torso's z axis and the measured gravity (ACC)
  double foot_force_z_n = 0.0;   // vertical contact force summed over the feet and toes
  // The walk at the end: its state, the steps begun and the emergencies entered.
  walk::WalkState walk_state = walk::WalkState::Idle;
  std::uint64_t steps = 0;
  std::uint64_t emergencies = 0;
  walk::EmergencyCause last_emergency_cause = walk::EmergencyCause::None;
  double last_emergency_time_s = 0.0;  // server time of its first cycle (when emergencies > 0)
  // The motion stage at the end: what it was doing, the falls it found, the get-ups it began
  // and the hand-backs to the walk (motion/motion_stage.hpp).
  motion::MotionKind motion = motion::MotionKind::Walk;
  std::uint64_t falls = 0;
  std::uint64_t get_ups = 0;
  std::uint64_t stood_up = 0;
  std::optional<int> signal;     // the signal that ended the session, if one did
  std::optional<int> unum;       // the player number the server gave, once it did
  // Cycles the agent did not answer in time, once numbered: the gaps of more than a cycle between
  // consecutive decoded perceptions (in real-time mode the server stepped without an answer;
  // perceptions passed over by keep_newest show as gaps too).
  std::int64_t late_cycles = 0;
  ThinkTimes think;
};

// Runs until a limit is reached (returns) or the connection fails (throws net::NetError) or a
// message cannot be written (throws AgentError).
// `log` (may be null): a row per answered cycle (--log-dir). `drawing` (may be null): RoboViz
// drawings of every answered cycle (--roboviz).
SessionSummary run_session(const AgentConfig& config, AgentTick& tick, const SessionLimits& stop,
                           CycleLog* log = nullptr, DebugDrawing* drawing = nullptr);

}  // namespace strider::agent
