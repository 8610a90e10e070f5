#pragma once
// One UDP datagram to 127.0.0.1:port through a plain POSIX socket (the agent's steering port in
// the process tests). Header-only, so a test needs only strider::testing.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <poll.h>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace strider::testing {

// Sends text as one datagram to 127.0.0.1:port; throws std::runtime_error unless it went whole.
inline void send_loopback_datagram(std::uint16_t port, std::string_view text) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) throw std::runtime_error("send_loopback_datagram: no UDP socket");
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(port);
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const auto n = ::sendto(fd, text.data(), text.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  ::close(fd);
  if (n != static_cast<ssize_t>(text.size()))
    throw std::runtime_error("send_loopback_datagram: " + std::to_string(n) + " of " + std::to_string(text.size()) +
                             " bytes sent to port " + std::to_string(port));
}

// A UDP socket bound to 127.0.0.1 on a free port, to receive what the code under test sends.
class LoopbackReceiver {
 public:
  LoopbackReceiver() : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {
    if (fd_ < 0) throw std::runtime_error("LoopbackReceiver: no UDP socket");
    sockaddr_in at{};
    at.sin_family = AF_INET;
    at.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof at;
    if (::bind(fd_, reinterpret_cast<const sockaddr*>(&at), sizeof at) != 0 ||
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&at), &len) != 0)
      throw std::runtime_error("LoopbackReceiver: cannot bind");
    port_ = ntohs(at.sin_port);
  }
  ~LoopbackReceiver() { ::close(fd_); }
  LoopbackReceiver(const LoopbackReceiver&) = delete;
  LoopbackReceiver& operator=(const LoopbackReceiver&) = delete;

  std::uint16_t port() const { return port_; }
  // The next datagram, waiting up to timeout_ms; nullopt if none came.
  std::optional<std::vector<std::uint8_t>> receive(int timeout_ms = 1000) const {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return std::nullopt;
    std::vector<std::uint8_t> buffer(65536);
    const auto n = ::recv(fd_, buffer.data(), buffer.size(), 0);
    if (n < 0) return std::nullopt;
    buffer.resize(static_cast<std::size_t>(n));
    return buffer;
  }

 private:
  int fd_;
  std::uint16_t port_ = 0;
};

}  // namespace strider::testing
