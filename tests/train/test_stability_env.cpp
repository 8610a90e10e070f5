// The stability environment: eq. (11) against the scenario stage's own return, and one short
// stretch of the scenario on the embedded simulator through the walk's policy hook.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "strider/common/units.hpp"
#include "strider/policy/layout.hpp"
#include "strider/robot/robot_model.hpp"
#include "strider/scenario/metrics.hpp"
#include "strider/planning/walk_params.hpp"
#include "strider/train/stability_env.hpp"
#include "strider/control/walk_params.hpp"
#include "strider/common/params.hpp"
#include "open_loop_walk.hpp"
#include "strider_test_paths.hpp"

namespace strider::train {
namespace {

TEST(StabilityReward, SumsToTheScenarioReturnOfEq11) {
  std::vector<scenario::CycleRow> rows(5);
  const double xs[] = {0.0, 0.01, 0.015, 0.012, 0.03}, ys[] = {0.0, 0.002, 0.01, 0.0, -0.01};
  const double yaws[] = {0.0, 0.1, 0.5, 2.0, -0.3};
  double sum = 0.0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    rows[i].torso_x_m = xs[i];
    rows[i].torso_y_m = ys[i];
    rows[i].torso_yaw_rad = yaws[i];
    if (i > 0) sum += stability_reward(xs[i] - xs[i - 1], ys[i] - ys[i - 1], yaws[i]);
  }
  EXPECT_NEAR(sum, scenario::ppo_return(rows), 1e-15);
  // Backwards is floored at 0: only the alive bonus is left.
  EXPECT_DOUBLE_EQ(stability_reward(-0.02, 0.0, 0.0), kAliveBonus);
}

TEST(StabilityReward, AlongTheCommandedDirection) {
  // Forward: eq. (11) itself; sideways to the left at heading 90 deg: travel along -x.
  EXPECT_DOUBLE_EQ(command_reward(0.01, 0.003, 0.4, 2.0, 0.0), stability_reward(0.01, 0.003, 0.4));
  EXPECT_NEAR(command_reward(-0.01, 0.0, std::numbers::pi / 2, 0.0, 0.5), 0.01 + kAliveBonus, 1e-15);
  EXPECT_NEAR(command_reward(0.0, 0.01, std::numbers::pi / 2, 0.0, 0.5), kAliveBonus, 1e-15);
  // Backward and to the right, 45 deg off the heading 0.
  EXPECT_NEAR(command_reward(-0.01, -0.01, 0.0, -1.0, -1.0), std::sqrt(2.0) * 0.01 + kAliveBonus, 1e-15);
  // No translation asked (a stop, a turn in place): the alive bonus alone.
  EXPECT_DOUBLE_EQ(command_reward(0.02, 0.01, 0.0, 0.0, 0.0), kAliveBonus);
}

TEST(StabilityActionSpec, StageOneLeavesTheComHeightOut) {
  StabilityEnvParams p;
  p.stage = TrainStage::Arms;
  const auto com = static_cast<Eigen::Index>(policy::index(policy::ActionSlot::ComHeightOffset));
  EXPECT_EQ(stability_action_spec(p).scale[com], 0.0);
  EXPECT_EQ(stability_action_spec(p).scale[0], p.arm_residual_scale_rad);
  p.stage = TrainStage::ArmsComHeight;
  EXPECT_EQ(stability_action_spec(p).scale[com], p.com_height_scale_m);
}

TEST(StabilityEnvironment, TheHookActsAndTheRewardIsEq11) {
  const robot::RobotModel model =
      robot::load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", 0);
  const walk::WalkEngineConfig config = walk::load_walk_engine_config(strider::testing::source_dir() / "params");
  StabilityEnvParams p;
  p.episode_cap_s = 0.5;
  StabilityEnvironment env(model, config, p);
  // A zero network: the action taken is the exploration alone.
  policy::Mlp zero = policy::Mlp::zeros(policy::kObservationSize, {64, 64}, policy::kActionSize);
  env.set_policy(zero);
  Eigen::VectorXd obs(static_cast<Eigen::Index>(policy::kObservationSize));
  Eigen::VectorXd act(static_cast<Eigen::Index>(policy::kActionSize));
  Eigen::VectorXd expl = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(policy::kActionSize));
  // Two episodes: the second starts as well as the first (a fresh world each).
  for (std::uint64_t seed : {3u, 4u}) {
    env.reset(seed);
    int steps = 0;
    double accel_z_sum = 0.0;
    StepResult r;
    do {
      expl[0] = 0.01 * std::sin(0.3 * steps);
      r = env.step(expl, obs, act);
      ++steps;
      EXPECT_NEAR((act - expl).cwiseAbs().maxCoeff(), 0.0, 1e-15);
      EXPECT_GE(r.reward, kAliveBonus);
      EXPECT_NEAR(r.forward_m, r.reward - kAliveBonus, 1e-15);
      accel_z_sum += obs[static_cast<Eigen::Index>(policy::observation_index(policy::ObservationBlock::Accelerometer, 2))];
    } while (r.end == StepEnd::Continue);
    EXPECT_EQ(r.end, StepEnd::Truncated) << "seed " << seed;
    EXPECT_EQ(steps, 25) << "seed " << seed;  // 0.5 s at 0.02 s
    // The observation's accelerometer block: g on z on average over the steps while the robot
    // is up (the gait's vertical acceleration swings it by up to |A_z| (2 pi / T)^2, 10 m/s^2 on
    // the default walk; lying, z reads about 0).
    EXPECT_NEAR(accel_z_sum / steps, 9.81, 1.5) << "seed " << seed;
  }
}

