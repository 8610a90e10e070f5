#include "walk_flag.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

#include "strider/common/units.hpp"

namespace strider::agent {

namespace {

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

bool is_separator(char c) { return c == ' ' || c == '\t' || c == ','; }

// Checks |value| <= limit (both in the flag's unit; the relative slack absorbs the round trip of
// a limit through radians, so "--walk 0 0 20" passes a 20 deg limit).
void check_range(std::string_view field, double value, double limit, std::string_view unit, std::string_view key,
                 std::string_view walk_file) {
  if (std::abs(value) <= limit * (1.0 + 1e-12)) return;
  throw UsageError("--walk " + std::string(field) + " = " + number_text(value) + " " + std::string(unit) +
                   " is outside [" + number_text(-limit) + ", " + number_text(limit) + "] " + std::string(unit) +
                   " (walk.footstep." + std::string(key) + " in " + std::string(walk_file) + ")");
}

}  // namespace

planning::WalkCommand parse_walk_flag(std::string_view text, const planning::FootstepParams& limits,
                                      std::string_view walk_file) {
  const auto usage = [&text]() {
    return UsageError("--walk takes three numbers X Y ALPHA_DEG (m, m, deg), got '" + std::string(text) + "'");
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
  check_range("X", v[0], limits.max_step_length_m, "m", "max_step_length_m", walk_file);
  check_range("Y", v[1], limits.max_step_width_m, "m", "max_step_width_m", walk_file);
  check_range("ALPHA_DEG", v[2], rad_to_deg(limits.max_step_angle_rad), "deg", "max_step_angle_deg", walk_file);
  return {v[0], v[1], deg_to_rad(v[2])};
}

}  // namespace strider::agent
