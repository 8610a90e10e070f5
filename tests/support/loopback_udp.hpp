#pragma once
// One UDP datagram to 127.0.0.1:port through a plain POSIX socket (the agent's steering port in
// the process tests). Header-only, so a test needs only strider::testing.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>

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

}  // namespace strider::testing
