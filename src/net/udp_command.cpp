#include "strider/net/udp_command.hpp"

#include <utility>  // before Asio: Boost 1.74's awaitable.hpp uses std::exchange without it

#include <boost/asio.hpp>

#include <array>

#include "socket_io.hpp"
#include "strider/net/net_error.hpp"

namespace strider::net {

namespace asio = boost::asio;
using udp = asio::ip::udp;

struct UdpCommandListener::Impl {
  asio::io_context io;
  udp::socket socket{io};
  std::array<char, kMaxSteeringDatagramBytes + 1> buffer{};  // one spare byte detects truncation
  std::uint64_t received = 0;
  std::uint64_t errors = 0;
};

UdpCommandListener::UdpCommandListener(const UdpCommandConfig& config) : impl_(std::make_unique<Impl>()) {
  (void)detail::open_udp(impl_->socket, config.bind_address, config.port, true, "steering listener");
}

UdpCommandListener::~UdpCommandListener() = default;

std::uint16_t UdpCommandListener::port() const {
  boost::system::error_code ec;
  const udp::endpoint local = impl_->socket.local_endpoint(ec);
  return ec ? 0 : local.port();
}

std::optional<SteeringDatagram> UdpCommandListener::poll() {
  boost::system::error_code ec;
  const std::size_t n = impl_->socket.receive(asio::buffer(impl_->buffer), 0, ec);
  if (ec) {
    if (ec != asio::error::would_block && ec != asio::error::try_again) ++impl_->errors;
    return std::nullopt;
  }
  ++impl_->received;
  const bool truncated = n > kMaxSteeringDatagramBytes;
  return SteeringDatagram{std::string_view(impl_->buffer.data(), truncated ? kMaxSteeringDatagramBytes : n), truncated};
}

std::uint64_t UdpCommandListener::received() const { return impl_->received; }
std::uint64_t UdpCommandListener::errors() const { return impl_->errors; }

}  // namespace strider::net
