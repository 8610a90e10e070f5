#include "strider/net/connection.hpp"

#include <sys/ioctl.h>

#include <cstring>
#include <stdexcept>

#include "socket_io.hpp"

namespace strider::net {

namespace asio = boost::asio;
using detail::Clock;
using detail::tcp;

struct Connection::Impl {
  Impl(std::string_view host, std::uint16_t port, const ConnectionOptions& o)
      : options(o),
        peer(std::string(host) + ":" + std::to_string(port)),
        decoder(o.max_frame_bytes),
        read_buffer(std::make_unique<char[]>(detail::kReadChunkBytes)),
        latest(o.keep_newest ? std::make_unique<char[]>(o.max_frame_bytes) : nullptr) {
    connect(host, port);
  }

  void connect(std::string_view host, std::uint16_t port) {
    tcp::resolver resolver(io);
    boost::system::error_code result = asio::error::would_block;
    bool resolved = false;
    resolver.async_resolve(std::string(host), std::to_string(port),
                           [&](const boost::system::error_code& ec, const tcp::resolver::results_type& endpoints) {
                             if (ec) {
                               result = ec;
                               return;
                             }
                             resolved = true;
                             asio::async_connect(socket, endpoints,
                                                 [&](const boost::system::error_code& cec, const tcp::endpoint&) {
                                                   result = cec;
                                                 });
                           });
    io.run_for(std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::duration<double>(std::max(0.0, options.connect_timeout_s))));
    if (!io.stopped()) {  // timed out: cancel and let the handlers finish
      resolver.cancel();
      boost::system::error_code ignored;
      socket.close(ignored);
      io.run();
      throw NetError(NetErrorKind::Timeout, "cannot connect to " + peer + ": no answer within " +
                                                detail::seconds_text(options.connect_timeout_s) +
                                                " (connect timeout)");
    }
    if (result == asio::error::connection_refused)
      throw NetError(NetErrorKind::Refused, "cannot connect to " + peer + ": connection refused");
    if (!resolved)
      throw NetError(NetErrorKind::Resolve, "cannot connect to " + peer + ": cannot resolve the host (" +
                                                result.message() + ")");
    if (result) throw NetError(NetErrorKind::Io, "cannot connect to " + peer + ": " + result.message());
    detail::prepare_socket(socket);
  }

  std::size_t bytes_available() {
    int n = 0;
    if (::ioctl(socket.native_handle(), FIONREAD, &n) != 0) return 0;
    return n > 0 ? static_cast<std::size_t>(n) : 0;
  }

  // Reads what the socket holds into the (empty) read buffer; false if nothing was there.
  bool read_now() {
    const detail::ReadResult r = detail::read_some(socket, {read_buffer.get(), detail::kReadChunkBytes});
    switch (r.status) {
      case detail::ReadStatus::Data:
        read_begin = 0;
        read_end = r.bytes;
        return true;
      case detail::ReadStatus::WouldBlock: return false;
      case detail::ReadStatus::Closed: throw NetError(NetErrorKind::Closed, detail::closed_text(decoder, peer));
      case detail::ReadStatus::Reset:
        throw NetError(NetErrorKind::Reset, "connection to " + peer + " reset by the peer");
      case detail::ReadStatus::Error: break;
    }
    throw NetError(NetErrorKind::Io, "cannot read from " + peer + ": " + r.error.message());
  }

  std::string_view receive(double timeout_s) {
    if (!socket.is_open()) throw NetError(NetErrorKind::Closed, "connection to " + peer + " is closed");
    const auto deadline = detail::deadline_after(timeout_s);
    bool have_latest = false;  // keep_newest: an earlier complete frame sits in `latest`
    std::size_t latest_size = 0;
    for (;;) {
      while (read_begin < read_end) {
        const DecodeResult r = decoder.feed({read_buffer.get() + read_begin, read_end - read_begin});
        read_begin += r.consumed;
        if (r.event == DecodeEvent::Fault) throw NetError(NetErrorKind::BadFrame, detail::fault_text(decoder, peer));
        if (r.event != DecodeEvent::Frame) continue;
        if (have_latest) ++skipped;
        if (!options.keep_newest || (read_begin == read_end && bytes_available() == 0)) return decoder.frame();
        const std::string_view f = decoder.frame();
        std::memcpy(latest.get(), f.data(), f.size());
        latest_size = f.size();
        have_latest = true;
      }
      read_begin = read_end = 0;
      if (have_latest) {
        // Only bytes already received count: a frame that is still arriving is left for later.
        bool more = false;
        try {
          more = bytes_available() > 0 && read_now();
        } catch (const NetError&) {
          more = false;  // report the closed connection on the next receive
        }
        if (!more) return {latest.get(), latest_size};
        continue;
      }
      if (read_now()) continue;
      if (!detail::wait_ready(socket.native_handle(), detail::WaitFor::Read, deadline)) {
        std::string msg = "no complete frame from " + peer + " within " + detail::seconds_text(timeout_s) +
                          " (read timeout)";
        if (decoder.pending_bytes() > 0)
          msg += "; " + std::to_string(decoder.pending_bytes()) + " bytes of a frame received";
        throw NetError(NetErrorKind::Timeout, msg);
      }
    }
  }

  asio::io_context io;
  tcp::socket socket{io};
  ConnectionOptions options;
  std::string peer;
  FrameDecoder decoder;
  std::unique_ptr<char[]> read_buffer;
  std::size_t read_begin = 0;
  std::size_t read_end = 0;
  std::unique_ptr<char[]> latest;
  std::size_t skipped = 0;
};

Connection::Connection(std::string_view host, std::uint16_t port, const ConnectionOptions& options)
    : impl_(std::make_unique<Impl>(host, port, options)) {}
Connection::~Connection() = default;
Connection::Connection(Connection&&) noexcept = default;
Connection& Connection::operator=(Connection&&) noexcept = default;

void Connection::send(std::string_view payload) {
  if (!impl_->socket.is_open()) throw NetError(NetErrorKind::Closed, "connection to " + impl_->peer + " is closed");
  detail::write_frame(impl_->socket, payload, impl_->options.max_frame_bytes,
                      detail::deadline_after(impl_->options.write_timeout_s), impl_->options.write_timeout_s,
                      impl_->peer);
}

std::string_view Connection::receive() { return impl_->receive(impl_->options.read_timeout_s); }
std::string_view Connection::receive(double timeout_s) { return impl_->receive(timeout_s); }
std::size_t Connection::frames_skipped() const { return impl_->skipped; }
void Connection::set_keep_newest(bool on) {
  if (on && !impl_->latest)
    throw std::logic_error("Connection::set_keep_newest: the connection was opened without keep_newest");
  impl_->options.keep_newest = on;
}
const std::string& Connection::peer() const { return impl_->peer; }

void Connection::close() {
  boost::system::error_code ignored;
  impl_->socket.shutdown(tcp::socket::shutdown_both, ignored);
  impl_->socket.close(ignored);
}

}  // namespace strider::net
