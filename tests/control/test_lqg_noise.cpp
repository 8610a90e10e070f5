// LQG on the model with measurement noise N(0, 6.25e-4) (the set-up of the paper's Figures 4
// and 5), seeded. The bounds are derived, not tuned: the closed loop (plant, Kalman filter,
// integrator, gains) is linear, so the mean and covariance of the tracking and estimation
// errors follow exactly from a recursion over the same phase-bin matrices,
//   xi = [d = x - x_r, eps = x_pred - x, x_i],
//   xi(k+1) = M xi(k) + N_v v(k) + N_w w(k) - [r(k); 0; 0],
// with r(k) = x_r(k+1) - A x_r(k) - B u_r(k) the reference's own model mismatch (velocity
// jumps at step boundaries, sampled sinusoids). The measured RMS over the run (several seeded
// runs) must lie within [0.8, 1.2] x the predicted RMS, and the estimate must beat the raw
// measurement.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <Eigen/Dense>

#include "walk_run.hpp"

namespace strider::testing {
namespace {

using planning::DynamicsModelKind;

constexpr double kNoiseVariance = 6.25e-4;  // paper, Figures 4 and 5

struct Reference {
  std::vector<planning::StateVector> x;
  std::vector<planning::InputVector> u;
  std::vector<double> t;
};

// Sagittal reference of a forward walk (X from 0 to 0.05 m through the lag filter).
Reference forward_walk_reference(const planning::DynamicsModel& model, const WalkSettings& ws,
                                 int steps) {
  const planning::HipModel hm = planning::hip_model(model);
  const double period = ws.sinusoids.com.step_period_s;
  const int per_step = static_cast<int>(std::lround(period / kCycle_s));
  planning::FeetState feet = initial_feet(ws.footsteps, planning::Side::Left);
  Reference ref;
  double x0 = 0.0;
  double cmd = 0.0;
  for (int s = 0; s < steps; ++s) {
    cmd += 0.3 * (0.05 - cmd);
    const planning::FootstepOutput fs =
        planning::plan_footstep({feet, planning::WalkCommand{cmd, 0.0, 0.0}}, ws.footsteps);
    const planning::Side swing = feet.swing_side();
    planning::HipAxisInput in{0.0, x0, fs.support.x_m, fs.target.x_m, fs.support.x_m,
                              ws.sinusoids.torso_lean_x_rad, swing};
    for (int k = 0; k < per_step; ++k) {
      in.t_s = k * kCycle_s;
      const planning::HipAxisOutput h = planning::plan_hip_axis(in, hm);
      ref.x.push_back(h.reference);
      ref.u.push_back(h.reference_input);
      ref.t.push_back(in.t_s);
    }
    in.t_s = period;
    x0 = planning::plan_hip_axis(in, hm).com_m;
    feet = fs.next;
  }
  return ref;
}

struct Prediction {
  Eigen::VectorXd tracking_ms;    // time-averaged E[d_i^2]
  Eigen::VectorXd estimation_ms;  // time-averaged E[(x_est - x)_i^2]
};

Prediction predict(const control::LqgController& lqg, const control::LqgParams& p,
                   const Reference& ref) {
  const int n = lqg.state_dim(), m = lqg.input_dim(), ns = 2 * n + m;
  Eigen::MatrixXd v = Eigen::MatrixXd::Zero(n, n), w = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd e = Eigen::MatrixXd::Zero(m, n);
  for (int i = 0; i < n; ++i) {
    v(i, i) = kNoiseVariance;
    w(i, i) = p.process_noise_variance[static_cast<std::size_t>(i)];
  }
  for (int i = 0; i < m; ++i) e(i, control::LqgController::integrated_state(i)) = 1.0;
  const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(ns);
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(ns, ns);
  Prediction out{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  const std::size_t cycles = ref.x.size();
  const double dt = lqg.cycle_s();
  for (std::size_t k = 0; k < cycles; ++k) {
    const control::LqgBin& bin = lqg.bin(lqg.bin_index(ref.t[k]));
    const Eigen::MatrixXd a = bin.a, b = bin.b, l = bin.l;
    const Eigen::MatrixXd kx = Eigen::MatrixXd(bin.k).leftCols(n);
    const Eigen::MatrixXd ki = Eigen::MatrixXd(bin.k).rightCols(m);
    const Eigen::MatrixXd fe = id - l;
    // Statistics at cycle k: d, and the posterior estimation error fe eps + l v.
    const Eigen::MatrixXd cdd = cov.topLeftCorner(n, n);
    const Eigen::VectorXd md = mean.head(n);
    out.tracking_ms += (cdd.diagonal() + md.cwiseAbs2());
    const Eigen::MatrixXd cee = fe * cov.block(n, n, n, n) * fe.transpose() + l * v * l.transpose();
    const Eigen::VectorXd me = fe * mean.segment(n, n);
    out.estimation_ms += (cee.diagonal() + me.cwiseAbs2());
    // Transition to k + 1.
    Eigen::MatrixXd mm = Eigen::MatrixXd::Zero(ns, ns), nv = Eigen::MatrixXd::Zero(ns, n),
                    nw = Eigen::MatrixXd::Zero(ns, n);
    mm.block(0, 0, n, n) = a - b * kx;
    mm.block(0, n, n, n) = -b * kx * fe;
    mm.block(0, 2 * n, n, m) = -b * ki;
    mm.block(n, n, n, n) = a * fe;
    mm.block(2 * n, 0, m, n) = dt * e;
    mm.block(2 * n, n, m, n) = dt * e * fe;
    mm.block(2 * n, 2 * n, m, m) = Eigen::MatrixXd::Identity(m, m);
    nv.block(0, 0, n, n) = -b * kx * l;
    nv.block(n, 0, n, n) = a * l;
    nv.block(2 * n, 0, m, n) = dt * e * l;
    nw.block(0, 0, n, n) = id;
    nw.block(n, 0, n, n) = -id;
    Eigen::VectorXd c = Eigen::VectorXd::Zero(ns);
    if (k + 1 < cycles) {
      c.head(n) = -(Eigen::VectorXd(ref.x[k + 1]) - a * Eigen::VectorXd(ref.x[k]) - b * Eigen::VectorXd(ref.u[k]));
    }
    mean = mm * mean + c;
    cov = mm * cov * mm.transpose() + nv * v * nv.transpose() + nw * w * nw.transpose();
  }
  out.tracking_ms /= static_cast<double>(cycles);
  out.estimation_ms /= static_cast<double>(cycles);
  return out;
}

class LqgNoise : public ::testing::TestWithParam<DynamicsModelKind> {};

TEST_P(LqgNoise, TrackingAndEstimationRmsMatchTheDerivedBounds) {
  WalkSettings ws = default_walk_settings(GetParam());
  // The paper's set-up: measurement noise N(0, 6.25e-4) on every state, a nearly exact model.
  ws.lqg.measurement_noise_variance = {kNoiseVariance, kNoiseVariance, kNoiseVariance, kNoiseVariance};
  ws.lqg.process_noise_variance = {1e-8, 1e-6, 1e-8, 1e-6};
  const planning::DynamicsModel model(GetParam(), nao_like_split(), ws.sinusoids.com);
  const Reference ref = forward_walk_reference(model, ws, 40);
  const int n = model.state_dim();
  const control::LqgController design(model, ws.lqg);
  const Prediction pred = predict(design, ws.lqg, ref);

  Eigen::VectorXd track_ms = Eigen::VectorXd::Zero(n), est_ms = Eigen::VectorXd::Zero(n),
                  meas_ms = Eigen::VectorXd::Zero(n);
  constexpr int kRuns = 8;
  for (int run = 0; run < kRuns; ++run) {
    std::mt19937 rng(1000u + static_cast<unsigned>(run));
    std::normal_distribution<double> n01(0.0, 1.0);
    control::LqgController lqg(model, ws.lqg);
    lqg.reset(ref.x[0]);
    planning::StateVector x = ref.x[0];
    for (std::size_t k = 0; k < ref.x.size(); ++k) {
      control::LqgInput in;
      in.t_s = ref.t[k];
      in.measured = x;
      for (int i = 0; i < n; ++i) in.measured(i) += std::sqrt(kNoiseVariance) * n01(rng);
      in.reference = ref.x[k];
      in.reference_input = ref.u[k];
      const control::LqgOutput out = lqg.step(in);
      ASSERT_EQ(out.status, control::LqgStatus::Ok);
      track_ms += (x - ref.x[k]).cwiseAbs2();
      est_ms += (out.estimate - x).cwiseAbs2();
      meas_ms += (in.measured - x).cwiseAbs2();
      // The plant: the model itself (bin matrices) with its process noise.
      const control::LqgBin& bin = lqg.bin(lqg.bin_index(ref.t[k]));
      planning::StateVector next = bin.a * x + bin.b * out.input;
      for (int i = 0; i < n; ++i) {
        next(i) += std::sqrt(ws.lqg.process_noise_variance[static_cast<std::size_t>(i)]) * n01(rng);
      }
      x = next;
    }
  }
  const double samples = static_cast<double>(kRuns) * static_cast<double>(ref.x.size());
  const char* names[] = {"x_c [m]", "x_c' [m/s]", "theta [rad]", "theta' [rad/s]"};
  for (int i = 0; i < n; ++i) {
    const double track = std::sqrt(track_ms(i) / samples);
    const double est = std::sqrt(est_ms(i) / samples);
    const double meas = std::sqrt(meas_ms(i) / samples);
    const double track_pred = std::sqrt(pred.tracking_ms(i));
    const double est_pred = std::sqrt(pred.estimation_ms(i));
    std::printf("[ figures  ] %s %-14s tracking RMS %.3e (predicted %.3e), estimation RMS %.3e "
                "(predicted %.3e), raw measurement RMS %.3e\n",
                kind_name(GetParam()).c_str(), names[i], track, track_pred, est, est_pred, meas);
    EXPECT_LE(track, 1.2 * track_pred) << names[i];
    EXPECT_GE(track, 0.8 * track_pred) << names[i];
    EXPECT_LE(est, 1.2 * est_pred) << names[i];
    EXPECT_GE(est, 0.8 * est_pred) << names[i];
    EXPECT_LT(est, 0.5 * meas) << names[i];  // the filter removes more than half the noise
  }
}

TEST(LqgStatus, RejectsANonFiniteMeasurementAndKeepsPredicting) {
  const planning::DynamicsModel model(DynamicsModelKind::Lipm, nao_like_split(), walk_com_motion());
  control::LqgController lqg(model, control::LqgParams{});
  planning::StateVector x0(2);
  x0 << 0.01, 0.0;
  lqg.reset(x0);
  control::LqgInput in;
  in.measured = planning::StateVector(2);
  in.measured << std::nan(""), 0.0;
  in.reference = planning::StateVector::Zero(2);
  in.reference_input = planning::InputVector::Zero(1);
  const control::LqgOutput out = lqg.step(in);
  EXPECT_EQ(out.status, control::LqgStatus::MeasurementRejected);
  EXPECT_TRUE(out.estimate.allFinite());
  EXPECT_EQ(out.estimate(0), 0.01);  // the prediction, no update
  EXPECT_TRUE(out.target.allFinite());
}

// With the estimate on the reference, an empty integrator and a model-consistent reference the
// controller adds nothing: u = u_r, correction = 0, target = A x_r + B u_r.
TEST(LqgStatus, NoCorrectionOnTheReference) {
  const planning::DynamicsModel model(DynamicsModelKind::TwoMass, nao_like_split(), walk_com_motion());
  control::LqgController lqg(model, control::LqgParams{});
  planning::StateVector xr(4);
  xr << 0.02, 0.1, 0.05, 0.0;
  lqg.reset(xr);
  control::LqgInput in;
  in.measured = xr;
  in.reference = xr;
  in.reference_input = planning::InputVector(2);
  in.reference_input << 0.01, 0.3;
  const control::LqgOutput out = lqg.step(in);
  EXPECT_LT((out.input - in.reference_input).norm(), 1e-15);
  EXPECT_LT(out.correction.norm(), 1e-15);
  const control::LqgBin& bin = lqg.bin(0);
  EXPECT_LT((out.target - (bin.a * xr + bin.b * in.reference_input)).norm(), 1e-15);
}

INSTANTIATE_TEST_SUITE_P(AllModels, LqgNoise,
                         ::testing::Values(DynamicsModelKind::Lipm,
                                           DynamicsModelKind::LipmVerticalCom,
                                           DynamicsModelKind::TwoMass),
                         [](const auto& param_info) { return kind_name(param_info.param); });

}  // namespace
}  // namespace strider::testing
