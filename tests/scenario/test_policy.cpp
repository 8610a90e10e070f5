// The residual policy in the scenarios (paper, section 8.3): the stability course's command rule
// on hand-made ground truths, a policy's measured effect on the arms in short episodes, the
// baseline-vs-policy comparison against separate runs of each arm and its files, and
// strider-scenario's policy options.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "open_loop_walk.hpp"
#include "scenario_support.hpp"
#include "strider/common/units.hpp"
#include "strider/policy/layout.hpp"
#include "strider/policy/policy_file.hpp"
#include "strider/scenario/stability_course.hpp"
#include "strider/common/params.hpp"
#include "strider/control/walk_params.hpp"

using namespace strider;
using namespace strider::scenario;
using strider::scenario::testing::embedded;
using strider::scenario::testing::short_options;
namespace fs = std::filesystem;

namespace {

// A course with the shipped walk's planners, a tuned walk's forward command (a sideways Y and a
// small alpha, as the GA's), and a bound on alpha large enough not to clamp.
StabilityCourseParams course_params(double max_step_angle_rad = 10.0) {
  StabilityCourseParams p = stability_course_params(short_options(1.0).walk.walk.planners);
  p.forward = {0.08, -0.03, deg_to_rad(-0.9)};
  p.max_step_angle_rad = max_step_angle_rad;
  return p;
}

void expect_forward(const planning::WalkCommand& cmd, const StabilityCourseParams& p) {
  EXPECT_EQ(cmd.step_length_m, p.forward.step_length_m);
  EXPECT_EQ(cmd.step_width_m, p.forward.step_width_m);
}

GroundTruth truth_at(double x_m, double y_m, double yaw_rad) {
  GroundTruth g;
  g.world_p_torso_m = Eigen::Vector3d(x_m, y_m, 0.33);
  g.world_R_torso = Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return g;
}

// A residual-policy network: weights N(0, weight_sd), the given output offsets (added to every
// output), the bounds of params/policy/zero.policy (arms +-0.5 rad, COM offset [-0.03, 0.02] m).
policy::Mlp make_policy(std::uint64_t seed, double weight_sd, const Eigen::VectorXd& offset) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01(0.0, 1.0);
  std::vector<policy::DenseLayer> layers;
  const std::array<std::size_t, 4> sizes{policy::kObservationSize, 16, 16, policy::kActionSize};
  for (std::size_t l = 0; l + 1 < sizes.size(); ++l) {
    policy::DenseLayer d;
    d.weight = Eigen::MatrixXd(static_cast<Eigen::Index>(sizes[l + 1]), static_cast<Eigen::Index>(sizes[l]));
    d.bias = Eigen::VectorXd(static_cast<Eigen::Index>(sizes[l + 1]));
    for (Eigen::Index i = 0; i < d.weight.size(); ++i) d.weight.data()[i] = weight_sd * n01(rng);
    for (Eigen::Index i = 0; i < d.bias.size(); ++i) d.bias[i] = weight_sd * n01(rng);
    layers.push_back(std::move(d));
  }
  const auto in = static_cast<Eigen::Index>(policy::kObservationSize), out = static_cast<Eigen::Index>(policy::kActionSize);
  policy::MlpScaling s;
  s.input_mean = Eigen::VectorXd::Zero(in);
  s.input_std = Eigen::VectorXd::Ones(in);
  s.input_clip = 10.0;
  s.output_scale = Eigen::VectorXd::Ones(out);
  s.output_offset = offset;
  s.output_min = Eigen::VectorXd::Constant(out, -0.5);
  s.output_max = Eigen::VectorXd::Constant(out, 0.5);
  const auto com = static_cast<Eigen::Index>(policy::index(policy::ActionSlot::ComHeightOffset));
  s.output_min[com] = -0.03;
  s.output_max[com] = 0.02;
  return policy::Mlp(std::move(layers), policy::Activation::Tanh, std::move(s));
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("strider_policy_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

fs::path zero_policy() { return strider::testing::source_dir() / "params/policy/zero.policy"; }

double mean_target_difference(const RunLog& a, const RunLog& b, JointId j, bool measured) {
  const std::size_t n = std::min(a.size(), b.size());
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const CycleRow &ra = a.rows()[i], &rb = b.rows()[i];
    sum += measured ? ra.joint_angle_rad[index(j)] - rb.joint_angle_rad[index(j)]
                    : ra.joint_target_rad[index(j)] - rb.joint_target_rad[index(j)];
  }
  return sum / static_cast<double>(n);
}

void expect_same_metrics(const ScenarioResult& a, const ScenarioResult& b) {
  ASSERT_EQ(a.metrics.size(), b.metrics.size());
  for (std::size_t i = 0; i < a.metrics.size(); ++i) {
    EXPECT_EQ(a.metrics[i].key, b.metrics[i].key);
    EXPECT_EQ(a.metrics[i].value, b.metrics[i].value) << a.name << " " << a.metrics[i].key;
  }
}

// comparison.csv as metric -> (baseline, policy) text fields.
std::map<std::string, std::pair<std::string, std::string>> read_comparison(const fs::path& file) {
  std::ifstream in(file);
  std::string l;
  std::getline(in, l);
  EXPECT_EQ(l, "metric,unit,baseline,policy");
  std::map<std::string, std::pair<std::string, std::string>> out;
  while (std::getline(in, l)) {
    std::vector<std::string> f;
    std::stringstream ss(l);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (!l.empty() && l.back() == ',') f.push_back("");
    EXPECT_EQ(f.size(), 4u) << l;
    if (f.size() == 4) out[f[0]] = {f[2], f[3]};
  }
  return out;
}

struct Cli {
  int status = -1;
  std::string stdout_text, stderr_text;
};

// Runs strider-scenario with the arguments (no plots); captures both streams.
Cli run_cli(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = std::string("'") + STRIDER_SCENARIO_BIN + "' " + args + " --no-plot >'" + out.string() +
                          "' 2>'" + err.string() + "'";
  Cli r;
  const int s = std::system(cmd.c_str());
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  std::ifstream o(out), e(err);
  r.stdout_text.assign(std::istreambuf_iterator<char>(o), std::istreambuf_iterator<char>());
  r.stderr_text.assign(std::istreambuf_iterator<char>(e), std::istreambuf_iterator<char>());
  return r;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The stability course's rule

TEST(StabilityCourse, StartIsInTheSquareAndRepeatsPerSeed) {
  StabilityCourse a(course_params()), b(course_params());
  for (std::uint64_t seed = 1; seed < 200; ++seed) {
    const CourseStart s = a.reset(seed);
    EXPECT_LE(std::abs(s.x_m), 1.0);
    EXPECT_LE(std::abs(s.y_m), 1.0);
    EXPECT_GE(s.yaw_rad, -kPi);
    EXPECT_LT(s.yaw_rad, kPi);
    const CourseStart t = b.reset(seed);
    EXPECT_EQ(s.x_m, t.x_m);
    EXPECT_EQ(s.y_m, t.y_m);
    EXPECT_EQ(s.yaw_rad, t.yaw_rad);
    EXPECT_FALSE(a.turning());
  }
}

TEST(StabilityCourse, TheCourseWalksTheWalksOwnCommandOrTheFullStep) {
  planning::WalkPlannerParams planners = short_options(1.0).walk.walk.planners;
  planners.default_command = {};
  const StabilityCourseParams untuned = stability_course_params(planners);
  EXPECT_EQ(untuned.forward.step_length_m, planners.footsteps.max_step_length_m);
  EXPECT_EQ(untuned.forward.step_width_m, 0.0);
  EXPECT_EQ(untuned.forward.step_angle_rad, 0.0);
  planners.default_command = {0.0826, -0.0294, deg_to_rad(-0.88)};
  const StabilityCourseParams tuned = stability_course_params(planners);
  EXPECT_EQ(tuned.forward.step_length_m, 0.0826);
  EXPECT_EQ(tuned.forward.step_width_m, -0.0294);
  EXPECT_EQ(tuned.forward.step_angle_rad, deg_to_rad(-0.88));
}

TEST(StabilityCourse, InsideWalksTheForwardCommand) {
  const StabilityCourseParams p = course_params();
  StabilityCourse c(p);
  c.reset(3);
  // Inside, whatever the heading (also away from the centre, also right at the edge).
  for (const auto& [x, y, yaw] : {std::array{0.0, 0.0, 0.0}, std::array{0.5, -0.7, 2.0},
                                  std::array{0.99, 0.99, deg_to_rad(45.0)}, std::array{-1.0, 0.3, kPi}}) {
    const planning::WalkCommand cmd = c.command(truth_at(x, y, yaw));
    expect_forward(cmd, p);
    EXPECT_EQ(cmd.step_angle_rad, p.forward.step_angle_rad) << x << " " << y;
    EXPECT_FALSE(c.turning());
  }
}

TEST(StabilityCourse, OutsideFacingTheCentreWalksStraight) {
  StabilityCourse c(course_params());
  c.reset(5);
  // (1.5, 0): the centre is at 180 deg; (1.2, 1.2): at -135 deg; (0, -1.4): at 90 deg. Within
  // 15 deg of it is facing.
  for (const auto& [x, y, to_centre_deg] :
       {std::array{1.5, 0.0, 180.0}, std::array{1.2, 1.2, -135.0}, std::array{0.0, -1.4, 90.0}})
    for (const double off_deg : {0.0, 14.0, -14.0}) {
      const planning::WalkCommand cmd = c.command(truth_at(x, y, deg_to_rad(to_centre_deg + off_deg)));
      EXPECT_EQ(cmd.step_angle_rad, c.params().forward.step_angle_rad) << x << " " << y << " " << off_deg;
      EXPECT_FALSE(c.turning());
    }
}

TEST(StabilityCourse, OutsideNotFacingTurnsAtARandomRateInRange) {
  const StabilityCourseParams p = course_params();
  const double per_rate = 2.0 * p.step_period_s;  // alpha per rad/s (alpha per two steps)
  int left = 0, right = 0;
  double lo = 1e9, hi = 0.0, sum = 0.0;
  const int n = 400;
  for (int seed = 0; seed < n; ++seed) {
    StabilityCourse c(p);
    c.reset(static_cast<std::uint64_t>(seed));
    // Outside to the right (x = 1.3), facing +x: 180 deg off the centre.
    const planning::WalkCommand cmd = c.command(truth_at(1.3, 0.2, 0.0));
    ASSERT_TRUE(c.turning());
    expect_forward(cmd, p);
    // The turn adds to the forward command's alpha.
    const double turn = cmd.step_angle_rad - p.forward.step_angle_rad;
    EXPECT_NEAR(turn, c.turn_step_angle_rad(), 1e-15);
    const double rate = std::abs(turn) / per_rate;
    EXPECT_GE(rate, deg_to_rad(30.0) - 1e-12);
    EXPECT_LE(rate, deg_to_rad(60.0) + 1e-12);
    lo = std::min(lo, rate);
    hi = std::max(hi, rate);
    sum += rate;
    (turn > 0 ? left : right) += 1;
    // The turn keeps its rate and direction while it lasts (turned 90 deg, still not facing).
    const planning::WalkCommand again = c.command(truth_at(1.35, 0.25, deg_to_rad(90.0)));
    EXPECT_EQ(again.step_angle_rad, cmd.step_angle_rad);
  }
  // Uniform on [30, 60] deg/s and either way: 400 draws cover the range, mean 45 deg/s (SD of
  // the mean 8.66 / sqrt(400) = 0.43 deg/s), directions near half and half.
  EXPECT_LT(lo, deg_to_rad(31.0));
  EXPECT_GT(hi, deg_to_rad(59.0));
  EXPECT_NEAR(sum / n, deg_to_rad(45.0), deg_to_rad(2.0));
  EXPECT_GT(left, n / 2 - 60);
  EXPECT_GT(right, n / 2 - 60);
}

TEST(StabilityCourse, TurnEndsWhenFacingOrBackInside) {
  StabilityCourse c(course_params());
  c.reset(11);
  const double straight = c.params().forward.step_angle_rad;
  EXPECT_NE(c.command(truth_at(1.3, 0.0, 0.0)).step_angle_rad, straight);
  EXPECT_TRUE(c.turning());
  // Facing the centre (at 180 deg, 10 deg off): straight.
  EXPECT_EQ(c.command(truth_at(1.3, 0.0, deg_to_rad(170.0))).step_angle_rad, straight);
  EXPECT_FALSE(c.turning());
  // Out and away again: a new turn; back inside while still not facing: straight.
  EXPECT_NE(c.command(truth_at(1.3, 0.0, 0.0)).step_angle_rad, straight);
  EXPECT_EQ(c.command(truth_at(0.9, 0.0, 0.0)).step_angle_rad, straight);
  EXPECT_FALSE(c.turning());
}

TEST(StabilityCourse, TurnIsClampedToThePlannersBound) {
  const StabilityCourseParams p = course_params(deg_to_rad(2.0));
  ASSERT_LT(p.max_step_angle_rad, deg_to_rad(30.0) * 2.0 * p.step_period_s);  // every draw above it
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    StabilityCourse c(p);
    c.reset(seed);
    // forward alpha + turn beyond the bound: the sum is clamped, whichever way the turn goes
    EXPECT_NEAR(std::abs(c.command(truth_at(-1.5, 0.0, kPi)).step_angle_rad), deg_to_rad(2.0), 1e-15);
  }
}

// ---------------------------------------------------------------------------------------------
// A policy in the episodes

// A network whose shoulder-pitch outputs are a constant +0.2 rad (every weight zero, offset
// 0.2) puts those targets 0.2 rad above the analytical walk's on average, the measured
// shoulders follow, and the arm joints without a residual stay where the walk puts them.
TEST(ScenarioPolicy, ConstantShoulderResidualRaisesTheArmTargets) {
  Eigen::VectorXd offset = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(policy::kActionSize));
  offset[0] = 0.2;  // kResidualJoints[0] = LShoulderPitch
  offset[4] = 0.2;  // kResidualJoints[4] = RShoulderPitch
  RunOptions o = short_options(0.05);  // straight 0.6 m
  o.episodes = 1;
  const ScenarioResult base = run_scenario("straight", embedded(), o);
  o.policy = make_policy(1, 0.0, offset);
  const ScenarioResult with = run_scenario("straight", embedded(), o);
  ASSERT_GT(base.log.size(), 20u);
  for (JointId j : {JointId::LShoulderPitch, JointId::RShoulderPitch}) {
    EXPECT_NEAR(mean_target_difference(with.log, base.log, j, false), 0.2, 0.02) << names(j).label;
    EXPECT_GT(mean_target_difference(with.log, base.log, j, true), 0.1) << names(j).label;
  }
  for (JointId j : {JointId::LShoulderRoll, JointId::RElbowYaw})
    EXPECT_LT(std::abs(mean_target_difference(with.log, base.log, j, false)), 0.02) << names(j).label;
  // The per-metre arm displacement is measured on the angles: both runs report one.
  EXPECT_GT(with.value("arm_displacement_per_m"), 0.0);
}

