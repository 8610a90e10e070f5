// strider-scenario: runs one of the paper's experiments (include/strider/scenario/scenario.hpp)
// and writes the per-cycle CSV, metrics.json and PNG plots into --out.
//
//   strider-scenario NAME [--world embedded | --server HOST --port P --monitor-port M]
//                    [--episodes N] [--seed S] [--params FILE|DIR]
//                    [--model lipm|lipm_vertical_com|two_mass] [--out DIR] [--time-scale F]
//                    [--policy FILE | --compare-policy FILE] [--stability-cap-s S]
//                    [--stability-end-at-emergency] [--no-emergency] [--log-episode K]
//
// The walk runs the residual policy of walk_machine.policy.file in the parameters (as
// strider-agent does), or --policy FILE. --compare-policy FILE runs stability or straight twice
// over the same seeds, without a policy (the baseline) and with FILE, and writes the comparison
// (comparison.csv, comparison.txt, baseline/, policy/ and the plots of
// scripts/plot_policy_comparison.py) into --out.
//
// On a server (rcssserver3d or strider-sim, in sync mode) each episode is one robot of the
// game, so episodes run one after another (--threads is ignored).

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <utility>

#include <boost/program_options.hpp>

#include "strider/common/params.hpp"
#include "strider/control/walk_params.hpp"
#include "strider/motion/motion_config.hpp"
#include "strider/policy/residual_policy.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider/scenario/embedded_world.hpp"
#include "strider/scenario/scenario.hpp"
#include "strider/scenario/server_world.hpp"
#include "strider/walk/walk_params.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace strider;

