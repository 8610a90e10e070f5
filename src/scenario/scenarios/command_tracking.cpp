// command-tracking: random steering commands held 2-5 s, commanded against achieved velocity per
// segment, falls, emergencies; table segments.csv. command-changes: the same on the range's
// corner commands (random_steering.hpp: corner_steering_message) held 2-8 s, and the falls'
// commands (table falls.csv: the command in force at each fall and the one before it).
#include "scenarios/scenarios.hpp"

#include <algorithm>
#include <array>
#include <random>
#include <span>

#include "strider/scenario/random_steering.hpp"
#include "strider/walk/command.hpp"

#include "scenarios/runner.hpp"

namespace strider::scenario::detail {

namespace {

constexpr double kTrackingEpisode_s = 60.0;
constexpr double kTrackingSkip_s = 1.0;  // of each segment: the filter's and the gait's transition

struct TrackingSegment {
  int episode = 0;
  double t0_s = 0, t1_s = 0;
  walk::SteeringMessage message;
  Velocity commanded, achieved;
};

struct TrackingEpisode {
  RunLog log;
  std::vector<TrackingSegment> segments;
  Incidents incidents;
  std::size_t fall_segment = 0;  // the segment in force at the fall (incidents.fell)
};

// A message as the falls table writes it: walk (1) or stop (0), VX, VY, the turn rate in deg/s.
std::array<double, 4> message_columns(const walk::SteeringMessage& m) {
  return {m.verb == walk::SteeringVerb::Walk ? 1.0 : 0.0, m.vx_fraction, m.vy_fraction, rad_to_deg(m.turn_rate_rad_s)};
}

struct SteeringKind {
  const char* name;
  SteeringDraw draw;
  double min_s, max_s;  // each command held a time uniform in [min_s, max_s]
  const char* what;     // the commands, in the summary
};

ScenarioResult run_commands(const WorldFactory& make_world, const RunOptions& o, int episodes, const SteeringKind& kind) {
  const double s = o.time_scale;
  const double end_s = kTrackingEpisode_s * s, skip_s = kTrackingSkip_s * s;
  const int n = episodes;
  const planning::FootstepParams& limits = o.walk.walk.planners.footsteps;
  auto eps = run_episodes<TrackingEpisode>(n, o, kind.name, [&](int e) {
    TrackingEpisode r;
    std::mt19937_64 rng(episode_seed(o, e));
    const std::vector<SteeringSegment> steering =
        random_steering_sequence(rng, end_s, kind.min_s * s, kind.max_s * s, kind.draw);
    auto world = make_world(episode_seed(o, e));
    Episode ep(*world, o.walk, o.policy, e, cycles_for(end_s));
    ep.start(0.0, 0.0, 0.0);
    while (ep.time_s() < end_s - 1e-9) {
      const walk::SteeringMessage& m = segment_at(steering, ep.time_s() + 1e-9).message;
      if (ep.cycle(walk::command_from_steering(m, limits, step_period(o)), m.verb == walk::SteeringVerb::Walk)) break;
    }
    const auto& rows = ep.log().rows();
    r.incidents = incidents_of(rows);
    if (r.incidents.fell)
      r.fall_segment = static_cast<std::size_t>(&segment_at(steering, r.incidents.fall_time_s) - steering.data());
    const std::span<const CycleRow> upright(rows.data(), r.incidents.first_fall);
    for (const SteeringSegment& q : steering) {
      TrackingSegment& g = r.segments.emplace_back();
      g.episode = e;
      g.t0_s = q.t0_s;
      g.t1_s = q.t1_s;
      g.message = q.message;
      // What the steering asks (the walk's measured speed each way, the turn rate), not the plan's speed.
      const walk::AskedVelocity asked = walk::asked_velocity(g.message, limits);
      g.commanded = {asked.forward_m_s, asked.lateral_m_s, asked.yaw_rate_rad_s, 0.0};
      g.achieved = achieved_velocity(upright, g.t0_s + skip_s, g.t1_s);
    }
    r.log = std::move(ep.log());
    return r;
  });
  ScenarioResult res;
  res.name = kind.name;
  Table t{"segments",
          {"episode", "t0_s", "t1_s", "walk", "vx", "vy", "cmd_turn_deg_s", "cmd_forward_m_s", "cmd_lateral_m_s",
           "forward_m_s", "lateral_m_s", "turn_deg_s", "covered_s"},
          {}};
  Table fall_table{"falls", {"episode", "fall_s", "walk", "vx", "vy", "turn_deg_s", "before_walk", "before_vx",
                              "before_vy", "before_turn_deg_s"}, {}};
  int falls = 0, emergencies = 0, measured = 0;
  double turn_error = 0.0, forward_error = 0.0, lateral_error = 0.0, walked = 0.0;
  for (const TrackingEpisode& r : eps) {
    const Incidents& i = r.incidents;
    falls += i.fell ? 1 : 0;
    if (i.fell) {  // the command in force at the fall, and the one before it (a stand before the first)
      const std::size_t k = r.fall_segment;
      const auto now = message_columns(r.segments[k].message);
      const auto before = k > 0 ? message_columns(r.segments[k - 1].message) : std::array<double, 4>{};
      std::vector<double>& row = fall_table.rows.emplace_back();
      row = {static_cast<double>(r.segments[k].episode), i.fall_time_s};
      row.insert(row.end(), now.begin(), now.end());
      row.insert(row.end(), before.begin(), before.end());
    }
    emergencies += i.emergencies;
    walked += i.fell ? i.fall_time_s : end_s;
    for (const TrackingSegment& g : r.segments) {
      const bool walks = g.message.verb == walk::SteeringVerb::Walk;
      t.rows.push_back({static_cast<double>(g.episode), g.t0_s, g.t1_s, walks ? 1.0 : 0.0, g.message.vx_fraction,
                        g.message.vy_fraction, rad_to_deg(g.commanded.yaw_rate_rad_s), g.commanded.forward_m_s,
                        g.commanded.lateral_m_s, g.achieved.forward_m_s, g.achieved.lateral_m_s,
                        rad_to_deg(g.achieved.yaw_rate_rad_s), g.achieved.duration_s});
      if (g.achieved.duration_s <= 0.0) continue;
      ++measured;
      turn_error += std::abs(g.achieved.yaw_rate_rad_s - g.commanded.yaw_rate_rad_s);
      forward_error += std::abs(g.achieved.forward_m_s - g.commanded.forward_m_s);
      lateral_error += std::abs(g.achieved.lateral_m_s - g.commanded.lateral_m_s);
    }
  }
  const double m = std::max(measured, 1);
  res.summary.push_back(line("%d episodes of %.0f s, %zu segments of %s (%d measured): %d falls, %d emergencies", n,
                             end_s, t.rows.size(), kind.what, measured, falls, emergencies));
  res.summary.push_back(line("mean |achieved - commanded| per segment: turn %.1f deg/s, forward %.3f m/s, sideways %.3f m/s",
                             rad_to_deg(turn_error / m), forward_error / m, lateral_error / m));
  res.summary.push_back(falls > 0 ? line("%.0f s of walking per fall", walked / falls)
                                  : line("no fall in %.0f s", walked));
  res.metrics.push_back({"episodes", static_cast<double>(n), ""});
  res.metrics.push_back({"falls", static_cast<double>(falls), ""});
  res.metrics.push_back({"emergencies", static_cast<double>(emergencies), ""});
  res.metrics.push_back({"segments", static_cast<double>(measured), ""});
  res.metrics.push_back({"turn_error", turn_error / m, "rad/s"});
  res.metrics.push_back({"forward_error", forward_error / m, "m/s"});
  res.metrics.push_back({"lateral_error", lateral_error / m, "m/s"});
  res.tables.push_back(std::move(t));
  res.tables.push_back(std::move(fall_table));
  res.log = take_logged_episode(eps, o);
  return res;
}

}  // namespace

ScenarioResult run_command_tracking(const WorldFactory& make_world, const RunOptions& o, int episodes) {
  return run_commands(make_world, o, episodes, {"command-tracking", random_steering_message, 2.0, 5.0, "random commands"});
}

ScenarioResult run_command_changes(const WorldFactory& make_world, const RunOptions& o, int episodes) {
  return run_commands(make_world, o, episodes, {"command-changes", corner_steering_message, 2.0, 8.0, "corner commands"});
}

}  // namespace strider::scenario::detail
