#pragma once
// Scenarios (paper, section 8, and issue "the paper's experiments as scenarios") as code over
// the world interface (world.hpp): each runs episodes of the walk tick in a ScenarioWorld and
// turns the per-cycle logs into metrics.
//
//   omni            the omnidirectional run: walking in place; t = 10 s X = 0.05 m; 20 s X = 0,
//                   Y = 0.04 m; 30 s X = 0.05 m with Y; 40 s also alpha = 10 deg; 60 s all zero
//                   (to 70 s); step time 0.2 s. Falls, achieved velocity per segment vs command.
//   max-speed       10 m from the halfway line, straight to it at the largest step length:
//                   time, mean speed, lateral deviation, falls; eq. (10) over a 10 s walk.
//   stability       the course of stability_course.hpp: random start in a 2 m square, forward
//                   at full speed, turning at a random |alpha| in [30, 60] deg/s outside it until
//                   facing its centre again; ends when the torso is below 0.3 m or at the time
//                   cap (RunOptions::stability_cap_s; the paper has none), optionally also where
//                   the walk enters its emergency state. Length and speed mean +- SD, return of
//                   eq. (11), how many episodes reached the cap, time stepping and in the
//                   emergency state; table episodes.csv (one row per episode).
//   straight        12 m held by a proportional heading controller: success rate, mean speed,
//                   angular displacement of the arm joints and of all joints per metre, over all
//                   episodes and over the successful ones (the paper's Figures 10 and 11), and
//                   per 1 m section of the path (successful episodes); tables episodes.csv and
//                   sections.csv.
//   turn            constant turn rates (15 to 90 deg/s, both ways) at the walk's forward speed,
//                   half of it and in place, one trial an episode: 2 s straight, then 10 s of the
//                   turn, the achieved rate measured from the torso's yaw over its last 8 s.
//                   Achieved against commanded rate, falls; table turn.csv.
//   command-tracking
//                   60 s episodes of random steering commands (as strider-agent's UDP steering
//                   gives them: VX in [-0.3, 1], VY, turn rates up to 90 deg/s, stops), each held
//                   2-5 s: commanded against achieved velocity per segment (its first second
//                   skipped), falls, emergencies; table segments.csv.
//   command-changes the same over the range's corners: VX and VY each -1, 0 or 1, the turn rate
//                   -90, 0 or +90 deg/s, stops, each held 2-8 s (full speed one way straight
//                   to the other); and the commands at each fall, table falls.csv.
//   controller-noise
//                   the paper's Figures 4 and 5: the LQG (estimator, integral action, gains) of
//                   each axis on the dynamics model itself, tracking the references of a forward
//                   walk while every measured state carries N(0, 6.25e-4) noise (the paper's
//                   variance; the walk's own noise parameters are replaced for this run). The
//                   world only lends the robot's masses (two-mass split at the zero pose).
//                   RMS of measurement, estimation and tracking errors per state; table
//                   noise.csv (measured, estimated, true and reference states per cycle).
//   push            walks forward at full speed; after 2 s a push of impulse J at the torso
//                   centre from the front, back, left or right; up 3 s later or not. J grows
//                   in steps of kPushStep_n_s (episodes = levels per direction); the largest
//                   impulse survived per direction (below the first fall), and how many of the
//                   survived pushes the walk caught by an emergency stop (it stops, stands, walks
//                   on). One control episode walks without a push (a walk that falls anyway
//                   makes the thresholds meaningless; the summary says so). Embedded world only.
//   models          max-speed for each of the three dynamics models (the parameters given per
//                   model in RunOptions::models, else the common ones with the model switched),
//                   as one table.
//   get-up          the robot knocked over onto its front, back, left and right side in turn
//                   (a push, or the deliberate fall of the `fall` steering verb where the world
//                   cannot push; standing or walking; knocked again, up to four times, until it
//                   lies on the trial's side), then the motion stage (motion/motion_stage.hpp)
//                   gets it up and hands it back to the walk (get_up.hpp): per side the trials,
//                   how many were up and still standing 2 s later, the mean and longest time
//                   from down to the walk; table get_up.csv. Episodes: trials per side.
//   kick            the robot stands, the ball is put at rest before a foot (the feet in turn,
//                   0.13-0.19 m ahead of the foot's centre, up to 0.02 m to either side), the
//                   kick plays (kick.hpp): the ball's travel and direction from the heading, the
//                   falls; table kick.csv. Episodes: kicks.
//
// time_scale shortens every duration and distance of a scenario (the tests run 0.1 to 0.3);
// push keeps at least 1 s of walking before and after the push, controller-noise 10 steps.
//
// The walk runs the residual policy of RunOptions::policy (none: zero residuals, the analytical
// walk); compare_policy runs stability or straight without and with it over the same seeds (the
// paper's section 8.3: Table 5, Figures 10 and 11).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "strider/motion/motion_stage.hpp"
#include "strider/planning/dynamics_model.hpp"
#include "strider/planning/footstep_planner.hpp"
#include "strider/policy/mlp.hpp"
#include "strider/scenario/run_log.hpp"
#include "strider/scenario/stability_course.hpp"
#include "strider/scenario/world.hpp"
#include "strider/walk/walk_engine.hpp"

