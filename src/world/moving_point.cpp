#include "strider/world/moving_point.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace strider::world {

void MovingPoint::predict(double dt_s) {
  age_s_ += dt_s;
  if (!has_) return;
  const double decay = std::exp(-p_.friction_per_s * dt_s);
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F(0, 2) = F(1, 3) = dt_s;
  F(2, 2) = F(3, 3) = decay;
  x_ = F * x_;
  Eigen::Matrix<double, 4, 2> G;
  G << 0.5 * dt_s * dt_s, 0, 0, 0.5 * dt_s * dt_s, dt_s, 0, 0, dt_s;
  const double q = p_.accel_noise_m_s2 * p_.accel_noise_m_s2;
  sigma_ = F * sigma_ * F.transpose() + q * G * G.transpose();
}

void MovingPoint::observe(const Eigen::Vector2d& z, const Eigen::Matrix2d& R) {
  const Eigen::Matrix2d S = sigma_.topLeftCorner<2, 2>() + R;
  const Eigen::Vector2d nu = z - x_.head<2>();
  if (!known() || nu.dot(S.ldlt().solve(nu)) > p_.restart_chi2) {
    x_ << z, 0.0, 0.0;
    sigma_.setZero();
    sigma_.topLeftCorner<2, 2>() = R;
    sigma_.bottomRightCorner<2, 2>() = Eigen::Matrix2d::Identity() * (p_.initial_speed_sd_m_s * p_.initial_speed_sd_m_s);
    has_ = true;
  } else {
    const Eigen::Matrix<double, 4, 2> K = sigma_.leftCols<2>() * S.inverse();
    x_ += K * nu;
    sigma_ -= K * sigma_.topRows<2>();
  }
  age_s_ = 0.0;
}

}  // namespace strider::world
