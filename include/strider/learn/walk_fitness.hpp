#pragma once
// The walk's fitness functions for strider-optimize, on the in-process embedded simulator.
//
//   max-speed        eq. (10) of the paper (section 8.2): a 10 s walk with the candidate's own
//                    walk command (walk.command.*), f = -|dx| + |dy| + 100 if the robot fell,
//                    dx, dy the torso's displacement along and across its start heading.
//   sideways-speed   the same walk judged sideways: f = -|dy| + |dx| + 100 if fallen.
//   turn-rate        the same walk judged by the turn: f = -|dyaw| (rad) + |(dx, dy)| + 100 if
//                    fallen (a turn on the spot).
//   command-course   the walk steered through a fixed course of velocity commands, as the agent's
//                    steering gives them (VX = 1: the candidate's own step, walk.command; the
//                    heading tracker of walk_machine.yaml closes the loop): straight, turning
//                    +-45 deg/s and -60 deg/s at full speed, 90 deg/s at half speed, sideways,
//                    straight again (kCourse in walk_fitness.cpp, 21 s), laps times over. Each
//                    segment is judged
//                    after its first second:
//                      f = -speed x (mean forward speed of the full-speed segments, m/s)
//                          + turn x (mean |achieved - commanded turn rate|, rad/s)
//                          + lateral x (|achieved - commanded sideways speed|, m/s)
//                          + emergency x (entries into the walk's Emergency) + 100 if fallen
//                          - stability x (path length / stability_s on the stability course,
//                            m/s, its falls and emergencies counted as above)
//                    with the weights of the optimisation file's optimize.course block; the
//                    stability course (scenario/stability_course.hpp, the seed's start) runs
//                    stability_s seconds after the course (the robot placed anew), unless it fell.
// A candidate is the base parameter file (params_dir/walk.yaml) with the candidate's values put
// at their key paths (the names of the optimisation file, e.g. walk.swing.height_m; degrees in
// _deg keys as in the file); params_dir/walk_machine.yaml is used as it is. A candidate the walk
// rejects at start-up (its schema, or the engine's checks such as |A_z| (2 pi / T)^2 >= g)
// scores as a fall with no displacement (100).
// Repeats: the embedded world is deterministic, so each seeded repeat starts from its own pose
// (heading uniform in +-5 deg, position in a 0.2 m square) with the server's beam noise on and the
// agent perceiving the wire text (two decimals, scenario::PerceptionPath::Wire); the
// fitness is their mean (evaluate_candidates).

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "strider/learn/fitness.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider/scenario/server_world.hpp"

namespace strider::learn {

// command-course's weights (optimize.course of the optimisation file; load_course_weights).
struct CourseWeights {
  double speed = 1.0;      // per m/s of forward speed (a reward: subtracted)
  double turn = 1.0;       // per rad/s of turn-rate error
  double lateral = 1.0;    // per m/s of sideways-speed error
  double emergency = 5.0;  // per Emergency the walk enters
  int laps = 1;            // the course driven this many times in a row (the falls of a longer walk)
  double stability_s = 0.0;  // then this long on the stability course (0: not), from the repeat's seeded start
  double stability = 1.0;    // per m/s of its path speed over that time (a reward: subtracted)
};

// The optimize.course block of an optimisation file, or the defaults where the file has none.
// Throws std::runtime_error naming the file and key for an unknown key or a value outside its
// range ([0, 1000]; laps a whole number in [1, 20]).
CourseWeights load_course_weights(const std::string& optimize_file);

struct WalkFitnessSetup {
  std::filesystem::path params_dir{};  // walk.yaml (the base) and walk_machine.yaml
  robot::RobotModel robot{};
  double duration_s = 10.0;          // the walk judged (after 1 s standing)
  std::string base_yaml{};           // the base walk parameters; empty: params_dir/walk.yaml
  // Evaluate on these SimSpark servers (rcssserver3d or strider-sim) instead of in-process
  // embedded worlds: one evaluation per server at a time, each on a fresh connection (its own
  // robot); an evaluation waits for a free server. Empty: embedded worlds.
  std::vector<scenario::ServerWorldOptions> servers{};
  CourseWeights course{};            // command-course's weights
};

// "HOST:AGENT_PORT:MONITOR_PORT[,HOST:AGENT_PORT:MONITOR_PORT...]"; throws std::invalid_argument
// naming the entry that is not of that form.
std::vector<scenario::ServerWorldOptions> parse_server_list(std::string_view list);

// params_dir/walk.yaml as text; throws std::runtime_error naming the file if unreadable.
std::string read_walk_yaml(const std::filesystem::path& params_dir);
// base_yaml with walk.model set to `model` (lipm | lipm_vertical_com | two_mass); throws
// params::Error naming the value and the choices if the walk's schema refuses it.
std::string with_walk_model(std::string_view base_yaml, std::string_view model);

enum class WalkObjective { Forward, Sideways, Turn, Course };

struct WalkOutcome {
  double forward_m = 0.0;   // along the start heading
  double lateral_m = 0.0;   // across it (left +)
  double yaw_rad = 0.0;     // accumulated turn
  bool fell = false;
  bool rejected = false;    // the walk refused the parameters
  // command-course: its terms (see above)
  double course_speed_m_s = 0.0;
  double course_turn_error_rad_s = 0.0;
  double course_lateral_error_m_s = 0.0;
  int emergencies = 0;
  double stability_speed_m_s = 0.0;  // path length / stability_s
  double fitness = 0.0;
};

// The walk parameters of one candidate as YAML text: base_yaml with each name's value replaced;
// the tuned command is the walk's largest step, so a footstep limit below |command| (length,
// width, angle) is raised to it. The result is a complete walk.yaml the agent loads as it is.
// Throws std::invalid_argument naming a key that is not a number in the base file.
std::string overlay_parameters(std::string_view base_yaml, std::span<const std::string> names,
                               std::span<const double> values);
// True if `name` is a number's key path in the base file.
bool has_numeric_key(std::string_view base_yaml, const std::string& name);

// One evaluation (the seed picks the start pose); thread-safe.
WalkOutcome evaluate_walk(const WalkFitnessSetup& setup, std::string_view base_yaml, const FitnessInput& in,
                          WalkObjective objective);

// True for the names register_walk_fitnesses adds.
bool is_walk_fitness(std::string_view name);

// Registers max-speed, sideways-speed, turn-rate and command-course (register_fitness). Reads the base file now;
// throws params::Error or std::runtime_error naming it if it cannot be read.
void register_walk_fitnesses(const WalkFitnessSetup& setup);

}  // namespace strider::learn
