#pragma once
// What teammates tell each other over (say ...): each player's claim on the ball, so that one of
// them goes to it and the others do not. The server lets a robot hear at most one teammate every
// other cycle (agentstate.cpp: hear capacity 2, decay 2, increment 1), so the team speaks in
// turns: the game clock's 40 ms slots go round the numbers 1..11, and a player says its claim in
// its own slot (every 0.44 s).
//
// A claim, at most 20 say characters: "S<unum>c<cost>[b<x>,<y>]"
//   unum   1..11
//   cost   the time the player reckons it needs to reach the ball and play it, in 0.1 s, 0..999
//          (999: it cannot: down, lost, or no ball seen)
//   x, y   where it sees the ball, field frame, decimetres (absent when it knows no ball)
// Pure and allocation-free.

#include <optional>
#include <string_view>

#include <Eigen/Core>

#include "strider/protocol/effector_command.hpp"

namespace strider::behaviour {

inline constexpr double kMaxClaimCost_s = 99.9;

struct BallClaim {
  int unum = 0;
  double cost_s = kMaxClaimCost_s;
  std::optional<Eigen::Vector2d> ball_m;  // field frame
};

// The say text of a claim (cost clamped to [0, 99.9] s, the ball to the field's +-32.7 m); nullopt
// for a number outside 1..11.
std::optional<protocol::SayText> encode_claim(const BallClaim& claim);
// A claim from a heard text; nullopt for anything else (another team's talk, a garbled text).
std::optional<BallClaim> decode_claim(std::string_view text);

// Whether game time t falls in the slot of player `unum` (40 ms slots, numbers 1..11 in turn).
bool is_say_slot(double game_time_s, int unum);

}  // namespace strider::behaviour
