#include "strider/policy/policy_file.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>
#include <utility>

namespace strider::policy {

std::string_view error_kind_name(PolicyFileErrorKind kind) {
  switch (kind) {
    case PolicyFileErrorKind::CannotOpen: return "cannot open";
    case PolicyFileErrorKind::BadMagic: return "bad magic";
    case PolicyFileErrorKind::UnsupportedVersion: return "unsupported version";
    case PolicyFileErrorKind::UnexpectedKey: return "unexpected key";
    case PolicyFileErrorKind::Truncated: return "truncated";
    case PolicyFileErrorKind::BadNumber: return "bad number";
    case PolicyFileErrorKind::BadSize: return "bad size";
    case PolicyFileErrorKind::UnsupportedActivation: return "unsupported activation";
    case PolicyFileErrorKind::BadScaling: return "bad scaling";
    case PolicyFileErrorKind::TrailingContent: return "trailing content";
    case PolicyFileErrorKind::IncompatibleShape: return "incompatible shape";
  }
  return "unknown";
}

namespace {

// Tokens of the text with their line numbers; comments and whitespace skipped.
class Tokenizer {
 public:
  Tokenizer(std::string_view text, std::string_view source) : text_(text), source_(source) {}

  // Next token, or an empty view at the end of the text.
  std::string_view next() {
    skip();
    token_line_ = line_;
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_]) && text_[pos_] != '#') ++pos_;
    return text_.substr(start, pos_ - start);
  }

  [[noreturn]] void fail(PolicyFileErrorKind kind, const std::string& what) const {
    throw PolicyFileError(kind, std::string(source_) + ":" + std::to_string(token_line_) + ": " + what);
  }

  // The next token, which must exist; `what` says what was being read.
  std::string_view require(const std::string& what) {
    const std::string_view t = next();
    if (t.empty()) fail(PolicyFileErrorKind::Truncated, "file ends while reading " + what);
    return t;
  }

  void expect_key(std::string_view key) {
    const std::string_view t = next();
    if (t.empty())
      fail(PolicyFileErrorKind::Truncated, "file ends, expected key '" + std::string(key) + "'");
    if (t != key)
      fail(PolicyFileErrorKind::UnexpectedKey,
           "expected key '" + std::string(key) + "', found '" + std::string(t) + "'");
  }

  std::size_t integer(const std::string& what, std::size_t min, std::size_t max) {
    std::string_view t = require(what);
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);
    std::size_t v = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size() || t.empty())
      fail(PolicyFileErrorKind::BadNumber, what + ": '" + std::string(t) + "' is not a non-negative integer");
    if (v < min || v > max)
      fail(PolicyFileErrorKind::BadSize, what + " is " + std::to_string(v) + ", allowed [" +
                                             std::to_string(min) + ", " + std::to_string(max) + "]");
    return v;
  }

  double number(const std::string& what, bool allow_infinite) {
    std::string_view t = require(what);
    const std::string_view original = t;
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc() || end != t.data() + t.size() || t.empty())
      fail(PolicyFileErrorKind::BadNumber, what + ": '" + std::string(original) + "' is not a number");
    if (std::isnan(v) || (!allow_infinite && std::isinf(v)))
      fail(PolicyFileErrorKind::BadNumber, what + ": '" + std::string(original) + "' is not finite");
    return v;
  }

  Eigen::VectorXd vector(std::string_view key, std::size_t n, bool allow_infinite = false) {
    expect_key(key);
    Eigen::VectorXd v(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i)
      v[static_cast<Eigen::Index>(i)] =
          number(std::string(key) + "[" + std::to_string(i) + "] (of " + std::to_string(n) + ")", allow_infinite);
    return v;
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
  void skip() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
        ++pos_;
      } else if (is_space(c)) {
        ++pos_;
      } else if (c == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
  }

  std::string_view text_;
  std::string_view source_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
  std::size_t token_line_ = 1;
};

}  // namespace

