// One invariant suite over all three dynamics models (STYLE.md 15): the planners and the LQG
// walk a closed loop on each model and must keep the same invariants.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "walk_run.hpp"

namespace strider::testing {
namespace {

using planning::DynamicsModelKind;
using planning::Side;
using planning::WalkCommand;

// Support-foot half sizes of the simulated NAO's sole (0.16 m x 0.08 m box).
constexpr double kFootHalfLength_m = 0.08;
constexpr double kFootHalfWidth_m = 0.04;

std::vector<WalkCommand> omnidirectional_commands() {
  // The paper's omnidirectional run, compressed: in place, forward, sideways, diagonal, diagonal
  // while turning, in place; each command passes a first-order lag filter (factor 0.3 per step),
  // as the walk stage smooths the operator's command.
  std::vector<WalkCommand> raw;
  auto add = [&raw](int steps, WalkCommand w) { raw.insert(raw.end(), static_cast<std::size_t>(steps), w); };
  add(4, {0.0, 0.0, 0.0});
  add(8, {0.05, 0.0, 0.0});
  add(8, {0.0, 0.04, 0.0});
  add(8, {0.05, 0.04, 0.0});
  add(8, {0.05, 0.04, deg_to_rad(10)});
  add(6, {0.0, 0.0, 0.0});
  std::vector<WalkCommand> c;
  WalkCommand f{};
  for (const WalkCommand& w : raw) {
    f.step_length_m += 0.3 * (w.step_length_m - f.step_length_m);
    f.step_width_m += 0.3 * (w.step_width_m - f.step_width_m);
    f.step_angle_rad += 0.3 * (w.step_angle_rad - f.step_angle_rad);
    c.push_back(f);
  }
  return c;
}

std::vector<WalkCommand> random_commands(unsigned seed, int steps, double scale) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<WalkCommand> c;
  for (int i = 0; i < steps; ++i) c.push_back({scale * 0.12 * u(rng), scale * 0.06 * u(rng), scale * 0.4 * u(rng)});
  return c;
}

class WalkInvariants : public ::testing::TestWithParam<DynamicsModelKind> {
 protected:
  WalkSettings settings_ = default_walk_settings(GetParam());
};

TEST_P(WalkInvariants, ComIsContinuousAcrossStepBoundaries) {
  for (const auto& commands : {omnidirectional_commands(), random_commands(7, 30, 1.0)}) {
    const WalkRun run = run_walk(settings_, initial_feet(settings_.footsteps, Side::Left), commands);
    for (std::size_t i = 1; i < run.steps.size(); ++i) {
      for (int axis = 0; axis < 2; ++axis) {
        EXPECT_NEAR(run.steps[i - 1].hip_end[axis].com_m, run.steps[i].hip_start[axis].com_m, 1e-12)
            << kind_name(GetParam()) << " step " << i << " axis " << axis;
      }
    }
  }
  // In a steady gait (in place and forward) the velocity is continuous too.
  for (const WalkCommand w : {WalkCommand{0, 0, 0}, WalkCommand{0.05, 0, 0}}) {
    const WalkRun run = run_walk(settings_, initial_feet(settings_.footsteps, Side::Left),
                                 std::vector<WalkCommand>(8, w));
    for (std::size_t i = 2; i < run.steps.size(); ++i) {
      for (int axis = 0; axis < 2; ++axis) {
        EXPECT_NEAR(run.steps[i - 1].hip_end[axis].com_velocity_m_s,
                    run.steps[i].hip_start[axis].com_velocity_m_s, 1e-9)
            << kind_name(GetParam()) << " step " << i << " axis " << axis;
      }
    }
  }
}

TEST_P(WalkInvariants, ZmpStaysInsideTheSupportFootInSingleSupport) {
  const WalkRun run = run_walk(settings_, initial_feet(settings_.footsteps, Side::Left),
                               omnidirectional_commands());
  double worst = 0.0;
  for (const CycleRecord& c : run.cycles) {
    for (const planning::Point2 z : {c.zmp_planned, c.zmp_commanded}) {
      const double dx = z.x_m - c.support.x_m, dy = z.y_m - c.support.y_m;
      const double cs = std::cos(c.support.theta_rad), sn = std::sin(c.support.theta_rad);
      const double fx = cs * dx + sn * dy, fy = -sn * dx + cs * dy;  // support-foot frame
      EXPECT_LE(std::abs(fx), kFootHalfLength_m) << kind_name(GetParam()) << " step " << c.step << " t " << c.t_s;
      EXPECT_LE(std::abs(fy), kFootHalfWidth_m) << kind_name(GetParam()) << " step " << c.step << " t " << c.t_s;
      worst = std::max(worst, std::max(std::abs(fx) / kFootHalfLength_m, std::abs(fy) / kFootHalfWidth_m));
    }
  }
  std::printf("[ figures  ] %s: commanded ZMP uses at most %.0f%% of the foot's half size\n",
              kind_name(GetParam()).c_str(), 100 * worst);
}

TEST_P(WalkInvariants, SwingFootStaysAboveGroundAndReachesTheApex) {
  const WalkRun run = run_walk(settings_, initial_feet(settings_.footsteps, Side::Right),
                               random_commands(11, 20, 1.0));
  for (const CycleRecord& c : run.cycles) EXPECT_GE(c.swing_foot.z_m, 0.0);
  // At the apex (t = T_ss / 2, a cycle boundary for T = 0.2 s): z = Z_swing.
  int apexes = 0;
  for (const CycleRecord& c : run.cycles) {
    if (std::abs(c.t_s - 0.5 * settings_.swing.single_support_s) < 1e-12) {
      EXPECT_NEAR(c.swing_foot.z_m, settings_.swing.swing_height_m, 1e-15);
      ++apexes;
    }
    if (c.t_s == 0.0) {
      EXPECT_EQ(c.swing_foot.z_m, 0.0);
    }
  }
  EXPECT_EQ(apexes, 20);
}

// Mirror: the command (X, -Y, -alpha) started with the other foot from the mirrored stance
// gives the mirrored walk: footsteps, ZMP, COM (reference, true and LQG target), frontal
// torso lean and arms.
TEST_P(WalkInvariants, LeftRightMirrorSymmetry) {
  const std::vector<WalkCommand> cmd = random_commands(5, 16, 0.6);
  std::vector<WalkCommand> mirrored;
  for (const WalkCommand& w : cmd) mirrored.push_back({w.step_length_m, -w.step_width_m, -w.step_angle_rad});
  WalkSettings ws = settings_;
  ws.initial_com_error_m = 0.0;  // the plant's initial error is not mirrored by run_walk
  const WalkRun a = run_walk(ws, initial_feet(ws.footsteps, Side::Left), cmd);
  const WalkRun b = run_walk(ws, initial_feet(ws.footsteps, Side::Right), mirrored);
  ASSERT_EQ(a.cycles.size(), b.cycles.size());
  const double tol = 1e-12;
  for (std::size_t i = 0; i < a.cycles.size(); ++i) {
    const CycleRecord& p = a.cycles[i];
    const CycleRecord& q = b.cycles[i];
    EXPECT_NE(p.swing, q.swing);
    EXPECT_NEAR(p.target.x_m, q.target.x_m, tol);
    EXPECT_NEAR(p.target.y_m, -q.target.y_m, tol);
    EXPECT_NEAR(p.target.theta_rad, -q.target.theta_rad, tol);
    EXPECT_NEAR(p.zmp_commanded.x_m, q.zmp_commanded.x_m, 1e-9);
    EXPECT_NEAR(p.zmp_commanded.y_m, -q.zmp_commanded.y_m, 1e-9);
    EXPECT_NEAR(p.com_reference.y_m, -q.com_reference.y_m, tol);
    EXPECT_NEAR(p.com_true.x_m, q.com_true.x_m, 1e-9);
    EXPECT_NEAR(p.com_true.y_m, -q.com_true.y_m, 1e-9);
    EXPECT_NEAR(p.com_target.y_m, -q.com_target.y_m, 1e-9);
    EXPECT_NEAR(p.swing_foot.pose.y_m, -q.swing_foot.pose.y_m, tol);
    EXPECT_NEAR(p.swing_foot.z_m, q.swing_foot.z_m, tol);
    EXPECT_NEAR(p.torso_lean_y_rad, -q.torso_lean_y_rad, tol);
    EXPECT_NEAR(p.left_arm_rad, q.right_arm_rad, tol);
  }
}

TEST_P(WalkInvariants, FootstepsRespectTheirLimitsForAnyCommand) {
  const planning::FootstepParams& p = settings_.footsteps;
  std::vector<WalkCommand> cmd = random_commands(GetParam() == DynamicsModelKind::Lipm ? 1u : 2u, 300, 3.0);
  cmd.push_back({1.0, 1.0, 1.0});
  cmd.push_back({-1.0, -1.0, -1.0});
  const WalkRun run = run_walk(settings_, initial_feet(p, Side::Left), cmd);
  const double eps = 1e-12;
  for (const StepRecord& s : run.steps) {
    const planning::FootPose& sup = s.footstep.support;
    const planning::FootPose& tgt = s.footstep.target;
    const double dx = tgt.x_m - sup.x_m, dy = tgt.y_m - sup.y_m;
    const double cs = std::cos(sup.theta_rad), sn = std::sin(sup.theta_rad);
    const double fx = cs * dx + sn * dy, fy = -sn * dx + cs * dy;
    const bool left_swings = s.footstep.next.left.pose.x_m == tgt.x_m && s.footstep.next.left.pose.y_m == tgt.y_m;
    const double side = left_swings ? 1.0 : -1.0;
    EXPECT_LE(std::abs(fx), p.max_step_length_m + eps);
    EXPECT_GE(side * fy, p.min_foot_distance_m - eps);  // on its own side: feet never cross
    EXPECT_LE(side * fy, p.max_foot_distance_m + eps);
    EXPECT_LE(std::hypot(fx, fy), p.max_foot_distance_m + eps);
    EXPECT_LE(std::abs(tgt.theta_rad - sup.theta_rad), p.max_step_angle_rad + eps);
    EXPECT_LE(std::abs(side * fy - p.nominal_foot_distance_m), p.max_step_width_m + eps);
  }
}

INSTANTIATE_TEST_SUITE_P(AllModels, WalkInvariants,
                         ::testing::Values(DynamicsModelKind::Lipm,
                                           DynamicsModelKind::LipmVerticalCom,
                                           DynamicsModelKind::TwoMass),
                         [](const auto& param_info) { return kind_name(param_info.param); });

}  // namespace
}  // namespace strider::testing
