#include "strider/control/lqg.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "strider/control/discretisation.hpp"

namespace strider::control {
namespace {

void require_positive(double v, const std::string& what) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument("LqgController: " + what + " = " + std::to_string(v) +
                                " (expected a finite value > 0)");
  }
}

constexpr double kMaxBinsPerStep = 1000.0;

}  // namespace

LqgController::LqgController(const planning::DynamicsModel& model, const LqgParams& p)
    : n_(model.state_dim()), m_(model.input_dim()), dt_(p.cycle_s) {
  require_positive(dt_, "cycle_s");
  for (int i = 0; i < n_; ++i) {
    const auto u = static_cast<std::size_t>(i);
    require_positive(p.state_weight[u], "state_weight[" + std::to_string(i) + "]");
    require_positive(p.process_noise_variance[u], "process_noise_variance[" + std::to_string(i) + "]");
    require_positive(p.measurement_noise_variance[u],
                     "measurement_noise_variance[" + std::to_string(i) + "]");
  }
  for (int i = 0; i < m_; ++i) {
    const auto u = static_cast<std::size_t>(i);
    require_positive(p.integral_weight[u], "integral_weight[" + std::to_string(i) + "]");
    require_positive(p.input_weight[u], "input_weight[" + std::to_string(i) + "]");
  }

  const double period_s = model.com_motion().step_period_s;
  const double bins_real = std::ceil(period_s / dt_ - 1e-9);
  if (bins_real > kMaxBinsPerStep) {
    throw std::invalid_argument("LqgController: step period " + std::to_string(period_s) +
                                " s over cycle " + std::to_string(dt_) + " s needs more than " +
                                std::to_string(kMaxBinsPerStep) + " phase bins");
  }
  const int bins = model.time_varying() ? static_cast<int>(bins_real) : 1;

  const int na = n_ + m_;
  Eigen::MatrixXd q = Eigen::MatrixXd::Zero(na, na);
  Eigen::MatrixXd r = Eigen::MatrixXd::Zero(m_, m_);
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(n_, n_);
  Eigen::MatrixXd v = Eigen::MatrixXd::Zero(n_, n_);
  for (int i = 0; i < n_; ++i) {
    const auto u = static_cast<std::size_t>(i);
    q(i, i) = p.state_weight[u];
    w(i, i) = p.process_noise_variance[u];
    v(i, i) = p.measurement_noise_variance[u];
  }
  for (int i = 0; i < m_; ++i) {
    const auto u = static_cast<std::size_t>(i);
    q(n_ + i, n_ + i) = p.integral_weight[u];
    r(i, i) = p.input_weight[u];
  }
  const Eigen::MatrixXd c = Eigen::MatrixXd::Identity(n_, n_);

  bins_.resize(static_cast<std::size_t>(bins));
  for (int j = 0; j < bins; ++j) {
    LqgBin& bin = bins_[static_cast<std::size_t>(j)];
    const double t0 = j * dt_;
    const double t1 = std::min((j + 1) * dt_, period_s);
    bin.mu_1_s2 = model.time_varying() ? model.mean_mu(t0, t1) : model.mu(0.0);
    const planning::ContinuousStateSpace ss = model.continuous(bin.mu_1_s2);
    const DiscreteSystem d = discretise_zoh(ss.a, ss.b, dt_);  // eq. (6)
    bin.a = d.a;
    bin.b = d.b;

    // Error system with integral action.
    Eigen::MatrixXd az = Eigen::MatrixXd::Zero(na, na);
    Eigen::MatrixXd bz = Eigen::MatrixXd::Zero(na, m_);
    az.topLeftCorner(n_, n_) = d.a;
    bz.topRows(n_) = d.b;
    for (int i = 0; i < m_; ++i) {
      az(n_ + i, integrated_state(i)) = dt_;
      az(n_ + i, n_ + i) = 1.0;
    }
    const std::string bin_name = " phase bin " + std::to_string(j) + " of " + std::to_string(bins);
    const std::string lqr_name = "LQR gain," + bin_name;
    const DareSolution lqr = solve_dare(az, bz, q, r, lqr_name.c_str());
    bin.k = lqr.k;
    bin.lqr_residual = lqr.relative_residual;
    bin.lqr_x = lqr.x;
    bin.closed_loop_radius = spectral_radius(az - bz * lqr.k);

    // Kalman filter: the dual DARE.
    const std::string kf_name = "Kalman filter," + bin_name;
    const DareSolution kf = solve_dare(d.a.transpose(), c.transpose(), w, v, kf_name.c_str());
    const Eigen::MatrixXd pp = kf.x;
    const Eigen::MatrixXd l = (c * pp * c.transpose() + v).ldlt().solve(c * pp).transpose();
    bin.l = l;
    bin.kalman_residual = kf.relative_residual;
    bin.kalman_p = pp;
    bin.estimator_radius =
        spectral_radius((Eigen::MatrixXd::Identity(n_, n_) - l * c) * d.a);
    if (!(bin.closed_loop_radius < 1.0) || !(bin.estimator_radius < 1.0)) {
      throw DareError("LqgController:" + bin_name + ": closed-loop spectral radius " +
                      std::to_string(bin.closed_loop_radius) + ", estimator " +
                      std::to_string(bin.estimator_radius) + " (both must be < 1)");
    }
  }
  reset(StateVector::Zero(n_));
}

