// Short versions of every scenario on the embedded simulator: each runs, and its metrics are
// produced and plausible (finite, in physical ranges, consistent with each other and with the
// log). Whether the walk reaches its commands is test_scenario_walking's question.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "strider/policy/policy_file.hpp"

#include "open_loop_walk.hpp"
#include "scenario_support.hpp"
#include "strider/common/params.hpp"
#include "strider/common/units.hpp"
#include "strider/control/walk_params.hpp"
#include "strider/scenario/metrics.hpp"

using namespace strider;
using namespace strider::scenario;
using strider::scenario::testing::embedded;
using strider::scenario::testing::short_options;

namespace {

void expect_finite(const ScenarioResult& r) {
  ASSERT_FALSE(r.metrics.empty());
  for (const auto& m : r.metrics) EXPECT_TRUE(std::isfinite(m.value)) << r.name << " " << m.key;
}

void expect_log_consistent(const RunLog& log) {
  ASSERT_GT(log.size(), 10u);
  const auto& rows = log.rows();
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_NEAR(rows[i].time_s - rows[i - 1].time_s, kCycle_s, 1e-9);
    // Ground truth moves continuously (no teleports): < 2 m/s.
    ASSERT_LT(std::hypot(rows[i].torso_x_m - rows[i - 1].torso_x_m, rows[i].torso_y_m - rows[i - 1].torso_y_m),
              2.0 * kCycle_s);
  }
  // The log never reallocated: the reservation covered the run.
  EXPECT_LE(log.size(), log.capacity());
}

}  // namespace

TEST(Scenarios, OmniShort) {
  const ScenarioResult r = run_scenario("omni", embedded(), short_options(0.1));  // 7 s
  expect_finite(r);
  expect_log_consistent(r.log);
  ASSERT_EQ(r.segments.size(), 6u);
  EXPECT_NEAR(r.value("duration"), 7.0, 0.03 + (r.value("falls") > 0 ? 7.0 : 0.0));
  const bool fell = r.value("falls") > 0;
  EXPECT_EQ(fell, first_fall(r.log.rows()) < r.log.size());
  for (const auto& s : r.segments) {
    // The commands are the paper's.
    EXPECT_NEAR(s.cmd_forward_m_s, s.x_m / 0.2, 1e-12);
    if (s.covered_s > 0) {
      EXPECT_LT(std::abs(s.forward_m_s), 1.0);
      EXPECT_LT(std::abs(s.lateral_m_s), 1.0);
      EXPECT_LT(std::abs(s.yaw_rate_rad_s), 3.0);
    }
    if (!fell) {
      EXPECT_GT(s.covered_s, 0.5 * (s.t1_s - s.t0_s) - 0.05);
    }
  }
  // The torso stays up at walking height while not fallen.
  for (const auto& row : r.log.rows())
    if (!row.fallen) {
      EXPECT_GT(row.torso_z_m, kFallHeight_m);
    }
}

TEST(Scenarios, MaxSpeedShort) {
  RunOptions o = short_options(0.1);  // 1 m, fitness over 1 s
  o.episodes = 2;
  const ScenarioResult r = run_scenario("max-speed", embedded(), o);
  expect_finite(r);
  expect_log_consistent(r.log);
  EXPECT_EQ(r.value("episodes"), 2.0);
  EXPECT_GE(r.value("time_mean"), 0.0);
  EXPECT_LE(r.value("time_mean"), 12.0 + 0.02);  // the cap
  EXPECT_LT(std::abs(r.value("speed_mean")), 1.5);
  EXPECT_GE(r.value("lateral_deviation_mean"), 0.0);
  // eq. (10): |f| <= distance covered (< 1.5 m/s over 1 s) unless a fall added 100.
  const double f = r.value("fitness_mean");
  EXPECT_TRUE(std::abs(f) < 1.5 || (f > 97.0 && f < 101.5)) << f;
}

TEST(Scenarios, StabilityShort) {
  RunOptions o = short_options(0.05);  // cap 3 s
  o.episodes = 2;
  const ScenarioResult r = run_scenario("stability", embedded(), o);
  expect_finite(r);
  expect_log_consistent(r.log);
  EXPECT_GT(r.value("length_mean"), 0.0);
  EXPECT_LE(r.value("length_mean"), 3.0 + 0.03);
  EXPECT_GE(r.value("speed_mean"), 0.0);
  EXPECT_LT(r.value("speed_mean"), 1.5);
  // eq. (11): at least k per cycle survived, at most k + 1.5 m/s * 0.02 s.
  const double cycles = r.value("length_mean") / kCycle_s;
  EXPECT_GE(r.value("return_mean"), 0.0);
  EXPECT_LE(r.value("return_mean"), cycles * (kAliveReward + 1.5 * kCycle_s) + 1e-9);
}

