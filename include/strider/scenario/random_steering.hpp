#pragma once
// Random steering: sequences of the agent's UDP steering messages (walk/steering.hpp) from the
// walk's whole range, as an operator's or a behaviour's commands come. The command-tracking
// scenario measures the walk on them and the trainer's command episodes (train/stability_env)
// train on them, so both draw from the same distribution.

#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "strider/walk/steering.hpp"

namespace strider::scenario {

// A message: a stop one time in ten, else VX uniform in [-0.3, 1], VY uniform in [-1, 1] three
// times in ten (else 0), a turn rate uniform up to 90 deg/s either way six times in ten (else 0).
walk::SteeringMessage random_steering_message(std::mt19937_64& rng);

// The hardest changes of command: a stop one time in ten, else VX, VY each one of -1, 0, 1 and the
// turn rate one of -90, 0, +90 deg/s, uniformly (the range's 27 corners, edge middles and centre).
walk::SteeringMessage corner_steering_message(std::mt19937_64& rng);

// One message held over [t0_s, t1_s) of an episode.
struct SteeringSegment {
  double t0_s = 0.0;
  double t1_s = 0.0;
  walk::SteeringMessage message;
};

// How a segment's message is drawn: random_steering_message or corner_steering_message.
using SteeringDraw = walk::SteeringMessage (*)(std::mt19937_64&);

// An endless random sequence: each next() segment starts where the last ended and lasts a time
// uniform in [min_s, max_s]; draws the length, then the message (from `draw` since the last reset).
class RandomSteering {
 public:
  RandomSteering(double min_s, double max_s);
  void reset(std::uint64_t seed, SteeringDraw draw = random_steering_message);  // the next segment starts at 0
  SteeringSegment next();
  // The message in force at t_s (t_s not decreasing between calls since reset).
  const walk::SteeringMessage& at(double t_s);

 private:
  double min_s_, max_s_;
  std::mt19937_64 rng_;
  SteeringDraw draw_ = random_steering_message;
  SteeringSegment current_;
  bool started_ = false;
};

// Segments covering [0, end_s), each lasting a time uniform in [min_s, max_s] (the last one cut
// at end_s), each with a message from `draw` (random_steering_message unless said). Draws the
// length, then the message.
std::vector<SteeringSegment> random_steering_sequence(std::mt19937_64& rng, double end_s, double min_s, double max_s,
                                                      SteeringDraw draw = random_steering_message);

// The segment in force at time t_s: the last one with t0_s <= t_s (the first before it).
const SteeringSegment& segment_at(std::span<const SteeringSegment> segments, double t_s);

}  // namespace strider::scenario
