#pragma once
// strider-agent's session with a server: connect, create the robot (scene), init, then every
// cycle decode the perception, run the tick, beam in BeforeKickOff, and answer. Everything the
// cycle needs is allocated before the first perception.

#include <cstdint>
#include <optional>
#include <stdexcept>

#include "agent_config.hpp"
#include "strider/control/joint_servo.hpp"

namespace strider::agent {

// A failure that ends the session other than a network error (net::NetError): one line.
class AgentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SessionLimits {
  std::optional<std::int64_t> cycles;  // stop cleanly after this many answered perceptions
  std::optional<double> seconds;       // stop cleanly after this much server time
};

struct SessionSummary {
  std::int64_t cycles = 0;            // perceptions answered
  std::int64_t decode_failures = 0;   // perceptions that did not decode (answered without commands)
  std::size_t frames_skipped = 0;     // older perceptions dropped by keep_newest
  // The last decoded perception, to tell at a glance whether the robot ended up standing:
  double torso_tilt_rad = 0.0;   // angle between the torso's z axis and the measured gravity (ACC)
  double foot_force_z_n = 0.0;   // vertical contact force summed over the feet and toes
};

// Runs until a limit is reached (returns) or the connection fails (throws net::NetError) or a
// message cannot be written (throws AgentError).
SessionSummary run_session(const AgentConfig& config, const PostureParams& posture,
                           const control::JointServoLimits& limits, const SessionLimits& stop);

}  // namespace strider::agent
