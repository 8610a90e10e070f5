#pragma once
// The policy weights file: a versioned, human-readable text format written by the trainer and
// read by the agent at start-up.
//
// Format version 1. Whitespace-separated tokens; '#' starts a comment to the end of the line.
// The keys come in this fixed order, each followed by its values:
//
//   strider_policy_mlp 1                # magic word and format version
//   input_size 67                       # integer >= 1
//   hidden_sizes 2 64 64                # count of hidden layers (0..8), then each width (1..4096)
//   output_size 9                       # integer >= 1
//   activation tanh                     # hidden-layer activation: tanh | relu (output is linear)
//   input_clip 10                       # > 0, normalised inputs clipped to [-clip, clip]
//   input_mean   <input_size numbers>
//   input_std    <input_size numbers>   # each > 0
//   output_scale <output_size numbers>
//   output_offset <output_size numbers>
//   output_min   <output_size numbers>
//   output_max   <output_size numbers>  # each >= the matching output_min; in these two keys
//                                       #   only, -inf / inf mean "unbounded"
//   layer 0 <rows> <cols>               # one block per layer, index 0.. in order; rows =
//   <rows*cols numbers, row-major>      #   outputs of the layer, cols = its inputs
//   <rows numbers: bias>
//   layer 1 ...
//   end
//
// Numbers are decimal (std::from_chars syntax, optional leading '+') and finite ("nan" is always
// refused, "inf" outside output_min / output_max). A layer's shape must chain (cols = previous
// rows, first cols = input_size, last rows = output_size, hidden rows = hidden_sizes).
// Nothing may follow "end".
// The meaning of the inputs and outputs for the residual policy is in layout.hpp and
// residual_policy.hpp; see mlp.hpp for the forward pass the numbers feed.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "strider/policy/mlp.hpp"

namespace strider::policy {

inline constexpr int kPolicyFileVersion = 1;
inline constexpr std::string_view kPolicyFileMagic = "strider_policy_mlp";
inline constexpr std::size_t kMaxHiddenLayers = 8;
inline constexpr std::size_t kMaxLayerWidth = 4096;

enum class PolicyFileErrorKind : std::uint8_t {
  CannotOpen,             // the file cannot be read
  BadMagic,               // the first token is not kPolicyFileMagic
  UnsupportedVersion,     // the version is not kPolicyFileVersion
  UnexpectedKey,          // a key is missing or out of order
  Truncated,              // the file ends before all values were read
  BadNumber,              // a token is not a (finite) number or integer
  BadSize,                // a size is out of range or a layer's shape does not chain
  UnsupportedActivation,  // not tanh or relu
  BadScaling,             // input_std <= 0, input_clip <= 0, or output_min > output_max
  TrailingContent,        // tokens after "end"
  IncompatibleShape,      // valid network, wrong input/output size for its user
};

std::string_view error_kind_name(PolicyFileErrorKind kind);

// what() reads "<source>:<line>: <what is wrong> (expected ..., found ...)".
class PolicyFileError : public std::runtime_error {
 public:
  PolicyFileError(PolicyFileErrorKind kind, const std::string& message)
      : std::runtime_error(message), kind_(kind) {}
  PolicyFileErrorKind kind() const { return kind_; }

 private:
  PolicyFileErrorKind kind_;
};

// Parses a weights file's text; `source` names it in error messages. Throws PolicyFileError.
Mlp parse_policy_file(std::string_view text, std::string_view source);

// Reads and parses a weights file. Throws PolicyFileError.
Mlp load_policy_file(const std::filesystem::path& path);

// Writes `net` in format version 1, every number with enough digits to read back bit-exact.
std::string format_policy_file(const Mlp& net);
void save_policy_file(const std::filesystem::path& path, const Mlp& net);  // throws on I/O error

}  // namespace strider::policy
