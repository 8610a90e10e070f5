#pragma once
// The steering listener: a UDP socket on which an operator, a script or a test harness sends
// text datagrams ("walk VX VY TURN_RATE [GAME_TIME]", parsed by walk/steering.hpp). Polled
// from the tick without blocking; every datagram lands in one preallocated buffer, so receiving
// never allocates once the listener is open. Boost.Asio stays in the .cpp (pimpl).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace strider::net {

// Longer datagrams are cut to this size and flagged as truncated (a steering message is < 80).
inline constexpr std::size_t kMaxSteeringDatagramBytes = 512;

struct UdpCommandConfig {
  std::string bind_address = "127.0.0.1";  // "0.0.0.0" to listen on every interface
  std::uint16_t port = 0;                  // 0: the system picks a free port (see port())
};

struct SteeringDatagram {
  std::string_view text;   // valid until the next poll()
  bool truncated = false;  // the datagram was longer than kMaxSteeringDatagramBytes
};

class UdpCommandListener {
 public:
  // Binds the socket; throws NetError(Io) naming the address and the reason.
  explicit UdpCommandListener(const UdpCommandConfig& config);
  ~UdpCommandListener();
  UdpCommandListener(const UdpCommandListener&) = delete;
  UdpCommandListener& operator=(const UdpCommandListener&) = delete;

  std::uint16_t port() const;

  // The next datagram waiting, or nullopt if none (never blocks). Call until nullopt to drain.
  // Socket errors other than "nothing waiting" are counted and reported as nullopt.
  std::optional<SteeringDatagram> poll();

  std::uint64_t received() const;
  std::uint64_t errors() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace strider::net