TEST(Scenarios, StabilityEndsWhereTheSelfCollisionRuleFreezesJoints) {
  // A stage-2 policy trained while the embedded rule left the arms' boxes out (it shipped until
  // the policies were retrained, tests/scenario/data/arm_meets_thigh.policy); under the server's
  // rule its arm swing meets a thigh (measured: every episode ends frozen, 10 joints, most at
  // 0.96 s, as on rcssserver3d within 2.2 s). The episode ends there, with the torso still up, and its last cycle is its
  // first with frozen joints. The walk alone never freezes on the same seeds. (The walk as the
  // policy was trained on it: open loop, as tuned.)
  RunOptions o = short_options(1.0);
  o.walk.walk = params::load<control::WalkParams>(strider::testing::source_dir() / "params/walk_ga_two_mass.yaml");
  strider::testing::make_open_loop_as_tuned(o.walk);
  o.walk.machine.emergency.limits.enabled = false;
  o.episodes = 4;
  o.stability_cap_s = 10.0;
  const ScenarioResult alone = run_scenario("stability", embedded(), o);
  EXPECT_EQ(alone.value("ended_frozen"), 0.0);
  o.policy = policy::load_policy_file(strider::testing::source_dir() / "tests/scenario/data/arm_meets_thigh.policy");
  const ScenarioResult touching = run_scenario("stability", embedded(), o);
  ASSERT_GE(touching.value("ended_frozen"), 1.0);
  EXPECT_EQ(touching.value("ended_frozen") + touching.value("ended_low") + touching.value("reached_cap"), 4.0);
  const Table& t = touching.tables.front();
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(t.columns.begin(), t.columns.end(), name) - t.columns.begin());
  };
  int frozen_episode = -1;
  for (std::size_t e = 0; e < t.rows.size() && frozen_episode < 0; ++e)
    if (t.rows[e][column("ended_frozen")] == 1.0) frozen_episode = static_cast<int>(e);
  ASSERT_GE(frozen_episode, 0);
  o.log_episode = frozen_episode;
  const ScenarioResult logged = run_scenario("stability", embedded(), o);
  const auto& rows = logged.log.rows();
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.front().episode, frozen_episode);
  EXPECT_GT(rows.back().frozen_joints, 0u);
  EXPECT_GE(rows.back().torso_z_m, 0.3);
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) ASSERT_EQ(rows[i].frozen_joints, 0u) << "cycle " << i;
  o.log_episode = 4;
  EXPECT_THROW(run_scenario("stability", embedded(), o), std::invalid_argument);
}

TEST(Scenarios, StraightShort) {
  RunOptions o = short_options(0.1);  // 1.2 m, cap 12 s
  o.episodes = 2;
  const ScenarioResult r = run_scenario("straight", embedded(), o);
  expect_finite(r);
  expect_log_consistent(r.log);
  EXPECT_GE(r.value("success_rate"), 0.0);
  EXPECT_LE(r.value("success_rate"), 1.0);
  EXPECT_GE(r.value("arm_displacement_per_m"), 0.0);
  EXPECT_GE(r.value("all_displacement_per_m"), r.value("arm_displacement_per_m"));
}

TEST(Scenarios, UnknownNameAndBadScaleAreRejected) {
  EXPECT_THROW(run_scenario("nope", embedded(), short_options(0.1)), std::invalid_argument);
  EXPECT_THROW(run_scenario("omni", embedded(), short_options(0.0)), std::invalid_argument);
}

