#pragma once
// Client side of SimSpark's TCP protocol: connect with a timeout, send a frame, receive a frame
// with a timeout. Every failure (refused, reset, closed, silent peer, bad frame) throws NetError
// with a one-line message; nothing waits forever. After construction, send() and receive()
// do not allocate: the read buffer and the frame buffer are sized once.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "strider/net/frame_decoder.hpp"
#include "strider/net/net_error.hpp"

namespace strider::net {

struct ConnectionOptions {
  double connect_timeout_s = 5.0;
  double read_timeout_s = 5.0;   // receive() gives up after this long without a complete frame
  double write_timeout_s = 5.0;  // send() gives up if the peer does not take the bytes
  std::size_t max_frame_bytes = kMaxFrameBytes;
  // After a frame arrives, also decode every further frame already received and return the
  // newest (the older ones are counted in frames_skipped()); for agents that fell behind.
  bool keep_newest = false;
};

class Connection {
 public:
  // Resolves and connects; throws NetError (Resolve, Refused, Timeout, Io).
  Connection(std::string_view host, std::uint16_t port, const ConnectionOptions& options = {});
  ~Connection();
  Connection(Connection&&) noexcept;
  Connection& operator=(Connection&&) noexcept;
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  // Sends one frame (header + payload), handling partial writes. Throws NetError.
  void send(std::string_view payload);

  // Waits up to options.read_timeout_s (or timeout_s) for a complete frame and returns it;
  // the view is valid until the next receive(). Throws NetError (Timeout, Closed, Reset,
  // BadFrame, Io).
  std::string_view receive();
  std::string_view receive(double timeout_s);

  // Receives frames until none has come for silence_s or max_frames have come, handing each to
  // on_frame (the view is valid during the call); returns how many came. For a sync-mode
  // server's first cycles, which it steps without waiting for answers: once it is silent, it
  // waits for the answer to the last frame. max_frames bounds the wait on a server that never
  // falls silent (a real-time one).
  template <class OnFrame>
  std::size_t receive_until_silent(double silence_s, std::size_t max_frames, OnFrame&& on_frame) {
    std::size_t n = 0;
    while (n < max_frames) {
      std::string_view frame;
      try {
        frame = receive(silence_s);
      } catch (const NetError& e) {
        if (e.kind() != NetErrorKind::Timeout) throw;
        break;
      }
      ++n;
      on_frame(frame);
    }
    return n;
  }

  // Switches keep_newest off and on again (on only if the connection was opened with it): for
  // a phase in which no frame may be passed over.
  void set_keep_newest(bool on);
  // Frames dropped by keep_newest since the connection opened.
  std::size_t frames_skipped() const;
  // "host:port" as given.
  const std::string& peer() const;
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace strider::net
