#include "strider/net/frame_decoder.hpp"

#include <algorithm>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace strider::net {

FrameDecoder::FrameDecoder(std::size_t max_frame_bytes) : max_frame_bytes_(max_frame_bytes) {
  if (max_frame_bytes == 0 || max_frame_bytes > std::numeric_limits<std::uint32_t>::max())
    throw std::invalid_argument("FrameDecoder: max_frame_bytes must be in [1, 2^32 - 1]");
  buffer_ = std::make_unique<char[]>(max_frame_bytes);
}

void FrameDecoder::reset() {
  header_filled_ = 0;
  length_ = 0;
  body_filled_ = 0;
  complete_ = false;
  fault_.reset();
}

std::string_view FrameDecoder::frame() const {
  return complete_ ? std::string_view(buffer_.get(), length_) : std::string_view();
}

DecodeResult FrameDecoder::feed(std::span<const char> in) {
  if (fault_) return {0, DecodeEvent::Fault};
  if (complete_) {  // the previous frame was handed out: start the next one
    complete_ = false;
    header_filled_ = 0;
    body_filled_ = 0;
    length_ = 0;
  }
  std::size_t used = 0;
  while (header_filled_ < kFrameHeaderBytes) {
    if (used == in.size()) return {used, DecodeEvent::NeedMore};
    header_[header_filled_++] = static_cast<unsigned char>(in[used++]);
    if (header_filled_ == kFrameHeaderBytes) {
      length_ = (std::uint32_t{header_[0]} << 24) | (std::uint32_t{header_[1]} << 16) |
                (std::uint32_t{header_[2]} << 8) | std::uint32_t{header_[3]};
      if (length_ == 0) fault_ = FrameFault::ZeroLength;
      else if (length_ > max_frame_bytes_) fault_ = FrameFault::TooLarge;
      if (fault_) return {used, DecodeEvent::Fault};
    }
  }
  const std::size_t take = std::min<std::size_t>(length_ - body_filled_, in.size() - used);
  if (take > 0) std::memcpy(buffer_.get() + body_filled_, in.data() + used, take);
  body_filled_ += take;
  used += take;
  if (body_filled_ < length_) return {used, DecodeEvent::NeedMore};
  complete_ = true;
  return {used, DecodeEvent::Frame};
}

}  // namespace strider::net
