#include "strider/world/field.hpp"

#include <cmath>

#include "strider/common/units.hpp"

namespace strider::world {

const std::array<FieldLine, kFieldLineCount>& field_lines() {
  static const std::array<FieldLine, kFieldLineCount> lines = [] {
    constexpr double hl = kFieldLength_m / 2.0;
    constexpr double hw = kFieldWidth_m / 2.0;
    constexpr double px = hl - kPenaltyLength_m;
    constexpr double pw = kPenaltyAreaWidth_m / 2.0;
    std::array<FieldLine, kFieldLineCount> l{};
    auto seg = [](double x0, double y0, double x1, double y1) {
      return FieldLine{{x0, y0, 0.0}, {x1, y1, 0.0}};
    };
    std::size_t i = 0;
    l[i++] = seg(0, -hw, 0, hw);     // centre line
    l[i++] = seg(hl, -hw, hl, hw);   // goal lines
    l[i++] = seg(-hl, -hw, -hl, hw);
    l[i++] = seg(hl, hw, -hl, hw);   // side lines
    l[i++] = seg(hl, -hw, -hl, -hw);
    l[i++] = seg(px, pw, px, -pw);   // right penalty area
    l[i++] = seg(px, pw, hl, pw);
    l[i++] = seg(px, -pw, hl, -pw);
    l[i++] = seg(-px, pw, -px, -pw);  // left penalty area
    l[i++] = seg(-px, pw, -hl, pw);
    l[i++] = seg(-px, -pw, -hl, -pw);
    // Centre circle: ten chords between the points at 0, 36, ..., 324 deg.
    for (int k = 0; k < 10; ++k) {
      const double a0 = deg_to_rad(36.0 * k);
      const double a1 = deg_to_rad(36.0 * ((k + 1) % 10));
      const double r = kCentreCircleRadius_m;
      l[i++] = seg(r * std::cos(a0), r * std::sin(a0), r * std::cos(a1), r * std::sin(a1));
    }
    return l;
  }();
  return lines;
}

}  // namespace strider::world
