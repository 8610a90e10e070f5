// omni: the paper's omnidirectional run (section 8), falls and achieved velocity per segment
// against the command.
#include "scenarios/scenarios.hpp"

#include <array>
#include <span>

#include "scenarios/runner.hpp"

namespace strider::scenario::detail {

namespace {

struct OmniSegment {
  double t0_s, t1_s, x_m, y_m, alpha_deg;
};
// The paper's omnidirectional run (section 8), ending 10 s after the stop command.
constexpr std::array<OmniSegment, 6> kOmni{{{0, 10, 0, 0, 0},
                                            {10, 20, 0.05, 0, 0},
                                            {20, 30, 0, 0.04, 0},
                                            {30, 40, 0.05, 0.04, 0},
                                            {40, 60, 0.05, 0.04, 10},
                                            {60, 70, 0, 0, 0}}};

}  // namespace

ScenarioResult run_omni(const WorldFactory& make_world, const RunOptions& o, int /*episodes: one run*/) {
  const double s = o.time_scale;
  const double end_s = kOmni.back().t1_s * s;
  ScenarioResult res;
  res.name = "omni";
  auto world = make_world(episode_seed(o, 0));
  Episode ep(*world, o.walk, o.policy, 0, cycles_for(end_s));
  ep.start(0.0, 0.0, 0.0);
  bool fell = false;
  while (ep.time_s() < end_s - 1e-9 && !fell) {
    const double t = ep.time_s();
    const OmniSegment* seg = &kOmni.back();
    for (const auto& g : kOmni)
      if (t >= g.t0_s * s && t < g.t1_s * s) { seg = &g; break; }
    fell = ep.cycle({seg->x_m, seg->y_m, deg_to_rad(seg->alpha_deg)}, true);
  }
  res.log = std::move(ep.log());
  const auto& rows = res.log.rows();
  const Incidents incidents = incidents_of(rows);
  const std::span<const CycleRow> upright(rows.data(), incidents.first_fall);
  res.metrics.push_back({"falls", incidents.fell ? 1.0 : 0.0, ""});
  res.metrics.push_back({"fall_time", incidents.fall_time_s, "s"});
  res.metrics.push_back({"duration", rows.empty() ? 0.0 : rows.back().time_s, "s"});
  res.summary.push_back(incidents.fell ? line("fell at t = %.2f s", incidents.fall_time_s) : std::string("no fall"));
  res.summary.push_back("segment       command (fwd m/s, lat m/s, yaw deg/s)   achieved");
  int i = 0;
  for (const auto& g : kOmni) {
    SegmentResult r;
    r.t0_s = g.t0_s * s;
    r.t1_s = g.t1_s * s;
    r.x_m = g.x_m;
    r.y_m = g.y_m;
    r.alpha_rad = deg_to_rad(g.alpha_deg);
    // The first second of a segment is the command filter's and the gait's transition.
    const double skip = std::min(1.0, 0.25 * (r.t1_s - r.t0_s));
    const Velocity c = commanded_velocity(r.x_m, r.y_m, r.alpha_rad, step_period(o));
    const Velocity a = achieved_velocity(upright, r.t0_s + skip, r.t1_s);
    r.cmd_forward_m_s = c.forward_m_s;
    r.cmd_lateral_m_s = c.lateral_m_s;
    r.cmd_yaw_rate_rad_s = c.yaw_rate_rad_s;
    r.forward_m_s = a.forward_m_s;
    r.lateral_m_s = a.lateral_m_s;
    r.yaw_rate_rad_s = a.yaw_rate_rad_s;
    r.covered_s = a.duration_s;
    const std::string k = "segment" + std::to_string(i++) + "_";
    res.metrics.push_back({k + "forward", r.forward_m_s, "m/s"});
    res.metrics.push_back({k + "lateral", r.lateral_m_s, "m/s"});
    res.metrics.push_back({k + "yaw_rate", r.yaw_rate_rad_s, "rad/s"});
    res.metrics.push_back({k + "covered", r.covered_s, "s"});
    res.summary.push_back(line("%4.1f-%4.1f s   (%6.3f, %6.3f, %6.1f)   (%6.3f, %6.3f, %6.1f) over %.1f s", r.t0_s,
                               r.t1_s, c.forward_m_s, c.lateral_m_s, rad_to_deg(c.yaw_rate_rad_s),
                               a.forward_m_s, a.lateral_m_s, rad_to_deg(a.yaw_rate_rad_s), a.duration_s));
    res.segments.push_back(r);
  }
  return res;
}

}  // namespace strider::scenario::detail
