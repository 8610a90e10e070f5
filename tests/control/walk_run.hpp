#pragma once
// A closed-loop walk of the planners and the LQG on a dynamics model, for tests: footstep ->
// ZMP -> sinusoids -> hip (eq. 9, both axes) -> swing, then one LQG per axis driving a plant
// that integrates the model's exact continuous dynamics (time-varying mu included) with RK4
// over each cycle, inputs held (zero-order hold). Noise-free unless a seed is given.

#include <cmath>
#include <random>
#include <vector>

#include "../planning/model_fixtures.hpp"
#include "strider/control/lqg.hpp"
#include "strider/planning/footstep_planner.hpp"
#include "strider/planning/hip_planner.hpp"
#include "strider/planning/sinusoid_planner.hpp"
#include "strider/planning/swing_planner.hpp"
#include "strider/planning/zmp_planner.hpp"

namespace strider::testing {

struct WalkSettings {
  planning::DynamicsModelKind kind = planning::DynamicsModelKind::TwoMass;
  planning::SinusoidParams sinusoids;
  planning::FootstepParams footsteps;
  planning::SwingParams swing{0.2, 0.03};
  control::LqgParams lqg;
  double initial_com_error_m = 0.004;  // plant starts off the reference (both axes)
};

inline WalkSettings default_walk_settings(planning::DynamicsModelKind kind) {
  WalkSettings s;
  s.kind = kind;
  s.sinusoids.com = walk_com_motion();
  // Torso sinusoids crossing their offsets at step boundaries (phase pi/2): a velocity-continuous
  // steady gait (hip_planner.hpp).
  s.sinusoids.torso_lean_x_rad = planning::Sinusoid{deg_to_rad(5.0), deg_to_rad(1.5), kPi / 2, 1};
  // Frontal sway with phase pi/2: the largest lean over the support foot at mid-step.
  s.sinusoids.torso_lean_y_rad = planning::Sinusoid{0.0, deg_to_rad(1.0), kPi / 2, 2};
  s.sinusoids.arm_swing_rad = planning::Sinusoid{0.0, deg_to_rad(10), 0.0, 2};
  return s;
}

struct CycleRecord {
  int step = 0;
  double t_s = 0.0;
  planning::Side swing = planning::Side::Left;
  planning::FootPose support;
  planning::FootPose target;
  planning::Point2 zmp_planned;
  planning::Point2 zmp_commanded;  // LQG u[0] per axis
  planning::Point2 com_reference;
  planning::Point2 com_true;
  planning::Point2 com_target;     // LQG target[0] per axis
  planning::SwingOutput swing_foot;
  double torso_lean_y_rad = 0.0;
  double left_arm_rad = 0.0;
  double right_arm_rad = 0.0;
};

struct StepRecord {
  planning::FootstepOutput footstep;
  planning::HipAxisOutput hip_start[2];  // t = 0, axes x, y
  planning::HipAxisOutput hip_end[2];    // t = T
};

struct WalkRun {
  std::vector<CycleRecord> cycles;
  std::vector<StepRecord> steps;
};

inline planning::FeetState initial_feet(const planning::FootstepParams& p, planning::Side first_swing) {
  planning::FeetState s;
  const double d = 0.5 * p.nominal_foot_distance_m;
  s.left = planning::FootState{{0.0, d, 0.0}, planning::FootRole::Support};
  s.right = planning::FootState{{0.0, -d, 0.0}, planning::FootRole::Support};
  s.foot(first_swing).role = planning::FootRole::Swing;
  return s;
}

// Runs one command per step (commands.size() steps).
inline WalkRun run_walk(const WalkSettings& ws, planning::FeetState feet,
                        const std::vector<planning::WalkCommand>& commands) {
  using namespace planning;
  const DynamicsModel model(ws.kind, nao_like_split(), ws.sinusoids.com);
  const HipModel hm = hip_model(model);
  const double period = ws.sinusoids.com.step_period_s;
  const int cycles_per_step = static_cast<int>(std::lround(period / kCycle_s));
  control::LqgController lqg[2] = {control::LqgController(model, ws.lqg),
                                   control::LqgController(model, ws.lqg)};
  const Sinusoid torso[2] = {ws.sinusoids.torso_lean_x_rad, ws.sinusoids.torso_lean_y_rad};
  const ZmpParams zp{period, 0.0};
  const int n = model.state_dim();

  // Start with the total COM between the feet.
  const ModelCoefficients mc = model.coefficients(hm.mu_1_s2);
  const Side first = feet.swing_side();
  const double lean0[2] = {sample(ws.sinusoids.torso_lean_x_rad, 0.0, period, first).value,
                           sample(ws.sinusoids.torso_lean_y_rad, 0.0, period, first).value};
  double x0[2] = {0.5 * (feet.left.pose.x_m + feet.right.pose.x_m) -
                      (hm.has_torso ? mc.theta_gain_m * lean0[0] : 0.0),
                  0.5 * (feet.left.pose.y_m + feet.right.pose.y_m) -
                      (hm.has_torso ? mc.theta_gain_m * lean0[1] : 0.0)};
  StateVector plant[2];
  bool started = false;
  WalkRun run;
  for (std::size_t si = 0; si < commands.size(); ++si) {
    const FootstepOutput fs = plan_footstep(FootstepInput{feet, commands[si]}, ws.footsteps);
    const Side swing = feet.swing_side();
    const FootPose swing_start = feet.foot(swing).pose;
    StepRecord rec;
    rec.footstep = fs;
    const double sup[2] = {fs.support.x_m, fs.support.y_m};
    const double nxt[2] = {fs.target.x_m, fs.target.y_m};
    for (int axis = 0; axis < 2; ++axis) {
      HipAxisInput hi{0.0, x0[axis], sup[axis], nxt[axis], sup[axis], torso[axis], swing};
      rec.hip_start[axis] = plan_hip_axis(hi, hm);
      hi.t_s = period;
      rec.hip_end[axis] = plan_hip_axis(hi, hm);
    }
    if (!started) {
      for (int axis = 0; axis < 2; ++axis) {
        const StateVector ref = rec.hip_start[axis].reference;
        lqg[axis].reset(ref);
        plant[axis] = ref;
        plant[axis](0) += (axis == 0 ? 1.0 : -1.0) * ws.initial_com_error_m;
      }
      started = true;
    }
    for (int k = 0; k < cycles_per_step; ++k) {
      const double t = k * kCycle_s;
      CycleRecord c;
      c.step = static_cast<int>(si);
      c.t_s = t;
      c.swing = swing;
      c.support = fs.support;
      c.target = fs.target;
      c.zmp_planned = plan_zmp(ZmpInput{t, {fs.support.x_m, fs.support.y_m},
                                        {fs.target.x_m, fs.target.y_m}}, zp);
      const SinusoidOutput so = plan_sinusoids(SinusoidInput{t, swing, 0.0}, ws.sinusoids);
      c.torso_lean_y_rad = so.torso_lean_y_rad.value;
      c.left_arm_rad = so.left_arm_swing_rad;
      c.right_arm_rad = so.right_arm_swing_rad;
      c.swing_foot = plan_swing(SwingInput{t, swing_start, fs.target, 0.0, 0.0}, ws.swing);
      const double zmp[2] = {c.zmp_planned.x_m, c.zmp_planned.y_m};
      double u0[2], ref0[2], tru0[2], tgt0[2];
      for (int axis = 0; axis < 2; ++axis) {
        const HipAxisOutput h =
            plan_hip_axis(HipAxisInput{t, x0[axis], sup[axis], nxt[axis], zmp[axis], torso[axis], swing}, hm);
        control::LqgInput li;
        li.t_s = t;
        li.measured = plant[axis];
        li.reference = h.reference;
        li.reference_input = h.reference_input;
        const control::LqgOutput lo = lqg[axis].step(li);
        u0[axis] = lo.input(0);
        ref0[axis] = h.com_m;
        tru0[axis] = plant[axis](0);
        tgt0[axis] = lo.target(0);
        plant[axis] = rk4(model, t, kCycle_s, plant[axis], lo.input, 10);
      }
      (void)n;
      c.zmp_commanded = Point2{u0[0], u0[1]};
      c.com_reference = Point2{ref0[0], ref0[1]};
      c.com_true = Point2{tru0[0], tru0[1]};
      c.com_target = Point2{tgt0[0], tgt0[1]};
      run.cycles.push_back(c);
    }
    for (int axis = 0; axis < 2; ++axis) x0[axis] = rec.hip_end[axis].com_m;
    run.steps.push_back(rec);
    feet = fs.next;
  }
  return run;
}

}  // namespace strider::testing
