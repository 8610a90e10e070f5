#pragma once
// Private to the net stage: non-blocking socket reads and writes with deadlines, shared by
// Connection and FrameServer. Sockets are in non-blocking mode; waiting is done with poll(2)
// on the native handle, so a read or write never allocates and never waits past its deadline.

#include <utility>  // before Asio: Boost 1.74's awaitable.hpp uses std::exchange without it

#include <boost/asio.hpp>

#include <chrono>
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "strider/net/frame_decoder.hpp"
#include "strider/net/net_error.hpp"

namespace strider::net::detail {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

Clock::time_point deadline_after(double seconds);

enum class WaitFor : std::uint8_t { Read, Write };

// Waits until the socket is ready or the deadline passes; false on timeout.
bool wait_ready(int fd, WaitFor what, Clock::time_point deadline);

// Outcome of one non-blocking read.
enum class ReadStatus : std::uint8_t { Data, WouldBlock, Closed, Reset, Error };
struct ReadResult {
  ReadStatus status = ReadStatus::WouldBlock;
  std::size_t bytes = 0;
  boost::system::error_code error;
};
ReadResult read_some(tcp::socket& socket, std::span<char> buffer);

// Opens `socket` non-blocking for UDP at address:port, bound there when `bind` (a listener), else
// only opened (a sender); returns the endpoint. Throws NetError(Io) naming `who`, the address
// and the reason.
asio::ip::udp::endpoint open_udp(asio::ip::udp::socket& socket, const std::string& address, std::uint16_t port,
                                 bool bind, std::string_view who);

// Writes header + payload completely before the deadline. Throws NetError naming `peer`.
void write_frame(tcp::socket& socket, std::string_view payload, std::size_t max_frame_bytes,
                 Clock::time_point deadline, double timeout_s, std::string_view peer);

// One-line descriptions shared by client and server.
std::string seconds_text(double seconds);
std::string fault_text(const FrameDecoder& decoder, std::string_view peer);
std::string closed_text(const FrameDecoder& decoder, std::string_view who);
std::string endpoint_text(const tcp::endpoint& endpoint);

// Non-blocking mode and TCP_NODELAY (small frames, one per cycle).
void prepare_socket(tcp::socket& socket);

inline constexpr std::size_t kReadChunkBytes = 64 * 1024;

}  // namespace strider::net::detail
