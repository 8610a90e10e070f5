// max-speed: 10 m straight to the halfway line at the largest step length (time, speed, lateral
// deviation, falls) and eq. (10) over a 10 s walk.
#include "scenarios/scenarios.hpp"

#include "scenarios/runner.hpp"

namespace strider::scenario::detail {

namespace {

struct MaxSpeedEpisode {
  RunLog log;
  bool reached = false, fell = false;
  double time_s = 0, speed_m_s = 0, deviation_m = 0;
  double fitness = 0, fit_dx_m = 0, fit_dy_m = 0;
  bool fit_fell = false;
};

}  // namespace

std::vector<Metric> MaxSpeedFigures::outcome_metrics() const {
  return {{"reached", static_cast<double>(reached), ""},
          {"falls", static_cast<double>(falls), ""},
          {"time_mean", time_s.mean, "s"},
          {"time_sd", time_s.sd, "s"},
          {"speed_mean", speed_m_s.mean, "m/s"},
          {"speed_sd", speed_m_s.sd, "m/s"},
          {"lateral_deviation_mean", lateral_deviation_m.mean, "m"},
          {"fitness_mean", fitness.mean, ""},
          {"fitness_sd", fitness.sd, ""}};
}

std::vector<Metric> MaxSpeedFigures::metrics() const {
  std::vector<Metric> m{{"episodes", static_cast<double>(episodes), ""}, {"distance", distance_m, "m"}};
  for (Metric& k : outcome_metrics()) m.push_back(std::move(k));
  return m;
}

ScenarioRun<MaxSpeedFigures> run_max_speed(const WorldFactory& make_world, const RunOptions& o, int episodes) {
  const double s = o.time_scale;
  const double distance_m = 10.0 * s;
  const double cap_s = 120.0 * s;
  const double fitness_s = 10.0 * s;
  const int n = episodes;
  // As fast as the parameters allow: the walk's own command when it has one (a tuned file's,
  // the GA's x, y, alpha), else the largest step straight ahead.
  const WalkCommand forward = planning::forward_command(o.walk.walk.planners);
  auto eps = run_episodes<MaxSpeedEpisode>(n, o, "max-speed", [&](int e) {
    MaxSpeedEpisode r;
    {  // to the halfway line (x = 0) from 10 m before it
      auto world = make_world(episode_seed(o, e));
      Episode ep(*world, o.walk, o.policy, e, cycles_for(cap_s));
      ep.start(-distance_m, 0.0, 0.0);
      const double x0 = ep.truth().world_p_torso_m.x();
      while (ep.time_s() < cap_s && !r.fell && ep.truth().world_p_torso_m.x() < x0 + distance_m)
        r.fell = ep.cycle(forward, true);
      r.reached = !r.fell && ep.truth().world_p_torso_m.x() >= x0 + distance_m;
      r.time_s = ep.time_s();
      r.speed_m_s = (ep.truth().world_p_torso_m.x() - x0) / std::max(r.time_s, kCycle_s);
      r.deviation_m = max_lateral_deviation_m(ep.log().rows(), 0.0);
      r.log = std::move(ep.log());
    }
    {  // eq. (10) over a 10 s walk
      auto world = make_world(episode_seed(o, e) + 7);
      Episode ep(*world, o.walk, o.policy, e, cycles_for(fitness_s));
      ep.start(-distance_m, 0.0, 0.0);
      const Eigen::Vector3d p0 = ep.truth().world_p_torso_m;
      while (ep.time_s() < fitness_s - 1e-9 && !r.fit_fell) r.fit_fell = ep.cycle(forward, true);
      r.fit_dx_m = ep.truth().world_p_torso_m.x() - p0.x();
      r.fit_dy_m = ep.truth().world_p_torso_m.y() - p0.y();
      r.fitness = ga_fitness(r.fit_dx_m, r.fit_dy_m, r.fit_fell);
    }
    return r;
  });
  ScenarioRun<MaxSpeedFigures> run;
  MaxSpeedFigures& f = run.figures;
  f.episodes = n;
  f.distance_m = distance_m;
  for (const auto& r : eps) {
    f.falls += (r.fell ? 1 : 0) + (r.fit_fell ? 1 : 0);
    f.reached += r.reached ? 1 : 0;
  }
  f.time_s = mean_sd_of(eps, &MaxSpeedEpisode::time_s);
  f.speed_m_s = mean_sd_of(eps, &MaxSpeedEpisode::speed_m_s);
  f.lateral_deviation_m = mean_sd_of(eps, &MaxSpeedEpisode::deviation_m);
  f.fitness = mean_sd_of(eps, &MaxSpeedEpisode::fitness);
  ScenarioResult& res = run.result;
  res.name = "max-speed";
  res.metrics = f.metrics();
  res.summary.push_back(line("%d/%d reached the line %.1f m away; falls %d (runs and fitness walks)", f.reached, n,
                             distance_m, f.falls));
  res.summary.push_back(line("time %.2f +- %.2f s, mean speed %.3f +- %.3f m/s, lateral deviation %.3f m",
                             f.time_s.mean, f.time_s.sd, f.speed_m_s.mean, f.speed_m_s.sd, f.lateral_deviation_m.mean));
  res.summary.push_back(line("eq. (10) fitness over %.1f s: %.3f +- %.3f (step length %.3f m)", fitness_s,
                             f.fitness.mean, f.fitness.sd, forward.step_length_m));
  res.log = take_logged_episode(eps, o);
  return run;
}

}  // namespace strider::scenario::detail
