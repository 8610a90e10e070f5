// stability: the course of stability_course.hpp from random starts until the torso is low, a
// freeze, the time cap (or an emergency); length, speed, eq. (11) return, end rates.
#include "scenarios/scenarios.hpp"

#include "strider/scenario/stability_course.hpp"
#include "strider/walk/state_machine.hpp"

#include "scenarios/runner.hpp"

namespace strider::scenario::detail {

namespace {

// The stability scenario's end rates (metrics.hpp: end_rate): per window of this, and early
// (the first seconds) against late (from a later time to the cap); all times --time-scale.
constexpr double kEndRateBin_s = 10.0;
constexpr double kEndRateEarly_s = 20.0;
constexpr double kEndRateLate_s = 30.0;

// The course's run (its log, start and end) with the figures taken from its log.
struct StabilityEpisode : StabilityRun {
  double length_s = 0, speed_m_s = 0, ret = 0;
  double stepping_s = 0, emergency_s = 0;  // time in the walk's single/double support, Emergency
};

}  // namespace

std::vector<Metric> StabilityFigures::metrics() const {
  return {{"episodes", static_cast<double>(episodes), ""},
          {"time_cap", time_cap_s, "s"},
          {"ended_low", static_cast<double>(ended_low), ""},
          {"ended_emergency", static_cast<double>(ended_emergency), ""},
          {"reached_cap", static_cast<double>(reached_cap), ""},
          {"length_mean", length_s.mean, "s"},
          {"length_sd", length_s.sd, "s"},
          {"speed_mean", speed_m_s.mean, "m/s"},
          {"speed_sd", speed_m_s.sd, "m/s"},
          {"return_mean", ret.mean, ""},
          {"return_sd", ret.sd, ""},
          {"stepping_mean", stepping_s.mean, "s"},
          {"emergency_mean", emergency_s.mean, "s"},
          {"ended_frozen", static_cast<double>(ended_frozen), ""},
          {"end_rate_early", early.rate_per_s, "1/s"},
          {"end_rate_early_until", early_until_s, "s"},
          {"end_rate_late", late.rate_per_s, "1/s"},
          {"end_rate_late_from", late_from_s, "s"}};
}

ScenarioRun<StabilityFigures> run_stability(const WorldFactory& make_world, const RunOptions& o, int episodes) {
  if (!(o.stability_cap_s > 0.0)) throw std::invalid_argument("stability_cap_s must be > 0");
  const double cap_s = o.stability_cap_s * o.time_scale;
  const int n = episodes;
  auto eps = run_episodes<StabilityEpisode>(n, o, "stability", [&](int e) {
    StabilityEpisode r;
    auto world = make_world(episode_seed(o, e));
    static_cast<StabilityRun&>(r) =
        run_stability_course(*world, o.walk, episode_seed(o, e), cap_s, o.stability_end_at_emergency, o.policy, e);
    const auto& rows = r.log.rows();
    r.length_s = rows.empty() ? 0.0 : rows.back().time_s;
    r.speed_m_s = path_length_m(rows) / std::max(r.length_s, kCycle_s);
    r.ret = ppo_return(rows);
    for (const CycleRow& row : rows) {
      r.stepping_s += row.walk_state == static_cast<int>(walk::WalkState::SingleSupport) ||
                              row.walk_state == static_cast<int>(walk::WalkState::DoubleSupport)
                          ? kCycle_s
                          : 0.0;
      r.emergency_s += row.walk_state == static_cast<int>(walk::WalkState::Emergency) ? kCycle_s : 0.0;
    }
    return r;
  });
  ScenarioRun<StabilityFigures> run;
  StabilityFigures& f = run.figures;
  f.episodes = n;
  f.time_cap_s = cap_s;
  f.length_s = mean_sd_of(eps, &StabilityEpisode::length_s);
  f.speed_m_s = mean_sd_of(eps, &StabilityEpisode::speed_m_s);
  f.ret = mean_sd_of(eps, &StabilityEpisode::ret);
  f.ended_low = count_of(eps, &StabilityEpisode::ended_low);
  f.ended_emergency = count_of(eps, &StabilityEpisode::ended_emergency);
  f.ended_frozen = count_of(eps, &StabilityEpisode::ended_frozen);
  f.reached_cap = n - f.ended_low - f.ended_emergency - f.ended_frozen;
  f.stepping_s = mean_sd_of(eps, &StabilityEpisode::stepping_s);
  f.emergency_s = mean_sd_of(eps, &StabilityEpisode::emergency_s);
  // How the ends spread over time: the rate per 10 s window, and in the first 20 s against from
  // 30 s on (a walk that fails at a constant rate has the same rate in both).
  std::vector<EpisodeEnd> ends;
  for (const StabilityEpisode& r : eps) ends.push_back({r.length_s, !r.reached_cap()});
  f.early_until_s = kEndRateEarly_s * o.time_scale;
  f.late_from_s = kEndRateLate_s * o.time_scale;
  f.early = end_rate(ends, 0.0, f.early_until_s);
  f.late = end_rate(ends, f.late_from_s, std::max(cap_s, f.late_from_s));

  ScenarioResult& res = run.result;
  res.name = "stability";
  res.metrics = f.metrics();
  res.summary.push_back(line("%d episodes (cap %.1f s): %d ended with the torso below %.1f m, %d with joints under the "
                             "self-collision freeze, %d reached the cap",
                             n, cap_s, f.ended_low, kStabilityEndHeight_m, f.ended_frozen, f.reached_cap));
  if (o.stability_end_at_emergency)
    res.summary.push_back(line("%d ended where the walk entered its emergency state (as the trainer's episodes do)",
                               f.ended_emergency));
  res.summary.push_back(line("episode length %.2f +- %.2f s, mean speed %.3f +- %.3f m/s, eq. (11) return %.2f +- %.2f",
                             f.length_s.mean, f.length_s.sd, f.speed_m_s.mean, f.speed_m_s.sd, f.ret.mean, f.ret.sd));
  res.summary.push_back(line("per episode the walk stepped %.2f s and stood in its emergency state %.2f s on average",
                             f.stepping_s.mean, f.emergency_s.mean));
  Table table{"episodes",
              {"episode", "seed", "start_x_m", "start_y_m", "start_yaw_rad", "length_s", "speed_m_s", "return",
               "ended_low", "ended_emergency", "ended_frozen", "reached_cap", "stepping_s", "emergency_s"},
              {}};
  for (std::size_t e = 0; e < eps.size(); ++e) {
    const StabilityEpisode& r = eps[e];
    table.rows.push_back({static_cast<double>(e), static_cast<double>(episode_seed(o, static_cast<int>(e))),
                          r.start.x_m, r.start.y_m, r.start.yaw_rad, r.length_s, r.speed_m_s, r.ret,
                          r.ended_low ? 1.0 : 0.0, r.ended_emergency ? 1.0 : 0.0, r.ended_frozen ? 1.0 : 0.0,
                          r.reached_cap() ? 1.0 : 0.0, r.stepping_s, r.emergency_s});
  }
  res.tables.push_back(std::move(table));
  Table rates{"end_rate", {"start_s", "end_s", "going", "ended", "exposure_s", "rate_per_s"}, {}};
  for (const EndRate& b : end_rate_bins(ends, kEndRateBin_s * o.time_scale))
    rates.rows.push_back({b.start_s, b.end_s, static_cast<double>(b.going), static_cast<double>(b.ended),
                          b.exposure_s, b.rate_per_s});
  res.tables.push_back(std::move(rates));
  res.summary.push_back(line("ends per minute of episode time: %.2f in the first %.0f s, %.2f from %.0f s on (%zu "
                             "episodes got there)",
                             60.0 * f.early.rate_per_s, f.early_until_s, 60.0 * f.late.rate_per_s, f.late_from_s,
                             f.late.going));
  res.log = take_logged_episode(eps, o);
  return run;
}

}  // namespace strider::scenario::detail