// Robot type 0 on the GA's fast two-mass walk (params/walk_ga_two_mass.yaml over params/), open
// loop as it was tuned: it falls within the cap (closed loop it walks the 120 s).
struct GaWalk {
  robot::RobotModel model =
      robot::load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", 0);
  walk::WalkEngineConfig config = [] {
    walk::WalkEngineConfig c = walk::load_walk_engine_config(strider::testing::source_dir() / "params");
    c.walk = params::load<control::WalkParams>(strider::testing::source_dir() / "params/walk_ga_two_mass.yaml");
    strider::testing::make_open_loop_as_tuned(c);
    return c;
  }();
};

// One episode from `seed` with zero actions, to its end; `each()` runs after every step.
template <typename Each>
StepResult run_zero_episode(StabilityEnvironment& env, std::uint64_t seed, Each each) {
  Eigen::VectorXd obs(static_cast<Eigen::Index>(policy::kObservationSize));
  Eigen::VectorXd act(static_cast<Eigen::Index>(policy::kActionSize));
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(policy::kActionSize));
  env.reset(seed);
  StepResult r;
  do {
    r = env.step(none, obs, act);
    each();
  } while (r.end == StepEnd::Continue);
  return r;
}

TEST(StabilityEnvironment, AnEpisodeEndsAtAFallOrWhereTheWalkGivesUp) {
  // The GA's fast walk without a policy: every episode ends, with the torso below 0.3 m, at a
  // self-collision freeze or at the first cycle of an Emergency; the walk gives up before most
  // falls, with the torso still high.
  const GaWalk ga;
  StabilityEnvParams p;
  p.episode_cap_s = 120.0;
  StabilityEnvironment env(ga.model, ga.config, p);
  int at_emergency = 0;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const StepResult r = run_zero_episode(env, seed, [] {});
    ASSERT_EQ(r.end, StepEnd::Terminal) << "seed " << seed << ": no end within " << env.time_s() << " s";
    const bool emergency = env.walk_state() == walk::WalkState::Emergency;
    EXPECT_TRUE(emergency || env.torso_height_m() < scenario::kStabilityEndHeight_m || env.frozen_joints() > 0) << "seed " << seed;
    if (emergency && env.torso_height_m() >= scenario::kStabilityEndHeight_m) ++at_emergency;
  }
  EXPECT_GE(at_emergency, 1);
}

