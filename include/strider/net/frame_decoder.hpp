#pragma once
// SimSpark's framing: every message, both directions, is a 4-byte big-endian unsigned length
// followed by that many bytes. FrameDecoder turns a byte stream, delivered in pieces of any size,
// into complete frames. It does no I/O and never allocates after construction: the client
// Connection and the server FrameServer both use it, and a fuzzer drives it directly.
//
// A length of zero or above the maximum (1 MiB by default) is a fault: the real server never
// resynchronises after a bad length, so neither do we; the decoder stays faulted until reset().

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string_view>

namespace strider::net {

inline constexpr std::size_t kFrameHeaderBytes = 4;
inline constexpr std::size_t kMaxFrameBytes = std::size_t{1} << 20;  // 1 MiB payload

enum class FrameFault : std::uint8_t {
  ZeroLength,  // the header declares an empty frame
  TooLarge,    // the header declares more than the maximum
};

enum class DecodeEvent : std::uint8_t {
  NeedMore,  // every byte given was consumed; the current frame is not complete yet
  Frame,     // a frame is complete: frame() holds it; bytes after it were not consumed
  Fault,     // the stream is invalid (see fault(), declared_length()); nothing more is consumed
};

struct DecodeResult {
  std::size_t consumed = 0;  // bytes of the input used by this call
  DecodeEvent event = DecodeEvent::NeedMore;
};

// Writes the 4-byte big-endian header for a payload of `length` bytes.
constexpr std::array<char, kFrameHeaderBytes> encode_frame_header(std::uint32_t length) {
  return {static_cast<char>((length >> 24) & 0xffU), static_cast<char>((length >> 16) & 0xffU),
          static_cast<char>((length >> 8) & 0xffU), static_cast<char>(length & 0xffU)};
}

class FrameDecoder {
 public:
  // Allocates the frame buffer once (max_frame_bytes, at most 2^32 - 1).
  explicit FrameDecoder(std::size_t max_frame_bytes = kMaxFrameBytes);

  // Consumes bytes of `in` up to the end of the current frame. Call again with the rest of the
  // input after a Frame event. After a Fault, consumes nothing until reset().
  DecodeResult feed(std::span<const char> in);

  // The frame completed by the last feed() (empty otherwise); valid until the next feed().
  std::string_view frame() const;
  // Set after a Fault event, until reset().
  std::optional<FrameFault> fault() const { return fault_; }
  // The length the current (or faulting) header declared; 0 while the header is incomplete.
  std::uint32_t declared_length() const { return header_filled_ == kFrameHeaderBytes ? length_ : 0; }
  // Bytes of the current frame received so far (header and payload): non-zero mid-frame.
  std::size_t pending_bytes() const { return complete_ ? 0 : header_filled_ + body_filled_; }
  std::size_t max_frame_bytes() const { return max_frame_bytes_; }

  // Back to the start of a frame; clears a fault.
  void reset();

 private:
  std::size_t max_frame_bytes_;
  std::unique_ptr<char[]> buffer_;
  std::array<unsigned char, kFrameHeaderBytes> header_{};
  std::size_t header_filled_ = 0;
  std::uint32_t length_ = 0;
  std::size_t body_filled_ = 0;
  bool complete_ = false;
  std::optional<FrameFault> fault_;
};

}  // namespace strider::net
