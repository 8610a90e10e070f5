#pragma once
// Effector reader (server side, for the embedded simulator): an agent's message ->
// EffectorCommand, as rcssserver3d reads it. A message that is not well-formed is ignored as a
// whole (an error is returned and nothing is set); inside a well-formed message, unknown
// effectors and malformed entries are skipped and counted, like the server does.

#include <cstdint>
#include <string_view>

#include "strider/protocol/effector_command.hpp"
#include "strider/sexp/sexp.hpp"

namespace strider::protocol {

struct EffectorReadCounters {
  std::uint32_t unknown_effectors = 0;  // (name ...) with a name no effector has
  std::uint32_t malformed = 0;          // a known effector with bad arguments (bad number, invalid say, ...)
};

// Reads the parsed message root into cmd (reset first; send_hinge marks the hinges present).
void read_effectors(sexp::Node root, EffectorCommand& cmd, EffectorReadCounters& counters);

class EffectorReader {
 public:
  explicit EffectorReader(sexp::Limits limits = {}) : doc_(limits) {}

  // counters are reset per call. On a syntax error cmd is reset and the error returned.
  sexp::Error read(std::string_view message, EffectorCommand& cmd, EffectorReadCounters& counters) {
    counters = {};
    if (const auto err = doc_.parse(message)) {
      cmd = EffectorCommand{};
      return err;
    }
    read_effectors(doc_.root(), cmd, counters);
    return sexp::kOk;
  }

 private:
  sexp::Document doc_;
};

}  // namespace strider::protocol