// A random network saved to a weights file and read back changes the arm joints in a stability
// episode; the shipped zero policy leaves every logged number as without a policy.
TEST(ScenarioPolicy, PolicyFileChangesTheArmsAndTheZeroPolicyChangesNothing) {
  const fs::path dir = temp_dir("file");
  policy::save_policy_file(dir / "random.policy",
                           make_policy(7, 0.3, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(policy::kActionSize))));
  RunOptions o = short_options(0.05);  // cap 3 s
  o.episodes = 1;
  const ScenarioResult base = run_scenario("stability", embedded(), o);
  o.policy = policy::load_policy_file(dir / "random.policy");
  const ScenarioResult with = run_scenario("stability", embedded(), o);
  double worst = 0.0;
  for (JointId j : policy::kResidualJoints) {
    const std::size_t n = std::min(base.log.size(), with.log.size());
    for (std::size_t i = 0; i < n; ++i)
      worst = std::max(worst, std::abs(with.log.rows()[i].joint_target_rad[index(j)] -
                                       base.log.rows()[i].joint_target_rad[index(j)]));
  }
  EXPECT_GT(worst, 0.05);
  o.policy = policy::load_policy_file(zero_policy());
  const ScenarioResult zero = run_scenario("stability", embedded(), o);
  ASSERT_EQ(zero.log.size(), base.log.size());
  for (std::size_t i = 0; i < base.log.size(); ++i) {
    ASSERT_EQ(zero.log.rows()[i].joint_target_rad, base.log.rows()[i].joint_target_rad) << i;
    ASSERT_EQ(zero.log.rows()[i].torso_x_m, base.log.rows()[i].torso_x_m) << i;
  }
  expect_same_metrics(zero, base);
  fs::remove_all(dir);
}