namespace strider::scenario {

// Makes the world of one episode (one per thread; called from the worker threads).
using WorldFactory = std::function<std::unique_ptr<ScenarioWorld>(std::uint64_t seed)>;

// The walk parameters of one dynamics model (models scenario).
struct ModelConfig {
  planning::DynamicsModelKind model = planning::DynamicsModelKind::TwoMass;
  walk::WalkEngineConfig walk;
  std::string source;  // where they came from (printed in the table)
};

struct RunOptions {
  int episodes = 0;                 // 0: the scenario's default
  std::uint64_t seed = 1;
  double time_scale = 1.0;          // in (0, 1]
  unsigned threads = 2;             // at most; one world per thread
  bool progress = true;             // episodes done, rate, time left on stderr
  walk::WalkEngineConfig walk = walk::default_walk_engine_config();
  std::vector<ModelConfig> models;  // models scenario: per-model parameters (missing ones: walk)
  // The residual policy's network (a weights file, policy_file.hpp); nullopt: zero residuals.
  // Every episode runs its own copy. The walk's walk_machine.policy.file is not read here: the
  // caller loads it (strider-scenario does, or takes --policy).
  std::optional<policy::Mlp> policy;
  double stability_cap_s = 60.0;  // stability: episode time cap before time_scale (> 0)
  // stability: an episode also ends where the walk enters its Emergency state (as the PPO
  // trainer's episodes do); false: only the paper's end (torso below 0.3 m) or the cap.
  bool stability_end_at_emergency = false;
  // max-speed, stability, straight: the episode (0-based) whose cycles the result's log holds.
  int log_episode = 0;
  // get-up, kick: the motions (params/motion/, motion::load_motion_library) and the motion
  // stage's parameters; the scenarios refuse to run without motions.
  std::optional<motion::MotionLibrary> motions;
  motion::MotionParams motion;
};

struct Metric {
  std::string key;
  double value = 0.0;
  std::string unit;
};

// One omni segment: the command and the velocity it asked for and got.
struct SegmentResult {
  double t0_s = 0.0, t1_s = 0.0;
  double x_m = 0.0, y_m = 0.0, alpha_rad = 0.0;
  double cmd_forward_m_s = 0.0, cmd_lateral_m_s = 0.0, cmd_yaw_rate_rad_s = 0.0;
  double forward_m_s = 0.0, lateral_m_s = 0.0, yaw_rate_rad_s = 0.0;
  double covered_s = 0.0;  // time walked in the segment before a fall (or its length)
};

// A per-cycle table of a scenario whose data are not a walk log (controller-noise), written as
// NAME.csv beside run.csv.
struct Table {
  std::string name;
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
};
void write_table_csv(const Table& table, const std::filesystem::path& file);

inline constexpr double kPushStep_n_s = 0.25;  // push: impulse levels J = k * step, k = 1..N

struct ScenarioResult {
  std::string name;
  std::vector<Metric> metrics;
  std::vector<SegmentResult> segments;  // omni only
  std::vector<std::string> summary;     // human-readable lines
  RunLog log;                           // the first episode's log
  std::vector<Table> tables;            // extra tables (controller-noise)
  double value(std::string_view key) const;  // throws std::out_of_range if absent
};

// A fixed command held for a duration (walk = false: stand).
struct CommandSegment {
  double duration_s = 0.0;
  planning::WalkCommand command;
  bool walk = true;
};
// Places the robot at (x, y, yaw), stands 1 s, then plays the segments; stops early at a fall.
// The log's time starts after the stand.
// The walk runs `policy` (nullopt: zero residuals).
RunLog run_command_sequence(ScenarioWorld& world, const walk::WalkEngineConfig& config,
                            const std::vector<CommandSegment>& segments, double x_m, double y_m,
                            double yaw_rad, const std::optional<policy::Mlp>& policy = std::nullopt);

// One episode of the stability course (stability_course.hpp) with the walk's own course
// parameters: the course's start for `seed`, the robot placed there, 1 s standing, then the
// course's command every cycle until the torso is low, a joint freeze, the cap or (end_at_emergency)
// the walk's Emergency. The log's time starts after the stand; its rows carry `episode`.
struct StabilityRun {
  RunLog log;
  CourseStart start;
  bool ended_low = false, ended_emergency = false, ended_frozen = false;
  bool reached_cap() const { return !ended_low && !ended_emergency && !ended_frozen; }
};
StabilityRun run_stability_course(ScenarioWorld& world, const walk::WalkEngineConfig& config, std::uint64_t seed,
                                  double cap_s, bool end_at_emergency,
                                  const std::optional<policy::Mlp>& policy = std::nullopt, int episode = 0);

// The scenarios of registry.hpp's table, in its order.
std::vector<std::string> scenario_names();
// Runs the scenario of that table called `name` (RunOptions::episodes 0: its default episodes).
// Throws std::invalid_argument for a time_scale outside (0, 1] or an unknown name.
ScenarioResult run_scenario(std::string_view name, const WorldFactory& make_world, const RunOptions& options);

// Writes metrics.json (name, metrics, segments) into dir.
void write_metrics_json(const ScenarioResult& result, const std::filesystem::path& file);

// A scenario run twice over the same seeds: the walk without a policy (zero residuals, the
// baseline) and with options.policy (paper, section 8.3: Table 5 for stability, Figures 10 and
// 11 for straight). Each arm is exactly run_scenario(name, ...) with policy unset / set.
struct PolicyComparison {
  std::string scenario;
  std::string policy_source;  // how the policy is named in the table (a file name)
  bool ends_at_emergency = false;  // stability: RunOptions::stability_end_at_emergency
  ScenarioResult baseline;
  ScenarioResult with_policy;
  std::vector<std::string> summary;  // the printed table
};
// Throws std::invalid_argument unless name is stability or straight and options.policy is set.
PolicyComparison compare_policy(std::string_view name, const WorldFactory& make_world, const RunOptions& options,
                                std::string policy_source);

// Writes into dir: comparison.csv (metric, unit, baseline, policy: every metric of the
// scenario, in its order), comparison.txt (the summary), and baseline/ and policy/ with each
// arm's run.csv, metrics.json and tables (episodes.csv, sections.csv).
void write_comparison(const PolicyComparison& comparison, const std::filesystem::path& dir);
void write_result(const ScenarioResult& result, const std::filesystem::path& dir);  // one arm

}  // namespace strider::scenario
