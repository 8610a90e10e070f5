// params/walk.yaml and params/walk_paper_best.yaml load through the schema, hold the documented
// values, and build every model's LQG at start-up; params/walk_ga_two_mass_fast.yaml is the tuned
// walk with a longer step.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "../planning/model_fixtures.hpp"
#include "strider/control/walk_params.hpp"
#include "strider_test_paths.hpp"

namespace strider::control {
namespace {

using planning::DynamicsModelKind;

WalkParams load_file(const char* name) {
  return params::load<WalkParams>(strider::testing::source_dir() / "params" / name);
}

TEST(WalkParams, HandTunedFileHoldsTheSchemaDefaults) {
  const WalkParams file = load_file("walk_hand_tuned.yaml");
  const WalkParams def = params::defaults<WalkParams>();
  EXPECT_EQ(file.planners.model, def.planners.model);
  EXPECT_EQ(file.planners.single_support_s, def.planners.single_support_s);
  EXPECT_EQ(file.planners.double_support_s, 0.0);  // the paper's setting
  EXPECT_EQ(file.planners.footsteps.max_step_angle_rad, def.planners.footsteps.max_step_angle_rad);
  EXPECT_EQ(file.lqg.state_weight, def.lqg.state_weight);
  EXPECT_EQ(file.lqg.measurement_noise_variance, def.lqg.measurement_noise_variance);
  // The schema defaults are the structs' own defaults.
  const LqgParams plain;
  EXPECT_EQ(def.lqg.state_weight, plain.state_weight);
  EXPECT_EQ(def.lqg.input_weight, plain.input_weight);
  EXPECT_EQ(def.lqg.process_noise_variance, plain.process_noise_variance);
  const planning::FootstepParams fp;
  EXPECT_DOUBLE_EQ(def.planners.footsteps.max_step_length_m, fp.max_step_length_m);
  EXPECT_DOUBLE_EQ(def.planners.footsteps.nominal_foot_distance_m, fp.nominal_foot_distance_m);
}

TEST(WalkParams, PaperBestFileHoldsThePapersTable) {
  const WalkParams p = load_file("walk_paper_best.yaml");
  EXPECT_DOUBLE_EQ(p.planners.single_support_s, 0.1274);
  EXPECT_DOUBLE_EQ(p.planners.default_command.step_length_m, 0.09059);
  EXPECT_DOUBLE_EQ(p.planners.default_command.step_width_m, 0.010086);
  EXPECT_NEAR(p.planners.default_command.step_angle_rad, deg_to_rad(-0.2899), 1e-15);
  EXPECT_DOUBLE_EQ(p.planners.swing_height_m, 0.038);
  EXPECT_NEAR(p.planners.torso_inclination_rad, deg_to_rad(5.601), 1e-15);
  EXPECT_DOUBLE_EQ(p.planners.com_amplitude_m, -0.004);
  EXPECT_NEAR(p.planners.torso_amplitude_rad, deg_to_rad(-1.9195), 1e-15);
  // The tuned step fits the default limits.
  EXPECT_LE(p.planners.default_command.step_length_m, p.planners.footsteps.max_step_length_m);
}

// A parameter file's values line by line (comments and blank lines dropped), without the step
// length lines if asked.
std::vector<std::string> file_values(const char* name, bool without_step_length = false) {
  std::ifstream in(strider::testing::source_dir() / "params" / name);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    const std::string value = line.substr(0, line.find('#'));
    if (value.find_first_not_of(' ') == std::string::npos) continue;
    if (without_step_length && value.find("step_length_m") != std::string::npos) continue;
    lines.push_back(value);
  }
  return lines;
}

// The default walk is the speed walk, value for value (params/walk_ga_speed.yaml holds its
// history), without the LQG's corrections.
TEST(WalkParams, DefaultFileIsTheSpeedWalk) {
  EXPECT_EQ(file_values("walk.yaml"), file_values("walk_ga_speed.yaml"));
  const WalkParams walk = load_file("walk.yaml");
  EXPECT_FALSE(walk.lqg_enabled);
  // Six whole cycles a step: every step sampled at the same times.
  EXPECT_EQ(walk.planners.step_timing, planning::StepTiming::WholeCycles);
  EXPECT_NEAR(planning::step_period_s(walk.planners), 6 * kCycle_s, 1e-15);
  EXPECT_FALSE(load_file("walk_ga_open_loop.yaml").lqg_enabled);
  EXPECT_TRUE(load_file("walk_ga_course.yaml").lqg_enabled);
}

// Robot types 1-3 walk open-loop walks of their own (each file says how it was tuned), with the
// differences from the speed walk that made them.
TEST(WalkParams, TypesOneToThreeWalkOpenLoopWalksOfTheirOwn) {
  const WalkParams speed = load_file("walk_ga_speed.yaml");
  const WalkParams one = load_file("walk_type1.yaml");
  const WalkParams two = load_file("walk_type2.yaml");
  const WalkParams three = load_file("walk_type3.yaml");
  for (const WalkParams* w : {&one, &two, &three}) {
    EXPECT_FALSE(w->lqg_enabled);
    EXPECT_LE(w->planners.default_command.step_length_m, w->planners.footsteps.max_step_length_m);
  }
  const auto period = [](const WalkParams& w) { return planning::step_period_s(w.planners); };
  // Type 1: slower steps, and a wider step angle bound for them (90 deg/s in place).
  EXPECT_GT(period(one), period(speed));
  EXPECT_GT(one.planners.footsteps.max_step_angle_rad, speed.planners.footsteps.max_step_angle_rad);
  // Type 2: shorter steps (at the speed walk's it falls).
  EXPECT_LT(two.planners.default_command.step_length_m, speed.planners.default_command.step_length_m);
  // Type 3: longer and slower steps.
  EXPECT_GT(three.planners.default_command.step_length_m, speed.planners.default_command.step_length_m);
  EXPECT_GT(period(three), period(speed));
}

// The faster walk the second pair of residual policies trains on (params/train/ppo_fast.yaml) is
// the GA-tuned walk with a longer step, every other value the same.
TEST(WalkParams, FastFileIsTheTunedWalkWithALongerStep) {
  EXPECT_EQ(file_values("walk_ga_two_mass_fast.yaml", true), file_values("walk_ga_two_mass.yaml", true));
  const WalkParams tuned = load_file("walk_ga_two_mass.yaml");
  const WalkParams fast = load_file("walk_ga_two_mass_fast.yaml");
  EXPECT_DOUBLE_EQ(fast.planners.default_command.step_length_m, 0.09);
  EXPECT_GT(fast.planners.default_command.step_length_m, tuned.planners.default_command.step_length_m);
  EXPECT_LE(fast.planners.default_command.step_length_m, fast.planners.footsteps.max_step_length_m);
}

TEST(WalkParams, BothFilesBuildEveryModelsController) {
  for (const char* file : {"walk.yaml", "walk_hand_tuned.yaml", "walk_paper_best.yaml"}) {
    const WalkParams p = load_file(file);
    for (DynamicsModelKind kind : {DynamicsModelKind::Lipm, DynamicsModelKind::LipmVerticalCom,
                                   DynamicsModelKind::TwoMass}) {
      const planning::DynamicsModel model(kind, strider::testing::nao_like_split(),
                                          planning::com_motion(p.planners));
      const LqgController lqg(model, p.lqg);
      EXPECT_EQ(lqg.bin_count(),
                model.time_varying()
                    ? static_cast<int>(std::ceil(planning::step_period_s(p.planners) / kCycle_s - 1e-9))
                    : 1)
          << file;
      EXPECT_LT(lqg.bin(0).closed_loop_radius, 1.0) << file;
    }
  }
}

TEST(WalkParams, OutOfRangeValueStopsStartUpNamingTheKey) {
  const std::string yaml = params::default_yaml<WalkParams>();
  const std::string bad = yaml.substr(0, yaml.find("single_support_s: 0.2")) + "single_support_s: 3.0" +
                          yaml.substr(yaml.find("single_support_s: 0.2") + 21);
  try {
    (void)params::load_string<WalkParams>(bad, "walk.yaml");
    FAIL() << "expected params::Error";
  } catch (const params::Error& e) {
    EXPECT_NE(std::string(e.what()).find("walk.single_support_s"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace strider::control
