#include "strider/scenario/scenario.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <mutex>
#include <numbers>
#include <random>
#include <stdexcept>

#include "strider/common/threads.hpp"
#include "strider/common/units.hpp"
#include "strider/control/lqg.hpp"
#include "strider/planning/hip_planner.hpp"
#include "strider/planning/walk_params.hpp"
#include "strider/policy/residual_policy.hpp"
#include "strider/robot/kinematics.hpp"
#include "strider/robot/two_mass.hpp"
#include "strider/scenario/metrics.hpp"
#include "strider/scenario/stability_course.hpp"
#include "strider/walk/command.hpp"

namespace strider::scenario {

namespace {

using planning::WalkCommand;

// The agent stands (walk off) this long after placement before the scenario starts.
constexpr double kSettle_s = 1.0;

// One episode: a world, the walk tick, the log.
class Episode {
 public:
  // The walk runs its own copy of `network` (nullopt: zero residuals).
  Episode(ScenarioWorld& world, const walk::WalkEngineConfig& config, const std::optional<policy::Mlp>& network,
          int episode, std::size_t max_cycles)
      : world_(world),
        engine_(world.model(), config, network ? policy::ResidualPolicy(*network) : policy::ResidualPolicy()),
        episode_(episode) {
    log_.reserve(max_cycles + static_cast<std::size_t>(kSettle_s / kCycle_s) + 2);
  }

  // Places the robot, PlayOn, stands kSettle_s. The log's time starts at 0 after that.
  void start(double x_m, double y_m, double yaw_rad) {
    world_.place(x_m, y_m, yaw_rad);
    world_.set_play_mode(protocol::PlayMode::PlayOn);
    engine_.set_command({}, false);
    const int n = static_cast<int>(std::lround(kSettle_s / kCycle_s));
    for (int i = 0; i < n; ++i) world_.step(engine_.tick(world_.perception()));
    t0_s_ = world_.truth().time_s;
  }

  // One cycle with the command; returns true once the robot has fallen.
  bool cycle(const WalkCommand& command, bool walk) {
    engine_.set_command(command, walk);
    const protocol::EffectorCommand& out = engine_.tick(world_.perception());
    // The attitude the perception describes, before the step: the estimate is compared with it.
    const Eigen::Matrix3d perceived_R_torso = world_.truth().world_R_torso;
    world_.step(out);
    record(command, walk, perceived_R_torso);
    return log_.rows().back().fallen;
  }

  double time_s() const { return world_.truth().time_s - t0_s_; }
  const GroundTruth& truth() const { return world_.truth(); }
  ScenarioWorld& world() { return world_; }
  RunLog& log() { return log_; }

 private:
  void record(const WalkCommand& command, bool walk, const Eigen::Matrix3d& perceived_R_torso) {
    const walk::WalkTelemetry& tm = engine_.telemetry();
    const GroundTruth& gt = world_.truth();
    CycleRow r;
    r.time_s = gt.time_s - t0_s_;
    r.episode = episode_;
    r.cmd_x_m = command.step_length_m;
    r.cmd_y_m = command.step_width_m;
    r.cmd_alpha_rad = command.step_angle_rad;
    r.walk = walk;
    r.walk_state = static_cast<int>(tm.phase.state);
    r.support_left = tm.phase.support == Side::Left ? 1 : 0;
    r.emergency_cause = static_cast<int>(tm.phase.cause);
    r.com_ref_x_m = tm.plan_p_com_reference_m.x();
    r.com_ref_y_m = tm.plan_p_com_reference_m.y();
    r.com_ref_z_m = tm.plan_p_com_reference_m.z();
    r.com_est_x_m = tm.plan_p_com_measured_m.x();
    r.com_est_y_m = tm.plan_p_com_measured_m.y();
    r.com_est_z_m = tm.plan_p_com_measured_m.z();
    r.zmp_ref_x_m = tm.plan_p_zmp_reference_m.x();
    r.zmp_ref_y_m = tm.plan_p_zmp_reference_m.y();
    r.zmp_cmd_x_m = tm.plan_p_zmp_commanded_m.x();
    r.zmp_cmd_y_m = tm.plan_p_zmp_commanded_m.y();
    const planning::FeetState& feet = engine_.feet();
    r.left_x_m = feet.left.pose.x_m;
    r.left_y_m = feet.left.pose.y_m;
    r.left_yaw_rad = feet.left.pose.theta_rad;
    r.right_x_m = feet.right.pose.x_m;
    r.right_y_m = feet.right.pose.y_m;
    r.right_yaw_rad = feet.right.pose.theta_rad;
    r.joint_target_rad = tm.joint_target_rad;
    r.joint_angle_rad = world_.perception().joint_angle_rad;
    r.torso_x_m = gt.world_p_torso_m.x();
    r.torso_y_m = gt.world_p_torso_m.y();
    r.torso_z_m = gt.world_p_torso_m.z();
    r.torso_yaw_rad = gt.yaw_rad();
    r.torso_tilt_rad = gt.tilt_rad();
    r.com_x_m = gt.world_p_com_m.x();
    r.com_y_m = gt.world_p_com_m.y();
    r.com_z_m = gt.world_p_com_m.z();
    r.fallen = is_fallen(r.torso_z_m, r.torso_tilt_rad) || (!log_.empty() && log_.rows().back().fallen);
    r.frozen_joints = gt.frozen_joints;
    const Eigen::Vector3d up_est = tm.estimate.world_R_torso.transpose().col(2);
    const Eigen::Vector3d up_true = perceived_R_torso.transpose().col(2);
    const Eigen::Vector3d tilt_error = up_est.cross(up_true);
    r.tilt_error_x_rad = tilt_error.x();
    r.tilt_error_y_rad = tilt_error.y();
    r.attitude_corrected = tm.estimate.attitude_corrected;
    log_.push(r);
  }

