// strider-train: PPO on the stability scenario (paper, sections 6 and 8.3).
//
//   strider-train --config params/train/ppo.yaml --out DIR [--resume | --from RUN/checkpoint] [--steps N]
//                 [--params DIR] [--walk FILE] [--robots FILE] [--evaluate EPISODES] [--policy FILE]
//   mpirun -np N strider-train ...   (every rank collects rollouts; gradients averaged)
//
// Stage 2 of the paper (arms and COM height) starts from stage 1's network, the COM-height output
// (which stage 1 left untrained) exploring from stability.com_height_init_log_std:
//   strider-train --config params/train/ppo_stage2.yaml --from runs/train/stage1/checkpoint --out ...
//
// Training writes into DIR: curve.csv (one row per update) and curve.png (the learning curve,
// scripts/plot_training.py), checkpoint/ (every run.checkpoint_every_updates updates; --resume
// continues from it), policy.txt (the deterministic policy in the agent's weights-file format,
// policy/policy_file.hpp, at every checkpoint and at the end) and command.txt (the command line).
// One progress line per update on stderr. With run.evaluate_every_updates, the updates so
// evaluated add the deterministic policy's figures to their line and to the curve, and the best
// of them so far (by mean return) is kept in best/: a checkpoint (stage 2 can start --from it)
// and its policy.txt.
//
// --evaluate N runs N episodes of the stability environment without exploration, with the zero
// policy and (with --policy FILE) with that policy, and prints episode length and speed,
// mean +- SD, for each.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <boost/program_options.hpp>

#include "strider/common/params.hpp"
#include "strider/common/threads.hpp"
#include "strider/control/walk_params.hpp"
#include "strider/policy/layout.hpp"
#include "strider/policy/policy_file.hpp"
#include "strider/ranks/ranks.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider/scenario/metrics.hpp"
#include "strider/train/ppo.hpp"
#include "strider/train/ppo_config.hpp"
#include "strider/train/stability_env.hpp"
#include "strider/walk/walk_engine.hpp"

namespace fs = std::filesystem;
namespace po = boost::program_options;
using namespace strider;

