// The MLP's forward pass against independent scalar arithmetic (no Eigen in the reference),
// hand-computed values, and the no-allocation contract.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "allocation_counter.hpp"
#include "strider/policy/mlp.hpp"

namespace strider::policy {
namespace {

// A plain-loop reference of mlp.hpp's documented forward pass.
std::vector<double> reference_forward(const Mlp& net, const std::vector<double>& x) {
  const MlpScaling& s = net.scaling();
  std::vector<double> cur(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    double v = (x[i] - s.input_mean[static_cast<Eigen::Index>(i)]) / s.input_std[static_cast<Eigen::Index>(i)];
    if (v > s.input_clip) v = s.input_clip;
    if (v < -s.input_clip) v = -s.input_clip;
    cur[i] = v;
  }
  for (std::size_t li = 0; li < net.layer_count(); ++li) {
    const DenseLayer& l = net.layers()[li];
    std::vector<double> next(static_cast<std::size_t>(l.weight.rows()));
    for (Eigen::Index r = 0; r < l.weight.rows(); ++r) {
      double acc = l.bias[r];
      for (Eigen::Index c = 0; c < l.weight.cols(); ++c) acc += l.weight(r, c) * cur[static_cast<std::size_t>(c)];
      const bool hidden = li + 1 < net.layer_count();
      if (hidden) acc = net.hidden_activation() == Activation::Tanh ? std::tanh(acc) : (acc > 0 ? acc : 0.0);
      next[static_cast<std::size_t>(r)] = acc;
    }
    cur = next;
  }
  for (std::size_t i = 0; i < cur.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    double v = s.output_offset[k] + s.output_scale[k] * cur[i];
    if (v < s.output_min[k]) v = s.output_min[k];
    if (v > s.output_max[k]) v = s.output_max[k];
    cur[i] = v;
  }
  return cur;
}

Mlp random_mlp(std::size_t in, std::vector<std::size_t> hidden, std::size_t out, Activation act,
               unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<DenseLayer> layers;
  std::size_t prev = in;
  hidden.push_back(out);
  for (std::size_t rows : hidden) {
    DenseLayer l{Eigen::MatrixXd(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(prev)),
                 Eigen::VectorXd(static_cast<Eigen::Index>(rows))};
    for (Eigen::Index r = 0; r < l.weight.rows(); ++r) {
      for (Eigen::Index c = 0; c < l.weight.cols(); ++c) l.weight(r, c) = u(rng);
      l.bias[r] = 0.5 * u(rng);
    }
    layers.push_back(l);
    prev = rows;
  }
  const auto ni = static_cast<Eigen::Index>(in), no = static_cast<Eigen::Index>(out);
  MlpScaling s;
  s.input_mean = Eigen::VectorXd(ni);
  s.input_std = Eigen::VectorXd(ni);
  for (Eigen::Index i = 0; i < ni; ++i) {
    s.input_mean[i] = 0.3 * u(rng);
    s.input_std[i] = 0.5 + std::abs(u(rng));
  }
  s.input_clip = 2.0;
  s.output_scale = Eigen::VectorXd(no);
  s.output_offset = Eigen::VectorXd(no);
  s.output_min = Eigen::VectorXd::Constant(no, -0.8);
  s.output_max = Eigen::VectorXd::Constant(no, 0.9);
  for (Eigen::Index i = 0; i < no; ++i) {
    s.output_scale[i] = 0.2 + std::abs(u(rng));
    s.output_offset[i] = 0.1 * u(rng);
  }
  return Mlp(layers, act, s);
}

TEST(Mlp, HandComputedOneNeuron) {
  // x = 1: hidden = tanh(0.5 * 1 + 0.1) = tanh(0.6) = 0.53704956699803523;
  // raw = 2 * 0.53704956699803523 - 0.3 = 0.77409913399607046; y = 0.25 + 0.5 * raw.
  std::vector<DenseLayer> layers{
      {Eigen::MatrixXd::Constant(1, 1, 0.5), Eigen::VectorXd::Constant(1, 0.1)},
      {Eigen::MatrixXd::Constant(1, 1, 2.0), Eigen::VectorXd::Constant(1, -0.3)}};
  MlpScaling s{Eigen::VectorXd::Constant(1, 3.0), Eigen::VectorXd::Constant(1, 2.0), 10.0,
               Eigen::VectorXd::Constant(1, 0.5), Eigen::VectorXd::Constant(1, 0.25),
               Eigen::VectorXd::Constant(1, -5.0), Eigen::VectorXd::Constant(1, 5.0)};
  const Mlp net(layers, Activation::Tanh, s);
  MlpWorkspace ws(net);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(1, 5.0);  // (5 - 3) / 2 = 1
  Eigen::VectorXd y(1);
  forward(net, x, ws, y);
  EXPECT_NEAR(y[0], 0.25 + 0.5 * 0.77409913399607046, 1e-15);
}

TEST(Mlp, HandComputedTwoHiddenLayersRelu) {
  // in 2 -> relu 2 -> relu 2 -> 1, identity scaling.
  // x = (1, -2). h1 = relu([1 1; 1 -1] x + [0; 0.5]) = relu(-1, 3.5) = (0, 3.5)
  // h2 = relu([2 0; -1 1] h1 + [0.25; -1]) = relu(0.25, 2.5) = (0.25, 2.5)
  // y  = [4 -1] h2 + 1 = 1 - 2.5 + 1 = -0.5
  Eigen::MatrixXd w1(2, 2), w2(2, 2), w3(1, 2);
  w1 << 1, 1, 1, -1;
  w2 << 2, 0, -1, 1;
  w3 << 4, -1;
  Eigen::VectorXd b1(2), b2(2);
  b1 << 0, 0.5;
  b2 << 0.25, -1;
  const Mlp base = Mlp::zeros(2, {2, 2}, 1, Activation::Relu);
  const Mlp net({{w1, b1}, {w2, b2}, {w3, Eigen::VectorXd::Constant(1, 1.0)}}, Activation::Relu, base.scaling());
  MlpWorkspace ws(net);
  Eigen::Vector2d x(1.0, -2.0);
  Eigen::VectorXd y(1);
  forward(net, x, ws, y);
  EXPECT_DOUBLE_EQ(y[0], -0.5);
}

TEST(Mlp, MatchesScalarReferenceOnRandomNetworks) {
  for (Activation act : {Activation::Tanh, Activation::Relu}) {
    const Mlp net = random_mlp(5, {4, 3}, 2, act, 7);
    MlpWorkspace ws(net);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-4.0, 4.0);  // wide enough to hit the input clip
    for (int trial = 0; trial < 50; ++trial) {
      std::vector<double> x(5);
      for (double& v : x) v = u(rng);
      Eigen::VectorXd ex = Eigen::Map<Eigen::VectorXd>(x.data(), 5);
      Eigen::VectorXd y(2);
      forward(net, ex, ws, y);
      const std::vector<double> ref = reference_forward(net, x);
      for (std::size_t i = 0; i < 2; ++i) EXPECT_NEAR(y[static_cast<Eigen::Index>(i)], ref[i], 1e-12);
    }
  }
}

TEST(Mlp, ClipsInputsAndClampsOutputs) {
  // One linear path: raw = 10 * clip(x); outputs clamped to [-1, 2].
  const Mlp base = Mlp::zeros(1, {}, 1);
  MlpScaling s = base.scaling();
  s.input_clip = 0.5;
  s.output_min[0] = -1.0;
  s.output_max[0] = 2.0;
  const Mlp net({{Eigen::MatrixXd::Constant(1, 1, 10.0), Eigen::VectorXd::Zero(1)}}, Activation::Tanh, s);
  MlpWorkspace ws(net);
  Eigen::VectorXd y(1);
  forward(net, Eigen::VectorXd::Constant(1, 0.01), ws, y);
  EXPECT_NEAR(y[0], 0.1, 1e-15);
  forward(net, Eigen::VectorXd::Constant(1, 100.0), ws, y);  // clip 0.5 -> 5 -> clamp 2
  EXPECT_DOUBLE_EQ(y[0], 2.0);
  forward(net, Eigen::VectorXd::Constant(1, -0.3), ws, y);   // -3 -> clamp -1
  EXPECT_DOUBLE_EQ(y[0], -1.0);
}

TEST(Mlp, RejectsInconsistentShapes) {
  const Mlp ok = Mlp::zeros(3, {4}, 2);
  std::vector<DenseLayer> layers = ok.layers();
  layers[1].weight = Eigen::MatrixXd::Zero(2, 5);  // does not chain with 4 hidden units
  EXPECT_THROW(Mlp(layers, Activation::Tanh, ok.scaling()), std::invalid_argument);
  MlpScaling s = ok.scaling();
  s.input_std[1] = 0.0;
  EXPECT_THROW(Mlp(ok.layers(), Activation::Tanh, s), std::invalid_argument);
  s = ok.scaling();
  s.output_min[0] = 1.0;
  s.output_max[0] = 0.0;
  EXPECT_THROW(Mlp(ok.layers(), Activation::Tanh, s), std::invalid_argument);
  s = ok.scaling();
  s.input_mean = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(Mlp(ok.layers(), Activation::Tanh, s), std::invalid_argument);
  EXPECT_THROW(Mlp({}, Activation::Tanh, s), std::invalid_argument);

  MlpWorkspace ws(ok);
  Eigen::VectorXd y(2);
  EXPECT_THROW(forward(ok, Eigen::VectorXd::Zero(2), ws, y), std::invalid_argument);
  MlpWorkspace too_small;
  EXPECT_THROW(forward(ok, Eigen::VectorXd::Zero(3), too_small, y), std::invalid_argument);
}

TEST(Mlp, ForwardDoesNotAllocate) {
  const Mlp net = random_mlp(67, {64, 64}, 9, Activation::Tanh, 3);
  MlpWorkspace ws(net);
  Eigen::Matrix<double, 67, 1> x = Eigen::Matrix<double, 67, 1>::Random();
  Eigen::Matrix<double, 9, 1> y;
  forward(net, x, ws, y);  // warm-up
  strider::testing::AllocationCounter counter;
  for (int i = 0; i < 100; ++i) forward(net, x, ws, y);
  EXPECT_EQ(counter.count(), 0u);
  // The counter itself works: an allocation is seen.
  strider::testing::AllocationCounter control;
  std::vector<double>* volatile p = new std::vector<double>(3);  // volatile: not elided
  EXPECT_GE(control.count(), 1u);
  delete p;
}

}  // namespace
}  // namespace strider::policy
