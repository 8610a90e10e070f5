#include "strider/learn/walk_fitness.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <condition_variable>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <utility>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "strider/common/params.hpp"
#include "strider/common/units.hpp"
#include "strider/control/walk_params.hpp"
#include "strider/planning/walk_params.hpp"
#include "strider/scenario/embedded_world.hpp"
#include "strider/scenario/metrics.hpp"
#include "strider/scenario/scenario.hpp"
#include "strider/walk/command.hpp"
#include "strider/walk/walk_params.hpp"

namespace strider::learn {
namespace {

constexpr double kFallPenalty = 100.0;         // eq. (10)
constexpr double kStartYawSpread_rad = deg_to_rad(5.0);
constexpr double kStartPositionSpread_m = 0.1;

std::vector<std::string> split_path(const std::string& name) {
  std::vector<std::string> parts;
  std::stringstream ss(name);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  return parts;
}

// The node at a dotted key path (a handle into root's tree), or an undefined node.
// (yaml-cpp: `node = other` would overwrite the node's value; reset() rebinds the handle.)
YAML::Node find_scalar(const YAML::Node& root, const std::string& name) {
  YAML::Node node;
  node.reset(root);
  for (const std::string& part : split_path(name)) {
    if (!node.IsMap() || !node[part]) return YAML::Node(YAML::NodeType::Undefined);
    const YAML::Node child = node[part];
    node.reset(child);
  }
  return node;
}

// A double as YAML text that reads back to the same value.
std::string exact_text(double v) {
  std::ostringstream out;
  out.precision(17);
  out << v;
  return out.str();
}

bool is_number(const YAML::Node& node) {
  if (!node.IsDefined() || !node.IsScalar()) return false;
  try {
    (void)node.as<double>();
    return true;
  } catch (const YAML::Exception&) {
    return false;
  }
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error(file.string() + ": cannot read the base walk parameters");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The servers of a run: an evaluation takes a free one and gives it back.
class ServerPool {
 public:
  explicit ServerPool(std::vector<scenario::ServerWorldOptions> servers)
      : servers_(std::move(servers)), busy_(servers_.size(), false) {}
  std::size_t acquire() {
    std::unique_lock lock(mutex_);
    for (;;) {
      for (std::size_t i = 0; i < busy_.size(); ++i)
        if (!busy_[i]) {
          busy_[i] = true;
          return i;
        }
      freed_.wait(lock);
    }
  }
  void release(std::size_t i) {
    {
      const std::lock_guard lock(mutex_);
      busy_[i] = false;
    }
    freed_.notify_one();
  }
  const scenario::ServerWorldOptions& options(std::size_t i) const { return servers_[i]; }

 private:
  std::vector<scenario::ServerWorldOptions> servers_;
  std::vector<bool> busy_;
  std::mutex mutex_;
  std::condition_variable freed_;
};

// One server for the lifetime of an evaluation.
struct ServerLease {
  ServerPool& pool;
  std::size_t index;
  explicit ServerLease(ServerPool& p) : pool(p), index(p.acquire()) {}
  ~ServerLease() { pool.release(index); }
  ServerLease(const ServerLease&) = delete;
  ServerLease& operator=(const ServerLease&) = delete;
};

// command-course: the steering messages and how long each is held.
struct CourseSegment {
  double vx, vy, turn_deg_s, duration_s;
};
constexpr std::array<CourseSegment, 7> kCourse{{{1.0, 0.0, 0.0, 4.0},
                                                {1.0, 0.0, 45.0, 3.0},
                                                {1.0, 0.0, -45.0, 3.0},
                                                {0.0, 1.0, 0.0, 2.0},
                                                {0.5, 0.0, 90.0, 3.0},
                                                {1.0, 0.0, -60.0, 3.0},
                                                {1.0, 0.0, 0.0, 3.0}}};
constexpr double kCourseSkip_s = 1.0;  // of each segment: the command's transition

// Runs the course and fills the outcome's course terms, displacement and fall.
void run_course(scenario::ScenarioWorld& world, const walk::WalkEngineConfig& config, int laps, double x, double y,
                double yaw, WalkOutcome& o) {
  planning::FootstepParams limits = config.walk.planners.footsteps;
  if (config.walk.planners.default_command.step_length_m > 0.0)  // VX = 1: the candidate's own step
    limits.max_step_length_m = config.walk.planners.default_command.step_length_m;
  const double period = planning::step_period_s(config.walk.planners);
  std::vector<CourseSegment> course;
  for (int lap = 0; lap < laps; ++lap) course.insert(course.end(), kCourse.begin(), kCourse.end());
  std::vector<scenario::CommandSegment> segments;
  for (const CourseSegment& c : course) {
    walk::SteeringMessage m;
    m.verb = walk::SteeringVerb::Walk;
    m.vx_fraction = c.vx;
    m.vy_fraction = c.vy;
    m.turn_rate_rad_s = deg_to_rad(c.turn_deg_s);
    segments.push_back({c.duration_s, walk::command_from_steering(m, limits, period), true});
  }
  const scenario::RunLog log = scenario::run_command_sequence(world, config, segments, x, y, yaw);
  const auto& rows = log.rows();
  if (rows.empty()) return;
  const std::size_t fall = scenario::first_fall(rows);
  o.fell = fall < rows.size();
  const std::span<const scenario::CycleRow> upright(rows.data(), fall);
  double t = 0.0, speed = 0.0, turn = 0.0, lateral = 0.0;
  int full = 0, turning = 0, sideways = 0;
  for (std::size_t k = 0; k < course.size(); ++k) {
    const CourseSegment& c = course[k];
    const planning::WalkCommand& w = segments[k].command;
    const scenario::Velocity want = scenario::commanded_velocity(w.step_length_m, w.step_width_m, w.step_angle_rad, period);
    // A segment the walk did not reach (it fell before) counts as standing still.
    const scenario::Velocity got = scenario::achieved_velocity(upright, t + kCourseSkip_s, t + c.duration_s);
    if (c.vx == 1.0) speed += got.forward_m_s, ++full;
    if (c.turn_deg_s != 0.0) turn += std::abs(got.yaw_rate_rad_s - deg_to_rad(c.turn_deg_s)), ++turning;
    if (c.vy != 0.0) lateral += std::abs(got.lateral_m_s - want.lateral_m_s), ++sideways;
    t += c.duration_s;
  }
  o.course_speed_m_s = speed / std::max(full, 1);
  o.course_turn_error_rad_s = turn / std::max(turning, 1);
  o.course_lateral_error_m_s = lateral / std::max(sideways, 1);
  o.emergencies = scenario::emergency_entries(rows);
  o.forward_m = rows.back().torso_x_m - rows.front().torso_x_m;
  o.lateral_m = rows.back().torso_y_m - rows.front().torso_y_m;
}

// The stability course after the command course: its path speed, falls and emergencies.
void run_stability(scenario::ScenarioWorld& world, const walk::WalkEngineConfig& config, double seconds,
                   std::uint64_t seed, WalkOutcome& o) {
  const scenario::StabilityRun run = scenario::run_stability_course(world, config, seed, seconds, false);
  const auto& rows = run.log.rows();
  o.fell = o.fell || !run.reached_cap() || scenario::first_fall(rows) < rows.size();
  o.stability_speed_m_s = scenario::path_length_m(rows) / seconds;
  o.emergencies += scenario::emergency_entries(rows);
}

double objective_value(const WalkOutcome& o, WalkObjective objective, const CourseWeights& w) {
  double f = 0.0;
  switch (objective) {
    case WalkObjective::Forward: f = -std::abs(o.forward_m) + std::abs(o.lateral_m); break;   // eq. (10)
    case WalkObjective::Sideways: f = -std::abs(o.lateral_m) + std::abs(o.forward_m); break;
    case WalkObjective::Turn: f = -std::abs(o.yaw_rad) + std::hypot(o.forward_m, o.lateral_m); break;
    case WalkObjective::Course:
      f = -w.speed * o.course_speed_m_s + w.turn * o.course_turn_error_rad_s + w.lateral * o.course_lateral_error_m_s +
          w.emergency * o.emergencies - w.stability * o.stability_speed_m_s;
      break;
  }
  return f + (o.fell ? kFallPenalty : 0.0);
}

}  // namespace

std::string read_walk_yaml(const std::filesystem::path& params_dir) { return read_text(params_dir / "walk.yaml"); }

std::string with_walk_model(std::string_view base_yaml, std::string_view model) {
  YAML::Node root = YAML::Load(std::string(base_yaml));
  YAML::Node node = find_scalar(root, "walk.model");
  if (!node.IsDefined() || !node.IsScalar()) throw std::invalid_argument("the base walk parameters have no walk.model");
  node = std::string(model);
  YAML::Emitter out;
  out << root;
  std::string text = out.c_str();
  (void)params::load_string<control::WalkParams>(text, "--model " + std::string(model));  // a model the walk knows
  return text;
}

bool has_numeric_key(std::string_view base_yaml, const std::string& name) {
  return is_number(find_scalar(YAML::Load(std::string(base_yaml)), name));
}

std::string overlay_parameters(std::string_view base_yaml, std::span<const std::string> names,
                               std::span<const double> values) {
  if (names.size() != values.size()) throw std::invalid_argument("overlay_parameters: names and values differ in length");
  YAML::Node root = YAML::Load(std::string(base_yaml));
  for (std::size_t i = 0; i < names.size(); ++i) {
    YAML::Node node = find_scalar(root, names[i]);
    if (!is_number(node)) throw std::invalid_argument(names[i] + ": not a number's key path in the base walk parameters");
    node = exact_text(values[i]);
  }
  // The tuned command is the walk's largest step: the footstep limits open up to it.
  const std::pair<const char*, const char*> limits[] = {{"walk.command.step_length_m", "walk.footstep.max_step_length_m"},
                                                        {"walk.command.step_width_m", "walk.footstep.max_step_width_m"},
                                                        {"walk.command.step_angle_deg", "walk.footstep.max_step_angle_deg"}};
  for (const auto& [command_key, limit_key] : limits) {
    YAML::Node command = find_scalar(root, command_key);
    YAML::Node limit = find_scalar(root, limit_key);
    if (is_number(command) && is_number(limit) && std::abs(command.as<double>()) > limit.as<double>()) {
      limit = exact_text(std::abs(command.as<double>()));
    }
  }
  YAML::Emitter out;
  out << root;
  return out.c_str();
}

namespace {

// pool: the servers' pool when setup.servers is not empty.
// machine: params_dir/walk_machine.yaml, read once per run.
WalkOutcome evaluate_walk_on(const WalkFitnessSetup& setup, const walk::WalkMachineParams& machine,
                             std::string_view base_yaml, const FitnessInput& in, WalkObjective objective,
                             ServerPool* pool) {
  WalkOutcome o;
  walk::WalkEngineConfig config = walk::default_walk_engine_config();
  config.machine = machine;
  try {
    config.walk = params::load_string<control::WalkParams>(overlay_parameters(base_yaml, in.names, in.values), "candidate");
  } catch (const params::Error&) {
    o.rejected = true;
  }
  std::mt19937_64 rng(in.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double yaw = kStartYawSpread_rad * unit(rng);
  const double x = kStartPositionSpread_m * unit(rng), y = kStartPositionSpread_m * unit(rng);
  if (!o.rejected) {
    std::unique_ptr<scenario::ScenarioWorld> world_owner;
    std::optional<ServerLease> lease;
    if (setup.servers.empty()) {
      // The server's noise and its two-decimal wire text, as the agent meets them on a server.
      world_owner = std::make_unique<scenario::EmbeddedWorld>(setup.robot, in.seed, true, scenario::PerceptionPath::Wire);
    } else {
      lease.emplace(*pool);  // a connection failure is the run's error, not the candidate's
      world_owner = std::make_unique<scenario::ServerWorld>(setup.robot, lease->pool.options(lease->index));
    }
    scenario::ScenarioWorld& world = *world_owner;
    try {
      if (objective == WalkObjective::Course) {
        run_course(world, config, setup.course.laps, x, y, yaw, o);
        // The same world, the robot placed anew.
        if (setup.course.stability_s > 0.0 && !o.fell) run_stability(world, config, setup.course.stability_s, in.seed, o);
      } else {
        const scenario::RunLog log = scenario::run_command_sequence(
            world, config, {{setup.duration_s, config.walk.planners.default_command, true}}, x, y, yaw);
        const auto& rows = log.rows();
        if (!rows.empty()) {
          const double dx = rows.back().torso_x_m - rows.front().torso_x_m;
          const double dy = rows.back().torso_y_m - rows.front().torso_y_m;
          o.forward_m = std::cos(yaw) * dx + std::sin(yaw) * dy;
          o.lateral_m = -std::sin(yaw) * dx + std::cos(yaw) * dy;
          for (std::size_t i = 1; i < rows.size(); ++i)
            o.yaw_rad += scenario::angle_difference(rows[i].torso_yaw_rad, rows[i - 1].torso_yaw_rad);
          o.fell = scenario::first_fall(rows) < rows.size();
        }
      }
    } catch (const std::invalid_argument&) {
      o.rejected = true;  // the engine's own checks (timings, COM motion, reach)
    } catch (const std::runtime_error&) {
      o.rejected = true;  // e.g. control::DareError: no stabilising LQG for these parameters
    }
  }
  if (o.rejected) {
    o = WalkOutcome{};
    o.rejected = true;
    o.fell = true;
  }
  o.fitness = objective_value(o, objective, setup.course);
  return o;
}

}  // namespace

WalkOutcome evaluate_walk(const WalkFitnessSetup& setup, std::string_view base_yaml, const FitnessInput& in,
                          WalkObjective objective) {
  ServerPool pool(setup.servers);
  return evaluate_walk_on(setup, params::load<walk::WalkMachineParams>(setup.params_dir / "walk_machine.yaml"),
                          base_yaml, in, objective, &pool);
}

std::vector<scenario::ServerWorldOptions> parse_server_list(std::string_view list) {
  std::vector<scenario::ServerWorldOptions> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t end = std::min(list.find(',', start), list.size());
    const std::string_view entry = list.substr(start, end - start);
    const auto fail = [&] {
      throw std::invalid_argument("server '" + std::string(entry) + "' is not HOST:AGENT_PORT:MONITOR_PORT");
    };
    const std::size_t b = entry.rfind(':');
    const std::size_t a = b == std::string_view::npos || b == 0 ? std::string_view::npos : entry.rfind(':', b - 1);
    if (a == std::string_view::npos || a == 0) fail();
    const auto port = [&](std::string_view s) {
      unsigned v = 0;
      const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
      if (r.ec != std::errc() || r.ptr != s.data() + s.size() || v == 0 || v > 65535) fail();
      return static_cast<std::uint16_t>(v);
    };
    scenario::ServerWorldOptions o;
    o.host = std::string(entry.substr(0, a));
    o.agent_port = port(entry.substr(a + 1, b - a - 1));
    o.monitor_port = port(entry.substr(b + 1));
    out.push_back(o);
    start = end + 1;
  }
  return out;
}

bool is_walk_fitness(std::string_view name) {
  return name == "max-speed" || name == "sideways-speed" || name == "turn-rate" || name == "command-course";
}

CourseWeights load_course_weights(const std::string& optimize_file) {
  CourseWeights w;
  const YAML::Node root = YAML::LoadFile(optimize_file);
  const YAML::Node course = root["optimize"] ? root["optimize"]["course"] : YAML::Node();
  if (!course) return w;
  const auto fail = [&](const std::string& key, const std::string& what) {
    throw std::runtime_error(optimize_file + ": optimize.course" + (key.empty() ? "" : "." + key) + " " + what);
  };
  if (!course.IsMap()) fail("", "is not a block of keys (speed, turn, lateral, emergency, laps, stability_s, stability)");
  for (const auto& kv : course) {
    const std::string key = kv.first.as<std::string>();
    if (key == "laps") {
      const double laps = kv.second.as<double>(0.0);
      if (!(laps >= 1.0 && laps <= 20.0 && laps == std::floor(laps)))
        fail(key, "= " + kv.second.as<std::string>("?") + " is not a whole number in [1, 20]");
      w.laps = static_cast<int>(laps);
      continue;
    }
    double* field = key == "speed" ? &w.speed : key == "turn" ? &w.turn : key == "lateral" ? &w.lateral
                    : key == "emergency" ? &w.emergency : key == "stability" ? &w.stability
                    : key == "stability_s" ? &w.stability_s : nullptr;
    if (field == nullptr)
      fail(key, "is not a key of it (allowed: speed, turn, lateral, emergency, laps, stability_s, stability)");
    double v = 0.0;
    try {
      v = kv.second.as<double>();
    } catch (const YAML::Exception&) {
      fail(key, "= " + kv.second.as<std::string>("?") + " is not a number");
    }
    if (!(v >= 0.0 && v <= 1000.0)) fail(key, "= " + kv.second.as<std::string>("?") + " is outside [0, 1000]");
    *field = v;
  }
  return w;
}

void register_walk_fitnesses(const WalkFitnessSetup& setup) {
  const auto shared = std::make_shared<const WalkFitnessSetup>(setup);
  const auto pool = std::make_shared<ServerPool>(setup.servers);  // shared by the run's evaluations
  const auto base = std::make_shared<const std::string>(setup.base_yaml.empty() ? read_walk_yaml(setup.params_dir)
                                                                                 : setup.base_yaml);
  (void)params::load_string<control::WalkParams>(*base, (setup.params_dir / "walk.yaml").string());  // valid as it is
  const auto machine =
      std::make_shared<const walk::WalkMachineParams>(params::load<walk::WalkMachineParams>(setup.params_dir / "walk_machine.yaml"));
  const std::string help = "number key paths of " + (setup.params_dir / "walk.yaml").string() + " (e.g. walk.swing.height_m)";
  const auto add = [&](const char* name, const char* doc, WalkObjective objective) {
    register_fitness({.name = name,
                      .doc = doc,
                      .evaluate = [shared, machine, base, pool, objective](const FitnessInput& in) {
                        return evaluate_walk_on(*shared, *machine, *base, in, objective, pool.get()).fitness;
                      },
                      .knows_parameter = [base](const std::string& key) { return has_numeric_key(*base, key); },
                      .parameter_help = help});
  };
  add("max-speed", "eq. (10): -|dx| + |dy| + 100 if fallen, over a 10 s walk with the candidate's command",
      WalkObjective::Forward);
  add("sideways-speed", "-|dy| + |dx| + 100 if fallen, over the same walk", WalkObjective::Sideways);
  add("turn-rate", "-|turn| (rad) + |displacement| + 100 if fallen, over the same walk", WalkObjective::Turn);
  add("command-course", "the steered course: -speed + turn and sideways errors + emergencies (weighted) + 100 if fallen",
      WalkObjective::Course);
}

}  // namespace strider::learn
