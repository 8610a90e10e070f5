#include "strider/agent/walk_flag.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

#include "strider/common/units.hpp"
#include "strider/planning/walk_params.hpp"

namespace strider::agent {

namespace {

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

bool is_separator(char c) { return c == ' ' || c == '\t' || c == ','; }

void check_range(std::string_view field, double value, double limit, std::string_view unit, const std::string& why) {
  // The relative slack absorbs a limit's round trip through other units.
  if (std::abs(value) <= limit * (1.0 + 1e-12)) return;
  throw UsageError("--walk " + std::string(field) + " = " + number_text(value) + (unit.empty() ? "" : " ") +
                   std::string(unit) + " is outside [" + number_text(-limit) + ", " + number_text(limit) + "]" +
                   (unit.empty() ? "" : " ") + std::string(unit) + why);
}

}  // namespace

walk::SteeringMessage parse_walk_flag(std::string_view text, const planning::FootstepParams& limits,
                                      double step_period_s, std::string_view walk_file) {
  const auto usage = [&text]() {
    return UsageError("--walk takes three numbers VX VY TURN_RATE (fractions of the fastest forward and sideways "
                      "speed, rad/s), got '" + std::string(text) + "'");
  };
  std::array<double, 3> v{};
  std::size_t count = 0;
  std::size_t i = 0;
  for (;;) {
    while (i < text.size() && is_separator(text[i])) ++i;
    if (i == text.size()) break;
    if (count == v.size()) throw usage();
    std::size_t begin = i;
    if (text[begin] == '+') ++begin;  // from_chars takes no leading '+'
    const auto [end, ec] = std::from_chars(text.data() + begin, text.data() + text.size(), v[count]);
    if (ec != std::errc() || !std::isfinite(v[count])) throw usage();
    i = static_cast<std::size_t>(end - text.data());
    if (i < text.size() && !is_separator(text[i])) throw usage();
    ++count;
  }
  if (count != v.size()) throw usage();
  check_range("VX", v[0], 1.0, "", "");
  check_range("VY", v[1], 1.0, "", "");
  char why[160];
  std::snprintf(why, sizeof why, " (walk.footstep.max_step_angle_deg = %g deg every 2 steps of %.3g s in ",
                rad_to_deg(limits.max_step_angle_rad), step_period_s);
  check_range("TURN_RATE", v[2], planning::turn_rate_for_step_angle(limits.max_step_angle_rad, step_period_s), "rad/s",
              why + std::string(walk_file) + ")");
  walk::SteeringMessage m;
  m.verb = walk::SteeringVerb::Walk;
  m.vx_fraction = v[0];
  m.vy_fraction = v[1];
  m.turn_rate_rad_s = v[2];
  return m;
}

}  // namespace strider::agent
