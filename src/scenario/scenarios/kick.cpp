// kick: the robot stands (every other group of ten kicks: after walking 1.5 s at VX 0.3), the ball
// is put before one foot (alternately the left and the right, 0.13-0.19 m ahead of the foot's
// centre and up to 0.02 m to either side of it), the kick plays;
// the ball's travel (distance, direction from the robot's heading) and whether the robot stayed
// up; table kick.csv, one row a kick.
#include "scenarios/scenarios.hpp"

#include <cmath>
#include <stdexcept>

#include "strider/scenario/kick.hpp"

#include "scenarios/runner.hpp"

namespace strider::scenario::detail {

ScenarioResult run_kick(const WorldFactory& make_world, const RunOptions& o, int episodes) {
  if (!o.motions) throw std::invalid_argument("kick: no motions given (RunOptions::motions)");
  const walk::WalkEngine prototype(make_world(episode_seed(o, 0))->model(), o.walk);
  struct KickEpisode {
    KickTrial trial;
    KickOutcome outcome;
  };
  auto eps = run_episodes<KickEpisode>(episodes, o, "kick", [&](int e) {
    KickEpisode r;
    r.trial.foot = e % 2 == 0 ? Side::Left : Side::Right;
    const int k = e / 2;
    // Placements on a grid that a few kicks already spread over: 5 distances x 5 offsets.
    r.trial.ball_ahead_m = 0.13 + 0.015 * static_cast<double>(k % 5);
    r.trial.ball_inside_m = -0.02 + 0.01 * static_cast<double>((k / 5 + 2 * k) % 5);
    r.trial.yaw_rad = -3.0 + 0.6 * static_cast<double>(k % 10);
    if ((k / 5) % 2 == 1) r.trial.walk_s = 1.5;
    const auto world = make_world(episode_seed(o, e));
    r.outcome = run_kick_trial(*world, prototype, *o.motions, o.motion, o.walk.machine.servo, r.trial);
    return r;
  });

  ScenarioResult res;
  res.name = "kick";
  Table t{"kick",
          {"foot", "ball_ahead_m", "ball_inside_m", "walked_s", "kicked", "fell", "stood", "distance_m", "forward_m",
           "direction_deg", "max_speed_m_s", "duration_s"},
          {}};
  std::vector<double> dist, dir, fwd;
  int fell = 0, stood = 0;
  for (const KickEpisode& r : eps) {
    const KickOutcome& u = r.outcome;
    t.rows.push_back({r.trial.foot == Side::Left ? 0.0 : 1.0, r.trial.ball_ahead_m, r.trial.ball_inside_m,
                      r.trial.walk_s, u.kicked ? 1.0 : 0.0, u.fell ? 1.0 : 0.0, u.stood ? 1.0 : 0.0, u.distance_m, u.forward_m,
                      rad_to_deg(u.direction_rad), u.max_speed_m_s, u.duration_s});
    dist.push_back(u.distance_m);
    fwd.push_back(u.forward_m);
    dir.push_back(rad_to_deg(u.direction_rad));
    fell += u.fell ? 1 : 0;
    stood += u.stood ? 1 : 0;
  }
  const MeanSd d = mean_sd(dist), a = mean_sd(dir), f = mean_sd(fwd);
  const auto n = static_cast<int>(eps.size());
  res.summary.push_back(line("%d kicks (foot 0 left, 1 right): ball %.2f +- %.2f m (forward %.2f), direction %.1f +- "
                             "%.1f deg from the heading; %d falls, %d stood after",
                             n, d.mean, d.sd, f.mean, a.mean, a.sd, fell, stood));
  res.metrics.push_back({"kicks", static_cast<double>(n), ""});
  res.metrics.push_back({"falls", static_cast<double>(fell), ""});
  res.metrics.push_back({"stood", static_cast<double>(stood), ""});
  res.metrics.push_back({"distance_mean", d.mean, "m"});
  res.metrics.push_back({"distance_sd", d.sd, "m"});
  res.metrics.push_back({"forward_mean", f.mean, "m"});
  res.metrics.push_back({"direction_mean", a.mean, "deg"});
  res.metrics.push_back({"direction_sd", a.sd, "deg"});
  res.tables.push_back(std::move(t));
  return res;
}

}  // namespace strider::scenario::detail
