#pragma once
// A multilayer perceptron with input normalisation and output scaling: the residual policy's
// network (paper, section 6: "a multilayer perceptron with two hidden layers of 64 neurons";
// PPO, as in the OpenAI baselines implementation the paper used: tanh hidden units, a linear
// output layer giving the mean action of the deterministic policy).
//
// forward():
//   x_n   = clamp((x - input_mean) / input_std, -input_clip, +input_clip)   (running-mean
//           observation normalisation, as the trainer's VecNormalize-style wrapper does)
//   h_1   = act(W_1 x_n + b_1), ..., h_k = act(W_k h_{k-1} + b_k)           (hidden layers)
//   raw   = W_{k+1} h_k + b_{k+1}                                           (linear output)
//   y     = clamp(output_offset + output_scale * raw, output_min, output_max)  (element-wise)
//
// The network (model) is built once and never changes; the per-call scratch lives in an
// MlpWorkspace sized for it, so forward() never allocates.
//
// The weights file format is documented in policy_file.hpp.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace strider::policy {

enum class Activation : std::uint8_t { Tanh, Relu };

std::string_view activation_name(Activation a);
std::optional<Activation> activation_from_name(std::string_view name);

struct DenseLayer {
  Eigen::MatrixXd weight;  // rows = outputs, cols = inputs
  Eigen::VectorXd bias;    // size = outputs
};

struct MlpScaling {
  Eigen::VectorXd input_mean;     // size = input size
  Eigen::VectorXd input_std;      // size = input size, every element > 0
  double input_clip = 10.0;       // > 0; normalised inputs are clipped to [-clip, clip]
  Eigen::VectorXd output_scale;   // size = output size
  Eigen::VectorXd output_offset;  // size = output size
  Eigen::VectorXd output_min;     // size = output size, output_min <= output_max
  Eigen::VectorXd output_max;
};

class Mlp {
 public:
  // Validates the shapes (layer i's cols = layer i-1's rows, scaling sizes match, at least one
  // layer, finite values, std > 0, min <= max, clip > 0); throws std::invalid_argument naming
  // what is wrong.
  Mlp(std::vector<DenseLayer> layers, Activation hidden_activation, MlpScaling scaling);

  // A network of the given shape with every weight and bias zero, identity scaling (mean 0,
  // std 1, scale 1, offset 0) and unbounded outputs.
  static Mlp zeros(std::size_t input_size, const std::vector<std::size_t>& hidden_sizes,
                   std::size_t output_size, Activation hidden_activation = Activation::Tanh);

  std::size_t input_size() const { return static_cast<std::size_t>(layers_.front().weight.cols()); }
  std::size_t output_size() const { return static_cast<std::size_t>(layers_.back().weight.rows()); }
  std::size_t layer_count() const { return layers_.size(); }
  std::vector<std::size_t> hidden_sizes() const;
  std::size_t widest_layer() const;

  const std::vector<DenseLayer>& layers() const { return layers_; }
  Activation hidden_activation() const { return activation_; }
  const MlpScaling& scaling() const { return scaling_; }

 private:
  std::vector<DenseLayer> layers_;
  Activation activation_;
  MlpScaling scaling_;
};

// Scratch for one network's forward pass; size it once with the network it serves.
class MlpWorkspace {
 public:
  MlpWorkspace() = default;
  explicit MlpWorkspace(const Mlp& net);

 private:
  friend void forward(const Mlp&, const Eigen::Ref<const Eigen::VectorXd>&, MlpWorkspace&,
                      Eigen::Ref<Eigen::VectorXd>);
  Eigen::VectorXd a_;  // ping
  Eigen::VectorXd b_;  // pong
  std::size_t capacity_ = 0;
};

// y = net(x) as documented above. x.size() must equal net.input_size() and y.size()
// net.output_size(); the workspace must have been built for a network at least this wide.
// No heap allocation. Throws std::invalid_argument on a size mismatch.
void forward(const Mlp& net, const Eigen::Ref<const Eigen::VectorXd>& x, MlpWorkspace& ws,
             Eigen::Ref<Eigen::VectorXd> y);

}  // namespace strider::policy