void LqgController::reset(const StateVector& x0) {
  if (x0.size() != n_) {
    throw std::invalid_argument("LqgController::reset: x0 has " + std::to_string(x0.size()) +
                                " entries (expected " + std::to_string(n_) + ")");
  }
  predicted_ = x0;
  integral_ = IntegralVector::Zero(m_);
}

bool LqgController::set_memory(const StateVector& prediction, const IntegralVector& integral) {
  if (prediction.size() != n_ || integral.size() != m_) return false;
  predicted_ = prediction;
  integral_ = integral;
  return true;
}

bool change_frame(LqgController& x_axis, LqgController& y_axis, double yaw_rad, double origin_x_m,
                  double origin_y_m) {
  if (x_axis.state_dim() != y_axis.state_dim() || x_axis.input_dim() != y_axis.input_dim()) {
    return false;
  }
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  StateVector px = x_axis.prediction();
  StateVector py = y_axis.prediction();
  IntegralVector ix = x_axis.integral();
  IntegralVector iy = y_axis.integral();
  px(0) -= origin_x_m;  // positions: translate, then rotate like every other state
  py(0) -= origin_y_m;
  for (Eigen::Index i = 0; i < px.size(); ++i) {
    const double vx = px(i), vy = py(i);
    px(i) = c * vx + s * vy;
    py(i) = -s * vx + c * vy;
  }
  for (Eigen::Index i = 0; i < ix.size(); ++i) {
    const double vx = ix(i), vy = iy(i);
    ix(i) = c * vx + s * vy;
    iy(i) = -s * vx + c * vy;
  }
  return x_axis.set_memory(px, ix) && y_axis.set_memory(py, iy);
}

int LqgController::bin_index(double t_s) const {
  const int last = bin_count() - 1;
  if (last == 0 || !(t_s > 0.0)) return 0;
  const double j = std::floor(t_s / dt_ + 1e-9);
  return j >= last ? last : static_cast<int>(j);
}

LqgOutput LqgController::step(const LqgInput& in) {
  const LqgBin& bin = bins_[static_cast<std::size_t>(bin_index(in.t_s))];
  LqgOutput out;
  const bool valid = in.measured.size() == n_ && in.measured.allFinite();
  out.status = valid ? LqgStatus::Ok : LqgStatus::MeasurementRejected;
  // 1. update (C = I)
  out.estimate = predicted_;
  if (valid) out.estimate.noalias() += bin.l * (in.measured - predicted_);
  // 2. control
  StateVector error = out.estimate - in.reference;
  out.input = in.reference_input;
  out.input.noalias() -= bin.k.leftCols(n_) * error;
  out.input.noalias() -= bin.k.rightCols(m_) * integral_;
  // 3. integrate
  for (int i = 0; i < m_; ++i) integral_(i) += dt_ * error(integrated_state(i));
  // 4. predict
  out.target.noalias() = bin.a * out.estimate;
  out.target.noalias() += bin.b * out.input;
  predicted_ = out.target;
  out.correction.noalias() = bin.a * in.reference;
  out.correction.noalias() += bin.b * in.reference_input;
  out.correction = out.target - out.correction;
  return out;
}

}  // namespace strider::control
