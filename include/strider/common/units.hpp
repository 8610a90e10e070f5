#pragma once
// Units. Inside Strider everything is SI (m, s, kg, rad, N); SimSpark's degrees appear only at
// the protocol boundary (protocol/ and sim/'s wire writers), converted with these functions.

#include <algorithm>
#include <cmath>
#include <numbers>

namespace strider {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kGravity_m_s2 = 9.81;  // SimSpark's gravity, (0, 0, -9.81)
inline constexpr double kCycle_s = 0.02;       // one SimSpark cycle (one ODE step)

constexpr double deg_to_rad(double deg) { return deg * (kPi / 180.0); }
constexpr double rad_to_deg(double rad) { return rad * (180.0 / kPi); }

// A duration rounded to whole cycles, at least one: the walk samples its plan once a cycle, so
// a phase of whole cycles starts every step at the same point between two samples.
inline double whole_cycles_s(double s) { return std::max(1.0, std::round(s / kCycle_s)) * kCycle_s; }

// An angle wrapped into [-pi, pi].
inline double wrap_angle(double a) { return std::remainder(a, 2.0 * kPi); }

}  // namespace strider
