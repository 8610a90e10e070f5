// libFuzzer target for FrameDecoder. The first two input bytes pick the maximum frame size and
// a chunking pattern; the rest is the byte stream. The decoder, fed in those chunks, must agree
// with a direct reading of the whole stream (the reference below): the same frames, and a fault
// exactly where the reference finds a bad length.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "strider/net/frame_decoder.hpp"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  const std::size_t max_frame = 1 + (data[0] % 64) * 17;  // small limits reach the fault paths
  const std::uint8_t pattern = data[1];
  const char* stream = reinterpret_cast<const char*>(data + 2);
  const std::size_t n = size - 2;

  // Reference: walk the stream header by header.
  std::vector<std::string_view> expected;
  bool expect_fault = false;
  for (std::size_t pos = 0; pos + 4 <= n;) {
    const auto b = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(stream[pos + i])); };
    const std::uint32_t len = (b(0) << 24) | (b(1) << 16) | (b(2) << 8) | b(3);
    if (len == 0 || len > max_frame) {
      expect_fault = true;
      break;
    }
    if (pos + 4 + len > n) break;
    expected.emplace_back(stream + pos + 4, len);
    pos += 4 + len;
  }

  strider::net::FrameDecoder decoder(max_frame);
  std::size_t got = 0;
  bool faulted = false;
  std::size_t pos = 0;
  std::size_t k = 0;
  while (pos < n && !faulted) {
    const std::size_t chunk = 1 + ((pattern >> (k++ % 8)) & 1U) * (pattern % 13) * 31;
    std::span<const char> in(stream + pos, std::min(chunk, n - pos));
    pos += in.size();
    while (!in.empty()) {
      const auto r = decoder.feed(in);
      check(r.consumed <= in.size());
      in = in.subspan(r.consumed);
      if (r.event == strider::net::DecodeEvent::Frame) {
        check(got < expected.size());
        check(decoder.frame() == expected[got]);
        ++got;
      } else if (r.event == strider::net::DecodeEvent::Fault) {
        check(decoder.fault().has_value());
        faulted = true;
        break;
      } else {
        check(in.empty());
      }
    }
  }
  check(got == expected.size());
  check(faulted == expect_fault);
  return 0;
}