  ScenarioWorld& world_;
  walk::WalkEngine engine_;
  int episode_;
  RunLog log_;
  double t0_s_ = 0.0;
};

std::size_t cycles_for(double seconds) { return static_cast<std::size_t>(std::ceil(seconds / kCycle_s)) + 1; }

double step_period(const RunOptions& o) { return planning::step_period_s(o.walk.walk.planners); }

// Runs fn(episode) for episodes 0..n-1 on up to options.threads threads, each episode with its
// own world, and prints progress. fn must be thread-safe across distinct episodes.
template <typename Result, typename Fn>
std::vector<Result> run_episodes(int n, const RunOptions& options, std::string_view name, Fn fn) {
  std::vector<Result> results(static_cast<std::size_t>(n));
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  const auto start = std::chrono::steady_clock::now();
  std::mutex print_mutex;
  const auto worker = [&](std::size_t) {
    for (int e = next++; e < n; e = next++) {
      try {
        results[static_cast<std::size_t>(e)] = fn(e);
      } catch (...) {
        next = n;  // the other threads stop after their current episode; on_threads rethrows
        throw;
      }
      const int d = ++done;
      if (options.progress) {
        const std::lock_guard<std::mutex> lock(print_mutex);
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const double rate = d / std::max(elapsed, 1e-9);
        std::fprintf(stderr, "\r%.*s: %d/%d episodes, %.2f episodes/s, %.0f s left   ",
                     static_cast<int>(name.size()), name.data(), d, n, rate, (n - d) / rate);
        if (d == n) std::fprintf(stderr, "\n");
      }
    }
  };
  on_threads(std::clamp<unsigned>(options.threads, 1u, static_cast<unsigned>(std::max(n, 1))), worker);
  return results;
}

std::uint64_t episode_seed(const RunOptions& o, int e) { return o.seed * 1000003ULL + static_cast<std::uint64_t>(e); }

// RunOptions::log_episode's cycles, taken out of its episode.
template <typename E>
RunLog take_logged_episode(std::vector<E>& episodes, const RunOptions& o) {
  if (o.log_episode < 0 || o.log_episode >= static_cast<int>(episodes.size()))
    throw std::invalid_argument("log episode " + std::to_string(o.log_episode) + " outside [0, " +
                                std::to_string(episodes.size()) + ")");
  return std::move(episodes[static_cast<std::size_t>(o.log_episode)].log);
}

// Mean and SD of one field over the episodes (only those with the flag `only` set, if given).
template <typename E>
MeanSd mean_sd_of(const std::vector<E>& episodes, double E::*field, bool E::*only = nullptr) {
  std::vector<double> v;
  v.reserve(episodes.size());
  for (const E& e : episodes)
    if (only == nullptr || e.*only) v.push_back(e.*field);
  return mean_sd(v);
}

// How many episodes have the flag set.
template <typename E>
int count_of(const std::vector<E>& episodes, bool E::*flag) {
  return static_cast<int>(std::count_if(episodes.begin(), episodes.end(), [&](const E& e) { return e.*flag; }));
}

template <typename... Args>
std::string line(const char* fmt, Args... args) {
  char text[256];
  std::snprintf(text, sizeof text, fmt, args...);
  return text;
}

// ---------------------------------------------------------------------------------------------
// omni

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

ScenarioResult run_omni(const WorldFactory& make_world, const RunOptions& o) {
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
  const std::size_t fall = first_fall(rows);
  const double fall_time = fall < rows.size() ? rows[fall].time_s : -1.0;
  const std::span<const CycleRow> upright(rows.data(), fall);
  res.metrics.push_back({"falls", fall < rows.size() ? 1.0 : 0.0, ""});
  res.metrics.push_back({"fall_time", fall_time, "s"});
  res.metrics.push_back({"duration", rows.empty() ? 0.0 : rows.back().time_s, "s"});
  res.summary.push_back(fall < rows.size() ? line("fell at t = %.2f s", fall_time) : std::string("no fall"));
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

// ---------------------------------------------------------------------------------------------
// turn

// How often the walk entered its Emergency state in the rows.
int emergency_entries(std::span<const CycleRow> rows) {
  const int emergency = static_cast<int>(walk::WalkState::Emergency);
  int n = 0;
  for (std::size_t i = 0; i < rows.size(); ++i)
    n += rows[i].walk_state == emergency && (i == 0 || rows[i - 1].walk_state != emergency) ? 1 : 0;
  return n;
}

// Constant turn rates, each at three forward speeds (the walk's forward command, half of it,
// in place): one trial an episode.
constexpr std::array<double, 5> kTurnRates_deg_s{15, 30, 45, 60, 90};
constexpr std::array<double, 3> kTurnForward{1.0, 0.5, 0.0};
constexpr double kTurnLead_s = 2.0;   // straight (or standing in place) before the turn
constexpr double kTurnHold_s = 10.0;  // the turn
constexpr double kTurnSkip_s = 2.0;   // the command filter's and the gait's transition, not measured

struct TurnEpisode {
  RunLog log;
  double forward_fraction = 0, cmd_rate_rad_s = 0, achieved_rate_rad_s = 0, forward_m_s = 0;
  double covered_s = 0, fall_time_s = -1;
  int emergencies = 0;  // entries into the walk's Emergency state
  bool fell = false;
};

ScenarioResult run_turn(const WorldFactory& make_world, const RunOptions& o) {
  const double s = o.time_scale;
  const double lead_s = kTurnLead_s * s, hold_s = kTurnHold_s * s, skip_s = std::min(kTurnSkip_s, 0.25 * hold_s);
  const WalkCommand forward = planning::forward_command(o.walk.walk.planners);
  const double max_alpha = o.walk.walk.planners.footsteps.max_step_angle_rad;
  const int trials = static_cast<int>(kTurnForward.size() * kTurnRates_deg_s.size() * 2);
  const int n = o.episodes > 0 ? std::min(o.episodes, trials) : trials;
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
    const std::size_t fall = first_fall(rows);
    r.fell = fall < rows.size();
    r.fall_time_s = r.fell ? rows[fall].time_s : -1.0;
    r.emergencies = emergency_entries(rows);
    const Velocity a = achieved_velocity(std::span<const CycleRow>(rows.data(), fall), lead_s + skip_s, lead_s + hold_s);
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
    const double ratio = r.achieved_rate_rad_s / r.cmd_rate_rad_s;
    falls += r.fell ? 1 : 0;
    emergencies += r.emergencies;
    if (r.covered_s > 0.0) {
      ++measured;
      in_band += ratio >= 0.9 && ratio <= 1.1 ? 1 : 0;
      ratio_min = std::min(ratio_min, ratio);
      ratio_max = std::max(ratio_max, ratio);
    }
    t.rows.push_back({r.forward_fraction, rad_to_deg(r.cmd_rate_rad_s), rad_to_deg(r.achieved_rate_rad_s),
                      r.covered_s > 0.0 ? ratio : std::numeric_limits<double>::quiet_NaN(), r.forward_m_s, r.covered_s,
                      r.fell ? 1.0 : 0.0, r.fall_time_s, static_cast<double>(r.emergencies)});
    res.summary.push_back(line("%-8.2f %9.1f %10.1f %7.2f %9.3f %8.1fs %4d  %s", r.forward_fraction,
                               rad_to_deg(r.cmd_rate_rad_s), rad_to_deg(r.achieved_rate_rad_s), r.covered_s > 0.0 ? ratio : 0.0,
                               r.forward_m_s, r.covered_s, r.emergencies,
                               r.fell ? line("fell at %.1f s", r.fall_time_s).c_str() : "-"));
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

// ---------------------------------------------------------------------------------------------
// command-tracking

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
  bool fell = false;
  double fall_time_s = -1;
  int emergencies = 0;
};

// A random steering message from the walk's range: a stop one time in ten, else VX in [-0.3, 1],
// VY in [-1, 1] three times in ten (else 0), a turn rate of up to 90 deg/s either way six
// times in ten (else 0), as an operator's or a behaviour's commands come.
walk::SteeringMessage random_message(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  walk::SteeringMessage m;
  if (u(rng) < 0.1) return m;  // stop
  m.verb = walk::SteeringVerb::Walk;
  m.vx_fraction = -0.3 + 1.3 * u(rng);
  m.vy_fraction = u(rng) < 0.3 ? 2.0 * u(rng) - 1.0 : 0.0;
  m.turn_rate_rad_s = u(rng) < 0.6 ? deg_to_rad(90.0) * (2.0 * u(rng) - 1.0) : 0.0;
  return m;
}

ScenarioResult run_command_tracking(const WorldFactory& make_world, const RunOptions& o) {
  const double s = o.time_scale;
  const double end_s = kTrackingEpisode_s * s, skip_s = kTrackingSkip_s * s;
  const int n = o.episodes > 0 ? o.episodes : 10;
  const planning::FootstepParams& limits = o.walk.walk.planners.footsteps;
  auto eps = run_episodes<TrackingEpisode>(n, o, "command-tracking", [&](int e) {
    TrackingEpisode r;
    std::mt19937_64 rng(episode_seed(o, e));
    std::uniform_real_distribution<double> length(2.0 * s, 5.0 * s);
    for (double t = 0.0; t < end_s;) {
      TrackingSegment g;
      g.episode = e;
      g.t0_s = t;
      g.t1_s = std::min(end_s, t + length(rng));
      g.message = random_message(rng);
      r.segments.push_back(g);
      t = g.t1_s;
    }
    auto world = make_world(episode_seed(o, e));
    Episode ep(*world, o.walk, o.policy, e, cycles_for(end_s));
    ep.start(0.0, 0.0, 0.0);
    std::size_t k = 0;
    while (ep.time_s() < end_s - 1e-9) {
      while (k + 1 < r.segments.size() && ep.time_s() >= r.segments[k].t1_s - 1e-9) ++k;
      const walk::SteeringMessage& m = r.segments[k].message;
      if (ep.cycle(walk::command_from_steering(m, limits, step_period(o)), m.verb == walk::SteeringVerb::Walk)) break;
    }
    const auto& rows = ep.log().rows();
    const std::size_t fall = first_fall(rows);
    r.fell = fall < rows.size();
    r.fall_time_s = r.fell ? rows[fall].time_s : -1.0;
    r.emergencies = emergency_entries(rows);
    const std::span<const CycleRow> upright(rows.data(), fall);
    for (TrackingSegment& g : r.segments) {
      const planning::WalkCommand c = walk::command_from_steering(g.message, limits, step_period(o));
      g.commanded = commanded_velocity(c.step_length_m, c.step_width_m, c.step_angle_rad, step_period(o));
      if (g.message.verb == walk::SteeringVerb::Walk)  // the turn asked, not the clamped step angle's
        g.commanded.yaw_rate_rad_s = g.message.turn_rate_rad_s;
      g.achieved = achieved_velocity(upright, g.t0_s + skip_s, g.t1_s);
    }
    r.log = std::move(ep.log());
    return r;
  });
  ScenarioResult res;
  res.name = "command-tracking";
  Table t{"segments",
          {"episode", "t0_s", "t1_s", "walk", "vx", "vy", "cmd_turn_deg_s", "cmd_forward_m_s", "cmd_lateral_m_s",
           "forward_m_s", "lateral_m_s", "turn_deg_s", "covered_s"},
          {}};
  int falls = 0, emergencies = 0, measured = 0;
  double turn_error = 0.0, forward_error = 0.0, lateral_error = 0.0, walked = 0.0;
  for (const TrackingEpisode& r : eps) {
    falls += r.fell ? 1 : 0;
    emergencies += r.emergencies;
    walked += r.fell ? r.fall_time_s : end_s;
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
  res.summary.push_back(line("%d episodes of %.0f s, %zu segments of random commands (%d measured): %d falls, %d emergencies",
                             n, end_s, t.rows.size(), measured, falls, emergencies));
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
  res.log = take_logged_episode(eps, o);
  return res;
}

// ---------------------------------------------------------------------------------------------
// max-speed

struct MaxSpeedEpisode {
  RunLog log;
  bool reached = false, fell = false;
  double time_s = 0, speed_m_s = 0, deviation_m = 0;
  double fitness = 0, fit_dx_m = 0, fit_dy_m = 0;
  bool fit_fell = false;
};

ScenarioResult run_max_speed(const WorldFactory& make_world, const RunOptions& o) {
  const double s = o.time_scale;
  const double distance_m = 10.0 * s;
  const double cap_s = 120.0 * s;
  const double fitness_s = 10.0 * s;
  const int n = o.episodes > 0 ? o.episodes : 3;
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
  ScenarioResult res;
  res.name = "max-speed";
  std::vector<double> times, speeds, devs, fits;
  int falls = 0, reached = 0;
  for (const auto& r : eps) {
    times.push_back(r.time_s);
    speeds.push_back(r.speed_m_s);
    devs.push_back(r.deviation_m);
    fits.push_back(r.fitness);
    falls += (r.fell ? 1 : 0) + (r.fit_fell ? 1 : 0);
    reached += r.reached ? 1 : 0;
  }
  const MeanSd t = mean_sd(times), v = mean_sd(speeds), d = mean_sd(devs), f = mean_sd(fits);
  res.metrics = {{"episodes", static_cast<double>(n), ""},
                 {"distance", distance_m, "m"},
                 {"reached", static_cast<double>(reached), ""},
                 {"falls", static_cast<double>(falls), ""},
                 {"time_mean", t.mean, "s"},
                 {"time_sd", t.sd, "s"},
                 {"speed_mean", v.mean, "m/s"},
                 {"speed_sd", v.sd, "m/s"},
                 {"lateral_deviation_mean", d.mean, "m"},
                 {"fitness_mean", f.mean, ""},
                 {"fitness_sd", f.sd, ""}};
  res.summary.push_back(line("%d/%d reached the line %.1f m away; falls %d (runs and fitness walks)", reached, n,
                             distance_m, falls));
  res.summary.push_back(line("time %.2f +- %.2f s, mean speed %.3f +- %.3f m/s, lateral deviation %.3f m", t.mean,
                             t.sd, v.mean, v.sd, d.mean));
  res.summary.push_back(line("eq. (10) fitness over %.1f s: %.3f +- %.3f (step length %.3f m)", fitness_s, f.mean,
                             f.sd, forward.step_length_m));
  res.log = take_logged_episode(eps, o);
  return res;
}

// ---------------------------------------------------------------------------------------------
// stability


// The stability scenario's end rates (metrics.hpp: end_rate): per window of this, and early
// (the first seconds) against late (from a later time to the cap); all times --time-scale.
constexpr double kEndRateBin_s = 10.0;
constexpr double kEndRateEarly_s = 20.0;
constexpr double kEndRateLate_s = 30.0;

struct StabilityEpisode {
  RunLog log;
  CourseStart start;
  double length_s = 0, speed_m_s = 0, ret = 0;
  double stepping_s = 0, emergency_s = 0;  // time in the walk's single/double support, Emergency
  bool ended_low = false;
  bool ended_emergency = false;  // RunOptions::stability_end_at_emergency only
  bool ended_frozen = false;     // the server's self-collision freeze stopped joints
  bool reached_cap() const { return !ended_low && !ended_emergency && !ended_frozen; }
};

ScenarioResult run_stability(const WorldFactory& make_world, const RunOptions& o) {
  if (!(o.stability_cap_s > 0.0)) throw std::invalid_argument("stability_cap_s must be > 0");
  const double cap_s = o.stability_cap_s * o.time_scale;
  const int n = o.episodes > 0 ? o.episodes : 4;
  const StabilityCourseParams course_params = stability_course_params(o.walk.walk.planners);
  auto eps = run_episodes<StabilityEpisode>(n, o, "stability", [&](int e) {
    StabilityCourse course(course_params);
    StabilityEpisode r;
    r.start = course.reset(episode_seed(o, e));
    auto world = make_world(episode_seed(o, e));
    Episode ep(*world, o.walk, o.policy, e, cycles_for(cap_s));
    ep.start(r.start.x_m, r.start.y_m, r.start.yaw_rad);
    while (ep.time_s() < cap_s) {
      if (stability_fell(ep.truth()) && ep.time_s() > 0.0) { r.ended_low = true; break; }
      ep.cycle(course.command(ep.truth()), true);
      if (o.stability_end_at_emergency &&
          ep.log().rows().back().walk_state == static_cast<int>(walk::WalkState::Emergency)) {
        r.ended_emergency = true;
        break;
      }
      if (stability_frozen(ep.truth())) {
        r.ended_frozen = true;
        break;
      }
    }
    const auto& rows = ep.log().rows();
    r.length_s = ep.time_s();
    r.speed_m_s = path_length_m(rows) / std::max(r.length_s, kCycle_s);
    r.ret = ppo_return(rows);
    for (const CycleRow& row : rows) {
      r.stepping_s += row.walk_state == static_cast<int>(walk::WalkState::SingleSupport) ||
                              row.walk_state == static_cast<int>(walk::WalkState::DoubleSupport)
                          ? kCycle_s
                          : 0.0;
      r.emergency_s += row.walk_state == static_cast<int>(walk::WalkState::Emergency) ? kCycle_s : 0.0;
    }
    r.log = std::move(ep.log());
    return r;
  });
  ScenarioResult res;
  res.name = "stability";
  const MeanSd l = mean_sd_of(eps, &StabilityEpisode::length_s), v = mean_sd_of(eps, &StabilityEpisode::speed_m_s),
               g = mean_sd_of(eps, &StabilityEpisode::ret);
  const int low = count_of(eps, &StabilityEpisode::ended_low);
  const int stopped = count_of(eps, &StabilityEpisode::ended_emergency);
  const int frozen = count_of(eps, &StabilityEpisode::ended_frozen);
  const int capped = n - low - stopped - frozen;
  const MeanSd stepping = mean_sd_of(eps, &StabilityEpisode::stepping_s),
               emergency = mean_sd_of(eps, &StabilityEpisode::emergency_s);
  res.metrics = {{"episodes", static_cast<double>(n), ""},      {"time_cap", cap_s, "s"},
                 {"ended_low", static_cast<double>(low), ""},    {"ended_emergency", static_cast<double>(stopped), ""},
                 {"reached_cap", static_cast<double>(capped), ""},
                 {"length_mean", l.mean, "s"},                   {"length_sd", l.sd, "s"},
                 {"speed_mean", v.mean, "m/s"},                  {"speed_sd", v.sd, "m/s"},
                 {"return_mean", g.mean, ""},                    {"return_sd", g.sd, ""},
                 {"stepping_mean", stepping.mean, "s"},          {"emergency_mean", emergency.mean, "s"},
                 {"ended_frozen", static_cast<double>(frozen), ""}};
  res.summary.push_back(line("%d episodes (cap %.1f s): %d ended with the torso below %.1f m, %d with joints under the "
                             "self-collision freeze, %d reached the cap",
                             n, cap_s, low, kStabilityEndHeight_m, frozen, capped));
  if (o.stability_end_at_emergency)
    res.summary.push_back(line("%d ended where the walk entered its emergency state (as the trainer's episodes do)",
                               stopped));
  res.summary.push_back(line("episode length %.2f +- %.2f s, mean speed %.3f +- %.3f m/s, eq. (11) return %.2f +- %.2f",
                             l.mean, l.sd, v.mean, v.sd, g.mean, g.sd));
  res.summary.push_back(line("per episode the walk stepped %.2f s and stood in its emergency state %.2f s on average",
                             stepping.mean, emergency.mean));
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
  // How the ends spread over time: the rate per 10 s window, and in the first 20 s against from
  // 30 s on (a walk that fails at a constant rate has the same rate in both).
  std::vector<EpisodeEnd> ends;
  for (const StabilityEpisode& r : eps) ends.push_back({r.length_s, !r.reached_cap()});
  Table rates{"end_rate", {"start_s", "end_s", "going", "ended", "exposure_s", "rate_per_s"}, {}};
  for (const EndRate& b : end_rate_bins(ends, kEndRateBin_s * o.time_scale))
    rates.rows.push_back({b.start_s, b.end_s, static_cast<double>(b.going), static_cast<double>(b.ended),
                          b.exposure_s, b.rate_per_s});
  res.tables.push_back(std::move(rates));
  const double early_s = kEndRateEarly_s * o.time_scale, late_s = kEndRateLate_s * o.time_scale;
  const EndRate early = end_rate(ends, 0.0, early_s), late = end_rate(ends, late_s, std::max(cap_s, late_s));
  res.metrics.push_back({"end_rate_early", early.rate_per_s, "1/s"});
  res.metrics.push_back({"end_rate_early_until", early_s, "s"});
  res.metrics.push_back({"end_rate_late", late.rate_per_s, "1/s"});
  res.metrics.push_back({"end_rate_late_from", late_s, "s"});
  res.summary.push_back(line("ends per minute of episode time: %.2f in the first %.0f s, %.2f from %.0f s on (%zu "
                             "episodes got there)",
                             60.0 * early.rate_per_s, early_s, 60.0 * late.rate_per_s, late_s, late.going));
  res.log = take_logged_episode(eps, o);
  return res;
}

// ---------------------------------------------------------------------------------------------
// straight

constexpr double kSection_m = 1.0;  // the paper's Figure 11: displacement per metre of the path

struct StraightEpisode {
  RunLog log;
  bool success = false;
  double time_s = 0, distance_m = 0, speed_m_s = 0, arm_per_m = 0, all_per_m = 0;
  std::vector<double> arm_section_rad, all_section_rad;
};

constexpr double kHeadingGain = 1.0;  // turn rate (rad/s) per rad of heading error

ScenarioResult run_straight(const WorldFactory& make_world, const RunOptions& o) {
  const double s = o.time_scale;
  const double length_m = 12.0 * s;
  const double cap_s = 120.0 * s;
  const int n = o.episodes > 0 ? o.episodes : 3;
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
  ScenarioResult res;
  res.name = "straight";
  const int ok = count_of(eps, &StraightEpisode::success);
  const MeanSd v = mean_sd_of(eps, &StraightEpisode::speed_m_s), a = mean_sd_of(eps, &StraightEpisode::arm_per_m),
               j = mean_sd_of(eps, &StraightEpisode::all_per_m);
  constexpr bool StraightEpisode::*kWon = &StraightEpisode::success;
  const MeanSd wv = mean_sd_of(eps, &StraightEpisode::speed_m_s, kWon),
               wa = mean_sd_of(eps, &StraightEpisode::arm_per_m, kWon),
               wj = mean_sd_of(eps, &StraightEpisode::all_per_m, kWon);
  res.metrics = {{"episodes", static_cast<double>(n), ""},
                 {"length", length_m, "m"},
                 {"successes", static_cast<double>(ok), ""},
                 {"success_rate", static_cast<double>(ok) / n, ""},
                 {"speed_mean", v.mean, "m/s"},
                 {"speed_sd", v.sd, "m/s"},
                 {"arm_displacement_per_m", a.mean, "rad/m"},
                 {"all_displacement_per_m", j.mean, "rad/m"}};
  res.summary.push_back(line("%d/%d walked the %.1f m line; mean speed %.3f +- %.3f m/s", ok, n, length_m, v.mean, v.sd));
  res.summary.push_back(line("angular displacement per metre: arms %.2f rad/m, all joints %.2f rad/m", a.mean, j.mean));
  Table sect{"sections",
             {"section", "start_m", "end_m", "successful_episodes", "arm_displacement_mean_rad",
              "arm_displacement_sd_rad", "all_displacement_mean_rad", "all_displacement_sd_rad"},
             {}};
  // The successful episodes' figures (the paper's: Figure 10's speeds, Figure 11's displacement);
  // only when there are some.
  if (ok > 0) {
    double slowest = std::numeric_limits<double>::infinity(), fastest = -slowest;
    for (const auto& r : eps)
      if (r.success) {
        slowest = std::min(slowest, r.speed_m_s);
        fastest = std::max(fastest, r.speed_m_s);
      }
    res.metrics.push_back({"success_speed_mean", wv.mean, "m/s"});
    res.metrics.push_back({"success_speed_sd", wv.sd, "m/s"});
    res.metrics.push_back({"success_speed_range", fastest - slowest, "m/s"});
    res.metrics.push_back({"success_arm_displacement_per_m", wa.mean, "rad/m"});
    res.metrics.push_back({"success_all_displacement_per_m", wj.mean, "rad/m"});
    res.summary.push_back(line("successful episodes: mean speed %.3f +- %.3f m/s, displacement per metre arms %.2f, "
                               "all joints %.2f rad/m",
                               wv.mean, wv.sd, wa.mean, wj.mean));
    if (ok > 1 && fastest == slowest)
      res.summary.push_back("the successful episodes are identical: every one starts at the same pose and this world "
                            "has no randomness that reaches the walk");
    for (std::size_t k = 0; k < sections; ++k) {
      std::vector<double> arm_k, all_k;
      for (const auto& r : eps)
        if (r.success) {
          arm_k.push_back(r.arm_section_rad[k]);
          all_k.push_back(r.all_section_rad[k]);
        }
      const MeanSd sa = mean_sd(arm_k), sj = mean_sd(all_k);
      const std::string key = "section" + std::to_string(k) + "_";
      res.metrics.push_back({key + "arm_displacement", sa.mean, "rad"});
      res.metrics.push_back({key + "all_displacement", sj.mean, "rad"});
      sect.rows.push_back({static_cast<double>(k), k * kSection_m, std::min((k + 1) * kSection_m, length_m),
                           static_cast<double>(ok), sa.mean, sa.sd, sj.mean, sj.sd});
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
  return res;
}

// ---------------------------------------------------------------------------------------------
// controller-noise

constexpr double kPaperNoiseVariance = 6.25e-4;  // paper, Figures 4 and 5: N(0, 6.25e-4)
// A nearly exact model, as in the paper's simulation (W tiny; tests/control/test_lqg_noise.cpp).
constexpr std::array<double, planning::kMaxStates> kPaperProcessNoise{1e-8, 1e-6, 1e-8, 1e-6};

// The robot's two-mass split at the zero pose (left sole as the support).
planning::TwoMassSplit zero_pose_split(const robot::RobotModel& model) {
  const robot::KinematicModel kin = robot::make_kinematic_model(model);
  robot::FkResult fk;
  robot::forward_kinematics(kin, JointArray<double>{}, fk);
  const robot::TwoMassModel tm = robot::two_mass_model(kin, fk, Side::Left);
  return {tm.lower_body_mass_kg, tm.torso_mass_kg, tm.torso_length_m, tm.z_c_m, tm.z_to_m};
}

ScenarioResult run_controller_noise(const WorldFactory& make_world, const RunOptions& o) {
  const robot::RobotModel model = make_world(episode_seed(o, 0))->model();
  const planning::WalkPlannerParams& pp = o.walk.walk.planners;
  const planning::SinusoidParams sin = planning::sinusoid_params(pp);
  const planning::DynamicsModel dyn(pp.model, zero_pose_split(model), planning::com_motion(pp));
  const planning::HipModel hm = planning::hip_model(dyn);
  control::LqgParams lqg_params = o.walk.walk.lqg;
  for (std::size_t i = 0; i < planning::kMaxStates; ++i) {
    lqg_params.measurement_noise_variance[i] = kPaperNoiseVariance;
    lqg_params.process_noise_variance[i] = kPaperProcessNoise[i];
  }
  const int n = dyn.state_dim();
  const int steps = std::max(10, static_cast<int>(std::lround(40 * o.time_scale)));
  const double period = sin.com.step_period_s;
  const int per_step = static_cast<int>(std::lround(period / kCycle_s));
  const double x_full = pp.footsteps.max_step_length_m;

  // References of both axes: a forward walk, X from 0 to full through a lag (0.3 per step).
  planning::FeetState feet;
  const double d0 = 0.5 * pp.footsteps.nominal_foot_distance_m;
  feet.left = planning::FootState{{0.0, d0, 0.0}, planning::FootRole::Support};
  feet.right = planning::FootState{{0.0, -d0, 0.0}, planning::FootRole::Swing};
  struct Ref {
    planning::StateVector x;
    planning::InputVector u;
    double t_s;
  };
  std::array<std::vector<Ref>, 2> ref;
  double x0[2] = {0.0, 0.0};
  double cmd = 0.0;
  for (int s = 0; s < steps; ++s) {
    cmd += 0.3 * (x_full - cmd);
    const planning::FootstepOutput fs = planning::plan_footstep({feet, WalkCommand{cmd, 0.0, 0.0}}, pp.footsteps);
    const planning::Side swing = feet.swing_side();
    const double sup[2] = {fs.support.x_m, fs.support.y_m}, tgt[2] = {fs.target.x_m, fs.target.y_m};
    const planning::Sinusoid lean[2] = {sin.torso_lean_x_rad, sin.torso_lean_y_rad};
    for (int a = 0; a < 2; ++a) {
      planning::HipAxisInput in{0.0, x0[a], sup[a], tgt[a], sup[a], lean[a], swing};
      for (int k = 0; k < per_step; ++k) {
        in.t_s = k * kCycle_s;
        const planning::HipAxisOutput h = planning::plan_hip_axis(in, hm);
        ref[static_cast<std::size_t>(a)].push_back({h.reference, h.reference_input, in.t_s});
      }
      in.t_s = period;
      x0[a] = planning::plan_hip_axis(in, hm).com_m;
    }
    feet = fs.next;
  }

  std::mt19937_64 rng(episode_seed(o, 0));
  std::normal_distribution<double> n01(0.0, 1.0);
  const double sigma = std::sqrt(kPaperNoiseVariance);
  ScenarioResult res;
  res.name = "controller-noise";
  Table table;
  table.name = "noise";
  table.columns = {"time_s"};
  const char* axis_names[2] = {"x", "y"};
  const char* state_names[4] = {"com", "com_velocity", "torso", "torso_velocity"};
  for (const char* a : axis_names) {
    for (int i = 0; i < n; ++i)
      for (const char* kind : {"reference", "measured", "estimated", "true"})
        table.columns.push_back(std::string(kind) + "_" + state_names[i] + "_" + a);
    table.columns.push_back(std::string("zmp_reference_") + a);
    table.columns.push_back(std::string("zmp_commanded_") + a);
  }
  const std::size_t cycles = ref[0].size();
  table.rows.assign(cycles, std::vector<double>(table.columns.size(), 0.0));
  res.summary.push_back(line("%s model, %d steps, measurement noise N(0, %.3g) on every state", 
                             std::string(model_name(pp.model)).c_str(), steps, kPaperNoiseVariance));
  res.summary.push_back("axis state            measured RMS   estimated RMS   tracking RMS  (errors against the true state)");
  std::size_t col = 1;
  for (int a = 0; a < 2; ++a) {
    const auto& r = ref[static_cast<std::size_t>(a)];
    control::LqgController lqg(dyn, lqg_params);
    lqg.reset(r[0].x);
    planning::StateVector x = r[0].x;
    std::vector<std::vector<double>> meas(static_cast<std::size_t>(n)), est(static_cast<std::size_t>(n)),
        tru(static_cast<std::size_t>(n)), rfx(static_cast<std::size_t>(n));
    for (std::size_t k = 0; k < cycles; ++k) {
      control::LqgInput in;
      in.t_s = r[k].t_s;
      in.measured = x;
      for (int i = 0; i < n; ++i) in.measured(i) += sigma * n01(rng);
      in.reference = r[k].x;
      in.reference_input = r[k].u;
      const control::LqgOutput out = lqg.step(in);
      auto& row = table.rows[k];
      row[0] = k * kCycle_s;
      std::size_t c = col;
      for (int i = 0; i < n; ++i) {
        const auto si = static_cast<std::size_t>(i);
        row[c++] = r[k].x(i);
        row[c++] = in.measured(i);
        row[c++] = out.estimate(i);
        row[c++] = x(i);
        meas[si].push_back(in.measured(i));
        est[si].push_back(out.estimate(i));
        tru[si].push_back(x(i));
        rfx[si].push_back(r[k].x(i));
      }
      row[c++] = r[k].u(0);
      row[c++] = out.input(0);
      // The plant: the model itself (the bin's discrete matrices) with its small process noise.
      const control::LqgBin& bin = lqg.bin(lqg.bin_index(r[k].t_s));
      planning::StateVector next = bin.a * x + bin.b * out.input;
      for (int i = 0; i < n; ++i)
        next(i) += std::sqrt(lqg_params.process_noise_variance[static_cast<std::size_t>(i)]) * n01(rng);
      x = next;
    }
    col += static_cast<std::size_t>(4 * n + 2);
    for (int i = 0; i < n; ++i) {
      const auto si = static_cast<std::size_t>(i);
      const double m = rms_difference(meas[si], tru[si]), e = rms_difference(est[si], tru[si]),
                   t = rms_difference(tru[si], rfx[si]);
      const std::string key = std::string(state_names[i]) + "_" + axis_names[a] + "_";
      const char* unit = i % 2 == 0 ? (i == 0 ? "m" : "rad") : (i == 1 ? "m/s" : "rad/s");
      res.metrics.push_back({key + "measured_rms", m, unit});
      res.metrics.push_back({key + "estimated_rms", e, unit});
      res.metrics.push_back({key + "tracking_rms", t, unit});
      res.summary.push_back(line("%-4s %-16s %12.3e   %12.3e   %12.3e", axis_names[a], state_names[i], m, e, t));
    }
  }
  res.metrics.push_back({"cycles", static_cast<double>(cycles), ""});
  res.metrics.push_back({"noise_variance", kPaperNoiseVariance, ""});
  res.tables.push_back(std::move(table));
  return res;
}

// ---------------------------------------------------------------------------------------------
// push

enum class PushFrom { Front, Back, Left, Right };
constexpr std::array<PushFrom, 4> kPushDirections{PushFrom::Front, PushFrom::Back, PushFrom::Left, PushFrom::Right};
constexpr std::array<const char*, 4> kPushNames{"front", "back", "left", "right"};

// The impulse of a push from that side on a torso heading yaw_rad (field frame, horizontal):
// from the front it points backwards, from the left to the robot's right.
Eigen::Vector3d push_impulse(PushFrom from, double impulse_n_s, double yaw_rad) {
  const Eigen::Vector3d fwd(std::cos(yaw_rad), std::sin(yaw_rad), 0.0), left(-std::sin(yaw_rad), std::cos(yaw_rad), 0.0);
  switch (from) {
    case PushFrom::Front: return -impulse_n_s * fwd;
    case PushFrom::Back: return impulse_n_s * fwd;
    case PushFrom::Left: return -impulse_n_s * left;
    case PushFrom::Right: return impulse_n_s * left;
  }
  return Eigen::Vector3d::Zero();
}

// Start 8 m before the halfway line, clear of the ball at the centre spot (5 s at 1 m/s end 3 m
// before it).
constexpr double kPushStartX_m = -8.0;

struct PushEpisode {
  RunLog log;
  std::size_t direction = 0;
  double impulse_n_s = 0.0;
  bool survived = false;
  bool emergency = false;     // the walk stopped (emergency state) after the push
  bool walked_on = false;     // ... and stepped again after the stop
  double fall_after_s = 0.0;  // time from the push to the fall (0 if none)
};

ScenarioResult run_push(const WorldFactory& make_world, const RunOptions& o) {
  const int levels = o.episodes > 0 ? o.episodes : 12;
  const double before_s = std::max(1.0, 2.0 * o.time_scale);
  const double after_s = std::max(1.0, 3.0 * o.time_scale);
  const WalkCommand forward = planning::forward_command(o.walk.walk.planners);
  // levels per direction, then one control episode without a push (impulse 0).
  const int pushed = levels * static_cast<int>(kPushDirections.size());
  const int n = pushed + 1;
  // A world that cannot push (a SimSpark server) says so now, not after the first walk.
  make_world(episode_seed(o, 0))->push_torso(Eigen::Vector3d::Zero());
  auto eps = run_episodes<PushEpisode>(n, o, "push", [&](int e) {
    PushEpisode r;
    r.direction = static_cast<std::size_t>(e) % kPushDirections.size();
    r.impulse_n_s = e < pushed ? kPushStep_n_s * (e / static_cast<int>(kPushDirections.size()) + 1) : 0.0;
    auto world = make_world(episode_seed(o, e));
    Episode ep(*world, o.walk, o.policy, e, cycles_for(before_s + after_s));
    ep.start(kPushStartX_m, 0.0, 0.0);
    bool fell = false;
    while (ep.time_s() < before_s - 1e-9 && !fell) fell = ep.cycle(forward, true);
    double pushed_at = -1.0;
    if (!fell) {
      ep.world().push_torso(push_impulse(kPushDirections[r.direction], r.impulse_n_s, ep.truth().yaw_rad()));
      pushed_at = ep.time_s();
      while (ep.time_s() < before_s + after_s - 1e-9 && !fell) fell = ep.cycle(forward, true);
    }
    r.survived = !fell;
    if (fell && pushed_at >= 0.0) r.fall_after_s = ep.time_s() - pushed_at;
    for (const CycleRow& row : ep.log().rows()) {
      if (pushed_at < 0.0 || row.time_s <= pushed_at) continue;
      if (row.walk_state == static_cast<int>(walk::WalkState::Emergency)) r.emergency = true;
      if (r.emergency && row.walk_state == static_cast<int>(walk::WalkState::SingleSupport)) r.walked_on = true;
    }
    r.log = std::move(ep.log());
    return r;
  });
  ScenarioResult res;
  res.name = "push";
  res.metrics.push_back({"levels", static_cast<double>(levels), ""});
  res.metrics.push_back({"impulse_step", kPushStep_n_s, "N s"});
  int before_falls = 0;
  for (const auto& r : eps) before_falls += (!r.survived && r.fall_after_s == 0.0) ? 1 : 0;
  res.summary.push_back(line("forward at %.3f m/s command (X = %.3f m), push after %.1f s, judged %.1f s later; "
                             "impulses %.2f to %.2f N s", forward.step_length_m / step_period(o), forward.step_length_m,
                             before_s, after_s, kPushStep_n_s, kPushStep_n_s * levels));
  const PushEpisode& control = eps.back();
  res.metrics.push_back({"control_survived", control.survived ? 1.0 : 0.0, ""});
  res.summary.push_back(control.survived ? std::string("without a push the walk stays up")
                                         : line("without a push the walk falls too (%.2f s after the push time): the "
                                                "thresholds below say nothing about pushes",
                                                control.fall_after_s));
  eps.pop_back();
  for (std::size_t d = 0; d < kPushDirections.size(); ++d) {
    std::vector<PushTrial> trials;
    std::string pattern;
    for (const auto& r : eps)
      if (r.direction == d) {
        trials.push_back({r.impulse_n_s, r.survived});
        pattern += r.survived ? (r.emergency ? 's' : '+') : 'x';
      }
    const double best = largest_survived_impulse(trials);
    res.metrics.push_back({std::string("largest_survived_") + kPushNames[d], best, "N s"});
    int survived = 0, stopped = 0, walked_on = 0;
    for (const auto& t : trials) survived += t.survived ? 1 : 0;
    for (const auto& r : eps) {
      if (r.direction != d || !r.survived || !r.emergency) continue;
      ++stopped;
      walked_on += r.walked_on ? 1 : 0;
    }
    res.metrics.push_back({std::string("survived_") + kPushNames[d], static_cast<double>(survived), ""});
    res.metrics.push_back({std::string("survived_with_stop_") + kPushNames[d], static_cast<double>(stopped), ""});
    res.metrics.push_back({std::string("walked_on_after_stop_") + kPushNames[d], static_cast<double>(walked_on), ""});
    res.summary.push_back(line("from the %-5s largest impulse survived %.2f N s (%d/%zu survived, %d of them by an "
                               "emergency stop, %d of those walking on within the %.1f s: %s)",
                               kPushNames[d], best, survived, trials.size(), stopped, walked_on, after_s, pattern.c_str()));
  }
  res.metrics.push_back({"falls_before_push", static_cast<double>(before_falls), ""});
  if (before_falls > 0) res.summary.push_back(line("%d episodes fell before their push", before_falls));
  // The log: the strongest push survived from the front (else the first episode).
  std::size_t pick = 0;
  for (std::size_t i = 0; i < eps.size(); ++i)
    if (eps[i].direction == 0 && eps[i].survived) pick = i;
  res.log = std::move(eps[pick].log);
  return res;
}

// ---------------------------------------------------------------------------------------------
// models

ScenarioResult run_models(const WorldFactory& make_world, const RunOptions& o) {
  ScenarioResult res;
  res.name = "models";
  res.summary.push_back("model           params                   reached  falls  time (s)        speed (m/s)     "
                        "lat. dev (m)  eq. (10) fitness");
  bool first = true;
  for (const planning::DynamicsModelKind kind :
       {planning::DynamicsModelKind::Lipm, planning::DynamicsModelKind::LipmVerticalCom,
        planning::DynamicsModelKind::TwoMass}) {
    RunOptions mo = o;
    std::string source = "common, model switched";
    mo.walk.walk.planners.model = kind;
    for (const ModelConfig& m : o.models)
      if (m.model == kind) {
        mo.walk = m.walk;
        mo.walk.walk.planners.model = kind;
        source = m.source;
      }
    ScenarioResult r = run_max_speed(make_world, mo);
    const std::string k = std::string(model_name(kind)) + "_";
    for (const char* key : {"reached", "falls", "time_mean", "time_sd", "speed_mean", "speed_sd",
                            "lateral_deviation_mean", "fitness_mean", "fitness_sd"})
      for (const Metric& m : r.metrics)
        if (m.key == key) res.metrics.push_back({k + key, m.value, m.unit});
    if (first) {
      res.metrics.push_back({"episodes", r.value("episodes"), ""});
      res.metrics.push_back({"distance", r.value("distance"), "m"});
    }
    res.summary.push_back(line("%-15s %-24.24s %3.0f/%-3.0f %5.0f  %6.2f +- %-5.2f %6.3f +- %-6.3f %8.3f    %8.3f +- %.3f",
                               std::string(model_name(kind)).c_str(), source.c_str(), r.value("reached"),
                               r.value("episodes"), r.value("falls"), r.value("time_mean"), r.value("time_sd"),
                               r.value("speed_mean"), r.value("speed_sd"), r.value("lateral_deviation_mean"),
                               r.value("fitness_mean"), r.value("fitness_sd")));
    if (kind == planning::DynamicsModelKind::TwoMass || first) res.log = std::move(r.log);
    first = false;
  }
  return res;
}

}  // namespace

RunLog run_command_sequence(ScenarioWorld& world, const walk::WalkEngineConfig& config,
                            const std::vector<CommandSegment>& segments, double x_m, double y_m,
                            double yaw_rad, const std::optional<policy::Mlp>& policy) {
  double total = 0.0;
  for (const auto& s : segments) total += s.duration_s;
  Episode ep(world, config, policy, 0, cycles_for(total));
  ep.start(x_m, y_m, yaw_rad);
  double end = 0.0;
  for (const auto& s : segments) {
    end += s.duration_s;
    while (ep.time_s() < end - 1e-9)
      if (ep.cycle(s.command, s.walk)) return std::move(ep.log());
  }
  return std::move(ep.log());
}

double ScenarioResult::value(std::string_view key) const {
  for (const auto& m : metrics)
    if (m.key == key) return m.value;
  throw std::out_of_range("no metric " + std::string(key) + " in " + name);
}

std::vector<std::string> scenario_names() {
  return {"omni", "max-speed", "stability", "straight", "turn", "command-tracking", "controller-noise", "push", "models"};
}

std::string_view model_name(planning::DynamicsModelKind kind) {
  switch (kind) {
    case planning::DynamicsModelKind::Lipm: return "lipm";
    case planning::DynamicsModelKind::LipmVerticalCom: return "lipm-vertical";
    case planning::DynamicsModelKind::TwoMass: return "two-mass";
  }
  return "unknown";
}

void write_table_csv(const Table& table, const std::filesystem::path& file) {
  std::FILE* f = std::fopen(file.c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot write " + file.string());
  for (std::size_t i = 0; i < table.columns.size(); ++i) std::fprintf(f, "%s%s", i ? "," : "", table.columns[i].c_str());
  std::fprintf(f, "\n");
  for (const auto& row : table.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) std::fprintf(f, "%s%.9g", i ? "," : "", row[i]);
    std::fprintf(f, "\n");
  }
  const bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) throw std::runtime_error("error writing " + file.string());
}

ScenarioResult run_scenario(std::string_view name, const WorldFactory& make_world, const RunOptions& options) {
  if (!(options.time_scale > 0.0 && options.time_scale <= 1.0))
    throw std::invalid_argument("time_scale must be in (0, 1]");
  if (name == "omni") return run_omni(make_world, options);
  if (name == "max-speed") return run_max_speed(make_world, options);
  if (name == "stability") return run_stability(make_world, options);
  if (name == "straight") return run_straight(make_world, options);
  if (name == "turn") return run_turn(make_world, options);
  if (name == "command-tracking") return run_command_tracking(make_world, options);
  if (name == "controller-noise") return run_controller_noise(make_world, options);
  if (name == "push") return run_push(make_world, options);
  if (name == "models") return run_models(make_world, options);
  throw std::invalid_argument("unknown scenario " + std::string(name));
}

void write_metrics_json(const ScenarioResult& result, const std::filesystem::path& file) {
  std::FILE* f = std::fopen(file.c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot write " + file.string());
  std::fprintf(f, "{\n  \"scenario\": \"%s\",\n  \"metrics\": {", result.name.c_str());
  for (std::size_t i = 0; i < result.metrics.size(); ++i) {
    const Metric& m = result.metrics[i];
    std::fprintf(f, "%s\n    \"%s\": {\"value\": %.9g, \"unit\": \"%s\"}", i ? "," : "", m.key.c_str(),
                 std::isfinite(m.value) ? m.value : 0.0, m.unit.c_str());
  }
  std::fprintf(f, "\n  },\n  \"segments\": [");
  for (std::size_t i = 0; i < result.segments.size(); ++i) {
    const SegmentResult& g = result.segments[i];
    std::fprintf(f,
                 "%s\n    {\"t0_s\": %.3f, \"t1_s\": %.3f, \"x_m\": %.4f, \"y_m\": %.4f, \"alpha_rad\": %.5f, "
                 "\"cmd_forward_m_s\": %.5f, \"cmd_lateral_m_s\": %.5f, \"cmd_yaw_rate_rad_s\": %.5f, "
                 "\"forward_m_s\": %.5f, \"lateral_m_s\": %.5f, \"yaw_rate_rad_s\": %.5f, \"covered_s\": %.3f}",
                 i ? "," : "", g.t0_s, g.t1_s, g.x_m, g.y_m, g.alpha_rad, g.cmd_forward_m_s, g.cmd_lateral_m_s,
                 g.cmd_yaw_rate_rad_s, g.forward_m_s, g.lateral_m_s, g.yaw_rate_rad_s, g.covered_s);
  }
  std::fprintf(f, "\n  ],\n  \"tables\": [");
  for (std::size_t i = 0; i < result.tables.size(); ++i)
    std::fprintf(f, "%s\"%s.csv\"", i ? ", " : "", result.tables[i].name.c_str());
  std::fprintf(f, "]\n}\n");
  const bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) throw std::runtime_error("error writing " + file.string());
}

namespace {

std::optional<double> find_metric(const ScenarioResult& r, std::string_view key) {
  for (const auto& m : r.metrics)
    if (m.key == key) return m.value;
  return std::nullopt;
}

// "+12.3 %" for policy against baseline; beyond 100 times the baseline (an arm that does not
// move without the policy) "> x100".
std::string change(double baseline, double with_policy) {
  if (baseline == with_policy) return "+0.0 %";
  if (std::abs(with_policy) > 100.0 * std::abs(baseline)) return "> x100";
  return line("%+.1f %%", 100.0 * (with_policy / baseline - 1.0));
}

std::vector<std::string> stability_table(const PolicyComparison& c) {
  std::vector<std::string> out;
  const ScenarioResult& b = c.baseline;
  out.push_back(line("stability: %.0f episodes per arm over the same seeds, time cap %.1f s (the paper has none); an "
                     "episode ends with the torso below %.1f m, at a self-collision freeze%s",
                     b.value("episodes"), b.value("time_cap"), kStabilityEndHeight_m,
                     c.ends_at_emergency ? " or where the walk enters its emergency state" : ""));
  out.push_back("arm                        episodes   ep. length mean +- SD (s)   speed mean +- SD (m/s)   frozen"
                "   reached cap   stepping / emergency (s, mean)");
  for (const ScenarioResult* r : {&c.baseline, &c.with_policy}) {
    const std::string arm = r == &c.baseline ? "baseline (no policy)" : "policy " + c.policy_source;
    out.push_back(line("%-26.26s %8.0f   %10.2f +- %-10.2f    %7.3f +- %-7.3f   %6.0f   %6.0f        %7.2f / %.2f",
                       arm.c_str(), r->value("episodes"), r->value("length_mean"), r->value("length_sd"),
                       r->value("speed_mean"), r->value("speed_sd"), r->value("ended_frozen"), r->value("reached_cap"),
                       r->value("stepping_mean"), r->value("emergency_mean")));
  }
  out.push_back(line("policy vs baseline: episode length %s, speed %s",
                     change(b.value("length_mean"), c.with_policy.value("length_mean")).c_str(),
                     change(b.value("speed_mean"), c.with_policy.value("speed_mean")).c_str()));
  out.push_back(line("ends per minute of episode time, first %.0f s / from %.0f s on: baseline %.2f / %.2f, policy "
                     "%.2f / %.2f (per window: end_rate.csv)",
                     b.value("end_rate_early_until"), b.value("end_rate_late_from"), 60.0 * b.value("end_rate_early"),
                     60.0 * b.value("end_rate_late"), 60.0 * c.with_policy.value("end_rate_early"),
                     60.0 * c.with_policy.value("end_rate_late")));
  return out;
}

std::vector<std::string> straight_table(const PolicyComparison& c) {
  std::vector<std::string> out;
  const ScenarioResult& b = c.baseline;
  const ScenarioResult& p = c.with_policy;
  out.push_back(line("straight: %.1f m, %.0f episodes per arm over the same seeds; speed and displacement over the "
                     "successful episodes (the paper's Figures 10 and 11)",
                     b.value("length"), b.value("episodes")));
  out.push_back("arm                        success   speed mean +- SD (m/s)   arms (rad/m)   all joints (rad/m)");
  for (const ScenarioResult* r : {&b, &p}) {
    const std::string arm = r == &b ? "baseline (no policy)" : "policy " + c.policy_source;
    if (find_metric(*r, "success_speed_mean"))
      out.push_back(line("%-26.26s %3.0f/%-3.0f    %7.3f +- %-7.3f      %9.3f      %9.3f", arm.c_str(),
                         r->value("successes"), r->value("episodes"), r->value("success_speed_mean"),
                         r->value("success_speed_sd"), r->value("success_arm_displacement_per_m"),
                         r->value("success_all_displacement_per_m")));
    else
      out.push_back(line("%-26.26s %3.0f/%-3.0f    (no successful episode)", arm.c_str(), r->value("successes"),
                         r->value("episodes")));
  }
  if (!find_metric(b, "success_speed_mean") || !find_metric(p, "success_speed_mean")) return out;
  if (b.value("successes") > 1 && p.value("successes") > 1 && b.value("success_speed_range") == 0.0 &&
      p.value("success_speed_range") == 0.0)
    out.push_back("(the successful episodes of each arm are identical: every one starts at the same pose and this "
                  "world has no randomness that reaches the walk)");
  out.push_back(line("policy vs baseline: speed %s, arm displacement per metre %s, all joints %s",
                     change(b.value("success_speed_mean"), p.value("success_speed_mean")).c_str(),
                     change(b.value("success_arm_displacement_per_m"), p.value("success_arm_displacement_per_m")).c_str(),
                     change(b.value("success_all_displacement_per_m"), p.value("success_all_displacement_per_m")).c_str()));
  out.push_back("angular displacement per section (rad, mean over the successful episodes)");
  out.push_back("section (m)     arms: baseline    policy    change     all joints: baseline    policy    change");
  const double length = b.value("length");
  for (std::size_t k = 0;; ++k) {
    const std::string key = "section" + std::to_string(k) + "_";
    const auto ba = find_metric(b, key + "arm_displacement"), pa = find_metric(p, key + "arm_displacement");
    if (!ba || !pa) break;
    const double bj = b.value(key + "all_displacement"), pj = p.value(key + "all_displacement");
    out.push_back(line("%5.1f-%-5.1f      %10.3f %9.3f %9s     %16.3f %9.3f %9s", k * kSection_m,
                       std::min((k + 1) * kSection_m, length), *ba, *pa, change(*ba, *pa).c_str(), bj, pj,
                       change(bj, pj).c_str()));
  }
  return out;
}

}  // namespace

PolicyComparison compare_policy(std::string_view name, const WorldFactory& make_world, const RunOptions& options,
                                std::string policy_source) {
  if (name != "stability" && name != "straight")
    throw std::invalid_argument("a policy comparison runs stability or straight, not " + std::string(name));
  if (!options.policy) throw std::invalid_argument("a policy comparison needs a policy (RunOptions::policy)");
  PolicyComparison c;
  c.scenario = std::string(name);
  c.ends_at_emergency = options.stability_end_at_emergency;
  c.policy_source = std::move(policy_source);
  RunOptions baseline = options;
  baseline.policy.reset();
  c.baseline = run_scenario(name, make_world, baseline);
  c.with_policy = run_scenario(name, make_world, options);
  c.summary = name == "stability" ? stability_table(c) : straight_table(c);
  return c;
}

void write_result(const ScenarioResult& result, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  write_csv(result.log, dir / "run.csv");
  write_metrics_json(result, dir / "metrics.json");
  for (const auto& t : result.tables) write_table_csv(t, dir / (t.name + ".csv"));
}

void write_comparison(const PolicyComparison& comparison, const std::filesystem::path& dir) {
  write_result(comparison.baseline, dir / "baseline");
  write_result(comparison.with_policy, dir / "policy");
  // Every metric of either arm, the baseline's order first; an arm without it leaves its field empty.
  std::vector<const Metric*> keys;
  for (const ScenarioResult* r : {&comparison.baseline, &comparison.with_policy})
    for (const Metric& m : r->metrics)
      if (std::none_of(keys.begin(), keys.end(), [&](const Metric* k) { return k->key == m.key; })) keys.push_back(&m);
  const std::filesystem::path csv = dir / "comparison.csv";
  std::FILE* f = std::fopen(csv.c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot write " + csv.string());
  std::fprintf(f, "metric,unit,baseline,policy\n");
  for (const Metric* k : keys) {
    std::fprintf(f, "%s,%s", k->key.c_str(), k->unit.c_str());
    for (const ScenarioResult* r : {&comparison.baseline, &comparison.with_policy}) {
      const auto v = find_metric(*r, k->key);
      if (v) std::fprintf(f, ",%.17g", *v);
      else std::fprintf(f, ",");
    }
    std::fprintf(f, "\n");
  }
  bool bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) throw std::runtime_error("error writing " + csv.string());
  const std::filesystem::path txt = dir / "comparison.txt";
  f = std::fopen(txt.c_str(), "w");
  if (f == nullptr) throw std::runtime_error("cannot write " + txt.string());
  std::fprintf(f, "policy: %s\n", comparison.policy_source.c_str());
  for (const auto& l : comparison.summary) std::fprintf(f, "%s\n", l.c_str());
  bad = std::ferror(f) != 0;
  std::fclose(f);
  if (bad) throw std::runtime_error("error writing " + txt.string());
}

}  // namespace strider::scenario