Mlp parse_policy_file(std::string_view text, std::string_view source) {
  Tokenizer tok(text, source);
  using K = PolicyFileErrorKind;

  const std::string_view magic = tok.next();
  if (magic != kPolicyFileMagic)
    tok.fail(K::BadMagic, "expected '" + std::string(kPolicyFileMagic) + "' as the first word, found '" +
                              std::string(magic) + "' (is this a Strider policy weights file?)");
  const std::string_view version_token = tok.require("the format version");
  if (version_token != std::to_string(kPolicyFileVersion))
    tok.fail(K::UnsupportedVersion, "format version '" + std::string(version_token) + "' is not supported (this build reads version " +
                                        std::to_string(kPolicyFileVersion) + ")");

  tok.expect_key("input_size");
  const std::size_t input_size = tok.integer("input_size", 1, kMaxLayerWidth);
  tok.expect_key("hidden_sizes");
  const std::size_t hidden_count = tok.integer("hidden layer count", 0, kMaxHiddenLayers);
  std::vector<std::size_t> hidden(hidden_count);
  for (std::size_t i = 0; i < hidden_count; ++i)
    hidden[i] = tok.integer("hidden_sizes[" + std::to_string(i) + "]", 1, kMaxLayerWidth);
  tok.expect_key("output_size");
  const std::size_t output_size = tok.integer("output_size", 1, kMaxLayerWidth);

  tok.expect_key("activation");
  const std::string_view act_name = tok.require("the activation");
  const std::optional<Activation> act = activation_from_name(act_name);
  if (!act) tok.fail(K::UnsupportedActivation, "activation '" + std::string(act_name) + "' is not supported (expected tanh or relu)");

  tok.expect_key("input_clip");
  MlpScaling s;
  s.input_clip = tok.number("input_clip", false);
  if (!(s.input_clip > 0.0)) tok.fail(K::BadScaling, "input_clip is " + std::to_string(s.input_clip) + ", must be > 0");
  s.input_mean = tok.vector("input_mean", input_size);
  s.input_std = tok.vector("input_std", input_size);
  for (Eigen::Index i = 0; i < s.input_std.size(); ++i)
    if (!(s.input_std[i] > 0.0))
      tok.fail(K::BadScaling, "input_std[" + std::to_string(i) + "] is " + std::to_string(s.input_std[i]) + ", must be > 0");
  s.output_scale = tok.vector("output_scale", output_size);
  s.output_offset = tok.vector("output_offset", output_size);
  s.output_min = tok.vector("output_min", output_size, true);
  s.output_max = tok.vector("output_max", output_size, true);
  for (Eigen::Index i = 0; i < s.output_min.size(); ++i)
    if (s.output_min[i] > s.output_max[i])
      tok.fail(K::BadScaling, "output_min[" + std::to_string(i) + "] = " + std::to_string(s.output_min[i]) +
                                  " is above output_max[" + std::to_string(i) + "] = " + std::to_string(s.output_max[i]));

  std::vector<DenseLayer> layers;
  std::size_t prev = input_size;
  for (std::size_t li = 0; li <= hidden_count; ++li) {
    const std::string name = "layer " + std::to_string(li);
    const std::size_t want_rows = li < hidden_count ? hidden[li] : output_size;
    tok.expect_key("layer");
    const std::size_t index = tok.integer(name + " index", 0, kMaxHiddenLayers);
    if (index != li) tok.fail(K::BadSize, "layer index is " + std::to_string(index) + ", expected " + std::to_string(li));
    const std::size_t rows = tok.integer(name + " rows", 1, kMaxLayerWidth);
    const std::size_t cols = tok.integer(name + " cols", 1, kMaxLayerWidth);
    if (rows != want_rows || cols != prev)
      tok.fail(K::BadSize, name + " is " + std::to_string(rows) + "x" + std::to_string(cols) + ", expected " +
                               std::to_string(want_rows) + "x" + std::to_string(prev) +
                               " (from input_size, hidden_sizes and output_size)");
    DenseLayer l{Eigen::MatrixXd(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(cols)),
                 Eigen::VectorXd(static_cast<Eigen::Index>(rows))};
    for (std::size_t r = 0; r < rows; ++r)
      for (std::size_t c = 0; c < cols; ++c)
        l.weight(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) =
            tok.number(name + " weight(" + std::to_string(r) + ", " + std::to_string(c) + ")", false);
    for (std::size_t r = 0; r < rows; ++r)
      l.bias[static_cast<Eigen::Index>(r)] = tok.number(name + " bias[" + std::to_string(r) + "]", false);
    layers.push_back(std::move(l));
    prev = rows;
  }
  tok.expect_key("end");
  const std::string_view extra = tok.next();
  if (!extra.empty()) tok.fail(K::TrailingContent, "'" + std::string(extra) + "' after 'end'");
  return Mlp(std::move(layers), *act, std::move(s));
}

