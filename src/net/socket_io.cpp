#include "socket_io.hpp"

#include <poll.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>

namespace strider::net::detail {

Clock::time_point deadline_after(double seconds) {
  const double clamped = std::isfinite(seconds) ? std::max(0.0, std::min(seconds, 1e6)) : 1e6;
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(clamped));
}

bool wait_ready(int fd, WaitFor what, Clock::time_point deadline) {
  for (;;) {
    const auto left = deadline - Clock::now();
    const auto left_ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
    pollfd p{fd, static_cast<short>(what == WaitFor::Read ? POLLIN : POLLOUT), 0};
    const int r = ::poll(&p, 1, left_ms > 0 ? static_cast<int>(std::min<long long>(left_ms, 1 << 30)) : 0);
    if (r > 0) return true;  // ready, or an error/hang-up the next read or write reports
    if (r == 0) {
      if (Clock::now() >= deadline) return false;
      continue;
    }
    if (errno != EINTR) return true;  // let the socket call report the problem
  }
}

ReadResult read_some(tcp::socket& socket, std::span<char> buffer) {
  ReadResult r;
  const std::size_t n = socket.read_some(asio::buffer(buffer.data(), buffer.size()), r.error);
  if (!r.error) {
    r.status = n > 0 ? ReadStatus::Data : ReadStatus::Closed;
    r.bytes = n;
  } else if (r.error == asio::error::would_block || r.error == asio::error::try_again ||
             r.error == asio::error::interrupted) {
    r.status = ReadStatus::WouldBlock;
  } else if (r.error == asio::error::eof) {
    r.status = ReadStatus::Closed;
  } else if (r.error == asio::error::connection_reset || r.error == asio::error::connection_aborted ||
             r.error == asio::error::broken_pipe) {
    r.status = ReadStatus::Reset;
  } else {
    r.status = ReadStatus::Error;
  }
  return r;
}

void write_frame(tcp::socket& socket, std::string_view payload, std::size_t max_frame_bytes,
                 Clock::time_point deadline, double timeout_s, std::string_view peer) {
  if (payload.empty())
    throw NetError(NetErrorKind::BadFrame, "cannot send an empty frame to " + std::string(peer));
  if (payload.size() > max_frame_bytes)
    throw NetError(NetErrorKind::BadFrame, "cannot send a frame of " + std::to_string(payload.size()) + " bytes to " +
                                               std::string(peer) + " (maximum " + std::to_string(max_frame_bytes) +
                                               ")");
  const auto header = encode_frame_header(static_cast<std::uint32_t>(payload.size()));
  const std::size_t total = header.size() + payload.size();
  std::size_t sent = 0;
  while (sent < total) {
    std::array<asio::const_buffer, 2> bufs{};
    if (sent < header.size()) {
      bufs[0] = asio::buffer(header.data() + sent, header.size() - sent);
      bufs[1] = asio::buffer(payload.data(), payload.size());
    } else {
      bufs[0] = asio::buffer(payload.data() + (sent - header.size()), total - sent);
    }
    boost::system::error_code ec;
    const std::size_t n = socket.write_some(bufs, ec);
    sent += n;
    if (!ec) continue;
    if (ec == asio::error::would_block || ec == asio::error::try_again || ec == asio::error::interrupted) {
      if (!wait_ready(socket.native_handle(), WaitFor::Write, deadline))
        throw NetError(NetErrorKind::Timeout, std::string(peer) + " did not take a frame within " +
                                                  seconds_text(timeout_s) + " (write timeout)");
      continue;
    }
    if (ec == asio::error::connection_reset || ec == asio::error::broken_pipe || ec == asio::error::eof)
      throw NetError(NetErrorKind::Closed, "connection to " + std::string(peer) + " closed by the peer while sending");
    throw NetError(NetErrorKind::Io, "cannot send to " + std::string(peer) + ": " + ec.message());
  }
}

std::string seconds_text(double seconds) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g s", seconds);
  return buf;
}

std::string fault_text(const FrameDecoder& decoder, std::string_view peer) {
  if (decoder.fault() == FrameFault::ZeroLength)
    return "frame from " + std::string(peer) + " declares zero length";
  return "frame from " + std::string(peer) + " declares " + std::to_string(decoder.declared_length()) +
         " bytes, more than the maximum " + std::to_string(decoder.max_frame_bytes());
}

std::string closed_text(const FrameDecoder& decoder, std::string_view who) {
  std::string s = "connection to " + std::string(who) + " closed by the peer";
  if (decoder.pending_bytes() > 0) {
    if (decoder.declared_length() == 0)
      s += " in the middle of a frame header (" + std::to_string(decoder.pending_bytes()) + " of 4 bytes)";
    else
      s += " in the middle of a frame (" + std::to_string(decoder.pending_bytes()) + " of " +
           std::to_string(decoder.declared_length() + kFrameHeaderBytes) + " bytes)";
  }
  return s;
}

std::string endpoint_text(const tcp::endpoint& endpoint) {
  return endpoint.address().to_string() + ":" + std::to_string(endpoint.port());
}

void prepare_socket(tcp::socket& socket) {
  socket.non_blocking(true);
  boost::system::error_code ignored;
  socket.set_option(tcp::no_delay(true), ignored);
}

asio::ip::udp::endpoint open_udp(asio::ip::udp::socket& socket, const std::string& address, std::uint16_t port,
                                 bool bind, std::string_view who) {
  const std::string where = address + ":" + std::to_string(port);
  boost::system::error_code ec;
  const asio::ip::address ip = asio::ip::make_address(address, ec);
  if (ec) throw NetError(NetErrorKind::Io, std::string(who) + ": '" + address + "' is not an IP address");
  const asio::ip::udp::endpoint endpoint(ip, port);
  socket.open(endpoint.protocol(), ec);
  if (!ec && bind) socket.bind(endpoint, ec);
  if (!ec) socket.non_blocking(true, ec);
  if (ec)
    throw NetError(NetErrorKind::Io, std::string(who) + ": cannot " + (bind ? "bind" : "open") + " UDP " + where + ": " +
                                         ec.message());
  return endpoint;
}

}  // namespace strider::net::detail