TEST(Scenarios, CsvAndJsonAreWritten) {
  const ScenarioResult r = run_scenario("omni", embedded(), short_options(0.02));
  const auto dir = std::filesystem::temp_directory_path() / ("strider_scenario_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_csv(r.log, dir / "run.csv");
  write_metrics_json(r, dir / "metrics.json");
  std::ifstream csv(dir / "run.csv");
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  EXPECT_EQ(header, csv_header());
  std::size_t columns = 1, values = 1;
  for (char c : header) columns += c == ',';
  for (char c : first) values += c == ',';
  EXPECT_EQ(columns, values);
  std::size_t lines = 1;
  for (std::string l; std::getline(csv, l);) ++lines;
  EXPECT_EQ(lines, r.log.size());
  std::ifstream json(dir / "metrics.json");
  const std::string text((std::istreambuf_iterator<char>(json)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"scenario\": \"omni\""), std::string::npos);
  EXPECT_NE(text.find("\"segment1_forward\""), std::string::npos);
  std::filesystem::remove_all(dir);
}

// The paper's Figures 4 and 5 set-up on the model: the measurement error is the N(0, 6.25e-4)
// noise (RMS 0.025, to within the sampling error of 2 x 100+ samples), the estimate beats it,
// and the controller keeps the true COM near its reference.
TEST(Scenarios, ControllerNoiseShort) {
  RunOptions o = short_options(0.25);  // 10 steps
  const ScenarioResult r = run_scenario("controller-noise", embedded(), o);
  expect_finite(r);
  ASSERT_EQ(r.tables.size(), 1u);
  const Table& t = r.tables.front();
  EXPECT_EQ(t.rows.size(), static_cast<std::size_t>(r.value("cycles")));
  EXPECT_EQ(t.rows.front().size(), t.columns.size());
  EXPECT_EQ(r.value("noise_variance"), 6.25e-4);
  const bool two_mass = o.walk.walk.planners.model == planning::DynamicsModelKind::TwoMass;
  std::vector<std::string> states{"com", "com_velocity"};
  if (two_mass) {
    states.push_back("torso");
    states.push_back("torso_velocity");
  }
  for (const char* axis : {"x", "y"})
    for (const auto& s : states) {
      const std::string k = s + "_" + axis + "_";
      EXPECT_NEAR(r.value(k + "measured_rms"), 0.025, 0.005) << k;
      EXPECT_LT(r.value(k + "estimated_rms"), r.value(k + "measured_rms")) << k;
    }
  EXPECT_LT(r.value("com_x_estimated_rms"), 0.5 * r.value("com_x_measured_rms"));
  EXPECT_LT(r.value("com_x_tracking_rms"), 0.02);
  EXPECT_LT(r.value("com_y_tracking_rms"), 0.02);
}

TEST(Scenarios, PushShort) {
  RunOptions o = short_options(0.1);  // 1 s walking, push, 1 s
  o.episodes = 2;                     // 0.25 and 0.5 N s
  const ScenarioResult r = run_scenario("push", embedded(), o);
  expect_finite(r);
  expect_log_consistent(r.log);
  EXPECT_EQ(r.value("levels"), 2.0);
  const double control = r.value("control_survived");
  EXPECT_TRUE(control == 0.0 || control == 1.0);
  for (const char* d : {"front", "back", "left", "right"}) {
    const double best = r.value(std::string("largest_survived_") + d);
    const double survived = r.value(std::string("survived_") + d);
    EXPECT_TRUE(best == 0.0 || best == 0.25 || best == 0.5) << d << " " << best;
    EXPECT_GE(survived, best / kPushStep_n_s) << d;  // every level up to best survived
    EXPECT_LE(survived, 2.0) << d;
    EXPECT_LE(r.value(std::string("survived_with_stop_") + d), survived) << d;
    EXPECT_LE(r.value(std::string("walked_on_after_stop_") + d), r.value(std::string("survived_with_stop_") + d)) << d;
  }
}

// The GA-tuned walk stops in its emergency state for 5 of the pushes it survives here (from the
// back, left and right); after each stop it walks on. The crouch used to leave the torso tilted
// past the settle bound where it clamped the front ankle: after 2 of these 5 stops the walk did
// not step again within the 3 s.
TEST(Scenarios, PushedWalkWalksOnAfterItsEmergencyStops) {
  RunOptions o = short_options(1.0);  // 2 s walking, push, 3 s
  o.walk.walk = params::load<control::WalkParams>(strider::testing::source_dir() / "params/walk_ga_two_mass.yaml");
  // The controller-error trigger at 0.06 m (the shipped 0.1 m rides through more of the pushes
  // without a stop) so that the stops this test is about happen.
  o.walk.machine.emergency.limits.max_controller_error_m = 0.06;
  o.episodes = 8;  // 0.25 to 2.0 N s
  const ScenarioResult r = run_scenario("push", embedded(), o);
  double stops = 0.0;
  for (const char* d : {"front", "back", "left", "right"}) {
    const double stopped = r.value(std::string("survived_with_stop_") + d);
    EXPECT_EQ(r.value(std::string("walked_on_after_stop_") + d), stopped) << d;
    stops += stopped;
  }
  EXPECT_GE(stops, 1.0);
}

TEST(Scenarios, ModelsShort) {
  RunOptions o = short_options(0.05);  // 0.5 m each
  o.episodes = 1;
  const ScenarioResult r = run_scenario("models", embedded(), o);
  expect_finite(r);
  expect_log_consistent(r.log);
  for (const char* m : {"lipm", "lipm_vertical_com", "two_mass"}) {
    const std::string k = std::string(m) + "_";
    EXPECT_GE(r.value(k + "time_mean"), 0.0) << m;
    EXPECT_LT(std::abs(r.value(k + "speed_mean")), 1.5) << m;
    EXPECT_GE(r.value(k + "falls"), 0.0) << m;
    EXPECT_LE(r.value(k + "reached"), 1.0) << m;
  }
  EXPECT_EQ(r.summary.size(), 4u);  // header + one line per model
}
