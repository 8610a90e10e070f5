// push: pushes of growing impulse from four sides while walking; the largest impulse survived per
// direction, emergency stops; one control episode without a push.
#include "scenarios/scenarios.hpp"

#include <array>

#include "strider/walk/state_machine.hpp"

#include "scenarios/runner.hpp"

namespace strider::scenario::detail {

namespace {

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

}  // namespace

ScenarioResult run_push(const WorldFactory& make_world, const RunOptions& o, int levels) {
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

}  // namespace strider::scenario::detail
