#include "strider/control/discretisation.hpp"

#include <stdexcept>
#include <string>

#include <unsupported/Eigen/MatrixFunctions>

namespace strider::control {

DiscreteSystem discretise_zoh(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double dt_s) {
  const Eigen::Index n = a.rows();
  const Eigen::Index m = b.cols();
  if (a.cols() != n || b.rows() != n || n == 0) {
    throw std::invalid_argument("discretise_zoh: A is " + std::to_string(a.rows()) + "x" +
                                std::to_string(a.cols()) + " and B is " +
                                std::to_string(b.rows()) + "x" + std::to_string(b.cols()) +
                                " (expected A n x n, B n x m, n > 0)");
  }
  if (!(dt_s > 0.0)) {
    throw std::invalid_argument("discretise_zoh: dt_s = " + std::to_string(dt_s) +
                                " (expected > 0)");
  }
  // eq. (6): exp([A B; 0 0] dt) = [A_d B_d; 0 I].
  Eigen::MatrixXd augmented = Eigen::MatrixXd::Zero(n + m, n + m);
  augmented.topLeftCorner(n, n) = a * dt_s;
  augmented.topRightCorner(n, m) = b * dt_s;
  const Eigen::MatrixXd e = augmented.exp();
  return DiscreteSystem{e.topLeftCorner(n, n), e.topRightCorner(n, m)};
}

}  // namespace strider::control
