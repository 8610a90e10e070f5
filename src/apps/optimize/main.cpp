// strider-optimize: tunes parameters with a genetic algorithm or CMA-ES (see
// include/strider/learn/optimizer.hpp and params/optimize/*.yaml).
//
//   strider-optimize --config params/optimize/rastrigin.yaml [--start PARAMS.yaml] [--method ga|cmaes] [--out DIR]
//                    [--resume] [--threads N] [--generations N] [--seed N]
//                    [--params DIR] [--robots FILE] [--robot-type N]
//
// Across processes or machines: `mpirun -np N strider-optimize ...` (built with MPI when Debian's
// OpenMPI is installed): every rank runs the same optimisation, evaluates its share of each
// generation and sums the fitness vectors with MPI_Allreduce, so the result equals a one-rank
// run with the same seed; rank 0 alone prints progress and writes the files.
//
// The walk fitnesses (max-speed, sideways-speed, turn-rate; learn/walk_fitness.hpp) evaluate
// candidates on the embedded simulator over DIR/walk.yaml (default: the repository's params/)
// with the robot of --robots / --robot-type; --model sets that file's walk.model. --servers
// evaluates on SimSpark servers instead (rcssserver3d or strider-sim, sync mode), one
// evaluation per server at a time (the thread count becomes the server count).
// --start takes each parameter's starting value from a parameter file (key path = its name).
// Writes DIR/checkpoint.txt (each generation), DIR/best.yaml and DIR/fitness.csv; plot with
// scripts/plot_fitness.py DIR/fitness.csv.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>
#include <sstream>
#include <vector>
#include <iostream>
#include <string>

#include "strider/learn/fitness.hpp"
#include "strider/learn/get_up_fitness.hpp"
#include "strider/learn/optimizer.hpp"
#include "strider/learn/walk_fitness.hpp"
#include "strider/ranks/ranks.hpp"
#include "strider/robot/robot_model.hpp"

namespace {

constexpr const char* kUsage =
    "usage: strider-optimize --config FILE [--start PARAMS.yaml] [--method ga|cmaes] [--out DIR] [--resume]\n"
    "                        [--threads N] [--generations N] [--seed N] [--params DIR] [--robots FILE]\n"
    "                        [--robot-type N] [--model lipm|lipm_vertical_com|two_mass]\n"
    "                        [--servers HOST:AGENT_PORT:MONITOR_PORT[,...]]\n";

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error(path.string() + ": cannot write");
}

}  // namespace

