#pragma once
// Discrete algebraic Riccati equation (start-up only; allocates):
//   X = A' X A - A' X B (R + B' X B)^{-1} B' X A + Q,
// solved by the structured doubling algorithm (SDA; Chu, Fan, Lin 2005), quadratically
// convergent, no eigenvalue reordering needed:
//   A_0 = A, G_0 = B R^{-1} B', H_0 = Q,  W = I + G_k H_k,
//   A_{k+1} = A_k W^{-1} A_k,  G_{k+1} = G_k + A_k W^{-1} G_k A_k',
//   H_{k+1} = H_k + A_k' H_k W^{-1} A_k  ->  X.
// The result is accepted only if the relative residual |X - ric(X)|_F / max(1, |X|_F) is below
// `residual_tol`; otherwise (or without convergence, or for a non-finite iterate) it throws
// DareError with the residual and iteration count in the message.

#include <stdexcept>

#include <Eigen/Dense>

namespace strider::control {

class DareError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DareOptions {
  int max_iterations = 100;
  double convergence_tol = 1e-14;  // relative change of H_k between iterations
  double residual_tol = 1e-9;      // accepted relative Riccati residual
};

struct DareSolution {
  Eigen::MatrixXd x;  // stabilising solution, symmetric positive semidefinite
  Eigen::MatrixXd k;  // gain (R + B' X B)^{-1} B' X A, so that A - B K is stable
  double relative_residual = 0.0;
  int iterations = 0;
};

// `what` names the equation in error messages (e.g. "LQR, phase bin 3").
[[nodiscard]] DareSolution solve_dare(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                      const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                                      const char* what, const DareOptions& options = {});

// |X - (A' X A - A' X B (R + B' X B)^{-1} B' X A + Q)|_F / max(1, |X|_F).
[[nodiscard]] double dare_relative_residual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                            const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                                            const Eigen::MatrixXd& x);

// Largest |eigenvalue| of a square matrix.
[[nodiscard]] double spectral_radius(const Eigen::MatrixXd& m);

}  // namespace strider::control