Mlp load_policy_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw PolicyFileError(PolicyFileErrorKind::CannotOpen, path.string() + ": cannot open the policy weights file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad())
    throw PolicyFileError(PolicyFileErrorKind::CannotOpen, path.string() + ": read error");
  return parse_policy_file(buffer.str(), path.string());
}

namespace {

void put(std::string& out, double v) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  out.append(buf, ec == std::errc() ? end : buf);
}

void put_vector(std::string& out, std::string_view key, const Eigen::VectorXd& v) {
  out.append(key);
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    out.push_back(' ');
    put(out, v[i]);
  }
  out.push_back('\n');
}

}  // namespace

std::string format_policy_file(const Mlp& net) {
  std::string out;
  out += "# Strider residual-policy weights; format documented in include/strider/policy/policy_file.hpp\n";
  out += std::string(kPolicyFileMagic) + " " + std::to_string(kPolicyFileVersion) + "\n";
  out += "input_size " + std::to_string(net.input_size()) + "\n";
  const std::vector<std::size_t> hidden = net.hidden_sizes();
  out += "hidden_sizes " + std::to_string(hidden.size());
  for (std::size_t h : hidden) out += " " + std::to_string(h);
  out += "\noutput_size " + std::to_string(net.output_size()) + "\n";
  out += "activation " + std::string(activation_name(net.hidden_activation())) + "\n";
  const MlpScaling& s = net.scaling();
  out += "input_clip ";
  put(out, s.input_clip);
  out += "\n";
  put_vector(out, "input_mean", s.input_mean);
  put_vector(out, "input_std", s.input_std);
  put_vector(out, "output_scale", s.output_scale);
  put_vector(out, "output_offset", s.output_offset);
  put_vector(out, "output_min", s.output_min);
  put_vector(out, "output_max", s.output_max);
  for (std::size_t li = 0; li < net.layer_count(); ++li) {
    const DenseLayer& l = net.layers()[li];
    out += "layer " + std::to_string(li) + " " + std::to_string(l.weight.rows()) + " " +
           std::to_string(l.weight.cols()) + "\n";
    for (Eigen::Index r = 0; r < l.weight.rows(); ++r) {
      for (Eigen::Index c = 0; c < l.weight.cols(); ++c) {
        if (c > 0) out.push_back(' ');
        put(out, l.weight(r, c));
      }
      out.push_back('\n');
    }
    for (Eigen::Index r = 0; r < l.bias.size(); ++r) {
      if (r > 0) out.push_back(' ');
      put(out, l.bias[r]);
    }
    out.push_back('\n');
  }
  out += "end\n";
  return out;
}

void save_policy_file(const std::filesystem::path& path, const Mlp& net) {
  const std::string text = format_policy_file(net);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(path.string() + ": cannot open for writing");
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw std::runtime_error(path.string() + ": write error");
}

}  // namespace strider::policy