namespace {

bool has_matplotlib() {
  return std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") == 0;
}

// The network of a weights file, checked for the residual policy's shape (PolicyFileError names
// the file).
policy::Mlp load_policy(const fs::path& file) { return *policy::ResidualPolicy::from_file(file).network(); }

// Runs a plot script; says where the plots went or why there are none.
void plot(const std::string& script, const std::string& args, const fs::path& out) {
  if (!has_matplotlib()) {
    std::cout << "plots: skipped (/usr/bin/python3 with matplotlib not found)\n";
    return;
  }
  const std::string cmd = "/usr/bin/python3 '" + script + "' " + args;
  if (std::system(cmd.c_str()) == 0) std::cout << "plots: " << out.string() << "/*.png\n";
  else std::cout << "plots: " << fs::path(script).filename().string() << " failed\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::string name, world_kind = "embedded", params, model_name, out_dir, robots = STRIDER_DEFAULT_ROBOTS;
  std::string server_host, policy_file, compare_file;
  int episodes = 0, port = 3100, monitor_port = 3200, robot_type = 0, log_episode = 0;
  unsigned threads = 2;
  std::uint64_t seed = 1;
  double time_scale = 1.0, stability_cap_s = scenario::RunOptions{}.stability_cap_s;
  bool noise = false, no_plot = false, monitor_updates = false, wire = false, end_at_emergency = false,
       no_emergency = false;
  po::options_description opts(
      "strider-scenario NAME [options]; NAME: omni, max-speed, stability, straight, controller-noise, push, models");
  opts.add_options()("help,h", "this help")
      ("world", po::value(&world_kind)->default_value(world_kind), "embedded (the in-process simulator)")
      ("server", po::value(&server_host), "run on a SimSpark server (rcssserver3d or strider-sim, sync mode) at this host")
      ("port", po::value(&port)->default_value(port), "the server's agent port")
      ("monitor-port", po::value(&monitor_port)->default_value(monitor_port), "the server's monitor port")
      ("episodes", po::value(&episodes)->default_value(0), "episodes (0: the scenario's default)")
      ("seed", po::value(&seed)->default_value(seed), "random seed")
      ("params", po::value(&params), "walk parameters: a directory with walk.yaml and walk_machine.yaml, or a walk.yaml-like file")
      ("model", po::value(&model_name), "dynamics model: lipm, lipm_vertical_com, two_mass (overrides the parameters)")
      ("out", po::value(&out_dir), "output directory (default runs/scenario/NAME)")
      ("time-scale", po::value(&time_scale)->default_value(1.0), "shorten every duration and distance by this factor")
      ("policy", po::value(&policy_file), "residual-policy weights file (default: walk_machine.policy.file of the parameters)")
      ("compare-policy", po::value(&compare_file), "stability / straight: run without a policy and with this weights file over the same seeds; write the comparison table and plots")
      ("stability-cap-s", po::value(&stability_cap_s)->default_value(stability_cap_s), "stability: episode time cap in s (times --time-scale; the paper has none)")
      ("stability-end-at-emergency", po::bool_switch(&end_at_emergency), "stability: an episode also ends where the walk enters its emergency state (as the trainer's episodes)")
      ("log-episode", po::value(&log_episode)->default_value(0), "max-speed, stability, straight: the episode (0-based) whose cycles run.csv holds")
      ("no-emergency", po::bool_switch(&no_emergency), "the walk's emergency trigger off (walk_machine.emergency.enabled: false), as the trainer's stability.walk_emergency: false")
      ("threads", po::value(&threads)->default_value(threads), "worker threads (one world each)")
      ("robots", po::value(&robots)->default_value(robots), "robot description")
      ("robot-type", po::value(&robot_type)->default_value(0), "NAO type 0-4")
      ("noise", po::bool_switch(&noise), "the server's beam and vision noise")
      ("wire-perception", po::bool_switch(&wire), "embedded: the agent perceives the server's two-decimal wire text (as on a server)")
      ("monitor-updates", po::bool_switch(&monitor_updates), "server: ground truth from the monitor's updates (5 mm) instead of (reqfullstate) every cycle")
      ("no-plot", po::bool_switch(&no_plot), "do not run the plot scripts (scripts/plot_run.py, scripts/plot_policy_comparison.py)")
      ("name", po::value(&name), "scenario");
  po::positional_options_description pos;
  pos.add("name", 1);
  try {
    po::variables_map vm;
    po::store(po::command_line_parser(argc, argv).options(opts).positional(pos).run(), vm);
    po::notify(vm);
    if (vm.count("help") || name.empty()) {
      std::cout << opts << "\n";
      return name.empty() && !vm.count("help") ? 2 : 0;
    }
    const bool on_server = vm.count("server") > 0;
    if (!on_server && world_kind != "embedded") {
      std::cerr << "strider-scenario: --world must be embedded (or give --server HOST)\n";
      return 2;
    }
    if (port < 1 || port > 65535 || monitor_port < 1 || monitor_port > 65535) {
      std::cerr << "strider-scenario: --port " << port << " / --monitor-port " << monitor_port
                << " outside [1, 65535]\n";
      return 2;
    }
    scenario::RunOptions o;
    o.episodes = episodes;
    o.seed = seed;
    o.time_scale = time_scale;
    o.threads = on_server ? 1u : threads;
    if (!(stability_cap_s > 0.0)) throw std::invalid_argument("--stability-cap-s must be > 0");
    o.stability_cap_s = stability_cap_s;
    o.stability_end_at_emergency = end_at_emergency;
    o.log_episode = log_episode;
    const bool compare = vm.count("compare-policy") > 0;
    if (compare && vm.count("policy")) {
      std::cerr << "strider-scenario: give --policy or --compare-policy, not both\n";
      return 2;
    }
    if (compare && name != "stability" && name != "straight") {
      std::cerr << "strider-scenario: --compare-policy runs stability or straight, not " << name << "\n";
      return 2;
    }
    const fs::path p = params.empty() ? fs::path(STRIDER_DEFAULT_PARAMS) : fs::path(params);
    // A folder, or a walk.yaml-like file with the walk machine of the default parameters.
    const bool folder = fs::is_directory(p);
    const fs::path params_dir = folder ? p : fs::path(STRIDER_DEFAULT_PARAMS);
    o.walk = walk::load_walk_engine_config(params_dir, folder ? walk::walk_file_for_type(params_dir, robot_type) : p);
    if (no_emergency) o.walk.machine.emergency.limits.enabled = false;
    // The residual policy: --compare-policy's file for the comparison's policy arm, else --policy,
    // else walk_machine.policy.file (relative to the parameter folder's parent).
    std::optional<fs::path> policy_path;
    if (compare) policy_path = compare_file;
    else if (vm.count("policy")) policy_path = policy_file;
    else policy_path = walk::resolve_policy_path(o.walk.machine.policy_file, params_dir);
    if (policy_path) o.policy = load_policy(*policy_path);
    if (!model_name.empty()) {
      const auto kind = planning::dynamics_model_kind(model_name);
      if (!kind) throw std::invalid_argument("--model must be lipm, lipm_vertical_com or two_mass");
      o.walk.walk.planners.model = *kind;
    }
    // models: a parameter directory may hold per-model walk parameters: the GA's
    // walk_ga_<model>.yaml, else walk_<model>.yaml (planning::kDynamicsModelNames); the other models
    // use the common parameters with the model switched.
    if (fs::is_directory(p))
      for (const auto& [kind, key] : planning::kDynamicsModelNames) {
        fs::path f = p / ("walk_ga_" + std::string(key) + ".yaml");
        if (!fs::exists(f)) f = p / ("walk_" + std::string(key) + ".yaml");
        if (!fs::exists(f)) continue;
        scenario::ModelConfig m{kind, o.walk, f.filename().string()};
        m.walk.walk = params::load<control::WalkParams>(f);
        o.models.push_back(m);
      }
    const robot::RobotModel model = robot::load_robot_model(robots, robot_type);
    o.motions = motion::load_motion_library(params_dir, model, walk::WalkEngine(model, o.walk).stance());
    o.motion = motion::load_motion_config(params_dir).stage;
    scenario::ServerWorldOptions so;
    so.host = server_host;
    so.agent_port = static_cast<std::uint16_t>(port);
    so.monitor_port = static_cast<std::uint16_t>(monitor_port);
    so.exact_truth = !monitor_updates;
    const scenario::WorldFactory factory = [&](std::uint64_t s) -> std::unique_ptr<scenario::ScenarioWorld> {
      if (on_server) return std::make_unique<scenario::ServerWorld>(model, so);
      return std::make_unique<scenario::EmbeddedWorld>(
          model, s, noise, wire ? scenario::PerceptionPath::Wire : scenario::PerceptionPath::Exact);
    };
    const fs::path out = out_dir.empty() ? fs::path("runs/scenario") / name : fs::path(out_dir);
    fs::create_directories(out);
    const std::string where = on_server ? "server " + server_host + ":" + std::to_string(port) : "embedded";
    const std::string policy_name = policy_path ? policy_path->string() : "none (zero residuals)";
    if (compare) {
      const scenario::PolicyComparison c =
          scenario::compare_policy(name, factory, o, policy_path->filename().string());
      scenario::write_comparison(c, out);
      std::cout << "strider-scenario " << name << " --compare-policy (" << where << ", seed " << seed << ")\n"
                << "  policy: " << policy_name << "\n";
      for (const auto& l : c.summary) std::cout << "  " << l << "\n";
      std::cout << "table: " << (out / "comparison.csv").string() << "\narms: " << (out / "baseline").string()
                << ", " << (out / "policy").string() << "\n";
      if (!no_plot) plot(STRIDER_COMPARE_PLOT_SCRIPT, "'" + out.string() + "'", out);
      return 0;
    }
    const scenario::ScenarioResult r = scenario::run_scenario(name, factory, o);
    scenario::write_result(r, out);
    const fs::path csv = out / "run.csv", json = out / "metrics.json";
    std::cout << "strider-scenario " << name << " (" << where << ", seed " << seed << ")\n";
    std::cout << "  policy: " << policy_name << "\n";
    for (const auto& l : r.summary) std::cout << "  " << l << "\n";
    std::cout << "log: " << csv.string() << "\nmetrics: " << json.string() << "\n";
    if (!no_plot)
      plot(STRIDER_PLOT_SCRIPT, "'" + csv.string() + "' --metrics '" + json.string() + "' --out '" + out.string() + "'",
           out);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "strider-scenario: " << e.what() << "\n";
    return 1;
  }
}
