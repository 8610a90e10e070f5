// turn: constant turn rates at three forward speeds, the achieved rate against the commanded
// one, falls; table turn.csv.
#include "scenarios/scenarios.hpp"

#include <array>
#include <limits>
#include <span>

#include "scenarios/runner.hpp"

namespace strider::scenario::detail {

namespace {

// Constant turn rates, each at three forward speeds (the walk's forward command, half of it,
// in place): one trial an episode.
constexpr std::array<double, 5> kTurnRates_deg_s{15, 30, 45, 60, 90};
constexpr std::array<double, 3> kTurnForward{1.0, 0.5, 0.0};
constexpr double kTurnLead_s = 2.0;   // straight (or standing in place) before the turn
constexpr double kTurnHold_s = 10.0;  // the turn
constexpr double kTurnSkip_s = 2.0;   // the command filter's and the gait's transition, not measured

static_assert(kTurnTrials == kTurnForward.size() * kTurnRates_deg_s.size() * 2);

struct TurnEpisode {
  RunLog log;
  double forward_fraction = 0, cmd_rate_rad_s = 0, achieved_rate_rad_s = 0, forward_m_s = 0;
  double covered_s = 0;
  Incidents incidents;
};

}  // namespace

ScenarioResult run_turn(const WorldFactory& make_world, const RunOptions& o, int episodes) {
  const double s = o.time_scale;
  const double lead_s = kTurnLead_s * s, hold_s = kTurnHold_s * s, skip_s = std::min(kTurnSkip_s, 0.25 * hold_s);
  const WalkCommand forward = planning::forward_command(o.walk.walk.planners);
  const double max_alpha = o.walk.walk.planners.footsteps.max_step_angle_rad;
  const int n = std::min(episodes, kTurnTrials);
  auto eps = run_episodes<TurnEpisode>(n, o, "turn", [&](int e) {
    TurnEpisode r;
    const auto k = static_cast<std::size_t>(e);
    r.forward_fraction = kTurnForward[k / (2 * kTurnRates_deg_s.size())];
    r.cmd_rate_rad_s = deg_to_rad(kTurnRates_deg_s[(k / 2) % kTurnRates_deg_s.size()]) * (k % 2 == 0 ? 1.0 : -1.0);
    // The walk's own straight command scaled (a tuned file's trims scale with it), plus the turn.
    WalkCommand straight{forward.step_length_m * r.forward_fraction, forward.step_width_m * r.forward_fraction,
                         forward.step_angle_rad * r.forward_fraction};
    const WalkCommand turning =
        planning::with_turn(straight, planning::step_angle_for_turn_rate(r.cmd_rate_rad_s, step_period(o)), max_alpha);
    auto world = make_world(episode_seed(o, e));
    Episode ep(*world, o.walk, o.policy, e, cycles_for(lead_s + hold_s));
    ep.start(0.0, 0.0, 0.0);
    while (ep.time_s() < lead_s + hold_s - 1e-9)
      if (ep.cycle(ep.time_s() < lead_s ? straight : turning, true)) break;
    const auto& rows = ep.log().rows();
    r.incidents = incidents_of(rows);
    const Velocity a = achieved_velocity(std::span<const CycleRow>(rows.data(), r.incidents.first_fall),
                                         lead_s + skip_s, lead_s + hold_s);
    r.achieved_rate_rad_s = a.yaw_rate_rad_s;
    r.forward_m_s = a.forward_m_s;
    r.covered_s = a.duration_s;
    r.log = std::move(ep.log());
    return r;
  });
  ScenarioResult res;
  res.name = "turn";
  Table t{"turn",
          {"forward_fraction", "cmd_rate_deg_s", "achieved_rate_deg_s", "ratio", "forward_m_s", "covered_s", "fell",
           "fall_time_s", "emergencies"},
          {}};
  res.summary.push_back(line("%-8s %9s %10s %7s %9s %9s %4s  %s", "forward", "cmd deg/s", "got deg/s", "ratio", "fwd m/s",
                             "measured", "emrg", "fall"));
  int falls = 0, in_band = 0, measured = 0, emergencies = 0;
  double ratio_min = std::numeric_limits<double>::infinity(), ratio_max = -ratio_min;
  for (const TurnEpisode& r : eps) {
    const Incidents& i = r.incidents;
    const double ratio = r.achieved_rate_rad_s / r.cmd_rate_rad_s;
    falls += i.fell ? 1 : 0;
    emergencies += i.emergencies;
    if (r.covered_s > 0.0) {
      ++measured;
      in_band += ratio >= 0.9 && ratio <= 1.1 ? 1 : 0;
      ratio_min = std::min(ratio_min, ratio);
      ratio_max = std::max(ratio_max, ratio);
    }
    t.rows.push_back({r.forward_fraction, rad_to_deg(r.cmd_rate_rad_s), rad_to_deg(r.achieved_rate_rad_s),
                      r.covered_s > 0.0 ? ratio : std::numeric_limits<double>::quiet_NaN(), r.forward_m_s, r.covered_s,
                      i.fell ? 1.0 : 0.0, i.fall_time_s, static_cast<double>(i.emergencies)});
    res.summary.push_back(line("%-8.2f %9.1f %10.1f %7.2f %9.3f %8.1fs %4d  %s", r.forward_fraction,
                               rad_to_deg(r.cmd_rate_rad_s), rad_to_deg(r.achieved_rate_rad_s), r.covered_s > 0.0 ? ratio : 0.0,
                               r.forward_m_s, r.covered_s, i.emergencies,
                               i.fell ? line("fell at %.1f s", i.fall_time_s).c_str() : "-"));
  }
  res.summary.push_back(line("%d trials: %d falls, %d emergencies; achieved/commanded rate within 0.9-1.1 in %d of %d "
                             "measured, range %.2f to %.2f",
                             n, falls, emergencies, in_band, measured, measured ? ratio_min : 0.0, measured ? ratio_max : 0.0));
  res.metrics.push_back({"trials", static_cast<double>(n), ""});
  res.metrics.push_back({"falls", static_cast<double>(falls), ""});
  res.metrics.push_back({"emergencies", static_cast<double>(emergencies), ""});
  res.metrics.push_back({"in_band", static_cast<double>(in_band), ""});
  res.metrics.push_back({"ratio_min", measured ? ratio_min : 0.0, ""});
  res.metrics.push_back({"ratio_max", measured ? ratio_max : 0.0, ""});
  res.tables.push_back(std::move(t));
  res.log = take_logged_episode(eps, o);
  return res;
}

}  // namespace strider::scenario::detail
