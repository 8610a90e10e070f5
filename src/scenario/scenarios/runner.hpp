#pragma once
// What every scenario runs on (internal to strider_scenario): an Episode (a world, the walk tick
// and the log), episodes on worker threads, the per-episode seed, and the small statistics and
// formatting the scenarios share.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "strider/common/units.hpp"
#include "strider/control/joint_servo.hpp"
#include "strider/planning/walk_params.hpp"
#include "strider/scenario/metrics.hpp"
#include "strider/scenario/scenario.hpp"

namespace strider::scenario::detail {

using planning::WalkCommand;

// The agent stands (walk off) this long after placement before the scenario starts.
inline constexpr double kSettle_s = 1.0;

// One episode: a world, the walk tick, the log.
class Episode {
 public:
  // The walk runs its own copy of `network` (nullopt: zero residuals).
  Episode(ScenarioWorld& world, const walk::WalkEngineConfig& config, const std::optional<policy::Mlp>& network,
          int episode, std::size_t max_cycles);

  // Places the robot, PlayOn, stands kSettle_s. The log's time starts at 0 after that.
  void start(double x_m, double y_m, double yaw_rad);

  // One cycle with the command; returns true once the robot has fallen.
  bool cycle(const WalkCommand& command, bool walk);

  double time_s() const { return world_.truth().time_s - t0_s_; }
  const GroundTruth& truth() const { return world_.truth(); }
  ScenarioWorld& world() { return world_; }
  RunLog& log() { return log_; }

 private:
  void record(const WalkCommand& command, bool walk, const Eigen::Matrix3d& perceived_R_torso);

  ScenarioWorld& world_;
  walk::WalkEngine engine_;
  control::JointServo servo_;  // the walk's targets to hinge speeds (the walk alone owns the joints here)
  int episode_;
  RunLog log_;
  double t0_s_ = 0.0;
};

// Cycles of `seconds` of walking (the log's reservation).
inline std::size_t cycles_for(double seconds) {
  return static_cast<std::size_t>(std::ceil(seconds / kCycle_s)) + 1;
}

inline double step_period(const RunOptions& o) { return planning::step_period_s(o.walk.walk.planners); }

inline std::uint64_t episode_seed(const RunOptions& o, int e) {
  return o.seed * 1000003ULL + static_cast<std::uint64_t>(e);
}

// The falls and emergencies in an episode's log.
struct Incidents {
  std::size_t first_fall = 0;  // index of the first fallen row (the log's size: none)
  bool fell = false;
  double fall_time_s = -1.0;   // that row's time; -1 without a fall (as the tables write it)
  int emergencies = 0;         // entries into the walk's Emergency state
};
Incidents incidents_of(std::span<const CycleRow> rows);

// Runs fn(episode) for episodes 0..n-1 on up to options.threads threads and prints progress
// (episodes done, rate, time left) on stderr when options.progress. fn must be thread-safe
// across distinct episodes; the first exception stops the others after their current episode.
void for_each_episode(int n, const RunOptions& options, std::string_view name, const std::function<void(int)>& fn);

// for_each_episode, collecting fn's result of each episode.
template <typename Result, typename Fn>
std::vector<Result> run_episodes(int n, const RunOptions& options, std::string_view name, Fn fn) {
  std::vector<Result> results(static_cast<std::size_t>(n));
  for_each_episode(n, options, name, [&](int e) { results[static_cast<std::size_t>(e)] = fn(e); });
  return results;
}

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

// How many episodes have the flag set (a flag of E or of a base of E).
template <typename E, typename Owner>
int count_of(const std::vector<E>& episodes, bool Owner::*flag) {
  return static_cast<int>(std::count_if(episodes.begin(), episodes.end(), [&](const E& e) { return e.*flag; }));
}

// One summary line, printf-formatted (at most 255 characters).
template <typename... Args>
std::string line(const char* fmt, Args... args) {
  char text[256];
  std::snprintf(text, sizeof text, fmt, args...);
  return text;
}

}  // namespace strider::scenario::detail
