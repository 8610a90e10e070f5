#include "strider/net/udp_sender.hpp"

#include <utility>  // before Asio: Boost 1.74's awaitable.hpp uses std::exchange without it

#include <boost/asio.hpp>

#include "socket_io.hpp"
#include "strider/net/net_error.hpp"

namespace strider::net {

namespace asio = boost::asio;
using udp = asio::ip::udp;

struct UdpSender::Impl {
  asio::io_context io;
  udp::socket socket{io};
  udp::endpoint destination;
  std::uint64_t sent = 0;
  std::uint64_t errors = 0;
};

UdpSender::UdpSender(const UdpSenderConfig& config) : impl_(std::make_unique<Impl>()) {
  impl_->destination = detail::open_udp(impl_->socket, config.host, config.port, false, "UDP sender");
}

UdpSender::~UdpSender() = default;

bool UdpSender::send(std::span<const std::uint8_t> datagram) {
  boost::system::error_code ec;
  impl_->socket.send_to(asio::buffer(datagram.data(), datagram.size()), impl_->destination, 0, ec);
  if (ec) {
    ++impl_->errors;
    return false;
  }
  ++impl_->sent;
  return true;
}

std::uint64_t UdpSender::sent() const { return impl_->sent; }
std::uint64_t UdpSender::errors() const { return impl_->errors; }

}  // namespace strider::net