namespace {

struct Evaluation {
  double length_mean_s = 0, length_sd_s = 0, speed_mean_m_s = 0, speed_sd_m_s = 0, return_mean = 0;
  int ended_low = 0;
};

Evaluation evaluate(const robot::RobotModel& model, const walk::WalkEngineConfig& walk_config,
                    const train::StabilityEnvParams& env_params, const std::optional<policy::Mlp>& net, int episodes,
                    unsigned threads, std::uint64_t seed) {
  std::vector<double> len(static_cast<std::size_t>(episodes)), spd(len.size()), ret(len.size());
  std::vector<int> low(len.size(), 0);
  std::atomic<int> next{0};
  auto work = [&](std::size_t) {
    train::StabilityEnvironment env(model, walk_config, env_params);
    if (net) env.set_policy(*net);
    for (int e = next++; e < episodes; e = next++) {
      const train::EpisodeFigures f = train::play_episode(env, seed + static_cast<std::uint64_t>(e), 0.0,
                                                          policy::kObservationSize, policy::kActionSize);
      const auto i = static_cast<std::size_t>(e);
      len[i] = f.length_s;
      spd[i] = f.speed_m_s;
      ret[i] = f.ret;
      low[i] = f.terminal ? 1 : 0;
    }
  };
  on_threads(threads, work);
  Evaluation ev;
  const scenario::MeanSd length = scenario::mean_sd(len), speed = scenario::mean_sd(spd);
  ev.length_mean_s = length.mean;
  ev.length_sd_s = length.sd;
  ev.speed_mean_m_s = speed.mean;
  ev.speed_sd_m_s = speed.sd;
  ev.return_mean = scenario::mean_sd(ret).mean;
  for (int l : low) ev.ended_low += l;
  return ev;
}

void print_evaluation(const char* label, const Evaluation& e, int episodes, double cap_s) {
  std::printf("%-10s %d episodes (cap %.0f s, %d fell): length %.2f +- %.2f s, speed %.3f +- %.3f m/s, return %.2f\n",
              label, episodes, cap_s, e.ended_low, e.length_mean_s, e.length_sd_s, e.speed_mean_m_s, e.speed_sd_m_s,
              e.return_mean);
}

std::string format_duration(double s) {
  char buf[32];
  const long t = std::lround(std::max(s, 0.0));
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  const ranks::Processes processes(argc, argv);
  const bool lead = processes.lead();
  std::string config_file, from_dir, out_dir, params_dir = STRIDER_DEFAULT_PARAMS, robots = STRIDER_DEFAULT_ROBOTS, policy_file,
      walk_file;
  long long steps_override = 0;
  int evaluate_episodes = 0;
  po::options_description opts("strider-train: PPO on the stability scenario (paper, sections 6 and 8.3)");
  opts.add_options()("help,h", "this help")
      ("config", po::value(&config_file), "trainer settings (params/train/ppo.yaml)")
      ("out", po::value(&out_dir), "output directory (curve, checkpoint, policy)")
      ("resume", "continue the run from OUT/checkpoint")
      ("from", po::value(&from_dir), "start a new run from another run's checkpoint directory (stage 2 from stage 1)")
      ("steps", po::value(&steps_override), "override run.total_steps")
      ("params", po::value(&params_dir), "walk parameter directory (walk.yaml, walk_machine.yaml)")
      ("walk", po::value(&walk_file), "walk parameters file replacing PARAMS/walk.yaml (e.g. params/walk_ga_two_mass.yaml)")
      ("robots", po::value(&robots), "robot model file (config/robots/nao.yaml)")
      ("evaluate", po::value(&evaluate_episodes), "evaluate N episodes without exploration instead of training")
      ("policy", po::value(&policy_file), "with --evaluate: the weights file to compare with the zero policy");
  try {
    po::variables_map vm;
    po::store(po::parse_command_line(argc, argv, opts), vm);
    po::notify(vm);
    if (vm.count("help") || config_file.empty() || (out_dir.empty() && evaluate_episodes == 0)) {
      if (lead) std::cout << opts << "\n";
      return vm.count("help") ? 0 : 2;
    }
    if (vm.count("resume") && !from_dir.empty()) throw std::invalid_argument("--resume and --from exclude each other");
    train::TrainConfig config = train::load_train_config(config_file);
    if (steps_override > 0) config.run.total_steps = static_cast<int>(steps_override);
    const robot::RobotModel model = robot::load_robot_model(robots, config.stability.robot_type);
    const walk::WalkEngineConfig walk_config = walk::load_walk_engine_config(
        params_dir, walk_file.empty() ? std::nullopt : std::optional<fs::path>(walk_file));

    if (evaluate_episodes > 0) {
      if (!lead) return 0;
      const auto threads = static_cast<unsigned>(config.run.threads);
      const std::uint64_t seed = 1000003ULL * static_cast<std::uint64_t>(config.run.seed);
      const Evaluation base =
          evaluate(model, walk_config, config.stability, std::nullopt, evaluate_episodes, threads, seed);
      print_evaluation("zero", base, evaluate_episodes, config.stability.episode_cap_s);
      if (!policy_file.empty()) {
        const Evaluation p = evaluate(model, walk_config, config.stability, policy::load_policy_file(policy_file),
                                             evaluate_episodes, threads, seed);
        print_evaluation("policy", p, evaluate_episodes, config.stability.episode_cap_s);
      }
      return 0;
    }

    const fs::path out(out_dir), checkpoint = out / "checkpoint", best = out / "best";
    if (lead) {
      fs::create_directories(out);
      std::ofstream cmd(out / "command.txt", vm.count("resume") ? std::ios::app : std::ios::trunc);
      for (int i = 0; i < argc; ++i) cmd << (i ? " " : "") << argv[i];
      cmd << '\n';
    }
    const train::ActionSpec spec = train::stability_action_spec(config.stability);
    train::PpoTrainer trainer(
        config, policy::kObservationSize, spec,
        [&](std::size_t) { return std::make_unique<train::StabilityEnvironment>(model, walk_config, config.stability); },
        {.rank = processes.rank(), .size = processes.size(), .sum = &ranks::Processes::sum});
    if (lead && processes.size() > 1)
      std::fprintf(stderr, "strider-train: %d MPI ranks, %d environments each\n", processes.size(),
                   config.run.environments);
    if (vm.count("resume")) {
      trainer.load_checkpoint(checkpoint);
      if (lead) std::fprintf(stderr, "strider-train: resumed at update %d, %lld steps\n", trainer.updates(), trainer.steps());
    } else if (!from_dir.empty()) {
      trainer.start_from_checkpoint(from_dir);
      if (lead) std::fprintf(stderr, "strider-train: starting from the network of %s\n", from_dir.c_str());
    }
    if (!vm.count("resume") && config.stability.stage == train::TrainStage::ArmsComHeight)
      trainer.set_initial_log_std(policy::index(policy::ActionSlot::ComHeightOffset),
                                  config.stability.com_height_init_log_std);
    auto write_outputs = [&] {
      std::ofstream(out / "curve.csv") << train::curve_csv(trainer.curve());
      policy::save_policy_file(out / "policy.txt", trainer.agent_policy());
    };
    const auto t0 = std::chrono::steady_clock::now();
    const long long steps0 = trainer.steps();
    while (!trainer.finished()) {
      const train::CurveRow& r = trainer.update();
      if (!lead) continue;
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double rate = static_cast<double>(trainer.steps() - steps0) / std::max(elapsed, 1e-9);
      const double left = static_cast<double>(config.run.total_steps - trainer.steps()) / std::max(rate, 1e-9);
      std::fprintf(stderr,
                   "update %d  steps %lld/%d  %.0f steps/s  episodes %d  mean return %.3f  episode %.2f s  "
                   "speed %.3f m/s  kl %.4f  std %.3f  time left %s\n",
                   r.update, r.steps, config.run.total_steps, r.steps_per_s, r.episodes, r.mean_return,
                   r.mean_length_s, r.mean_speed_m_s, r.approx_kl, r.mean_std, format_duration(left).c_str());
      if (r.evaluated())
        std::fprintf(stderr, "evaluation at update %d: %d episodes of the mean action: return %.3f  episode %.2f s  speed %.3f m/s%s\n",
                     r.update, config.run.evaluate_episodes, r.eval_return, r.eval_length_s, r.eval_speed_m_s,
                     trainer.best_so_far() ? "  (best so far: best/)" : "");
      if (trainer.best_so_far()) {
        trainer.save_checkpoint(best);
        policy::save_policy_file(best / "policy.txt", trainer.agent_policy());
      }
      std::ofstream(out / "curve.csv") << train::curve_csv(trainer.curve());
      if (trainer.at_checkpoint()) {
        trainer.save_checkpoint(checkpoint);
        write_outputs();
      }
    }
    if (!lead) return 0;
    write_outputs();
    const std::string plot = std::string("/usr/bin/python3 ") + STRIDER_PLOT_SCRIPT + " " + (out / "curve.csv").string() +
                             " " + (out / "curve.png").string();
    if (std::system(plot.c_str()) != 0) std::fprintf(stderr, "strider-train: the plot failed (%s)\n", plot.c_str());
    std::fprintf(stderr, "strider-train: %lld steps; wrote %s (curve.csv, curve.png, policy.txt, checkpoint/%s)\n",
                 trainer.steps(), out.string().c_str(), fs::exists(best / "policy.txt") ? ", best/" : "");
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "strider-train: " << e.what() << "\n";
    processes.abort_all(1);
    return 1;
  }
}