TEST(StabilityEnvironment, WithoutTheWalksEmergencyOnlyTheFallEndsAnEpisode) {
  // stability.walk_emergency false: the same walk, started on the same seeds, never enters
  // Emergency; each episode ends with the torso below 0.3 m or at a self-collision freeze (the
  // feet of a falling robot can meet), and later on average than with the trigger on (the
  // trigger fires before the fall).
  const GaWalk ga;
  StabilityEnvParams p;
  p.episode_cap_s = 120.0;
  double with_trigger_s = 0.0, without_s = 0.0;
  for (bool trigger : {true, false}) {
    p.walk_emergency = trigger;
    StabilityEnvironment env(ga.model, ga.config, p);
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      bool entered = false;
      const StepResult r =
          run_zero_episode(env, seed, [&] { entered = entered || env.walk_state() == walk::WalkState::Emergency; });
      ASSERT_EQ(r.end, StepEnd::Terminal) << "seed " << seed;
      if (trigger) {
        with_trigger_s += env.time_s();
        continue;
      }
      EXPECT_FALSE(entered) << "seed " << seed;
      EXPECT_TRUE(env.torso_height_m() < scenario::kStabilityEndHeight_m || env.frozen_joints() > 0) << "seed " << seed;
      without_s += env.time_s();
    }
  }
  EXPECT_GT(without_s, with_trigger_s);
}

TEST(StabilityEnvironment, AWarmUpStartsTrainingEpisodesLaterOnTheCourse) {
  // stability.warm_up_max_s: reset() walks the course first (here up to 3 s, the GA walk alone);
  // the episode's own time starts after it, and an evaluation's start has none.
  const GaWalk ga;
  StabilityEnvParams p;
  p.warm_up_max_s = 3.0;
  StabilityEnvironment env(ga.model, ga.config, p);
  const std::uint64_t seed = 5;
  env.reset_for_evaluation(seed);
  const double start_s = env.truth().time_s;
  const Eigen::Vector3d start_p = env.truth().world_p_torso_m;
  env.reset(seed);
  const double warmed_s = env.truth().time_s;
  EXPECT_GT(warmed_s, start_s + 0.5);  // this seed's draw is longer (the walk alone survives 3 s)
  EXPECT_LE(warmed_s, start_s + p.warm_up_max_s + 1e-9);
  EXPECT_GT((env.truth().world_p_torso_m - start_p).head<2>().norm(), 0.1) << "it walked";
  EXPECT_EQ(env.time_s(), 0.0);
  env.reset(seed);
  EXPECT_EQ(env.truth().time_s, warmed_s) << "the same seed, the same warm-up";
  Eigen::VectorXd obs(static_cast<Eigen::Index>(policy::kObservationSize));
  Eigen::VectorXd act(static_cast<Eigen::Index>(policy::kActionSize));
  const Eigen::VectorXd expl = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(policy::kActionSize));
  EXPECT_EQ(env.step(expl, obs, act).end, StepEnd::Continue);
  EXPECT_DOUBLE_EQ(env.time_s(), kCycle_s);
  env.reset_for_evaluation(seed);
  EXPECT_EQ(env.truth().time_s, start_s);
}

// The turn rates an episode's commands ask for over 20 s with the zero residual.
std::vector<double> commanded_turn_rates(StabilityEnvironment& env, std::uint64_t seed, double period_s) {
  Eigen::VectorXd obs(static_cast<Eigen::Index>(policy::kObservationSize));
  Eigen::VectorXd act(static_cast<Eigen::Index>(policy::kActionSize));
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(policy::kActionSize));
  std::vector<double> rates;
  env.reset(seed);
  for (int i = 0; i < 1000 && env.step(none, obs, act).end == StepEnd::Continue; ++i) {
    const planning::WalkCommand& c = env.command();
    rates.push_back(
        scenario::commanded_velocity(c.step_length_m, c.step_width_m, c.step_angle_rad, period_s).yaw_rate_rad_s);
  }
  return rates;
}

TEST(StabilityEnvironment, CornerEpisodesTurnAtTheRangesEndsOrNotAtAll) {
  // stability.corner_fraction 1: every steered episode's turn rate is -90, 0 or +90 deg/s (the
  // corner draw); with 0 the whole range's draw gives rates in between.
  const robot::RobotModel model =
      robot::load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", 0);
  const walk::WalkEngineConfig config = walk::load_walk_engine_config(strider::testing::source_dir() / "params");
  const double period_s = planning::step_period_s(config.walk.planners);
  StabilityEnvParams p;
  p.episode_cap_s = 20.0;
  p.command_fraction = 1.0;
  StabilityEnvironment whole(model, config, p);
  p.corner_fraction = 1.0;
  StabilityEnvironment corners(model, config, p);
  const double full = deg_to_rad(90.0);
  int turning = 0, between = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    for (double r : commanded_turn_rates(corners, seed, period_s)) {
      const double off = std::min({std::abs(r), std::abs(r - full), std::abs(r + full)});
      EXPECT_LT(off, 1e-9) << "seed " << seed << ": " << r;
      turning += std::abs(r) > 1.0 ? 1 : 0;
    }
    for (double r : commanded_turn_rates(whole, seed, period_s)) between += std::abs(r) > 0.05 && std::abs(r) < full - 0.05 ? 1 : 0;
  }
  EXPECT_GT(turning, 0);
  EXPECT_GT(between, 0);
}

