// FrameDecoder against an independent reference: frames built by hand (tests/net/raw_peer.hpp's
// frame_bytes), fed in every kind of split.

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "raw_peer.hpp"
#include "strider/net/frame_decoder.hpp"

namespace {

using strider::net::DecodeEvent;
using strider::net::FrameDecoder;
using strider::net::FrameFault;
using strider::net::testing::frame_bytes;

// Feeds `stream` in chunks of the given sizes (cycled), collecting the frames.
std::vector<std::string> decode_all(FrameDecoder& d, const std::string& stream, const std::vector<std::size_t>& chunks,
                                    bool* faulted = nullptr) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  std::size_t k = 0;
  while (pos < stream.size()) {
    const std::size_t len = std::min(chunks[k++ % chunks.size()], stream.size() - pos);
    std::span<const char> in(stream.data() + pos, len);
    while (!in.empty()) {
      const auto r = d.feed(in);
      in = in.subspan(r.consumed);
      if (r.event == DecodeEvent::Frame) out.emplace_back(d.frame());
      if (r.event == DecodeEvent::Fault) {
        if (faulted) *faulted = true;
        return out;
      }
    }
    pos += len;
  }
  return out;
}

TEST(FrameDecoder, HeaderIsBigEndian) {
  constexpr auto h = strider::net::encode_frame_header(0x01020304U);
  EXPECT_EQ(h[0], 1);
  EXPECT_EQ(h[1], 2);
  EXPECT_EQ(h[2], 3);
  EXPECT_EQ(h[3], 4);
  EXPECT_EQ(frame_bytes(std::string(0x0102, 'x')).substr(0, 4), std::string("\x00\x00\x01\x02", 4));
}

TEST(FrameDecoder, ByteByByte) {
  FrameDecoder d;
  const std::string stream = frame_bytes("(time (now 1.00))") + frame_bytes("(syn)");
  EXPECT_EQ(decode_all(d, stream, {1}), (std::vector<std::string>{"(time (now 1.00))", "(syn)"}));
  EXPECT_EQ(d.pending_bytes(), 0u);
}

TEST(FrameDecoder, SeveralFramesInOneRead) {
  FrameDecoder d;
  const std::string stream = frame_bytes("a") + frame_bytes("bb") + frame_bytes("ccc");
  const auto r = d.feed(stream);
  EXPECT_EQ(r.event, DecodeEvent::Frame);
  EXPECT_EQ(r.consumed, 5u);  // only the first frame; the rest is left to the caller
  EXPECT_EQ(d.frame(), "a");
  EXPECT_EQ(decode_all(d, stream.substr(5), {stream.size()}), (std::vector<std::string>{"bb", "ccc"}));
}

TEST(FrameDecoder, RandomSplitsGiveTheSameFrames) {
  std::mt19937 rng(7);
  std::vector<std::string> payloads;
  std::string stream;
  for (int i = 0; i < 200; ++i) {
    std::string p(1 + rng() % 3000, ' ');
    for (char& c : p) c = static_cast<char>(rng() & 0xff);  // binary payloads, NUL bytes included
    stream += frame_bytes(p);
    payloads.push_back(std::move(p));
  }
  for (const std::vector<std::size_t>& chunks : {std::vector<std::size_t>{1}, {3, 1, 4096}, {7000}, {2, 5, 11, 999}}) {
    FrameDecoder d;
    EXPECT_EQ(decode_all(d, stream, chunks), payloads);
  }
}

TEST(FrameDecoder, ZeroLengthIsAFaultUntilReset) {
  FrameDecoder d;
  const std::string zero("\0\0\0\0", 4);
  auto r = d.feed(zero);
  EXPECT_EQ(r.event, DecodeEvent::Fault);
  EXPECT_EQ(d.fault(), FrameFault::ZeroLength);
  EXPECT_EQ(d.feed(frame_bytes("a")).event, DecodeEvent::Fault);
  EXPECT_EQ(d.feed(frame_bytes("a")).consumed, 0u);
  d.reset();
  EXPECT_FALSE(d.fault().has_value());
  r = d.feed(frame_bytes("a"));
  EXPECT_EQ(r.event, DecodeEvent::Frame);
  EXPECT_EQ(d.frame(), "a");
}

TEST(FrameDecoder, OversizedIsAFaultAtTheHeader) {
  FrameDecoder d;  // 1 MiB
  const std::string header = frame_bytes(std::string(strider::net::kMaxFrameBytes + 1, 'x')).substr(0, 4);
  const auto r = d.feed(header);
  EXPECT_EQ(r.event, DecodeEvent::Fault);
  EXPECT_EQ(r.consumed, 4u);
  EXPECT_EQ(d.fault(), FrameFault::TooLarge);
  EXPECT_EQ(d.declared_length(), strider::net::kMaxFrameBytes + 1);
}

TEST(FrameDecoder, ExactlyTheMaximumIsAccepted) {
  FrameDecoder d(1000);
  const std::string p(1000, 'q');
  bool faulted = false;
  EXPECT_EQ(decode_all(d, frame_bytes(p), {333}, &faulted), std::vector<std::string>{p});
  EXPECT_FALSE(faulted);
  FrameDecoder small(999);
  decode_all(small, frame_bytes(p), {333}, &faulted);
  EXPECT_TRUE(faulted);
}

TEST(FrameDecoder, PendingBytesTrackAPartialFrame) {
  FrameDecoder d;
  const std::string f = frame_bytes("hello");
  EXPECT_EQ(d.feed({f.data(), 2}).event, DecodeEvent::NeedMore);
  EXPECT_EQ(d.pending_bytes(), 2u);
  EXPECT_EQ(d.declared_length(), 0u);
  EXPECT_EQ(d.feed({f.data() + 2, 4}).event, DecodeEvent::NeedMore);
  EXPECT_EQ(d.pending_bytes(), 6u);
  EXPECT_EQ(d.declared_length(), 5u);
  EXPECT_EQ(d.frame(), "");
  EXPECT_EQ(d.feed({f.data() + 6, 3}).event, DecodeEvent::Frame);
  EXPECT_EQ(d.frame(), "hello");
}

}  // namespace
