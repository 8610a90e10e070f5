#include "strider/net/frame_server.hpp"

#include <poll.h>

#include <algorithm>
#include <deque>
#include <vector>

#include "socket_io.hpp"

namespace strider::net {

namespace asio = boost::asio;
using detail::Clock;
using detail::tcp;

namespace {

struct Client {
  Client(ClientId client_id, tcp::socket s, std::size_t max_frame_bytes)
      : id(client_id),
        socket(std::move(s)),
        decoder(max_frame_bytes),
        read_buffer(std::make_unique<char[]>(detail::kReadChunkBytes)) {
    boost::system::error_code ec;
    const tcp::endpoint ep = socket.remote_endpoint(ec);
    name = "client " + std::to_string(id.value) + (ec ? std::string() : " (" + detail::endpoint_text(ep) + ")");
  }

  ClientId id;
  tcp::socket socket;
  FrameDecoder decoder;
  std::unique_ptr<char[]> read_buffer;
  std::size_t read_begin = 0;
  std::size_t read_end = 0;
  std::string name;
};

enum class Extract : std::uint8_t { Frame, Nothing, Gone };

}  // namespace

struct FrameServer::Impl {
  explicit Impl(const FrameServerOptions& o) : options(o), acceptor(io) {
    boost::system::error_code ec;
    const auto address = asio::ip::make_address(o.bind_address, ec);
    if (ec) throw NetError(NetErrorKind::Io, "cannot listen on " + o.bind_address + ": not an IP address");
    const tcp::endpoint ep(address, o.port);
    const std::string where = o.bind_address + ":" + std::to_string(o.port);
    acceptor.open(ep.protocol(), ec);
    if (!ec) acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
    if (!ec) acceptor.bind(ep, ec);
    if (!ec) acceptor.listen(asio::socket_base::max_listen_connections, ec);
    if (!ec) acceptor.non_blocking(true, ec);
    if (ec) throw NetError(NetErrorKind::Io, "cannot listen on " + where + ": " + ec.message());
  }

  Client* find(ClientId id) {
    for (auto& c : clients)
      if (c->id == id) return c.get();
    return nullptr;
  }

  // Takes one waiting connection, if any.
  Client* accept_one() {
    tcp::socket s(io);
    boost::system::error_code ec;
    acceptor.accept(s, ec);
    if (ec) return nullptr;
    detail::prepare_socket(s);
    clients.push_back(std::make_unique<Client>(ClientId{next_id++}, std::move(s), options.max_frame_bytes));
    return clients.back().get();
  }

  // Drops a client, remembering why for a later Disconnected event.
  void drop(Client& c, std::string why) {
    boost::system::error_code ignored;
    c.socket.close(ignored);
    gone.emplace_back(c.id, std::move(why));
    const ClientId id = c.id;
    clients.erase(std::remove_if(clients.begin(), clients.end(), [id](const auto& p) { return p->id == id; }),
                  clients.end());
  }

  // A complete frame from what the client has sent so far, without waiting.
  Extract extract(Client& c) {
    for (;;) {
      while (c.read_begin < c.read_end) {
        const DecodeResult r = c.decoder.feed({c.read_buffer.get() + c.read_begin, c.read_end - c.read_begin});
        c.read_begin += r.consumed;
        if (r.event == DecodeEvent::Frame) return Extract::Frame;
        if (r.event == DecodeEvent::Fault) {
          drop(c, detail::fault_text(c.decoder, c.name) + "; disconnected");
          return Extract::Gone;
        }
      }
      c.read_begin = c.read_end = 0;
      const detail::ReadResult r = detail::read_some(c.socket, {c.read_buffer.get(), detail::kReadChunkBytes});
      switch (r.status) {
        case detail::ReadStatus::Data: c.read_end = r.bytes; continue;
        case detail::ReadStatus::WouldBlock: return Extract::Nothing;
        case detail::ReadStatus::Closed: drop(c, detail::closed_text(c.decoder, c.name)); return Extract::Gone;
        case detail::ReadStatus::Reset: drop(c, "connection to " + c.name + " reset by the peer"); return Extract::Gone;
        case detail::ReadStatus::Error:
          drop(c, "cannot read from " + c.name + ": " + r.error.message());
          return Extract::Gone;
      }
    }
  }

  ServerEvent take_gone() {
    reason = std::move(gone.front().second);
    const ClientId id = gone.front().first;
    gone.pop_front();
    return {ServerEventKind::Disconnected, id, {}, reason};
  }