TEST(StabilityEnvironment, CommandEpisodesFollowRandomSteeringAndTheMixFollowsTheSeed) {
  const robot::RobotModel model =
      robot::load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", 0);
  const walk::WalkEngineConfig config = walk::load_walk_engine_config(strider::testing::source_dir() / "params");
  const planning::WalkCommand forward = planning::forward_command(config.walk.planners);
  StabilityEnvParams p;
  p.episode_cap_s = 12.0;
  p.command_fraction = 0.5;
  StabilityEnvironment env(model, config, p);
  int steered = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    env.reset_for_evaluation(seed);
    steered += env.steered() ? 1 : 0;
  }
  EXPECT_GE(steered, 10);
  EXPECT_LE(steered, 30);
  // A steered episode's commands change every 2-5 s and leave the course's forward command.
  std::uint64_t seed = 1;
  for (env.reset(seed); !env.steered(); env.reset(++seed)) {}
  Eigen::VectorXd obs(static_cast<Eigen::Index>(policy::kObservationSize));
  Eigen::VectorXd act(static_cast<Eigen::Index>(policy::kActionSize));
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(policy::kActionSize));
  int changes = 0, off_course = 0;
  planning::WalkCommand last = env.command();
  for (int i = 0; i < 500; ++i) {
    if (env.step(none, obs, act).end != StepEnd::Continue) break;
    const planning::WalkCommand& c = env.command();
    changes += i > 0 && (c.step_length_m != last.step_length_m || c.step_width_m != last.step_width_m ||
                         c.step_angle_rad != last.step_angle_rad) ? 1 : 0;
    off_course += c.step_length_m != forward.step_length_m ? 1 : 0;
    last = c;
  }
  EXPECT_GE(changes, 2) << "seed " << seed;  // 10 s: at least two new segments
  EXPECT_GT(off_course, 0) << "seed " << seed;
  // The same seed: the same choice and the same first command.
  env.reset(seed);
  EXPECT_TRUE(env.steered());
}

TEST(StabilityEnvironment, TheWirePerceptionHasTheServersTwoDecimals) {
  const robot::RobotModel model =
      robot::load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", 0);
  const walk::WalkEngineConfig config = walk::load_walk_engine_config(strider::testing::source_dir() / "params");
  const auto joint = static_cast<Eigen::Index>(policy::observation_index(policy::ObservationBlock::JointAngle, 10));
  const auto hundredths_off = [](double rad) {  // distance of the angle in 0.01 deg from a whole number
    const double h = rad * 180.0 / std::numbers::pi * 100.0;
    return std::abs(h - std::round(h));
  };
  Eigen::VectorXd obs(static_cast<Eigen::Index>(policy::kObservationSize));
  Eigen::VectorXd act(static_cast<Eigen::Index>(policy::kActionSize));
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(policy::kActionSize));
  double exact_off = 0.0, wire_off = 0.0;
  for (bool wire : {false, true}) {
    StabilityEnvParams p;
    p.wire_perception = wire;
    StabilityEnvironment env(model, config, p);
    env.reset(7);
    for (int i = 0; i < 20; ++i) {
      env.step(none, obs, act);
      (wire ? wire_off : exact_off) += hundredths_off(obs[joint]);
    }
  }
  EXPECT_LT(wire_off, 1e-6);
  EXPECT_GT(exact_off, 1.0);  // 20 exact angles: about 0.25 each off the grid
}

