#include "strider/control/dare.hpp"

#include <algorithm>
#include <sstream>

#include <Eigen/Eigenvalues>

namespace strider::control {
namespace {

[[noreturn]] void fail(const char* what, const std::string& why) {
  std::ostringstream os;
  os << "DARE (" << what << "): " << why;
  throw DareError(os.str());
}

}  // namespace

double dare_relative_residual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                              const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                              const Eigen::MatrixXd& x) {
  const Eigen::MatrixXd s = r + b.transpose() * x * b;
  const Eigen::MatrixXd bxa = b.transpose() * x * a;
  const Eigen::MatrixXd ric =
      a.transpose() * x * a - bxa.transpose() * s.ldlt().solve(bxa) + q;
  return (x - ric).norm() / std::max(1.0, x.norm());
}

double spectral_radius(const Eigen::MatrixXd& m) {
  return m.eigenvalues().cwiseAbs().maxCoeff();
}

DareSolution solve_dare(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                        const Eigen::MatrixXd& q, const Eigen::MatrixXd& r, const char* what,
                        const DareOptions& options) {
  const Eigen::Index n = a.rows();
  const Eigen::Index m = b.cols();
  if (a.cols() != n || b.rows() != n || q.rows() != n || q.cols() != n || r.rows() != m ||
      r.cols() != m) {
    std::ostringstream os;
    os << "dimension mismatch: A " << a.rows() << "x" << a.cols() << ", B " << b.rows() << "x"
       << b.cols() << ", Q " << q.rows() << "x" << q.cols() << ", R " << r.rows() << "x"
       << r.cols();
    fail(what, os.str());
  }
  const Eigen::LLT<Eigen::MatrixXd> r_llt(r);
  if (r_llt.info() != Eigen::Success) fail(what, "R is not symmetric positive definite");
  if (!(q.transpose() - q).isZero(1e-12 * std::max(1.0, q.norm())) ||
      q.selfadjointView<Eigen::Lower>().eigenvalues().minCoeff() < -1e-12 * std::max(1.0, q.norm())) {
    fail(what, "Q is not symmetric positive semidefinite");
  }

  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd ak = a;
  Eigen::MatrixXd gk = b * r_llt.solve(b.transpose());
  Eigen::MatrixXd hk = q;
  int it = 0;
  bool converged = false;
  for (; it < options.max_iterations && !converged; ++it) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> w(identity + gk * hk);
    const Eigen::MatrixXd w_inv_a = w.solve(ak);             // W^{-1} A_k
    const Eigen::MatrixXd w_inv_g = w.solve(gk);             // W^{-1} G_k
    const Eigen::MatrixXd h_next = hk + ak.transpose() * hk * w_inv_a;
    const Eigen::MatrixXd g_next = gk + ak * w_inv_g * ak.transpose();
    const Eigen::MatrixXd a_next = ak * w_inv_a;
    if (!h_next.allFinite() || !g_next.allFinite() || !a_next.allFinite()) {
      fail(what, "the doubling iteration diverged (non-finite iterate at step " +
                     std::to_string(it + 1) + "); is (A, B) stabilisable and (A, Q) detectable?");
    }
    converged = (h_next - hk).norm() <= options.convergence_tol * std::max(1.0, h_next.norm());
    hk = 0.5 * (h_next + h_next.transpose());
    gk = 0.5 * (g_next + g_next.transpose());
    ak = a_next;
  }
  DareSolution sol;
  sol.x = hk;
  sol.iterations = it;
  const Eigen::MatrixXd s = r + b.transpose() * sol.x * b;
  sol.k = s.ldlt().solve(b.transpose() * sol.x * a);
  sol.relative_residual = dare_relative_residual(a, b, q, r, sol.x);
  if (!converged || !(sol.relative_residual <= options.residual_tol)) {
    std::ostringstream os;
    os << (converged ? "converged" : "did not converge") << " after " << it
       << " iterations with relative residual " << sol.relative_residual << " (required <= "
       << options.residual_tol << "); is (A, B) stabilisable and (A, Q) detectable?";
    fail(what, os.str());
  }
  return sol;
}

}  // namespace strider::control
