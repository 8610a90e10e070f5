#pragma once
// Perception decoder: a SimSpark perception message -> Perception (SI units, Strider axes).
// It only parses: no filtering, no estimation. Unknown perceptors are skipped and counted;
// a known perceptor with a malformed field is an error (with the byte offset).

#include <string_view>

#include "strider/protocol/perception.hpp"
#include "strider/sexp/sexp.hpp"

namespace strider::protocol {

// Decodes the parsed message (a Document's root) into out. out is reset first (presence flags,
// counts, optionals, counters). On error out holds what was decoded before the error; keep the
// last good Perception elsewhere if it is needed.
sexp::Error decode_perception(sexp::Node root, Perception& out);

// Reader + decoder with reusable storage: no allocation per message once warm.
class PerceptionDecoder {
 public:
  explicit PerceptionDecoder(sexp::Limits limits = {}) : doc_(limits) {}

  // message must stay alive only for the duration of the call.
  sexp::Error decode(std::string_view message, Perception& out) {
    if (const auto err = doc_.parse(message)) return err;
    return decode_perception(doc_.root(), out);
  }

  const sexp::Document& document() const { return doc_; }

 private:
  sexp::Document doc_;
};

}  // namespace strider::protocol