TEST(StabilityEnvironment, PushesComeAtTheirRateFromTheSeedAndMoveTheTorso) {
  // stability.push_rate_per_s 2 over 10 s of the default walk: about 20 pushes (a Poisson
  // count, sd 4.5), the same ones again from the same seed; with the rate 0 none, and the torso's
  // path is not the pushed one's.
  const robot::RobotModel model =
      robot::load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", 0);
  const walk::WalkEngineConfig config = walk::load_walk_engine_config(strider::testing::source_dir() / "params");
  Eigen::VectorXd obs(static_cast<Eigen::Index>(policy::kObservationSize));
  Eigen::VectorXd act(static_cast<Eigen::Index>(policy::kActionSize));
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(policy::kActionSize));
  const auto walk_10_s = [&](const StabilityEnvParams& p) {
    StabilityEnvironment env(model, config, p);
    env.reset(3);
    for (int i = 0; i < 500 && env.step(none, obs, act).end == StepEnd::Continue; ++i) {}
    return std::pair{env.pushes(), Eigen::Vector3d(env.truth().world_p_torso_m)};
  };
  StabilityEnvParams p;
  p.episode_cap_s = 10.0;
  const auto [unpushed, unpushed_p] = walk_10_s(p);
  EXPECT_EQ(unpushed, 0);
  p.push_rate_per_s = 2.0;
  p.push_max_n_s = 0.5;
  const auto [pushes, pushed_p] = walk_10_s(p);
  EXPECT_GE(pushes, 8);
  EXPECT_LE(pushes, 32);
  EXPECT_GT((pushed_p - unpushed_p).head<2>().norm(), 0.01) << "the pushes moved the torso";
  const auto [again, again_p] = walk_10_s(p);
  EXPECT_EQ(again, pushes);
  EXPECT_EQ(again_p, pushed_p) << "the same seed, the same pushes";
}

TEST(StabilityEnvironment, TheTurnTermIsTheYawRateErrorOverTwoSteps) {
  // stability.turn_error_weight w: the reward is eq. (11)'s minus w |omega - omega_c| 0.02 s, omega
  // the torso's yaw change over the last two step periods (12 cycles of the default walk) per second,
  // recomputed here from the ground truth; the same seed with w = 0 walks the same episode.
  const robot::RobotModel model =
      robot::load_robot_model(strider::testing::source_dir() / "config/robots/nao.yaml", 0);
  const walk::WalkEngineConfig config = walk::load_walk_engine_config(strider::testing::source_dir() / "params");
  const double period_s = planning::step_period_s(config.walk.planners);
  const int window = static_cast<int>(std::lround(2.0 * period_s / kCycle_s));
  ASSERT_EQ(window, 12);
  StabilityEnvParams p;
  p.episode_cap_s = 20.0;
  p.command_fraction = 1.0;  // steered: turns, stops and straight stretches
  StabilityEnvironment plain(model, config, p);
  p.turn_error_weight = 2.0;
  StabilityEnvironment weighted(model, config, p);
  plain.reset(11);
  weighted.reset(11);
  Eigen::VectorXd obs(static_cast<Eigen::Index>(policy::kObservationSize));
  Eigen::VectorXd act(static_cast<Eigen::Index>(policy::kActionSize));
  const Eigen::VectorXd none = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(policy::kActionSize));
  std::vector<double> yaw;  // unwrapped
  double last_wrapped = 0.0, largest = 0.0;
  int checked = 0;
  for (int i = 0; i < 1000; ++i) {
    const StepResult a = plain.step(none, obs, act);
    const StepResult b = weighted.step(none, obs, act);
    ASSERT_EQ(a.end, b.end);
    const double y = weighted.truth().yaw_rad();
    yaw.push_back(yaw.empty() ? y : yaw.back() + scenario::angle_difference(y, last_wrapped));
    last_wrapped = y;
    double error = 0.0;
    if (static_cast<int>(yaw.size()) > window) {
      const planning::WalkCommand& c = weighted.command();
      const double commanded =
          scenario::commanded_velocity(c.step_length_m, c.step_width_m, c.step_angle_rad, period_s).yaw_rate_rad_s;
      error = std::abs((yaw.back() - yaw[yaw.size() - 1 - static_cast<std::size_t>(window)]) / (window * kCycle_s) - commanded);
      ++checked;
    }
    EXPECT_NEAR(weighted.last_turn_error_rad_s(), error, 1e-9) << "cycle " << i;
    EXPECT_NEAR(b.reward, a.reward - 2.0 * error * kCycle_s, 1e-12) << "cycle " << i;
    largest = std::max(largest, error);
    if (a.end != StepEnd::Continue) break;
  }
  EXPECT_GT(checked, 500);
  EXPECT_GT(largest, 0.05) << "the commands' turns and changes show in the term";
}

}  // namespace
}  // namespace strider::train
