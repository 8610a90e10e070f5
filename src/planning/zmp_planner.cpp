#include "strider/planning/zmp_planner.hpp"

#include <algorithm>

namespace strider::planning {

Point2 plan_zmp(const ZmpInput& in, const ZmpParams& p) {
  // eq. (7)
  if (in.t_s < p.single_support_s || !(p.double_support_s > 0.0)) return in.support;
  const double s = std::min(1.0, (in.t_s - p.single_support_s) / p.double_support_s);
  return Point2{in.support.x_m + (in.next.x_m - in.support.x_m) * s,
                in.support.y_m + (in.next.y_m - in.support.y_m) * s};
}

}  // namespace strider::planning
