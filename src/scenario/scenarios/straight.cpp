// straight: 12 m held by a proportional heading controller; success rate, speed and the joints'
// angular displacement per metre and per 1 m section (the paper's Figures 10 and 11).
#include "scenarios/scenarios.hpp"

#include <limits>

#include "scenarios/runner.hpp"

namespace strider::scenario::detail {

namespace {

constexpr double kSection_m = 1.0;  // the paper's Figure 11: displacement per metre of the path

struct StraightEpisode {
  RunLog log;
  bool success = false;
  double time_s = 0, distance_m = 0, speed_m_s = 0, arm_per_m = 0, all_per_m = 0;
  std::vector<double> arm_section_rad, all_section_rad;
};

constexpr double kHeadingGain = 1.0;  // turn rate (rad/s) per rad of heading error

// The successful episodes' figures, sections of kSection_m up to length_m.
StraightSuccess success_figures(const std::vector<StraightEpisode>& eps, std::size_t sections, double length_m) {
  constexpr bool StraightEpisode::*kWon = &StraightEpisode::success;
  StraightSuccess w;
  w.speed_m_s = mean_sd_of(eps, &StraightEpisode::speed_m_s, kWon);
  w.arm_per_m = mean_sd_of(eps, &StraightEpisode::arm_per_m, kWon);
  w.all_per_m = mean_sd_of(eps, &StraightEpisode::all_per_m, kWon);
  double slowest = std::numeric_limits<double>::infinity(), fastest = -slowest;
  for (const auto& r : eps)
    if (r.success) {
      slowest = std::min(slowest, r.speed_m_s);
      fastest = std::max(fastest, r.speed_m_s);
    }
  w.speed_range_m_s = fastest - slowest;
  for (std::size_t k = 0; k < sections; ++k) {
    std::vector<double> arm_k, all_k;
    for (const auto& r : eps)
      if (r.success) {
        arm_k.push_back(r.arm_section_rad[k]);
        all_k.push_back(r.all_section_rad[k]);
      }
    w.sections.push_back({k * kSection_m, std::min((k + 1) * kSection_m, length_m), mean_sd(arm_k), mean_sd(all_k)});
  }
  return w;
}

}  // namespace

std::vector<Metric> StraightFigures::metrics() const {
  std::vector<Metric> m{{"episodes", static_cast<double>(episodes), ""},
                        {"length", length_m, "m"},
                        {"successes", static_cast<double>(successes), ""},
                        {"success_rate", static_cast<double>(successes) / episodes, ""},
                        {"speed_mean", speed_m_s.mean, "m/s"},
                        {"speed_sd", speed_m_s.sd, "m/s"},
                        {"arm_displacement_per_m", arm_per_m.mean, "rad/m"},
                        {"all_displacement_per_m", all_per_m.mean, "rad/m"}};
  if (!successful) return m;
  const StraightSuccess& w = *successful;
  m.push_back({"success_speed_mean", w.speed_m_s.mean, "m/s"});
  m.push_back({"success_speed_sd", w.speed_m_s.sd, "m/s"});
  m.push_back({"success_speed_range", w.speed_range_m_s, "m/s"});
  m.push_back({"success_arm_displacement_per_m", w.arm_per_m.mean, "rad/m"});
  m.push_back({"success_all_displacement_per_m", w.all_per_m.mean, "rad/m"});
  for (std::size_t k = 0; k < w.sections.size(); ++k) {
    const std::string key = "section" + std::to_string(k) + "_";
    m.push_back({key + "arm_displacement", w.sections[k].arm_rad.mean, "rad"});
    m.push_back({key + "all_displacement", w.sections[k].all_rad.mean, "rad"});
  }
  return m;
}

ScenarioRun<StraightFigures> run_straight(const WorldFactory& make_world, const RunOptions& o, int episodes) {
  const double s = o.time_scale;
  const double length_m = 12.0 * s;
  const double cap_s = 120.0 * s;
  const int n = episodes;
  const double T = step_period(o);
  const double max_alpha = o.walk.walk.planners.footsteps.max_step_angle_rad;
  // The walk's forward command (a tuned walk's own X, Y and alpha); the heading controller adds
  // its turn to alpha.
  const WalkCommand forward = planning::forward_command(o.walk.walk.planners);
  const auto sections = static_cast<std::size_t>(std::ceil(length_m / kSection_m - 1e-9));
  std::vector<JointId> arms, all;
  for (Side side : {Side::Left, Side::Right})
    for (JointId j : arm_joints(side)) arms.push_back(j);
  for (std::size_t i = 0; i < kJointCountNoToes; ++i) all.push_back(joint_at(i));
  auto eps = run_episodes<StraightEpisode>(n, o, "straight", [&](int e) {
    StraightEpisode r;
    auto world = make_world(episode_seed(o, e));
    Episode ep(*world, o.walk, o.policy, e, cycles_for(cap_s));
    const double x_start = -length_m / 2;
    ep.start(x_start, 0.0, 0.0);
    const double goal_x = ep.truth().world_p_torso_m.x() + length_m;
    bool fell = false;
    while (ep.time_s() < cap_s && !fell && ep.truth().world_p_torso_m.x() < goal_x) {
      const GroundTruth& g = ep.truth();
      // proportional heading controller towards the end of the line (goal_x, 0)
      const double desired = std::atan2(-g.world_p_torso_m.y(), goal_x - g.world_p_torso_m.x());
      const double rate = kHeadingGain * angle_difference(desired, g.yaw_rad());
      fell = ep.cycle(planning::with_turn(forward, planning::step_angle_for_turn_rate(rate, T), max_alpha), true);
    }
    const auto& rows = ep.log().rows();
    r.success = !fell && ep.truth().world_p_torso_m.x() >= goal_x;
    r.time_s = ep.time_s();
    r.distance_m = ground_distance_m(rows);
    const double dist = std::max(r.distance_m, 1e-3);
    r.speed_m_s = r.distance_m / std::max(r.time_s, kCycle_s);
    r.arm_per_m = joint_angular_displacement_rad(rows, arms) / dist;
    r.all_per_m = joint_angular_displacement_rad(rows, all) / dist;
    r.arm_section_rad = section_angular_displacement_rad(rows, arms, kSection_m, sections);
    r.all_section_rad = section_angular_displacement_rad(rows, all, kSection_m, sections);
    r.log = std::move(ep.log());
    return r;
  });
  ScenarioRun<StraightFigures> run;
  StraightFigures& f = run.figures;
  f.episodes = n;
  f.length_m = length_m;
  f.successes = count_of(eps, &StraightEpisode::success);
  f.speed_m_s = mean_sd_of(eps, &StraightEpisode::speed_m_s);
  f.arm_per_m = mean_sd_of(eps, &StraightEpisode::arm_per_m);
  f.all_per_m = mean_sd_of(eps, &StraightEpisode::all_per_m);
  // The successful episodes' figures (the paper's: Figure 10's speeds, Figure 11's displacement);
  // only when there are some.
  if (f.successes > 0) f.successful = success_figures(eps, sections, length_m);

  ScenarioResult& res = run.result;
  res.name = "straight";
  res.metrics = f.metrics();
  res.summary.push_back(line("%d/%d walked the %.1f m line; mean speed %.3f +- %.3f m/s", f.successes, n, length_m,
                             f.speed_m_s.mean, f.speed_m_s.sd));
  res.summary.push_back(line("angular displacement per metre: arms %.2f rad/m, all joints %.2f rad/m", f.arm_per_m.mean,
                             f.all_per_m.mean));
  Table sect{"sections",
             {"section", "start_m", "end_m", "successful_episodes", "arm_displacement_mean_rad",
              "arm_displacement_sd_rad", "all_displacement_mean_rad", "all_displacement_sd_rad"},
             {}};
  if (f.successful) {
    const StraightSuccess& w = *f.successful;
    res.summary.push_back(line("successful episodes: mean speed %.3f +- %.3f m/s, displacement per metre arms %.2f, "
                               "all joints %.2f rad/m",
                               w.speed_m_s.mean, w.speed_m_s.sd, w.arm_per_m.mean, w.all_per_m.mean));
    if (f.successes > 1 && w.speed_range_m_s == 0.0)
      res.summary.push_back("the successful episodes are identical: every one starts at the same pose and this world "
                            "has no randomness that reaches the walk");
    for (std::size_t k = 0; k < w.sections.size(); ++k) {
      const StraightSection& c = w.sections[k];
      sect.rows.push_back({static_cast<double>(k), c.start_m, c.end_m, static_cast<double>(f.successes),
                           c.arm_rad.mean, c.arm_rad.sd, c.all_rad.mean, c.all_rad.sd});
    }
  } else {
    res.summary.push_back("no successful episode: no per-section displacement");
  }
  Table table{"episodes",
              {"episode", "seed", "success", "time_s", "distance_m", "speed_m_s", "arm_displacement_per_m_rad",
               "all_displacement_per_m_rad"},
              {}};
  for (std::size_t e = 0; e < eps.size(); ++e) {
    const StraightEpisode& r = eps[e];
    table.rows.push_back({static_cast<double>(e), static_cast<double>(episode_seed(o, static_cast<int>(e))),
                          r.success ? 1.0 : 0.0, r.time_s, r.distance_m, r.speed_m_s, r.arm_per_m, r.all_per_m});
  }
  res.tables.push_back(std::move(table));
  res.tables.push_back(std::move(sect));
  res.log = take_logged_episode(eps, o);
  return run;
}

}  // namespace strider::scenario::detail
