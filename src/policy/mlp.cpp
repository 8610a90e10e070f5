#include "strider/policy/mlp.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

namespace strider::policy {

std::string_view activation_name(Activation a) {
  switch (a) {
    case Activation::Tanh: return "tanh";
    case Activation::Relu: return "relu";
  }
  return "unknown";
}

std::optional<Activation> activation_from_name(std::string_view name) {
  if (name == "tanh") return Activation::Tanh;
  if (name == "relu") return Activation::Relu;
  return std::nullopt;
}

namespace {

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("Mlp: " + what);
}

std::string sz(Eigen::Index n) { return std::to_string(n); }

}  // namespace

Mlp::Mlp(std::vector<DenseLayer> layers, Activation hidden_activation, MlpScaling scaling)
    : layers_(std::move(layers)), activation_(hidden_activation), scaling_(std::move(scaling)) {
  require(!layers_.empty(), "needs at least one layer");
  for (std::size_t i = 0; i < layers_.size(); ++i) {
    const DenseLayer& l = layers_[i];
    const std::string name = "layer " + std::to_string(i);
    require(l.weight.rows() > 0 && l.weight.cols() > 0, name + " has an empty weight matrix");
    require(l.bias.size() == l.weight.rows(),
            name + " bias has " + sz(l.bias.size()) + " values, expected " + sz(l.weight.rows()));
    if (i > 0)
      require(l.weight.cols() == layers_[i - 1].weight.rows(),
              name + " takes " + sz(l.weight.cols()) + " inputs, expected " +
                  sz(layers_[i - 1].weight.rows()) + " (the previous layer's outputs)");
    require(l.weight.allFinite() && l.bias.allFinite(), name + " has a non-finite value");
  }
  const Eigen::Index in = layers_.front().weight.cols();
  const Eigen::Index out = layers_.back().weight.rows();
  const auto check_size = [&](const Eigen::VectorXd& v, Eigen::Index n, const char* what) {
    require(v.size() == n, std::string(what) + " has " + sz(v.size()) + " values, expected " + sz(n));
    require(v.allFinite(), std::string(what) + " has a non-finite value");
  };
  check_size(scaling_.input_mean, in, "input_mean");
  check_size(scaling_.input_std, in, "input_std");
  check_size(scaling_.output_scale, out, "output_scale");
  check_size(scaling_.output_offset, out, "output_offset");
  require(scaling_.output_min.size() == out && scaling_.output_max.size() == out,
          "output_min/output_max need " + sz(out) + " values");
  require(!scaling_.output_min.hasNaN() && !scaling_.output_max.hasNaN(),
          "output_min/output_max have a NaN");
  require((scaling_.input_std.array() > 0.0).all(), "input_std must be > 0");
  require(scaling_.input_clip > 0.0, "input_clip must be > 0");
  require((scaling_.output_min.array() <= scaling_.output_max.array()).all(),
          "output_min must be <= output_max");
}

Mlp Mlp::zeros(std::size_t input_size, const std::vector<std::size_t>& hidden_sizes,
               std::size_t output_size, Activation hidden_activation) {
  std::vector<DenseLayer> layers;
  std::size_t prev = input_size;
  auto add = [&](std::size_t rows) {
    const auto r = static_cast<Eigen::Index>(rows);
    layers.push_back({Eigen::MatrixXd::Zero(r, static_cast<Eigen::Index>(prev)), Eigen::VectorXd::Zero(r)});
    prev = rows;
  };
  for (std::size_t h : hidden_sizes) add(h);
  add(output_size);
  const auto in = static_cast<Eigen::Index>(input_size);
  const auto out = static_cast<Eigen::Index>(output_size);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  MlpScaling s{Eigen::VectorXd::Zero(in), Eigen::VectorXd::Ones(in), 10.0,
               Eigen::VectorXd::Ones(out), Eigen::VectorXd::Zero(out),
               Eigen::VectorXd::Constant(out, -kInf), Eigen::VectorXd::Constant(out, kInf)};
  return Mlp(std::move(layers), hidden_activation, std::move(s));
}

std::vector<std::size_t> Mlp::hidden_sizes() const {
  std::vector<std::size_t> h;
  for (std::size_t i = 0; i + 1 < layers_.size(); ++i)
    h.push_back(static_cast<std::size_t>(layers_[i].weight.rows()));
  return h;
}

std::size_t Mlp::widest_layer() const {
  std::size_t w = input_size();
  for (const DenseLayer& l : layers_) w = std::max(w, static_cast<std::size_t>(l.weight.rows()));
  return w;
}

MlpWorkspace::MlpWorkspace(const Mlp& net)
    : a_(static_cast<Eigen::Index>(net.widest_layer())),
      b_(static_cast<Eigen::Index>(net.widest_layer())),
      capacity_(net.widest_layer()) {}

void forward(const Mlp& net, const Eigen::Ref<const Eigen::VectorXd>& x, MlpWorkspace& ws,
             Eigen::Ref<Eigen::VectorXd> y) {
  if (static_cast<std::size_t>(x.size()) != net.input_size() ||
      static_cast<std::size_t>(y.size()) != net.output_size() || ws.capacity_ < net.widest_layer())
    throw std::invalid_argument("forward: input, output or workspace size does not fit the network");

  const MlpScaling& s = net.scaling();
  const Eigen::Index n_in = x.size();
  // Normalised input in ws.a_.
  ws.a_.head(n_in).array() =
      ((x.array() - s.input_mean.array()) / s.input_std.array()).cwiseMax(-s.input_clip).cwiseMin(s.input_clip);

  Eigen::VectorXd* cur = &ws.a_;
  Eigen::VectorXd* nxt = &ws.b_;
  Eigen::Index cur_n = n_in;
  const auto& layers = net.layers();
  for (std::size_t i = 0; i + 1 < layers.size(); ++i) {
    const DenseLayer& l = layers[i];
    const Eigen::Index rows = l.weight.rows();
    auto out = nxt->head(rows);
    out.noalias() = l.weight * cur->head(cur_n);
    out += l.bias;
    switch (net.hidden_activation()) {
      case Activation::Tanh: out.array() = out.array().tanh(); break;
      case Activation::Relu: out.array() = out.array().cwiseMax(0.0); break;
    }
    std::swap(cur, nxt);
    cur_n = rows;
  }
  const DenseLayer& last = layers.back();
  y.noalias() = last.weight * cur->head(cur_n);
  y += last.bias;
  y.array() = (s.output_offset.array() + s.output_scale.array() * y.array())
                  .cwiseMax(s.output_min.array())
                  .cwiseMin(s.output_max.array());
}

}  // namespace strider::policy
