// The five planners of section 5 against closed forms, finite differences and their own
// contracts.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "model_fixtures.hpp"
#include "strider/planning/footstep_planner.hpp"
#include "strider/planning/hip_planner.hpp"
#include "strider/planning/sinusoid_planner.hpp"
#include "strider/planning/swing_planner.hpp"
#include "strider/planning/walk_params.hpp"
#include "strider/planning/zmp_planner.hpp"

namespace strider::planning {
namespace {

using testing::kind_name;

// ---------------------------------------------------------------- hip planner, eq. (9)

class HipPlanner : public ::testing::TestWithParam<DynamicsModelKind> {
 protected:
  DynamicsModel model_{GetParam(), testing::nao_like_split(), testing::walk_com_motion()};
  HipModel hip_ = hip_model(model_);

  HipAxisInput input(const Sinusoid& torso) const {
    HipAxisInput in;
    in.x0_m = -0.021;
    in.support_m = 0.013;
    in.next_support_m = 0.071;
    in.zmp_m = 0.013;
    in.torso_rad = torso;
    in.swing = Side::Right;
    return in;
  }
};

const Sinusoid kTorsoLean{deg_to_rad(5.6), deg_to_rad(1.9), 0.7, 1};
const Sinusoid kTorsoSway{0.0, deg_to_rad(2.0), 0.3, 2};

TEST_P(HipPlanner, MeetsItsBoundaryValues) {
  for (const Sinusoid& torso : {Sinusoid{}, kTorsoLean, kTorsoSway}) {
    HipAxisInput in = input(torso);
    in.t_s = 0.0;
    EXPECT_NEAR(plan_hip_axis(in, hip_).com_m, in.x0_m, 1e-12) << kind_name(GetParam());
    in.t_s = hip_.step_period_s;
    const HipAxisOutput end = plan_hip_axis(in, hip_);
    // x_f: the total COM x_c + a theta midway between the feet (x_c itself for the LIPMs).
    const double a = model_.coefficients(hip_.mu_1_s2).theta_gain_m;
    const double mid = 0.5 * (in.support_m + in.next_support_m);
    EXPECT_NEAR(end.com_m + a * end.torso_rad.value, mid, 1e-12);
    EXPECT_DOUBLE_EQ(end.xf_m, end.com_m);
    if (GetParam() != DynamicsModelKind::TwoMass) {
      EXPECT_EQ(a, 0.0);
      EXPECT_NEAR(end.com_m, mid, 1e-12);
    }
  }
}

// eq. (4): x'' = mu (x + a theta - p) - b theta'' at every time, checked with the analytic
// second derivative and with central finite differences of the position.
TEST_P(HipPlanner, SatisfiesTheDynamicsModel) {
  const ModelCoefficients c = model_.coefficients(hip_.mu_1_s2);
  for (const Sinusoid& torso : {Sinusoid{}, kTorsoLean, kTorsoSway}) {
    HipAxisInput in = input(torso);
    for (int i = 1; i < 40; ++i) {
      in.t_s = hip_.step_period_s * i / 40.0;
      const HipAxisOutput o = plan_hip_axis(in, hip_);
      const double theta = GetParam() == DynamicsModelKind::TwoMass ? o.torso_rad.value : 0.0;
      const double theta_dd = GetParam() == DynamicsModelKind::TwoMass ? o.torso_rad.accel : 0.0;
      const double rhs = c.mu_1_s2 * (o.com_m + c.theta_gain_m * theta - in.zmp_m) -
                         c.theta_accel_gain_m * theta_dd;  // eq. (4)
      EXPECT_NEAR(o.com_accel_m_s2, rhs, 1e-9) << kind_name(GetParam()) << " t " << in.t_s;
      const double h = 1e-4;
      HipAxisInput a = in, b = in;
      a.t_s -= h;
      b.t_s += h;
      const double xa = plan_hip_axis(a, hip_).com_m;
      const double xb = plan_hip_axis(b, hip_).com_m;
      const double fd_acc = (xb - 2 * o.com_m + xa) / (h * h);
      const double fd_vel = (xb - xa) / (2 * h);
      // Central differences: truncation h^2 x''''/12 ~ 1e-8 * 4e3, rounding 1e-16/h^2 ~ 1e-8.
      EXPECT_NEAR(fd_acc, rhs, 1e-4 * std::max(1.0, std::abs(rhs)));
      EXPECT_NEAR(fd_vel, o.com_velocity_m_s, 1e-6);  // h^2 x'''/6 with the torso term
    }
  }
}

// With a constant torso, the planner is eq. (9) verbatim.
TEST_P(HipPlanner, EqualsEquation9WithAConstantTorso) {
  const Sinusoid torso{deg_to_rad(4.0), 0.0, 0.0, 1};
  HipAxisInput in = input(torso);
  const ModelCoefficients c = model_.coefficients(hip_.mu_1_s2);
  const double theta = GetParam() == DynamicsModelKind::TwoMass ? torso.offset : 0.0;
  const double gx = in.zmp_m - c.theta_gain_m * theta;  // + b/mu theta'' = 0
  const double sq = std::sqrt(hip_.mu_1_s2);
  const double t0 = 0.0, tf = hip_.step_period_s, x0 = in.x0_m;
  const double xf = 0.5 * (in.support_m + in.next_support_m) - c.theta_gain_m * theta;
  for (int i = 0; i <= 20; ++i) {
    const double t = tf * i / 20.0;
    in.t_s = t;
    const double eq9 = gx + ((gx - xf) * std::sinh(sq * (t - t0)) + (x0 - gx) * std::sinh(sq * (t - tf))) /
                                std::sinh(sq * (t0 - tf));
    EXPECT_NEAR(plan_hip_axis(in, hip_).com_m, eq9, 1e-13) << t;
  }
}

TEST_P(HipPlanner, ReferenceVectorsFollowTheModelLayout) {
  HipAxisInput in = input(kTorsoLean);
  in.t_s = 0.05;
  const HipAxisOutput o = plan_hip_axis(in, hip_);
  ASSERT_EQ(o.reference.size(), model_.state_dim());
  ASSERT_EQ(o.reference_input.size(), model_.input_dim());
  EXPECT_EQ(o.reference(0), o.com_m);
  EXPECT_EQ(o.reference(1), o.com_velocity_m_s);
  EXPECT_EQ(o.reference_input(0), in.zmp_m);
  if (model_.state_dim() == 4) {
    EXPECT_EQ(o.reference(2), o.torso_rad.value);
    // Cycle-averaged torso acceleration: between the accelerations at t and t + dt.
    HipAxisInput next = in;
    next.t_s += hip_.cycle_s;
    const double acc_next = plan_hip_axis(next, hip_).torso_rad.accel;
    EXPECT_LE(o.reference_input(1), std::max(o.torso_rad.accel, acc_next) + 1e-12);
    EXPECT_GE(o.reference_input(1), std::min(o.torso_rad.accel, acc_next) - 1e-12);
    EXPECT_NEAR(o.reference_input(1) * hip_.cycle_s,
                plan_hip_axis(next, hip_).torso_rad.rate - o.torso_rad.rate, 1e-15);
  }
}

INSTANTIATE_TEST_SUITE_P(AllModels, HipPlanner,
                         ::testing::Values(DynamicsModelKind::Lipm,
                                           DynamicsModelKind::LipmVerticalCom,
                                           DynamicsModelKind::TwoMass),
                         [](const auto& param_info) { return kind_name(param_info.param); });

// ---------------------------------------------------------------- ZMP planner, eq. (7)

TEST(DynamicsModelNames, EveryModelHasOneNameBothWays) {
  for (const auto k : {DynamicsModelKind::Lipm, DynamicsModelKind::LipmVerticalCom, DynamicsModelKind::TwoMass})
    EXPECT_EQ(dynamics_model_kind(dynamics_model_name(k)), k) << dynamics_model_name(k);
  EXPECT_EQ(dynamics_model_name(DynamicsModelKind::LipmVerticalCom), "lipm_vertical_com");
  EXPECT_FALSE(dynamics_model_kind("lipm-vertical").has_value());
}

TEST(ZmpPlanner, HoldsTheSupportFootThenMovesLinearlyInDoubleSupport) {
  ZmpParams p{0.16, 0.04};
  ZmpInput in{0.0, {0.10, -0.05}, {0.15, 0.05}};
  for (double t : {0.0, 0.08, 0.1599}) {
    in.t_s = t;
    const Point2 z = plan_zmp(in, p);
    EXPECT_EQ(z.x_m, 0.10);
    EXPECT_EQ(z.y_m, -0.05);
  }
  in.t_s = 0.17;  // a quarter into double support
  const Point2 z = plan_zmp(in, p);
  EXPECT_NEAR(z.x_m, 0.10 + 0.05 * 0.25, 1e-15);
  EXPECT_NEAR(z.y_m, -0.05 + 0.10 * 0.25, 1e-15);
  in.t_s = 0.2;
  EXPECT_NEAR(plan_zmp(in, p).x_m, 0.15, 1e-15);
  // T_ds = 0 (default): the support foot over the whole step.
  in.t_s = 0.199;
  EXPECT_EQ(plan_zmp(in, ZmpParams{0.2, 0.0}).x_m, 0.10);
}

// ---------------------------------------------------------------- swing planner

TEST(SwingPlanner, SplineIsC2ThroughItsKnotsWithClampedEnds) {
  const double h = 0.1;
  const double p0 = 0.3, p1 = -0.2, p2 = 0.9;
  EXPECT_NEAR(clamped_spline3(p0, p1, p2, h, 0.0).value, p0, 1e-15);
  EXPECT_NEAR(clamped_spline3(p0, p1, p2, h, h).value, p1, 1e-15);
  EXPECT_NEAR(clamped_spline3(p0, p1, p2, h, 2 * h).value, p2, 1e-15);
  EXPECT_NEAR(clamped_spline3(p0, p1, p2, h, 0.0).rate, 0.0, 1e-15);
  EXPECT_NEAR(clamped_spline3(p0, p1, p2, h, 2 * h).rate, 0.0, 1e-15);
  // C1 and C2 at the middle knot, by one-sided finite differences of the rate.
  const double e = 1e-6;
  const double left = clamped_spline3(p0, p1, p2, h, h - e).rate;
  const double right = clamped_spline3(p0, p1, p2, h, h + e).rate;
  const double mid = clamped_spline3(p0, p1, p2, h, h).rate;
  EXPECT_NEAR(left, mid, 1e-3);  // |x''| e ~ 5e-4
  EXPECT_NEAR(right, mid, 1e-3);
  const double acc_left = (mid - clamped_spline3(p0, p1, p2, h, h - 1e-4).rate) / 1e-4;
  const double acc_right = (clamped_spline3(p0, p1, p2, h, h + 1e-4).rate - mid) / 1e-4;
  EXPECT_NEAR(acc_left, acc_right, 1e-2 * std::max(1.0, std::abs(acc_left)));
  // Rate against finite differences of the value.
  for (double t : {0.013, 0.07, 0.12, 0.19}) {
    const double fd = (clamped_spline3(p0, p1, p2, h, t + 1e-7).value -
                       clamped_spline3(p0, p1, p2, h, t - 1e-7).value) / 2e-7;
    EXPECT_NEAR(fd, clamped_spline3(p0, p1, p2, h, t).rate, 1e-6) << t;
  }
}

TEST(SwingPlanner, TheHorizontalTimeLawIsTheSplineAtHalfAndFlattensBelow) {
  // r = 1/2: the clamped spline's 3 s^2 - 2 s^3 and its rate 6 s (1 - s).
  for (double s : {0.0, 0.1, 0.37, 0.5, 0.81, 1.0}) {
    EXPECT_NEAR(swing_progress(s, 0.5).value, 3 * s * s - 2 * s * s * s, 1e-14) << s;
    EXPECT_NEAR(swing_progress(s, 0.5).rate, 6 * s * (1 - s), 1e-14) << s;
  }
  for (double r : {0.05, 0.1, 0.25, 0.4}) {
    const double peak = 1.0 / (1.0 - 2.0 * r / 3.0);  // constant middle speed
    EXPECT_NEAR(swing_progress(0.0, r).value, 0.0, 1e-15);
    EXPECT_NEAR(swing_progress(1.0, r).value, 1.0, 1e-14);
    EXPECT_NEAR(swing_progress(0.0, r).rate, 0.0, 1e-15);
    EXPECT_NEAR(swing_progress(1.0, r).rate, 0.0, 1e-15);
    EXPECT_NEAR(swing_progress(0.5, r).rate, peak, 1e-14);
    EXPECT_NEAR(swing_progress(0.5, r).value, 0.5, 1e-14);
    // Rate against finite differences, monotone, C1 at the ramp's end.
    double last = -1.0;
    for (int i = 1; i < 400; ++i) {
      const double s = i / 400.0;
      const double fd = (swing_progress(s + 1e-7, r).value - swing_progress(s - 1e-7, r).value) / 2e-7;
      EXPECT_NEAR(fd, swing_progress(s, r).rate, 1e-5) << r << " " << s;
      EXPECT_GT(swing_progress(s, r).value, last);
      EXPECT_LE(swing_progress(s, r).rate, peak + 1e-12);
      last = swing_progress(s, r).value;
    }
    EXPECT_NEAR(swing_progress(r - 1e-9, r).rate, swing_progress(r + 1e-9, r).rate, 1e-6);
  }
}

TEST(SwingPlanner, AFlatterTimeLawReachesTheSameTargetAtALowerPeakSpeed) {
  SwingParams cubic{0.2, 0.038, 0.5};
  SwingParams flat{0.2, 0.038, 0.1};
  SwingInput in;
  in.start = FootPose{-0.1, 0.1, 0.0};
  in.target = FootPose{0.1, 0.1, 0.0};
  double peak_cubic = 0.0, peak_flat = 0.0;
  for (int i = 0; i <= 200; ++i) {
    in.t_s = 0.2 * i / 200.0;
    peak_cubic = std::max(peak_cubic, plan_swing(in, cubic).vx_m_s);
    peak_flat = std::max(peak_flat, plan_swing(in, flat).vx_m_s);
    EXPECT_NEAR(plan_swing(in, flat).z_m, plan_swing(in, cubic).z_m, 1e-15);  // z keeps the spline
  }
  EXPECT_NEAR(peak_cubic, 1.5 * 0.2 / 0.2, 1e-12);               // 1.5 x the mean 1 m/s
  EXPECT_NEAR(peak_flat, 0.2 / 0.2 / (1.0 - 0.2 / 3.0), 1e-12);  // 1.07 x
  in.t_s = 0.2;
  EXPECT_NEAR(plan_swing(in, flat).pose.x_m, 0.1, 1e-14);
}

TEST(SwingPlanner, LiftsToTheApexAndLandsOnTheTarget) {
  const SwingParams p{0.2, 0.038};
  SwingInput in;
  in.start = FootPose{-0.05, 0.1, 0.0};
  in.target = FootPose{0.05, 0.1, 0.2};
  for (int i = 0; i <= 200; ++i) {
    in.t_s = 0.2 * i / 200.0;
    const SwingOutput o = plan_swing(in, p);
    EXPECT_GE(o.z_m, 0.0) << in.t_s;
    EXPECT_LE(o.z_m, p.swing_height_m + 1e-15) << in.t_s;
  }
  in.t_s = 0.1;
  const SwingOutput apex = plan_swing(in, p);
  EXPECT_NEAR(apex.z_m, 0.038, 1e-15);
  EXPECT_NEAR(apex.pose.x_m, 0.0, 1e-15);
  EXPECT_NEAR(apex.pose.theta_rad, 0.1, 1e-15);
  for (double t : {0.0, 0.2}) {
    in.t_s = t;
    const SwingOutput o = plan_swing(in, p);
    EXPECT_NEAR(o.z_m, 0.0, 1e-15);
    EXPECT_NEAR(o.vz_m_s, 0.0, 1e-12);
    EXPECT_NEAR(o.vx_m_s, 0.0, 1e-12);
  }
  in.t_s = 0.25;  // double support: resting on the target
  const SwingOutput rest = plan_swing(in, p);
  EXPECT_NEAR(rest.pose.x_m, 0.05, 1e-15);
  EXPECT_EQ(rest.z_m, 0.0);
}

// ---------------------------------------------------------------- step timing

TEST(StepTiming, WholeCyclesRoundsThePeriodAndKeepsTheDoubleSupport) {
  WalkPlannerParams p;
  p.double_support_s = 0.009;
  for (double t_ss : {0.1109, 0.111, 0.1205, 0.1295}) {
    p.single_support_s = t_ss;
    p.step_timing = StepTiming::AsGiven;
    EXPECT_EQ(single_support_s(p), t_ss);
    EXPECT_EQ(step_period_s(p), t_ss + 0.009);
    p.step_timing = StepTiming::WholeCycles;
    const double cycles = std::round((t_ss + 0.009) / 0.02);  // 6 for the first three, 7 for the last
    EXPECT_NEAR(step_period_s(p), cycles * 0.02, 1e-15) << t_ss;
    EXPECT_NEAR(single_support_s(p), cycles * 0.02 - 0.009, 1e-15) << t_ss;
    EXPECT_EQ(zmp_params(p).single_support_s, single_support_s(p));
    EXPECT_EQ(swing_params(p).single_support_s, single_support_s(p));
    EXPECT_EQ(com_motion(p).step_period_s, step_period_s(p));
  }
  // The rounding moves T_ss by at most half a cycle, and never leaves it under half a cycle.
  p.single_support_s = 0.06;
  p.double_support_s = 0.075;  // 0.135 s -> 7 cycles
  EXPECT_NEAR(single_support_s(p), 0.065, 1e-15);
  p.single_support_s = 0.002;
  p.double_support_s = 0.031;  // 0.033 s -> 2 cycles would leave 0.009 s: one more cycle
  EXPECT_NEAR(single_support_s(p), 0.029, 1e-15);
}

// ---------------------------------------------------------------- sinusoid planner, eq. (3)

TEST(SinusoidPlanner, ComHeightIsEquation3AndDerivativesMatchFiniteDifferences) {
  SinusoidParams p;
  p.com = VerticalComMotion{0.24, -0.004, 0.4, 0.2};
  p.torso_lean_x_rad = Sinusoid{0.1, 0.03, 0.2, 1};
  p.torso_lean_y_rad = Sinusoid{0.0, 0.02, 0.0, 2};
  p.arm_swing_rad = Sinusoid{0.05, 0.3, 0.0, 2};
  for (double t : {0.0, 0.033, 0.1, 0.18}) {
    const SinusoidOutput o = plan_sinusoids(SinusoidInput{t, Side::Left, 0.01}, p);
    EXPECT_NEAR(o.com_height_m.value, 0.24 - 0.004 * std::cos(2 * kPi / 0.2 * t + 0.4) + 0.01,
                1e-15);
    const double e = 1e-6;
    const SinusoidOutput a = plan_sinusoids(SinusoidInput{t - e, Side::Left, 0.01}, p);
    const SinusoidOutput b = plan_sinusoids(SinusoidInput{t + e, Side::Left, 0.01}, p);
    EXPECT_NEAR((b.com_height_m.value - a.com_height_m.value) / (2 * e), o.com_height_m.rate, 1e-6);
    EXPECT_NEAR((b.torso_lean_x_rad.rate - a.torso_lean_x_rad.rate) / (2 * e),
                o.torso_lean_x_rad.accel, 1e-4);
  }
}

TEST(SinusoidPlanner, TwoStepSinusoidsContinueAcrossStepsAndMirror) {
  SinusoidParams p;
  p.com.step_period_s = 0.2;
  p.torso_lean_y_rad = Sinusoid{0.0, 0.02, 0.3, 2};
  p.arm_swing_rad = Sinusoid{0.1, 0.3, 0.0, 2};
  // End of a left step = start of the right step.
  const SinusoidOutput end_left = plan_sinusoids(SinusoidInput{0.2, Side::Left, 0.0}, p);
  const SinusoidOutput start_right = plan_sinusoids(SinusoidInput{0.0, Side::Right, 0.0}, p);
  EXPECT_NEAR(end_left.torso_lean_y_rad.value, start_right.torso_lean_y_rad.value, 1e-15);
  EXPECT_NEAR(end_left.torso_lean_y_rad.rate, start_right.torso_lean_y_rad.rate, 1e-13);
  EXPECT_NEAR(end_left.left_arm_swing_rad, start_right.left_arm_swing_rad, 1e-15);
  // Mirror: the right step is the left step with left and right exchanged.
  for (double t : {0.0, 0.07, 0.15}) {
    const SinusoidOutput l = plan_sinusoids(SinusoidInput{t, Side::Left, 0.0}, p);
    const SinusoidOutput r = plan_sinusoids(SinusoidInput{t, Side::Right, 0.0}, p);
    EXPECT_NEAR(l.torso_lean_y_rad.value, -r.torso_lean_y_rad.value, 1e-15);
    EXPECT_NEAR(l.left_arm_swing_rad, r.right_arm_swing_rad, 1e-15);
    EXPECT_NEAR(l.right_arm_swing_rad, r.left_arm_swing_rad, 1e-15);
  }
}

// ---------------------------------------------------------------- footstep planner

TEST(FootstepPlanner, WalkingInPlaceKeepsTheNominalStance) {
  FootstepParams p;
  FeetState s;
  s.left = FootState{{0.0, 0.05, 0.0}, FootRole::Swing};
  s.right = FootState{{0.0, -0.05, 0.0}, FootRole::Support};
  for (int i = 0; i < 4; ++i) {
    const FootstepOutput o = plan_footstep(FootstepInput{s, WalkCommand{}}, p);
    EXPECT_NEAR(std::abs(o.target.y_m - o.support.y_m), p.nominal_foot_distance_m, 1e-15);
    EXPECT_NEAR(o.target.x_m, 0.0, 1e-15);
    EXPECT_NE(o.next.swing_side(), s.swing_side());  // phi toggles
    s = o.next;
  }
}

TEST(FootstepPlanner, ForwardSidewaysAndTurningCommands) {
  FootstepParams p;
  FeetState s;
  s.left = FootState{{0.0, 0.05, 0.0}, FootRole::Swing};
  s.right = FootState{{0.0, -0.05, 0.0}, FootRole::Support};
  // Forward X = 0.05: each swing foot lands X ahead of the support foot.
  FeetState f = s;
  for (int i = 0; i < 4; ++i) f = plan_footstep(FootstepInput{f, WalkCommand{0.05, 0, 0}}, p).next;
  EXPECT_NEAR(f.left.pose.x_m + f.right.pose.x_m, 2 * 0.05 * 4 - 0.05, 1e-12);
  // Sideways Y = 0.04 to the left: +Y per two steps.
  FeetState g = s;
  for (int i = 0; i < 4; ++i) g = plan_footstep(FootstepInput{g, WalkCommand{0, 0.04, 0}}, p).next;
  EXPECT_NEAR(g.left.pose.y_m, 0.05 + 2 * 0.04, 1e-12);
  EXPECT_NEAR(g.right.pose.y_m, -0.05 + 2 * 0.04, 1e-12);
  // Turning alpha = 10 deg: the robot turns by alpha every two steps.
  FeetState h = s;
  for (int i = 0; i < 4; ++i)
    h = plan_footstep(FootstepInput{h, WalkCommand{0, 0, deg_to_rad(10)}}, p).next;
  EXPECT_NEAR(h.left.pose.theta_rad, deg_to_rad(20), 1e-12);
  EXPECT_NEAR(h.right.pose.theta_rad, deg_to_rad(20), 1e-12);
}

namespace {
// The feet's midpoint and mean yaw.
FootPose midpoint(const FeetState& f) {
  return {0.5 * (f.left.pose.x_m + f.right.pose.x_m), 0.5 * (f.left.pose.y_m + f.right.pose.y_m),
          f.left.pose.theta_rad + 0.5 * wrap_angle(f.right.pose.theta_rad - f.left.pose.theta_rad)};
}
}  // namespace

TEST(FootstepPlanner, TurningInPlaceTurnsAboutTheFeetsMidpoint) {
  FootstepParams p;
  p.nominal_foot_distance_m = 0.1;
  p.max_step_angle_rad = deg_to_rad(30);
  p.sole_length_m = 0.16;  // the NAO's sole: turned steps open wider than d_0 to clear it
  p.sole_width_m = 0.08;
  FeetState s;
  s.left = FootState{{0.0, 0.05, 0.0}, FootRole::Swing};
  s.right = FootState{{0.0, -0.05, 0.0}, FootRole::Support};
  const double alpha = deg_to_rad(20);
  // The opening step's width: the clearance rule (footstep_planner.hpp), beyond d_0 at 20 deg.
  const double opened = 0.04 * (1.0 + std::cos(alpha)) + 0.08 * std::sin(alpha) + p.sole_clearance_m;
  ASSERT_GT(opened, p.nominal_foot_distance_m);
  FootPose settled;  // the midpoint after the first pair
  for (int pair = 0; pair < 9; ++pair) {  // 180 deg
    for (int i = 0; i < 2; ++i) s = plan_footstep(FootstepInput{s, WalkCommand{0, 0, alpha}}, p).next;
    const FootPose m = midpoint(s);
    EXPECT_NEAR(m.theta_rad, alpha * (pair + 1), 1e-12);
    // Closed form of the steady pair: the closing step lands 2 L / (1 + cos alpha) from the turned
    // foot, L the opening step's width.
    EXPECT_NEAR(std::hypot(s.left.pose.x_m - s.right.pose.x_m, s.left.pose.y_m - s.right.pose.y_m),
                2.0 * opened / (1.0 + std::cos(alpha)), 1e-12);
    if (pair == 0) settled = m;
    // The first pair (from feet d_0 apart) moves the midpoint once; from then on it stays.
    EXPECT_NEAR(m.x_m, settled.x_m, 1e-12);
    EXPECT_NEAR(m.y_m, settled.y_m, 1e-12);
  }
  // That first move: by L / (1 + cos alpha) - d_0 / 2 across and by the wider stance's pivot
  // along, under 2 cm; about the swing foot the midpoint walks a circle of d_0 / 2 = 5 cm.
  EXPECT_LT(std::hypot(settled.x_m, settled.y_m), 0.02);
  // Walking (from 0.15 of the largest step), the turn keeps the swing foot's pivot.
  const FootPose turned{-0.02, -0.11, -alpha};
  const WalkCommand walking{0.3 * p.max_step_length_m, 0.0, alpha};
  const StepAction a = step_action(walking, Side::Right, p, turned), b = step_action(walking, Side::Right, p);
  EXPECT_EQ(a.dx_m, b.dx_m);
  EXPECT_EQ(a.dy_m, b.dy_m);
}

TEST(FootstepPlanner, TurningShortensBothStepsOfThePair) {
  FootstepParams p;
  p.max_step_angle_rad = deg_to_rad(20);
  p.turn_shortening_angle_rad = deg_to_rad(40);
  FeetState s;
  s.left = FootState{{0.0, 0.05, 0.0}, FootRole::Swing};
  s.right = FootState{{0.0, -0.05, 0.0}, FootRole::Support};
  // alpha = 10 deg of 40: X scaled by 0.75 on the opening (left) and the closing (right) step.
  const WalkCommand c{0.08, 0.0, deg_to_rad(10)};
  EXPECT_NEAR(step_action(c, Side::Left, p).dx_m, 0.06, 1e-15);
  EXPECT_NEAR(step_action(c, Side::Right, p).dx_m, 0.06, 1e-15);
  EXPECT_NEAR(step_action(c, Side::Left, p).dtheta_rad, deg_to_rad(10), 1e-15);
  // The limited angle counts (max_step_angle_rad 20 deg: alpha 50 deg scales by 1 - 20/40).
  EXPECT_NEAR(step_action({0.08, 0.0, deg_to_rad(50)}, Side::Left, p).dx_m, 0.04, 1e-15);
  // At or past the shortening angle the walk turns in place; backwards steps shorten alike.
  p.max_step_angle_rad = deg_to_rad(60);
  EXPECT_EQ(step_action({0.08, 0.0, deg_to_rad(45)}, Side::Left, p).dx_m, 0.0);
  EXPECT_NEAR(step_action({-0.08, 0.0, deg_to_rad(-10)}, Side::Right, p).dx_m, -0.06, 1e-15);
  // 0 disables.
  p.turn_shortening_angle_rad = 0.0;
  EXPECT_NEAR(step_action(c, Side::Left, p).dx_m, 0.08, 1e-15);
}

TEST(FootstepPlanner, BackwardStepsHaveTheirOwnLimit) {
  FootstepParams p;
  p.max_step_length_m = 0.08;
  p.max_backward_step_length_m = 0.05;
  EXPECT_NEAR(step_action({-0.08, 0.0, 0.0}, Side::Left, p).dx_m, -0.05, 1e-15);
  EXPECT_NEAR(step_action({-0.03, 0.0, 0.0}, Side::Right, p).dx_m, -0.03, 1e-15);
  EXPECT_NEAR(step_action({0.1, 0.0, 0.0}, Side::Left, p).dx_m, 0.08, 1e-15);
}

TEST(FootstepPlanner, ComposeIsARigidTransform) {
  const FootPose support{0.3, -0.2, 0.7};
  const StepAction a{0.04, 0.1, 0.1};
  const FootPose t = compose(support, a);
  // Back into the support frame.
  const double dx = t.x_m - support.x_m, dy = t.y_m - support.y_m;
  EXPECT_NEAR(std::cos(support.theta_rad) * dx + std::sin(support.theta_rad) * dy, a.dx_m, 1e-15);
  EXPECT_NEAR(-std::sin(support.theta_rad) * dx + std::cos(support.theta_rad) * dy, a.dy_m, 1e-15);
  EXPECT_NEAR(t.theta_rad - support.theta_rad, a.dtheta_rad, 1e-15);
  // relative() undoes it.
  const FootPose r = relative(support, t);
  EXPECT_NEAR(r.x_m, a.dx_m, 1e-15);
  EXPECT_NEAR(r.y_m, a.dy_m, 1e-15);
  EXPECT_NEAR(r.theta_rad, a.dtheta_rad, 1e-15);
}

}  // namespace
}  // namespace strider::planning
