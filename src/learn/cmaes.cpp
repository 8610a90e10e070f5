// CMA-ES (Hansen, "The CMA Evolution Strategy: A Tutorial", 2016: default parameters, rank-one
// and rank-mu update, cumulative step-size adaptation), run in normalised coordinates
// u = (x - min) / (max - min) so that one sigma serves parameters of any unit.
// Bounds: a sample u outside [0, 1]^n is evaluated at its projection p = clamp(u) (so the
// fitness is only ever evaluated inside the bounds), and ranked by f(p) + bound_penalty *
// |u - p|^2, which steers the distribution back inside (Hansen's tutorial, boundary handling
// by penalisation of the projection distance). The mean is updated from the unprojected u.

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "strider/learn/optimizer.hpp"

namespace strider::learn::detail {

namespace {

struct Constants {
  std::size_t n = 0, lambda = 0, mu = 0;
  Eigen::VectorXd w;
  double mueff = 0, cc = 0, cs = 0, c1 = 0, cmu = 0, damps = 0, chi_n = 0;
};

Constants constants(const OptimizeConfig& c) {
  Constants k;
  k.n = c.parameters.size();
  const double n = static_cast<double>(k.n);
  k.lambda = c.cmaes.population > 0 ? static_cast<std::size_t>(c.cmaes.population)
                                     : 4 + static_cast<std::size_t>(std::floor(3 * std::log(n)));
  k.mu = k.lambda / 2;
  k.w.resize(static_cast<Eigen::Index>(k.mu));
  for (std::size_t i = 0; i < k.mu; ++i)
    k.w(static_cast<Eigen::Index>(i)) = std::log(static_cast<double>(k.mu) + 0.5) - std::log(static_cast<double>(i + 1));
  k.w /= k.w.sum();
  k.mueff = 1 / k.w.squaredNorm();
  k.cc = (4 + k.mueff / n) / (n + 4 + 2 * k.mueff / n);
  k.cs = (k.mueff + 2) / (n + k.mueff + 5);
  k.c1 = 2 / ((n + 1.3) * (n + 1.3) + k.mueff);
  k.cmu = std::min(1 - k.c1, 2 * (k.mueff - 2 + 1 / k.mueff) / ((n + 2) * (n + 2) + k.mueff));
  k.damps = 1 + 2 * std::max(0.0, std::sqrt((k.mueff - 1) / (n + 1)) - 1) + k.cs;
  k.chi_n = std::sqrt(n) * (1 - 1 / (4 * n) + 1 / (21 * n * n));
  return k;
}

}  // namespace

void cmaes_initialise(const OptimizeConfig& c, OptimizerState& s, const Evaluate& evaluate) {
  const std::size_t n = c.parameters.size();
  s.mean.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    const ParameterSpec& p = c.parameters[j];
    s.mean[j] = (p.start - p.min) / (p.max - p.min);
  }
  s.sigma = c.cmaes.initial_sigma;
  s.covariance.assign(n * n, 0.0);
  for (std::size_t j = 0; j < n; ++j) s.covariance[j * n + j] = 1.0;
  s.path_sigma.assign(n, 0.0);
  s.path_c.assign(n, 0.0);
  cmaes_generation(c, s, evaluate);
}

void cmaes_generation(const OptimizeConfig& c, OptimizerState& s, const Evaluate& evaluate) {
  const Constants k = constants(c);
  const auto n = static_cast<Eigen::Index>(k.n);
  Eigen::Map<Eigen::VectorXd> mean(s.mean.data(), n);
  Eigen::Map<Eigen::MatrixXd> cov(s.covariance.data(), n, n);
  Eigen::Map<Eigen::VectorXd> ps(s.path_sigma.data(), n);
  Eigen::Map<Eigen::VectorXd> pc(s.path_c.data(), n);

  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov);
  const Eigen::MatrixXd basis = eig.eigenvectors();
  const Eigen::VectorXd d = eig.eigenvalues().cwiseMax(1e-300).cwiseSqrt();

  const auto lambda = static_cast<Eigen::Index>(k.lambda);
  Eigen::MatrixXd y(n, lambda), u(n, lambda);
  std::vector<double> candidates(k.lambda * k.n);
  std::vector<double> penalty(k.lambda, 0.0);
  for (Eigen::Index i = 0; i < lambda; ++i) {
    Eigen::VectorXd z(n);
    for (Eigen::Index j = 0; j < n; ++j) z(j) = standard_normal(s.rng);
    y.col(i) = basis * d.cwiseProduct(z);
    u.col(i) = mean + s.sigma * y.col(i);
    for (Eigen::Index j = 0; j < n; ++j) {
      const double uj = u(j, i), pj = std::clamp(uj, 0.0, 1.0);
      penalty[static_cast<std::size_t>(i)] += c.cmaes.bound_penalty * (uj - pj) * (uj - pj);
      const ParameterSpec& p = c.parameters[static_cast<std::size_t>(j)];
      candidates[static_cast<std::size_t>(i) * k.n + static_cast<std::size_t>(j)] =
          std::clamp(p.min + pj * (p.max - p.min), p.min, p.max);
    }
  }
  s.population = candidates;
  s.fitness = evaluate(candidates);
  s.evaluations += k.lambda;
  for (std::size_t i = 0; i < k.lambda; ++i)
    if (!s.has_best || s.fitness[i] < s.best_f) {
      s.has_best = true;
      s.best_f = s.fitness[i];
      s.best_x.assign(candidates.begin() + static_cast<std::ptrdiff_t>(i * k.n),
                      candidates.begin() + static_cast<std::ptrdiff_t>((i + 1) * k.n));
    }

  std::vector<std::size_t> order(k.lambda);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return s.fitness[a] + penalty[a] < s.fitness[b] + penalty[b];
  });

  Eigen::VectorXd y_w = Eigen::VectorXd::Zero(n);
  for (std::size_t i = 0; i < k.mu; ++i) y_w += k.w(static_cast<Eigen::Index>(i)) * y.col(static_cast<Eigen::Index>(order[i]));
  mean += s.sigma * y_w;

  const Eigen::MatrixXd c_inv_sqrt = basis * d.cwiseInverse().asDiagonal() * basis.transpose();
  ps = (1 - k.cs) * ps + std::sqrt(k.cs * (2 - k.cs) * k.mueff) * (c_inv_sqrt * y_w);
  const double gen = static_cast<double>(s.generation + 1);
  const double ps_norm = ps.norm();
  const bool hsig = ps_norm / std::sqrt(1 - std::pow(1 - k.cs, 2 * gen)) / k.chi_n < 1.4 + 2 / (static_cast<double>(k.n) + 1);
  pc = (1 - k.cc) * pc + (hsig ? std::sqrt(k.cc * (2 - k.cc) * k.mueff) : 0.0) * y_w;

  Eigen::MatrixXd rank_mu = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t i = 0; i < k.mu; ++i) {
    const auto col = y.col(static_cast<Eigen::Index>(order[i]));
    rank_mu += k.w(static_cast<Eigen::Index>(i)) * col * col.transpose();
  }
  const Eigen::MatrixXd next = (1 - k.c1 - k.cmu) * cov +
                               k.c1 * (pc * pc.transpose() + (hsig ? 0.0 : k.cc * (2 - k.cc)) * cov) + k.cmu * rank_mu;
  cov = 0.5 * (next + next.transpose());  // keep it exactly symmetric
  s.sigma *= std::exp(k.cs / k.damps * (ps_norm / k.chi_n - 1));
  s.sigma = std::clamp(s.sigma, 1e-300, 1e6);
}

}  // namespace strider::learn::detail