// ---------------------------------------------------------------------------------------------
// The comparison

// Each arm of the comparison is the separate run of the scenario with and without the policy,
// and comparison.csv carries those numbers exactly; the arms' files are there.
TEST(ScenarioPolicy, StabilityComparisonArmsAreTheSeparateRuns) {
  RunOptions o = short_options(0.05);
  o.episodes = 2;
  o.stability_cap_s = 40.0;  // 2 s
  o.policy = make_policy(3, 0.3, Eigen::VectorXd::Zero(static_cast<Eigen::Index>(policy::kActionSize)));
  const PolicyComparison c = compare_policy("stability", embedded(), o, "random.policy");
  const ScenarioResult with = run_scenario("stability", embedded(), o);
  RunOptions b = o;
  b.policy.reset();
  const ScenarioResult base = run_scenario("stability", embedded(), b);
  expect_same_metrics(c.baseline, base);
  expect_same_metrics(c.with_policy, with);
  EXPECT_EQ(base.value("time_cap"), 2.0);
  EXPECT_EQ(base.value("reached_cap") + base.value("ended_low") + base.value("ended_frozen"), 2.0);
  // Time stepping and time in the emergency state are parts of the episode.
  EXPECT_GE(base.value("stepping_mean"), 0.0);
  EXPECT_GE(base.value("emergency_mean"), 0.0);
  EXPECT_LE(base.value("stepping_mean") + base.value("emergency_mean"), base.value("length_mean") + 1e-9);
  // The episodes start where the stability course puts them for their seed.
  for (const Table& t : base.tables)
    if (t.name == "episodes") {
      ASSERT_EQ(t.rows.size(), 2u);
      for (const auto& row : t.rows) {
        StabilityCourse course(o.walk.walk.planners);
        const CourseStart start = course.reset(static_cast<std::uint64_t>(row.at(1)));
        EXPECT_EQ(row.at(2), start.x_m);
        EXPECT_EQ(row.at(3), start.y_m);
        EXPECT_EQ(row.at(4), start.yaw_rad);
      }
    }
  ASSERT_GE(c.summary.size(), 4u);
  EXPECT_NE(c.summary[3].find("random.policy"), std::string::npos);

  const fs::path dir = temp_dir("compare");
  write_comparison(c, dir);
  for (const char* f : {"comparison.csv", "comparison.txt", "baseline/run.csv", "baseline/metrics.json",
                        "baseline/episodes.csv", "policy/run.csv", "policy/metrics.json", "policy/episodes.csv"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const auto table = read_comparison(dir / "comparison.csv");
  EXPECT_EQ(table.size(), base.metrics.size());
  for (const Metric& m : base.metrics) {
    ASSERT_TRUE(table.count(m.key)) << m.key;
    EXPECT_EQ(std::stod(table.at(m.key).first), m.value) << m.key;
    EXPECT_EQ(std::stod(table.at(m.key).second), with.value(m.key)) << m.key;
  }
  // episodes.csv: one row per episode whose lengths give the mean.
  std::ifstream eps(dir / "policy/episodes.csv");
  std::string header, l;
  std::getline(eps, header);
  EXPECT_EQ(header.rfind("episode,seed,start_x_m,start_y_m,start_yaw_rad,length_s,", 0), 0u) << header;
  double sum = 0.0;
  int rows = 0;
  while (std::getline(eps, l)) {
    std::stringstream ss(l);
    std::string f;
    for (int k = 0; k < 6; ++k) std::getline(ss, f, ',');
    sum += std::stod(f);
    ++rows;
  }
  EXPECT_EQ(rows, 2);
  EXPECT_NEAR(sum / 2.0, with.value("length_mean"), 1e-6);
  fs::remove_all(dir);
}

// With stability_end_at_emergency an episode ends at the first cycle the walk is in its
// Emergency state (the trainer's rule): the first episode then lasts exactly up to the first
// Emergency row of its log without the option (the runs are the same up to there).
TEST(ScenarioPolicy, StabilityCanEndWhereTheWalkEntersItsEmergency) {
  RunOptions o = short_options(0.1);  // cap 6 s
  o.walk.walk = params::load<control::WalkParams>(strider::testing::source_dir() / "params/walk_ga_two_mass.yaml");
  // Open loop at the full 0.1 m step instead of its own 0.083 m the walk reaches its emergency
  // state within the cap (at its own, in 8.5 s on average; closed loop it does not fall).
  strider::testing::make_open_loop_as_tuned(o.walk);
  o.walk.walk.planners.default_command = {};
  o.episodes = 2;
  const ScenarioResult plain = run_scenario("stability", embedded(), o);
  const auto& rows = plain.log.rows();
  const auto first = std::find_if(rows.begin(), rows.end(), [](const CycleRow& r) {
    return r.walk_state == static_cast<int>(walk::WalkState::Emergency);
  });
  ASSERT_NE(first, rows.end()) << "the GA walk's first stability episode (seed 1) reaches its emergency state";
  o.stability_end_at_emergency = true;
  const ScenarioResult ended = run_scenario("stability", embedded(), o);
  ASSERT_FALSE(ended.log.empty());
  EXPECT_NEAR(ended.log.rows().back().time_s, first->time_s, 1e-9);
  EXPECT_EQ(ended.log.size(), static_cast<std::size_t>(first - rows.begin()) + 1);
  EXPECT_GE(ended.value("ended_emergency"), 1.0);
  EXPECT_EQ(ended.value("ended_low") + ended.value("ended_emergency") + ended.value("ended_frozen") +
                ended.value("reached_cap"),
            2.0);
  EXPECT_LE(ended.value("emergency_mean"), kCycle_s + 1e-12);
  EXPECT_EQ(plain.value("ended_emergency"), 0.0);
  EXPECT_LE(ended.value("length_mean"), plain.value("length_mean"));
}

// straight's comparison: success and the successful episodes' speed per arm, and the per-metre
// sections, whose sums are the whole displacement of the episodes.
TEST(ScenarioPolicy, StraightComparisonHasTheSections) {
  RunOptions o = short_options(0.1);  // 1.2 m: sections [0, 1) and [1, 1.2]
  o.episodes = 1;
  o.policy = policy::load_policy_file(zero_policy());
  const PolicyComparison c = compare_policy("straight", embedded(), o, "zero.policy");
  expect_same_metrics(c.baseline, c.with_policy);  // the zero policy is the baseline
  const ScenarioResult& r = c.baseline;
  ASSERT_EQ(r.value("successes"), 1.0) << "the shipped walk should walk 1.2 m";
  const double arm = r.value("section0_arm_displacement") + r.value("section1_arm_displacement");
  const double all = r.value("section0_all_displacement") + r.value("section1_all_displacement");
  EXPECT_THROW(r.value("section2_arm_displacement"), std::out_of_range);
  // One successful episode: the sections' sum is its displacement, per metre of its distance.
  double distance = 0.0;
  for (const Table& t : r.tables)
    if (t.name == "episodes") distance = t.rows.at(0).at(4);
  ASSERT_GT(distance, 1.19);
  EXPECT_NEAR(arm / distance, r.value("success_arm_displacement_per_m"), 1e-9);
  EXPECT_NEAR(all / distance, r.value("success_all_displacement_per_m"), 1e-9);
  EXPECT_GT(all, arm);
  EXPECT_THROW(compare_policy("omni", embedded(), o, "zero.policy"), std::invalid_argument);
  RunOptions none = o;
  none.policy.reset();
  EXPECT_THROW(compare_policy("straight", embedded(), none, ""), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// strider-scenario

TEST(ScenarioCli, BadPolicyFileIsOneLineNamingTheFile) {
  const fs::path dir = temp_dir("cli_bad");
  {
    std::ofstream bad(dir / "bad.policy");
    bad << "strider_policy_mlp 1\ninput_size 67\nhidden_sizes 1 4\noutput_size nine\n";
  }
  const Cli r = run_cli("stability --episodes 1 --time-scale 0.02 --policy '" + (dir / "bad.policy").string() +
                            "' --out '" + (dir / "out").string() + "'",
                        dir);
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.stderr_text.find((dir / "bad.policy").string()), std::string::npos) << r.stderr_text;
  EXPECT_EQ(std::count(r.stderr_text.begin(), r.stderr_text.end(), '\n'), 1) << r.stderr_text;
  // A missing file, named by the parameters' walk_machine.policy.file (relative to the parameter
  // folder's parent), is the same kind of error: the scenarios read that key.
  fs::create_directories(dir / "params");
  fs::copy_file(strider::testing::source_dir() / "params/walk.yaml", dir / "params/walk.yaml");
  std::ifstream machine_in(strider::testing::source_dir() / "params/walk_machine.yaml");
  std::string machine((std::istreambuf_iterator<char>(machine_in)), std::istreambuf_iterator<char>());
  const std::string key = "file: \"\"";
  ASSERT_NE(machine.find(key), std::string::npos);
  machine.replace(machine.find(key), key.size(), "file: \"missing/none.policy\"");
  std::ofstream(dir / "params/walk_machine.yaml") << machine;
  const Cli m = run_cli("straight --episodes 1 --time-scale 0.02 --params '" + (dir / "params").string() +
                            "' --out '" + (dir / "out").string() + "'",
                        dir);
  EXPECT_NE(m.status, 0);
  EXPECT_NE(m.stderr_text.find((dir / "missing/none.policy").string()), std::string::npos) << m.stderr_text;
  EXPECT_EQ(std::count(m.stderr_text.begin(), m.stderr_text.end(), '\n'), 1) << m.stderr_text;
  // --compare-policy is for stability and straight only, and not with --policy.
  EXPECT_EQ(run_cli("omni --compare-policy '" + zero_policy().string() + "'", dir).status, 2);
  EXPECT_EQ(run_cli("stability --compare-policy '" + zero_policy().string() + "' --policy '" + zero_policy().string() +
                        "'",
                    dir)
                .status,
            2);
  fs::remove_all(dir);
}

TEST(ScenarioCli, ComparePolicyWritesTheTableAndBothArms) {
  const fs::path dir = temp_dir("cli_compare");
  const Cli r = run_cli("stability --episodes 2 --time-scale 0.05 --stability-cap-s 30 --compare-policy '" +
                            zero_policy().string() + "' --out '" + (dir / "out").string() + "'",
                        dir);
  ASSERT_EQ(r.status, 0) << r.stderr_text;
  EXPECT_NE(r.stdout_text.find("ep. length mean +- SD (s)"), std::string::npos) << r.stdout_text;
  EXPECT_NE(r.stdout_text.find("policy zero.policy"), std::string::npos) << r.stdout_text;
  const auto table = read_comparison(dir / "out/comparison.csv");
  ASSERT_TRUE(table.count("length_mean"));
  EXPECT_EQ(std::stod(table.at("time_cap").first), 1.5);  // 30 s x 0.05
  for (const auto& [key, values] : table) EXPECT_EQ(values.first, values.second) << key;  // zero policy = baseline
  EXPECT_TRUE(fs::exists(dir / "out/baseline/episodes.csv"));
  EXPECT_TRUE(fs::exists(dir / "out/policy/episodes.csv"));
  fs::remove_all(dir);
}
