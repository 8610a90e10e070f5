// controller-noise: the paper's Figures 4 and 5, the LQG of each axis on the dynamics model with
// noisy measurements; RMS errors per state, table noise.csv.
#include "scenarios/scenarios.hpp"

#include <array>
#include <random>

#include "strider/control/lqg.hpp"
#include "strider/planning/hip_planner.hpp"
#include "strider/robot/kinematics.hpp"
#include "strider/robot/two_mass.hpp"

#include "scenarios/runner.hpp"

namespace strider::scenario::detail {

namespace {

constexpr double kPaperNoiseVariance = 6.25e-4;  // paper, Figures 4 and 5: N(0, 6.25e-4)
// A nearly exact model, as in the paper's simulation (W tiny; tests/control/test_lqg_noise.cpp).
constexpr std::array<double, planning::kMaxStates> kPaperProcessNoise{1e-8, 1e-6, 1e-8, 1e-6};

// The robot's two-mass split at the zero pose (left sole as the support).
planning::TwoMassSplit zero_pose_split(const robot::RobotModel& model) {
  const robot::KinematicModel kin = robot::make_kinematic_model(model);
  robot::FkResult fk;
  robot::forward_kinematics(kin, JointArray<double>{}, fk);
  const robot::TwoMassModel tm = robot::two_mass_model(kin, fk, Side::Left);
  return {tm.lower_body_mass_kg, tm.torso_mass_kg, tm.torso_length_m, tm.z_c_m, tm.z_to_m};
}

}  // namespace

ScenarioResult run_controller_noise(const WorldFactory& make_world, const RunOptions& o, int /*episodes: one run*/) {
  const robot::RobotModel model = make_world(episode_seed(o, 0))->model();
  const planning::WalkPlannerParams& pp = o.walk.walk.planners;
  const planning::SinusoidParams sin = planning::sinusoid_params(pp);
  const planning::DynamicsModel dyn(pp.model, zero_pose_split(model), planning::com_motion(pp));
  const planning::HipModel hm = planning::hip_model(dyn);
  control::LqgParams lqg_params = o.walk.walk.lqg;
  for (std::size_t i = 0; i < planning::kMaxStates; ++i) {
    lqg_params.measurement_noise_variance[i] = kPaperNoiseVariance;
    lqg_params.process_noise_variance[i] = kPaperProcessNoise[i];
  }
  const int n = dyn.state_dim();
  const int steps = std::max(10, static_cast<int>(std::lround(40 * o.time_scale)));
  const double period = sin.com.step_period_s;
  const int per_step = static_cast<int>(std::lround(period / kCycle_s));
  const double x_full = pp.footsteps.max_step_length_m;

  // References of both axes: a forward walk, X from 0 to full through a lag (0.3 per step).
  planning::FeetState feet;
  const double d0 = 0.5 * pp.footsteps.nominal_foot_distance_m;
  feet.left = planning::FootState{{0.0, d0, 0.0}, planning::FootRole::Support};
  feet.right = planning::FootState{{0.0, -d0, 0.0}, planning::FootRole::Swing};
  struct Ref {
    planning::StateVector x;
    planning::InputVector u;
    double t_s;
  };
  std::array<std::vector<Ref>, 2> ref;
  double x0[2] = {0.0, 0.0};
  double cmd = 0.0;
  for (int s = 0; s < steps; ++s) {
    cmd += 0.3 * (x_full - cmd);
    const planning::FootstepOutput fs = planning::plan_footstep({feet, WalkCommand{cmd, 0.0, 0.0}}, pp.footsteps);
    const planning::Side swing = feet.swing_side();
    const double sup[2] = {fs.support.x_m, fs.support.y_m}, tgt[2] = {fs.target.x_m, fs.target.y_m};
    const planning::Sinusoid lean[2] = {sin.torso_lean_x_rad, sin.torso_lean_y_rad};
    for (int a = 0; a < 2; ++a) {
      planning::HipAxisInput in{0.0, x0[a], sup[a], tgt[a], sup[a], lean[a], swing};
      for (int k = 0; k < per_step; ++k) {
        in.t_s = k * kCycle_s;
        const planning::HipAxisOutput h = planning::plan_hip_axis(in, hm);
        ref[static_cast<std::size_t>(a)].push_back({h.reference, h.reference_input, in.t_s});
      }
      in.t_s = period;
      x0[a] = planning::plan_hip_axis(in, hm).com_m;
    }
    feet = fs.next;
  }

  std::mt19937_64 rng(episode_seed(o, 0));
  std::normal_distribution<double> n01(0.0, 1.0);
  const double sigma = std::sqrt(kPaperNoiseVariance);
  ScenarioResult res;
  res.name = "controller-noise";
  Table table;
  table.name = "noise";
  table.columns = {"time_s"};
  const char* axis_names[2] = {"x", "y"};
  const char* state_names[4] = {"com", "com_velocity", "torso", "torso_velocity"};
  for (const char* a : axis_names) {
    for (int i = 0; i < n; ++i)
      for (const char* kind : {"reference", "measured", "estimated", "true"})
        table.columns.push_back(std::string(kind) + "_" + state_names[i] + "_" + a);
    table.columns.push_back(std::string("zmp_reference_") + a);
    table.columns.push_back(std::string("zmp_commanded_") + a);
  }
  const std::size_t cycles = ref[0].size();
  table.rows.assign(cycles, std::vector<double>(table.columns.size(), 0.0));
  res.summary.push_back(line("%s model, %d steps, measurement noise N(0, %.3g) on every state",
                             std::string(planning::dynamics_model_name(pp.model)).c_str(), steps, kPaperNoiseVariance));
  res.summary.push_back("axis state            measured RMS   estimated RMS   tracking RMS  (errors against the true state)");
  std::size_t col = 1;
  for (int a = 0; a < 2; ++a) {
    const auto& r = ref[static_cast<std::size_t>(a)];
    control::LqgController lqg(dyn, lqg_params);
    lqg.reset(r[0].x);
    planning::StateVector x = r[0].x;
    std::vector<std::vector<double>> meas(static_cast<std::size_t>(n)), est(static_cast<std::size_t>(n)),
        tru(static_cast<std::size_t>(n)), rfx(static_cast<std::size_t>(n));
    for (std::size_t k = 0; k < cycles; ++k) {
      control::LqgInput in;
      in.t_s = r[k].t_s;
      in.measured = x;
      for (int i = 0; i < n; ++i) in.measured(i) += sigma * n01(rng);
      in.reference = r[k].x;
      in.reference_input = r[k].u;
      const control::LqgOutput out = lqg.step(in);
      auto& row = table.rows[k];
      row[0] = k * kCycle_s;
      std::size_t c = col;
      for (int i = 0; i < n; ++i) {
        const auto si = static_cast<std::size_t>(i);
        row[c++] = r[k].x(i);
        row[c++] = in.measured(i);
        row[c++] = out.estimate(i);
        row[c++] = x(i);
        meas[si].push_back(in.measured(i));
        est[si].push_back(out.estimate(i));
        tru[si].push_back(x(i));
        rfx[si].push_back(r[k].x(i));
      }
      row[c++] = r[k].u(0);
      row[c++] = out.input(0);
      // The plant: the model itself (the bin's discrete matrices) with its small process noise.
      const control::LqgBin& bin = lqg.bin(lqg.bin_index(r[k].t_s));
      planning::StateVector next = bin.a * x + bin.b * out.input;
      for (int i = 0; i < n; ++i)
        next(i) += std::sqrt(lqg_params.process_noise_variance[static_cast<std::size_t>(i)]) * n01(rng);
      x = next;
    }
    col += static_cast<std::size_t>(4 * n + 2);
    for (int i = 0; i < n; ++i) {
      const auto si = static_cast<std::size_t>(i);
      const double m = rms_difference(meas[si], tru[si]), e = rms_difference(est[si], tru[si]),
                   t = rms_difference(tru[si], rfx[si]);
      const std::string key = std::string(state_names[i]) + "_" + axis_names[a] + "_";
      const char* unit = i % 2 == 0 ? (i == 0 ? "m" : "rad") : (i == 1 ? "m/s" : "rad/s");
      res.metrics.push_back({key + "measured_rms", m, unit});
      res.metrics.push_back({key + "estimated_rms", e, unit});
      res.metrics.push_back({key + "tracking_rms", t, unit});
      res.summary.push_back(line("%-4s %-16s %12.3e   %12.3e   %12.3e", axis_names[a], state_names[i], m, e, t));
    }
  }
  res.metrics.push_back({"cycles", static_cast<double>(cycles), ""});
  res.metrics.push_back({"noise_variance", kPaperNoiseVariance, ""});
  res.tables.push_back(std::move(table));
  return res;
}

}  // namespace strider::scenario::detail