  // Waits until the acceptor or any client is readable, or the deadline; false on timeout.
  bool wait_any(Clock::time_point deadline) {
    fds.clear();
    fds.push_back({acceptor.native_handle(), POLLIN, 0});
    for (const auto& c : clients) fds.push_back({c->socket.native_handle(), POLLIN, 0});
    for (;;) {
      const auto left_ms = std::chrono::ceil<std::chrono::milliseconds>(deadline - Clock::now()).count();
      const int r = ::poll(fds.data(), fds.size(), left_ms > 0 ? static_cast<int>(std::min<long long>(left_ms, 1 << 30)) : 0);
      if (r > 0) return true;
      if (r == 0 && Clock::now() >= deadline) return false;
      if (r < 0 && errno != EINTR) return true;
    }
  }

  std::optional<ServerEvent> poll(double timeout_s) {
    const auto deadline = detail::deadline_after(timeout_s);
    for (;;) {
      if (!gone.empty()) return take_gone();
      if (Client* c = accept_one()) return ServerEvent{ServerEventKind::Connected, c->id, {}, {}};
      // Round robin: start after the client served last.
      const std::size_t n = clients.size();
      for (std::size_t k = 0; k < n && k < clients.size(); ++k) {
        const std::size_t i = (turn + k) % clients.size();
        Client& c = *clients[i];
        const ClientId id = c.id;
        const Extract e = extract(c);
        if (e == Extract::Frame) {
          turn = i + 1;
          return ServerEvent{ServerEventKind::Frame, id, c.decoder.frame(), {}};
        }
        if (e == Extract::Gone) return take_gone();
      }
      if (!wait_any(deadline)) return std::nullopt;
    }
  }

  std::optional<std::string_view> receive(ClientId id, double timeout_s) {
    const auto deadline = detail::deadline_after(timeout_s);
    for (;;) {
      Client* c = find(id);
      if (c == nullptr) return std::nullopt;
      const Extract e = extract(*c);
      if (e == Extract::Frame) return c->decoder.frame();
      if (e == Extract::Gone) return std::nullopt;
      if (!detail::wait_ready(c->socket.native_handle(), detail::WaitFor::Read, deadline)) return std::nullopt;
    }
  }

  bool send(ClientId id, std::string_view payload) {
    Client* c = find(id);
    if (c == nullptr) return false;
    try {
      detail::write_frame(c->socket, payload, options.max_frame_bytes, detail::deadline_after(options.write_timeout_s),
                          options.write_timeout_s, c->name);
    } catch (const NetError& e) {
      if (e.kind() == NetErrorKind::BadFrame) throw;  // the caller's mistake, not the client's
      drop(*c, e.what());
      return false;
    }
    return true;
  }

  asio::io_context io;
  FrameServerOptions options;
  tcp::acceptor acceptor;
  std::vector<std::unique_ptr<Client>> clients;
  std::deque<std::pair<ClientId, std::string>> gone;
  std::string reason;
  std::vector<pollfd> fds;
  std::uint32_t next_id = 1;
  std::size_t turn = 0;
};

FrameServer::FrameServer(const FrameServerOptions& options) : impl_(std::make_unique<Impl>(options)) {}
FrameServer::~FrameServer() = default;
FrameServer::FrameServer(FrameServer&&) noexcept = default;
FrameServer& FrameServer::operator=(FrameServer&&) noexcept = default;

std::uint16_t FrameServer::port() const {
  boost::system::error_code ec;
  return impl_->acceptor.local_endpoint(ec).port();
}

std::optional<ServerEvent> FrameServer::poll(double timeout_s) { return impl_->poll(timeout_s); }

std::optional<std::string_view> FrameServer::receive(ClientId client, double timeout_s) {
  return impl_->receive(client, timeout_s);
}

bool FrameServer::send(ClientId client, std::string_view payload) { return impl_->send(client, payload); }

void FrameServer::close(ClientId client) {
  auto& cs = impl_->clients;
  for (auto& c : cs) {
    if (c->id == client) {
      boost::system::error_code ignored;
      c->socket.close(ignored);
    }
  }
  cs.erase(std::remove_if(cs.begin(), cs.end(), [client](const auto& p) { return p->id == client; }), cs.end());
}

bool FrameServer::connected(ClientId client) const {
  for (const auto& c : impl_->clients)
    if (c->id == client) return true;
  return false;
}

std::size_t FrameServer::client_count() const { return impl_->clients.size(); }

}  // namespace strider::net
