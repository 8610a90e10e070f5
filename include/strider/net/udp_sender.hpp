#pragma once
// A UDP datagram sender that never blocks and never throws once open: for debug output (RoboViz
// drawings) that must not hold up or end the cycle. A send the socket refuses (nobody listening,
// a full buffer) is counted and dropped. Boost.Asio stays in the .cpp (pimpl).

#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace strider::net {

struct UdpSenderConfig {
  std::string host = "127.0.0.1";  // an IP address
  std::uint16_t port = 32769;      // RoboViz's drawing port
};

class UdpSender {
 public:
  // Opens the socket; throws NetError(Io) naming the address and the reason.
  explicit UdpSender(const UdpSenderConfig& config);
  ~UdpSender();
  UdpSender(const UdpSender&) = delete;
  UdpSender& operator=(const UdpSender&) = delete;

  // Sends one datagram; false (and counted) if the socket refused it. Does not allocate.
  bool send(std::span<const std::uint8_t> datagram);

  std::uint64_t sent() const;
  std::uint64_t errors() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace strider::net
