#include "strider/learn/get_up_fitness.hpp"

#include <algorithm>
#include <fstream>
#include <cmath>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "strider/common/params.hpp"
#include "strider/motion/motion_config.hpp"
#include "strider/motion/motion_stage.hpp"
#include "strider/scenario/embedded_world.hpp"
#include "strider/scenario/get_up.hpp"
#include "strider/scenario/kick.hpp"
#include "strider/walk/walk_engine.hpp"

namespace strider::learn {

namespace {

constexpr const char* kMotionFiles[] = {"getup_front", "getup_back", "getup_side", "fall_front",
                                        "fall_back",   "fall_left",  "kick"};

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  if (!in) throw std::runtime_error(p.string() + ": cannot be read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t dot = s.find('.', start);
    out.push_back(s.substr(start, dot - start));
    if (dot == std::string::npos) return out;
    start = dot + 1;
  }
}

// The node at a key path below motion: (frames.<i>.duration_s, frames.<i>.joints_deg.<Joint>);
// an undefined node if there is none.
YAML::Node node_at(YAML::Node root, const std::vector<std::string>& parts) {
  if (parts.size() == 2 && parts[1] == "servo_gain_per_s") return root["motion"]["servo_gain_per_s"];
  if (parts.size() < 4 || parts[1] != "frames") return YAML::Node(YAML::NodeType::Undefined);
  YAML::Node frames = root["motion"]["frames"];
  std::size_t i = 0;
  try {
    i = std::stoul(parts[2]);
  } catch (const std::exception&) {
    return YAML::Node(YAML::NodeType::Undefined);
  }
  if (!frames.IsSequence() || i >= frames.size()) return YAML::Node(YAML::NodeType::Undefined);
  YAML::Node f = frames[i];
  if (parts.size() == 4 && parts[3] == "duration_s") return f["duration_s"];
  if (parts.size() == 5 && parts[3] == "joints_deg" && f["joints_deg"] && f["joints_deg"][parts[4]])
    return f["joints_deg"][parts[4]];
  return YAML::Node(YAML::NodeType::Undefined);
}

struct Shared {
  GetUpFitnessSetup setup;
  walk::WalkEngineConfig walk;
  std::unique_ptr<walk::WalkEngine> engine;  // the prototype each trial copies
  std::map<std::string, std::string> files;
  motion::MotionParams stage;                 // params_dir/motion/motion.yaml
};

double score(const scenario::GetUpOutcome& o, motion::LyingOn target_a, motion::LyingOn target_b) {
  if (!o.fell || (o.lying != target_a && o.lying != target_b)) return 10.0;  // not the fall this fitness tunes
  if (o.stayed_up) return o.time_to_stand_s;
  if (o.stood) return 15.0 - 5.0 * o.progress;
  return 20.0 - 5.0 * o.progress;
}

double kick_score(const scenario::KickOutcome& o) {
  return -std::min(o.forward_m, 8.0) + 3.0 * std::abs(o.direction_rad) + (o.fell ? 5.0 : o.stood ? 0.0 : 2.0) +
         0.3 * o.duration_s;
}

}  // namespace

bool is_get_up_fitness(const std::string& name) {
  return name == "get-up-front" || name == "get-up-back" || name == "get-up-side" || name == "kick";
}

namespace {

std::map<std::string, std::string> read_motion_files(const std::filesystem::path& params_dir) {
  std::map<std::string, std::string> files;
  for (const char* f : kMotionFiles) files[f] = read_text(params_dir / "motion" / (std::string(f) + ".yaml"));
  return files;
}

std::map<std::string, std::string> overlay(const std::map<std::string, std::string>& files,
                                           std::span<const std::string> names, std::span<const double> values) {
  std::map<std::string, YAML::Node> roots;
  for (const auto& [stem, text] : files) roots[stem] = YAML::Load(text);
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::vector<std::string> parts = split(names[k]);
    const auto it = roots.find(parts[0]);
    YAML::Node n = it == roots.end() ? YAML::Node(YAML::NodeType::Undefined) : node_at(it->second, parts);
    if (!n.IsDefined() || !n.IsScalar())
      throw std::invalid_argument("'" + names[k] + "' is not a number key of a motion file (e.g. getup_front.frames.1.duration_s)");
    n = values[k];
  }
  std::map<std::string, std::string> out;
  for (auto& [stem, root] : roots) {
    YAML::Emitter e;
    e << root;
    out[stem] = std::string(e.c_str()) + "\n";
  }
  return out;
}

}  // namespace

std::map<std::string, std::string> overlay_motion_parameters(const std::filesystem::path& params_dir,
                                                             std::span<const std::string> names,
                                                             std::span<const double> values) {
  return overlay(read_motion_files(params_dir), names, values);
}

namespace {

// The motions with the candidate's values; nullopt when a motion file rejects them.
std::optional<motion::MotionLibrary> library_of(const Shared& s, const FitnessInput& in) {
  motion::MotionLibrary motions;
  try {
    const auto files = overlay(s.files, in.names, in.values);
    const auto parse = [&](const char* stem) {
      return motion::parse_keyframe_motion(files.at(stem), std::string(stem) + ".yaml", s.setup.robot, &s.engine->stance());
    };
    motions.front = parse("getup_front");
    motions.back = parse("getup_back");
    motions.side = parse("getup_side");
    motions.side_right = motion::mirrored(motions.side);
    motions.falls[0] = parse("fall_front");
    motions.falls[1] = parse("fall_back");
    motions.falls[2] = parse("fall_left");
    motions.falls[3] = motion::mirrored(motions.falls[2]);
    motions.kicks[0] = parse("kick");
    motions.kicks[1] = motion::mirrored(motions.kicks[0]);
  } catch (const params::Error&) {
    return std::nullopt;
  }
  return motions;
}

bool knows_motion_parameter(const Shared& s, const std::string& key) {
  const std::vector<std::string> parts = split(key);
  if (std::find(std::begin(kMotionFiles), std::end(kMotionFiles), parts[0]) == std::end(kMotionFiles)) return false;
  const YAML::Node root = YAML::Load(s.files.at(parts[0]));
  const YAML::Node n = node_at(root, parts);
  return n.IsDefined() && n.IsScalar();
}

}  // namespace

