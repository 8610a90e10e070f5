#pragma once
// Server side of the framing, for servers written on top of Strider (the embedded simulator's
// strider-sim, and test servers): listen (loopback by default), accept several clients, wait for
// events (a client connected, sent a complete frame, or went away) with a timeout, and send
// frames. Single-threaded and poll-driven; no Asio type leaks out of this header.
//
// A client whose stream is invalid (zero-length or oversized frame) or that closes or resets is
// closed by the server and reported once as a Disconnected event with a one-line reason; the
// server itself keeps running.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "strider/net/frame_decoder.hpp"
#include "strider/net/net_error.hpp"

namespace strider::net {

// A client of one FrameServer. Ids are never reused within a server's life.
struct ClientId {
  std::uint32_t value = 0;
  friend bool operator==(ClientId, ClientId) = default;
};

struct FrameServerOptions {
  std::string bind_address = "127.0.0.1";  // "0.0.0.0" to accept other hosts
  std::uint16_t port = 0;                  // 0: an ephemeral port (see FrameServer::port())
  std::size_t max_frame_bytes = kMaxFrameBytes;
  double write_timeout_s = 5.0;  // a client that does not take its bytes this long is dropped
};

enum class ServerEventKind : std::uint8_t { Connected, Frame, Disconnected };

struct ServerEvent {
  ServerEventKind kind = ServerEventKind::Connected;
  ClientId client;
  std::string_view frame;   // Frame: the payload, valid until the next call on the server
  std::string_view reason;  // Disconnected: one line, e.g. "client 3 closed the connection"
};

class FrameServer {
 public:
  // Binds and listens; throws NetError (Io) if the address cannot be bound.
  explicit FrameServer(const FrameServerOptions& options = {});
  ~FrameServer();
  FrameServer(FrameServer&&) noexcept;
  FrameServer& operator=(FrameServer&&) noexcept;
  FrameServer(const FrameServer&) = delete;
  FrameServer& operator=(const FrameServer&) = delete;

  std::uint16_t port() const;

  // The next event from any client (new connections included), waiting up to timeout_s
  // (0: only what is ready now). nullopt on timeout. Clients are served in turn, so one chatty
  // client cannot starve the others.
  std::optional<ServerEvent> poll(double timeout_s);

  // The next complete frame of one client, waiting up to timeout_s; nullopt on timeout or if the
  // client is (or becomes) disconnected, in which case its Disconnected event is still reported
  // by poll(). Frames of other clients that arrive meanwhile stay queued in their sockets.
  std::optional<std::string_view> receive(ClientId client, double timeout_s);

  // Sends one frame to a client; false if the client is not connected (or is dropped now for
  // not taking its bytes within write_timeout_s: its Disconnected event follows from poll()).
  bool send(ClientId client, std::string_view payload);

  // Closes a client now (no Disconnected event is reported for it).
  void close(ClientId client);
  bool connected(ClientId client) const;
  std::size_t client_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace strider::net