int main(int argc, char** argv) {
  using namespace strider::learn;
  const strider::ranks::Processes processes(argc, argv);
  const bool lead = processes.lead();
  std::string config_path, start_path, out_dir = "runs/optimize", method, threads, generations, seed;
  std::string params_dir = STRIDER_DEFAULT_PARAMS, robots = STRIDER_DEFAULT_ROBOTS, robot_type = "0", model, servers;
  bool resume = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](std::string& dst) {
      if (i + 1 >= argc) {
        std::cerr << "strider-optimize: " << a << " needs a value\n" << kUsage;
        std::exit(2);
      }
      dst = argv[++i];
    };
    if (a == "--config") value(config_path);
    else if (a == "--out") value(out_dir);
    else if (a == "--start") value(start_path);
    else if (a == "--method") value(method);
    else if (a == "--threads") value(threads);
    else if (a == "--generations") value(generations);
    else if (a == "--seed") value(seed);
    else if (a == "--params") value(params_dir);
    else if (a == "--robots") value(robots);
    else if (a == "--robot-type") value(robot_type);
    else if (a == "--model") value(model);
    else if (a == "--servers") value(servers);
    else if (a == "--resume") resume = true;
    else if (a == "--help" || a == "-h") {
      std::cout << kUsage << "fitnesses:";
      for (const auto& n : fitness_names()) std::cout << ' ' << n;
      std::cout << '\n';
      return 0;
    } else {
      std::cerr << "strider-optimize: unknown option " << a << '\n' << kUsage;
      return 2;
    }
  }
  if (config_path.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  try {
    std::string base = read_walk_yaml(params_dir);
    if (!model.empty()) base = with_walk_model(base, model);
    const auto server_list = servers.empty() ? std::vector<strider::scenario::ServerWorldOptions>{} : parse_server_list(servers);
    const strider::robot::RobotModel robot = strider::robot::load_robot_model(robots, std::stoi(robot_type));
    register_get_up_fitnesses({.params_dir = params_dir, .robot = robot});
    register_walk_fitnesses({.params_dir = params_dir,
                             .robot = robot,
                             .base_yaml = base,
                             .servers = server_list,
                             .course = load_course_weights(config_path)});
    OptimizeConfig config = load_optimize_config(config_path);
    if (!server_list.empty()) config.threads = static_cast<int>(server_list.size());  // one evaluation per server
    if (!start_path.empty()) apply_start_file(config, start_path);
    if (!method.empty()) config.method = parse_method(method);
    if (!threads.empty()) config.threads = std::stoi(threads);
    if (!generations.empty()) config.generations = std::stoi(generations);
    if (!seed.empty()) config.seed = std::stoull(seed);
    std::filesystem::create_directories(out_dir);
    const std::filesystem::path dir(out_dir);
    const FitnessEntry fitness = find_fitness(config.fitness);
    const RunResult result = run_optimizer(config, fitness.evaluate,
                                           {.checkpoint_path = (dir / "checkpoint.txt").string(),
                                            .resume = resume,
                                            .write_checkpoint = lead,
                                            .progress = lead ? &std::cout : nullptr,
                                            .rank = processes.rank(),
                                            .ranks = processes.size(),
                                            .combine = &strider::ranks::Processes::sum});
    if (!lead) return 0;
    if (processes.size() > 1) std::cout << "evaluated on " << processes.size() << " MPI ranks\n";
    write_file(dir / "best.yaml", best_parameters_yaml(config, result));
    write_file(dir / "fitness.csv", fitness_csv(result));
    if (is_get_up_fitness(config.fitness)) {
      // The complete motion files of the best candidate, loadable as they are.
      std::vector<std::string> names;
      for (const auto& p : config.parameters) names.push_back(p.name);
      std::filesystem::create_directories(dir / "motion");
      for (const auto& [stem, text] : overlay_motion_parameters(params_dir, names, result.best_x)) {
        write_file(dir / "motion" / (stem + ".yaml"), "# strider-optimize --config " + config_path + ": fitness " +
                                                          config.fitness + " = " + std::to_string(result.best_f) + "\n" + text);
      }
      std::cout << "wrote " << (dir / "motion").string() << "/ (the motion files)\n";
    }
    if (is_walk_fitness(config.fitness)) {
      // The complete walk parameter file of the best candidate, loadable as it is.
      std::vector<std::string> names;
      for (const auto& p : config.parameters) names.push_back(p.name);
      std::ostringstream header;
      header << "# strider-optimize --config " << config_path << " (method " << method_name(config.method) << ", seed "
             << config.seed << "): fitness " << config.fitness << " = " << result.best_f << " after "
             << result.evaluations << " evaluations, over " << (std::filesystem::path(params_dir) / "walk.yaml").string()
             << (model.empty() ? "" : ", model " + model) << "\n";
      write_file(dir / "walk.yaml", header.str() + overlay_parameters(base, names, result.best_x) + "\n");
      std::cout << "wrote " << (dir / "walk.yaml").string() << " (the whole walk parameter file)\n";
    }
    std::cout << "best fitness " << result.best_f << " after " << result.evaluations << " evaluations; wrote "
              << (dir / "best.yaml").string() << " and " << (dir / "fitness.csv").string() << '\n';
  } catch (const std::exception& e) {
    std::cerr << "strider-optimize: " << e.what() << '\n';
    processes.abort_all(1);
    return 1;
  }
  return 0;
}