void register_get_up_fitnesses(const GetUpFitnessSetup& setup) {
  auto shared = std::make_shared<Shared>();
  shared->setup = setup;
  shared->walk = walk::load_walk_engine_config(setup.params_dir,
                                               walk::walk_file_for_type(setup.params_dir, setup.robot.type.type));
  shared->engine = std::make_unique<walk::WalkEngine>(setup.robot, shared->walk);
  (void)motion::load_motion_library(setup.params_dir, setup.robot, shared->engine->stance());  // valid as they are
  shared->files = read_motion_files(setup.params_dir);
  shared->stage = motion::load_motion_config(setup.params_dir).stage;
  const std::shared_ptr<const Shared> s = shared;
  const auto add = [&](const char* name, const char* doc, std::array<motion::FallDirection, 2> directions) {
    register_fitness(
        {.name = name,
         .doc = doc,
         .evaluate = [s, directions](const FitnessInput& in) {
           const std::optional<motion::MotionLibrary> parsed = library_of(*s, in);
           if (!parsed) return 25.0;  // a candidate the motion files reject
           const motion::MotionLibrary& motions = *parsed;
           // Knocked over until it lies on the fitness's side (a push may throw it another way),
           // at most four times.
           std::mt19937_64 rng(in.seed);
           std::uniform_real_distribution<double> u(0.0, 1.0);
           const scenario::WorldFactory world = [&](std::uint64_t seed) -> std::unique_ptr<scenario::ScenarioWorld> {
             return std::make_unique<scenario::EmbeddedWorld>(s->setup.robot, seed, true, scenario::PerceptionPath::Wire);
           };
           const scenario::GetUpOutcome o =
               scenario::run_get_up_on_side(
                   world, in.seed, 4,
                   [&](int attempt) {
                     scenario::GetUpTrial t;
                     t.direction = directions[(in.seed + static_cast<unsigned>(attempt)) % 2];
                     t.push = (in.seed / 2 + static_cast<unsigned>(attempt)) % 2 == 0;
                     t.impulse_n_s = 4.0 + 2.0 * u(rng);  // harder pushes throw the robot the other way
                     t.before_s = 0.5 + u(rng);
                     t.walking = u(rng) < 0.5;
                     t.yaw_rad = (2.0 * u(rng) - 1.0) * 3.14159;
                     t.want = motion::lying_after(directions[0]);
                     t.or_want = motion::lying_after(directions[1]);
                     return t;
                   },
                   *s->engine, motions, s->stage, s->walk.machine.servo)
                   .outcome;
           return score(o, motion::lying_after(directions[0]), motion::lying_after(directions[1]));
         },
         .knows_parameter = [s](const std::string& key) { return knows_motion_parameter(*s, key); },
         .parameter_help = "key paths of the motion files, e.g. getup_front.frames.1.joints_deg.LHipPitch"});
  };
  using motion::FallDirection;
  add("get-up-front", "time to stand after falls onto the front (20 - 5 progress if it never stands)",
      {FallDirection::Front, FallDirection::Front});
  add("get-up-back", "time to stand after falls onto the back", {FallDirection::Back, FallDirection::Back});
  add("get-up-side", "time to stand after falls onto either side", {FallDirection::Left, FallDirection::Right});

  // The kick: per repeat one kick (scenario/kick.hpp) with a foot, a ball placement, a heading and
  // (every other kick) a walk before it drawn from the seed.
  register_fitness(
      {.name = "kick",
       .doc = "-(ball's forward travel, at most 8 m) + 3 |direction error, rad| + 5 for a fall (2 for not standing) "
              "+ 0.3 x the kick's duration (s)",
       .evaluate =
           [s](const FitnessInput& in) {
             const std::optional<motion::MotionLibrary> motions = library_of(*s, in);
             if (!motions) return 25.0;
             std::mt19937_64 rng(in.seed);
             std::uniform_real_distribution<double> u(0.0, 1.0);
             scenario::KickTrial t;
             t.foot = in.seed % 2 == 0 ? Side::Left : Side::Right;
             t.ball_ahead_m = 0.13 + 0.06 * u(rng);
             t.ball_inside_m = -0.02 + 0.04 * u(rng);
             t.yaw_rad = (2.0 * u(rng) - 1.0) * 3.14159;
             if (u(rng) < 0.5) {  // after walking, as a player kicks
               t.walk_s = 1.0 + u(rng);
               t.walk_vx = 0.1 + 0.3 * u(rng);
             }
             scenario::EmbeddedWorld world(s->setup.robot, in.seed, true, scenario::PerceptionPath::Wire);
             return kick_score(scenario::run_kick_trial(world, *s->engine, *motions, s->stage, s->walk.machine.servo, t));
           },
       .knows_parameter = [s](const std::string& key) { return knows_motion_parameter(*s, key); },
       .parameter_help = "key paths of the motion files, e.g. kick.frames.3.joints_deg.LHipPitch"});
}

}  // namespace strider::learn
