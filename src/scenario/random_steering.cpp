#include "strider/scenario/random_steering.hpp"

#include <algorithm>
#include <stdexcept>

#include "strider/common/units.hpp"

namespace strider::scenario {

walk::SteeringMessage random_steering_message(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  walk::SteeringMessage m;
  if (u(rng) < 0.1) return m;  // stop
  m.verb = walk::SteeringVerb::Walk;
  m.vx_fraction = -0.3 + 1.3 * u(rng);
  m.vy_fraction = u(rng) < 0.3 ? 2.0 * u(rng) - 1.0 : 0.0;
  m.turn_rate_rad_s = u(rng) < 0.6 ? deg_to_rad(90.0) * (2.0 * u(rng) - 1.0) : 0.0;
  return m;
}

walk::SteeringMessage corner_steering_message(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> corner(-1, 1);
  walk::SteeringMessage m;
  if (u(rng) < 0.1) return m;  // stop
  m.verb = walk::SteeringVerb::Walk;
  m.vx_fraction = corner(rng);
  m.vy_fraction = corner(rng);
  m.turn_rate_rad_s = deg_to_rad(90.0) * corner(rng);
  return m;
}

namespace {
SteeringSegment next_segment(std::mt19937_64& rng, double t0_s, double min_s, double max_s,
                             SteeringDraw draw = random_steering_message) {
  SteeringSegment g;
  g.t0_s = t0_s;
  g.t1_s = t0_s + std::uniform_real_distribution<double>(min_s, max_s)(rng);
  g.message = draw(rng);
  return g;
}
void check_lengths(double min_s, double max_s) {
  if (!(min_s > 0.0 && min_s <= max_s)) throw std::invalid_argument("random steering: need 0 < min_s <= max_s");
}
}  // namespace

RandomSteering::RandomSteering(double min_s, double max_s) : min_s_(min_s), max_s_(max_s) { check_lengths(min_s, max_s); }

void RandomSteering::reset(std::uint64_t seed, SteeringDraw draw) {
  rng_.seed(seed);
  draw_ = draw;
  started_ = false;
}

SteeringSegment RandomSteering::next() {
  current_ = next_segment(rng_, started_ ? current_.t1_s : 0.0, min_s_, max_s_, draw_);
  started_ = true;
  return current_;
}

const walk::SteeringMessage& RandomSteering::at(double t_s) {
  if (!started_) next();
  while (t_s >= current_.t1_s) next();
  return current_.message;
}

std::vector<SteeringSegment> random_steering_sequence(std::mt19937_64& rng, double end_s, double min_s, double max_s,
                                                      SteeringDraw draw) {
  check_lengths(min_s, max_s);
  std::vector<SteeringSegment> out;
  for (double t = 0.0; t < end_s;) {
    SteeringSegment g = next_segment(rng, t, min_s, max_s, draw);
    g.t1_s = std::min(end_s, g.t1_s);
    out.push_back(g);
    t = g.t1_s;
  }
  return out;
}

const SteeringSegment& segment_at(std::span<const SteeringSegment> segments, double t_s) {
  if (segments.empty()) throw std::invalid_argument("segment_at: no segments");
  const auto after = std::upper_bound(segments.begin(), segments.end(), t_s,
                                      [](double t, const SteeringSegment& g) { return t < g.t0_s; });
  return after == segments.begin() ? segments.front() : *(after - 1);
}

}  // namespace strider::scenario
