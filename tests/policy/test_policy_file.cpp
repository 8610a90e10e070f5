// Weights file: round trips (text and file), and every class of malformed file gives its error,
// naming the source and the line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "strider/policy/policy_file.hpp"
#include "strider/policy/residual_policy.hpp"
#include "strider_test_paths.hpp"

namespace strider::policy {
namespace {

Mlp small_random_network() {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  Mlp z = Mlp::zeros(3, {4, 2}, 2);
  std::vector<DenseLayer> layers = z.layers();
  for (DenseLayer& l : layers) {
    for (Eigen::Index i = 0; i < l.weight.size(); ++i) l.weight.data()[i] = n(rng) * 1e-3 * (i + 1);
    for (Eigen::Index i = 0; i < l.bias.size(); ++i) l.bias[i] = n(rng) / 3.0;
  }
  MlpScaling s = z.scaling();
  s.input_mean << 0.1, -2.5e-7, 3.0;
  s.input_std << 0.7, 1e-3, 12.0;
  s.input_clip = 5.0;
  s.output_scale << 0.25, 0.01;
  s.output_offset << 0.0, -0.02;
  s.output_min << -0.5, -0.03;  // output_max[0] stays +inf: unbounded survives the round trip
  s.output_max(1) = 0.03;
  return Mlp(layers, Activation::Tanh, s);
}

void expect_identical(const Mlp& a, const Mlp& b) {
  ASSERT_EQ(a.layer_count(), b.layer_count());
  EXPECT_EQ(a.hidden_activation(), b.hidden_activation());
  for (std::size_t i = 0; i < a.layer_count(); ++i) {
    EXPECT_EQ(a.layers()[i].weight, b.layers()[i].weight) << "layer " << i;  // bit-exact
    EXPECT_EQ(a.layers()[i].bias, b.layers()[i].bias) << "layer " << i;
  }
  EXPECT_EQ(a.scaling().input_mean, b.scaling().input_mean);
  EXPECT_EQ(a.scaling().input_std, b.scaling().input_std);
  EXPECT_EQ(a.scaling().input_clip, b.scaling().input_clip);
  EXPECT_EQ(a.scaling().output_scale, b.scaling().output_scale);
  EXPECT_EQ(a.scaling().output_offset, b.scaling().output_offset);
  EXPECT_EQ(a.scaling().output_min, b.scaling().output_min);
  EXPECT_EQ(a.scaling().output_max, b.scaling().output_max);
}

TEST(PolicyFile, TextRoundTripIsBitExact) {
  const Mlp net = small_random_network();
  const std::string text = format_policy_file(net);
  expect_identical(net, parse_policy_file(text, "memory"));
  // The same text again from the parsed network: formatting is deterministic.
  EXPECT_EQ(format_policy_file(parse_policy_file(text, "memory")), text);
}

TEST(PolicyFile, FileRoundTrip) {
  const Mlp net = Mlp::zeros(67, {64, 64}, 9);
  const auto path = std::filesystem::temp_directory_path() / "strider_test_policy_roundtrip.policy";
  save_policy_file(path, net);
  const Mlp back = load_policy_file(path);
  std::filesystem::remove(path);
  expect_identical(net, back);
  EXPECT_EQ(back.hidden_sizes(), (std::vector<std::size_t>{64, 64}));
}

TEST(PolicyFile, CommentsAndLayoutAreFree) {
  const std::string text =
      "# a comment\nstrider_policy_mlp 1 input_size 1 hidden_sizes 0 output_size 1 # trailing\n"
      "activation relu input_clip +3\ninput_mean 0 input_std 1 output_scale 1 output_offset 0\n"
      "output_min -inf output_max inf\nlayer 0 1 1\n 2.5 \n -1e-1\nend\n# done\n";
  const Mlp net = parse_policy_file(text, "inline");
  EXPECT_EQ(net.layers()[0].weight(0, 0), 2.5);
  EXPECT_EQ(net.layers()[0].bias[0], -0.1);
  EXPECT_EQ(net.scaling().input_clip, 3.0);
  EXPECT_EQ(net.hidden_activation(), Activation::Relu);
}

// The text of a valid small file with one substitution.
std::string mutate(const std::string& from, const std::string& to) {
  std::string text = format_policy_file(small_random_network());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  return text;
}

struct Malformed {
  const char* name;
  std::string text;
  PolicyFileErrorKind kind;
  const char* message_part;
};

TEST(PolicyFile, EveryMalformedClassGivesItsError) {
  const std::string valid = format_policy_file(small_random_network());
  const std::vector<Malformed> cases{
      {"magic", mutate("strider_policy_mlp", "pytorch_model"), PolicyFileErrorKind::BadMagic, "pytorch_model"},
      {"empty", "", PolicyFileErrorKind::BadMagic, "first word"},
      {"version", mutate("strider_policy_mlp 1", "strider_policy_mlp 2"), PolicyFileErrorKind::UnsupportedVersion, "'2'"},
      {"key", mutate("input_std", "input_sdt"), PolicyFileErrorKind::UnexpectedKey, "expected key 'input_std'"},
      {"order", mutate("output_size 2\nactivation tanh", "activation tanh\noutput_size 2"), PolicyFileErrorKind::UnexpectedKey, "'output_size'"},
      {"truncated", valid.substr(0, valid.find("layer 1") + 12), PolicyFileErrorKind::Truncated, "file ends"},
      {"no end", valid.substr(0, valid.rfind("end")), PolicyFileErrorKind::Truncated, "'end'"},
      {"number", mutate("input_clip 5", "input_clip five"), PolicyFileErrorKind::BadNumber, "'five'"},
      {"nan", mutate("input_mean 0.1", "input_mean nan"), PolicyFileErrorKind::BadNumber, "not finite"},
      {"inf weight", mutate("layer 2 2 2\n", "layer 2 2 2\ninf "), PolicyFileErrorKind::BadNumber, "not finite"},
      {"integer", mutate("input_size 3", "input_size 3.5"), PolicyFileErrorKind::BadNumber, "integer"},
      {"too many layers", mutate("hidden_sizes 2 4 2", "hidden_sizes 9 4 2"), PolicyFileErrorKind::BadSize, "allowed [0, 8]"},
      {"zero width", mutate("hidden_sizes 2 4 2", "hidden_sizes 2 0 2"), PolicyFileErrorKind::BadSize, "hidden_sizes[0]"},
      {"layer shape", mutate("layer 1 2 4", "layer 1 3 4"), PolicyFileErrorKind::BadSize, "expected 2x4"},
      {"layer index", mutate("layer 1 2 4", "layer 2 2 4"), PolicyFileErrorKind::BadSize, "expected 1"},
      {"activation", mutate("activation tanh", "activation sigmoid"), PolicyFileErrorKind::UnsupportedActivation, "sigmoid"},
      {"std", mutate("input_std 0.7", "input_std -0.7"), PolicyFileErrorKind::BadScaling, "input_std[0]"},
      {"clip", mutate("input_clip 5", "input_clip 0"), PolicyFileErrorKind::BadScaling, "input_clip"},
      {"bounds", mutate("output_min -0.5 -0.03", "output_min -0.5 0.07"), PolicyFileErrorKind::BadScaling, "output_max[1]"},
      {"trailing", valid + "0.5\n", PolicyFileErrorKind::TrailingContent, "'0.5'"},
  };
  for (const Malformed& c : cases) {
    try {
      (void)parse_policy_file(c.text, "policies/test.policy");
      ADD_FAILURE() << c.name << ": no error";
    } catch (const PolicyFileError& e) {
      EXPECT_EQ(e.kind(), c.kind) << c.name << ": " << e.what();
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("policies/test.policy:", 0), 0u) << c.name << ": " << what;
      EXPECT_NE(what.find(c.message_part), std::string::npos) << c.name << ": " << what;
    }
  }
}

TEST(PolicyFile, ErrorNamesTheLine) {
  // The bad token is on line 4.
  const std::string text = "strider_policy_mlp 1\ninput_size 1\nhidden_sizes 0\noutput_size x\n";
  try {
    (void)parse_policy_file(text, "f.policy");
    FAIL();
  } catch (const PolicyFileError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("f.policy:4: ", 0), 0u) << e.what();
  }
}

TEST(PolicyFile, MissingFileAndWrongShapeNameThePath) {
  const auto missing = std::filesystem::temp_directory_path() / "strider_no_such_file.policy";
  try {
    (void)load_policy_file(missing);
    FAIL();
  } catch (const PolicyFileError& e) {
    EXPECT_EQ(e.kind(), PolicyFileErrorKind::CannotOpen);
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos);
  }
  const auto wrong = std::filesystem::temp_directory_path() / "strider_test_policy_wrong_shape.policy";
  save_policy_file(wrong, small_random_network());  // 3 -> 2, not 67 -> 9
  try {
    (void)ResidualPolicy::from_file(wrong);
    FAIL();
  } catch (const PolicyFileError& e) {
    EXPECT_EQ(e.kind(), PolicyFileErrorKind::IncompatibleShape);
    EXPECT_NE(std::string(e.what()).find(wrong.string()), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("expected 67 -> 9"), std::string::npos) << e.what();
  }
  std::filesystem::remove(wrong);
}

}  // namespace
}  // namespace strider::policy
