#pragma once
// The twelve scenarios' run functions (internal to strider_scenario; scenario.hpp describes each,
// registry.cpp lists them) and the typed figures of those whose results another part of the
// library reads: models reads max-speed's, the policy comparison stability's and straight's.
// Each figures struct makes its scenario's metric list, so the metrics and their readers agree.

#include <optional>
#include <string_view>
#include <vector>

#include "strider/scenario/metrics.hpp"
#include "strider/scenario/scenario.hpp"

namespace strider::scenario::detail {

// A scenario's result with its figures.
template <typename Figures>
struct ScenarioRun {
  ScenarioResult result;
  Figures figures;
};

struct MaxSpeedFigures {
  int episodes = 0;
  double distance_m = 0.0;  // to the halfway line
  int reached = 0;
  int falls = 0;  // runs and fitness walks
  MeanSd time_s, speed_m_s, lateral_deviation_m, fitness;
  // reached .. fitness_sd: the outcome the models scenario lists per model.
  std::vector<Metric> outcome_metrics() const;
  std::vector<Metric> metrics() const;  // episodes, distance, then outcome_metrics()
};

struct StabilityFigures {
  int episodes = 0;
  double time_cap_s = 0.0;
  int ended_low = 0, ended_emergency = 0, ended_frozen = 0, reached_cap = 0;
  MeanSd length_s, speed_m_s, ret, stepping_s, emergency_s;
  // Ends per second of episode time in [0, early_until_s] and from late_from_s to the cap.
  EndRate early, late;
  double early_until_s = 0.0, late_from_s = 0.0;
  std::vector<Metric> metrics() const;
};

// One section of the straight line, over the successful episodes (the paper's Figure 11).
struct StraightSection {
  double start_m = 0.0, end_m = 0.0;
  MeanSd arm_rad, all_rad;  // angular displacement of the arm joints, of all joints
};
// The successful episodes' figures (Figure 10's speeds, Figure 11's displacement).
struct StraightSuccess {
  MeanSd speed_m_s;
  double speed_range_m_s = 0.0;  // fastest - slowest
  MeanSd arm_per_m, all_per_m;   // rad/m
  std::vector<StraightSection> sections;
};
struct StraightFigures {
  int episodes = 0;
  double length_m = 0.0;
  int successes = 0;
  MeanSd speed_m_s, arm_per_m, all_per_m;  // all episodes
  std::optional<StraightSuccess> successful;  // nullopt: no successful episode
  std::vector<Metric> metrics() const;
};

// Checks the options every scenario reads (time_scale in (0, 1]), then the name (registry.hpp:
// find_scenario), and returns the episodes the scenario runs: RunOptions::episodes, or its
// default for 0. Throws std::invalid_argument.
int checked_episodes(std::string_view name, const RunOptions& options);

// turn: rates x forward speeds x both ways, one trial an episode.
inline constexpr int kTurnTrials = 30;

// `episodes` is RunOptions::episodes or the registry's default; omni and controller-noise run
// once, push takes it as the impulse levels per direction, models as max-speed's episodes.
ScenarioResult run_omni(const WorldFactory& make_world, const RunOptions& o, int episodes);
ScenarioRun<MaxSpeedFigures> run_max_speed(const WorldFactory& make_world, const RunOptions& o, int episodes);
ScenarioRun<StabilityFigures> run_stability(const WorldFactory& make_world, const RunOptions& o, int episodes);
ScenarioRun<StraightFigures> run_straight(const WorldFactory& make_world, const RunOptions& o, int episodes);
ScenarioResult run_turn(const WorldFactory& make_world, const RunOptions& o, int episodes);
ScenarioResult run_command_tracking(const WorldFactory& make_world, const RunOptions& o, int episodes);
ScenarioResult run_command_changes(const WorldFactory& make_world, const RunOptions& o, int episodes);
ScenarioResult run_controller_noise(const WorldFactory& make_world, const RunOptions& o, int episodes);
ScenarioResult run_push(const WorldFactory& make_world, const RunOptions& o, int episodes);
ScenarioResult run_models(const WorldFactory& make_world, const RunOptions& o, int episodes);
// get-up: `episodes` trials per side.
ScenarioResult run_get_up(const WorldFactory& make_world, const RunOptions& o, int episodes);
// kick: `episodes` kicks, the feet in turn.
ScenarioResult run_kick(const WorldFactory& make_world, const RunOptions& o, int episodes);

}  // namespace strider::scenario::detail
