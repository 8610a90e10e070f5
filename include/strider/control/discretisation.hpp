#pragma once
// Zero-order-hold discretisation of a continuous linear system (paper, eq. (6)).
//
// The inputs (ZMP, torso angular acceleration) are held constant over one control cycle, so
//   x(k+1) = A_d x(k) + B_d u(k),   A_d = e^{A dt},   B_d = int_0^dt e^{A s} ds B,
// both read off one matrix exponential of the augmented matrix
//   exp([A B; 0 0] dt) = [A_d B_d; 0 I].
// C is unchanged by the discretisation (C_d = C). Runs at start-up only (it allocates).

#include <Eigen/Dense>

namespace strider::control {

struct DiscreteSystem {
  Eigen::MatrixXd a;  // A_d, n x n
  Eigen::MatrixXd b;  // B_d, n x m
};

// eq. (6): ZOH of dx/dt = A x + B u over dt_s > 0. Throws std::invalid_argument on mismatched
// sizes or a non-positive dt_s.
[[nodiscard]] DiscreteSystem discretise_zoh(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                            double dt_s);

}  // namespace strider::control
