#pragma once
// Steering datagrams: plain-text UDP messages that steer the walk live (an operator, a script or
// a test harness). The parser is pure code (no sockets; fuzzed); net/udp_command.hpp receives the
// datagrams and SteeringInbox keeps the latest good one.
//
// Grammar (one message per datagram; fields separated by spaces or tabs; a trailing "\n" or
// "\r\n" is allowed; nothing else may follow):
//   walk VX VY TURN_RATE [GAME_TIME]
//   stop [GAME_TIME]
//   fall DIRECTION [GAME_TIME]
//   kick FOOT [GAME_TIME]
//   VX, VY     in [-1, 1]: fractions of the largest step forward / to the left
//   TURN_RATE  rad/s, counter-clockwise positive, finite
//   GAME_TIME  s, finite, >= 0: the sender's clock, used only to drop datagrams that arrive out
//              of order (see SteeringInbox)
// Numbers are decimal (std::from_chars syntax, optional leading '+'); inf and nan are refused.
// "stop" is Strider's extension: it asks the walk to finish the current step and stand (Idle).
// "fall" (Strider's too) asks for a deliberate fall, DIRECTION one of front, back, left, right:
// get-up trials (motion/motion_stage.hpp). It is an event, not a walk request: the inbox hands it
// out once (take_fall) and the held walk request stays as it was.
// "kick" (Strider's too) asks for a kick with FOOT, left or right: the walk stops, and once it
// stands the kick plays (motion/motion_stage.hpp); an event like "fall" (take_kick).

#include <cstdint>
#include <optional>
#include <string_view>

#include "strider/common/joints.hpp"

namespace strider::walk {

enum class SteeringVerb : std::uint8_t { Walk, Stop, Fall, Kick };
enum class FallSide : std::uint8_t { Front, Back, Left, Right };

struct SteeringMessage {
  SteeringVerb verb = SteeringVerb::Stop;
  double vx_fraction = 0.0;
  double vy_fraction = 0.0;
  double turn_rate_rad_s = 0.0;
  std::optional<double> game_time_s;
  FallSide fall = FallSide::Front;  // Fall only
  Side kick = Side::Left;           // Kick only: the kicking foot

  friend bool operator==(const SteeringMessage&, const SteeringMessage&) = default;
};

enum class SteeringError : std::uint8_t {
  None,
  Empty,          // nothing but white space
  UnknownVerb,    // the first word is not walk, stop, fall or kick
  BadDirection,   // fall's direction is not front, back, left or right; kick's foot not left or right
  MissingField,   // fewer numbers than the verb needs
  BadNumber,      // a field is not a finite decimal number
  OutOfRange,     // |VX| or |VY| > 1, or GAME_TIME < 0
  TooManyFields,  // more fields than the verb takes
  BadCharacter,   // a control character or NUL inside the datagram
};

struct SteeringParse {
  SteeringError error = SteeringError::None;
  SteeringMessage message;  // meaningful when error == None
  bool ok() const { return error == SteeringError::None; }
};

SteeringParse parse_steering_datagram(std::string_view datagram);

// The latest datagram wins: every well-formed message replaces the held one, except one whose
// GAME_TIME is older than the held message's GAME_TIME (reordered on the way; counted as stale).
// Malformed datagrams are counted and ignored. No allocation.
class SteeringInbox {
 public:
  void receive(std::string_view datagram);

  const std::optional<SteeringMessage>& latest() const { return latest_; }
  // The fall asked for since the last call, if any (a later one replaces an earlier one).
  std::optional<FallSide> take_fall() {
    const std::optional<FallSide> f = fall_;
    fall_.reset();
    return f;
  }
  // The kick asked for since the last call, if any (a later one replaces an earlier one).
  std::optional<Side> take_kick() {
    const std::optional<Side> k = kick_;
    kick_.reset();
    return k;
  }
  std::uint64_t accepted() const { return accepted_; }
  std::uint64_t malformed() const { return malformed_; }
  std::uint64_t stale() const { return stale_; }
  SteeringError last_error() const { return last_error_; }

 private:
  std::optional<SteeringMessage> latest_;
  std::optional<FallSide> fall_;
  std::optional<Side> kick_;
  std::uint64_t accepted_ = 0;
  std::uint64_t malformed_ = 0;
  std::uint64_t stale_ = 0;
  SteeringError last_error_ = SteeringError::None;
};

}  // namespace strider::walk
