// FrameServer with several clients: Strider Connections and raw POSIX sockets (for broken
// streams). Bounded: every wait has a timeout.

#include <gtest/gtest.h>

#include <chrono>
#include <optional>
#include <string>
#include <thread>

#include "raw_peer.hpp"
#include "strider/net/connection.hpp"
#include "strider/net/frame_server.hpp"

namespace {

using namespace strider::net;
using namespace strider::net::testing;

// The next event, which must come within 2 s.
ServerEvent next(FrameServer& s) {
  const auto e = s.poll(2.0);
  EXPECT_TRUE(e.has_value());
  return e.value_or(ServerEvent{ServerEventKind::Disconnected, {}, {}, "timeout in test"});
}

TEST(FrameServer, ListensOnLoopbackWithAnEphemeralPort) {
  FrameServer s;
  EXPECT_NE(s.port(), 0);
  EXPECT_EQ(s.client_count(), 0u);
}

TEST(FrameServer, PollTimesOutWhenNothingHappens) {
  FrameServer s;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(s.poll(0.1).has_value());
  const double waited_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(waited_s, 0.1);
  EXPECT_LT(waited_s, 1.0);
}

TEST(FrameServer, SeveralClientsExchangeFrames) {
  FrameServer s;
  Connection a("127.0.0.1", s.port());
  const ServerEvent ca = next(s);
  ASSERT_EQ(ca.kind, ServerEventKind::Connected);
  Connection b("127.0.0.1", s.port());
  const ServerEvent cb = next(s);
  ASSERT_EQ(cb.kind, ServerEventKind::Connected);
  EXPECT_NE(ca.client.value, cb.client.value);
  EXPECT_EQ(s.client_count(), 2u);

  a.send("(scene a)");
  b.send("(scene b)");
  for (int i = 0; i < 2; ++i) {
    const ServerEvent f = next(s);
    ASSERT_EQ(f.kind, ServerEventKind::Frame);
    const std::string expected = f.client == ca.client ? "(scene a)" : "(scene b)";
    EXPECT_EQ(f.frame, expected);
  }
  EXPECT_TRUE(s.send(ca.client, "(time (now 0.02))"));
  EXPECT_TRUE(s.send(cb.client, "(time (now 0.04))"));
  EXPECT_EQ(a.receive(), "(time (now 0.02))");
  EXPECT_EQ(b.receive(), "(time (now 0.04))");
}

TEST(FrameServer, ReceiveWaitsForOneClient) {
  FrameServer s;
  Connection a("127.0.0.1", s.port());
  const ServerEvent ca = next(s);
  EXPECT_FALSE(s.receive(ca.client, 0.05).has_value());  // silent: times out
  std::thread later([&a] {
    sleep_ms(50);
    a.send("(syn)");
  });
  const auto f = s.receive(ca.client, 2.0);
  later.join();
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(*f, "(syn)");
}

TEST(FrameServer, RoundRobinDoesNotStarveAClient) {
  FrameServer s;
  Connection a("127.0.0.1", s.port());
  const ClientId ida = next(s).client;
  Connection b("127.0.0.1", s.port());
  const ClientId idb = next(s).client;
  for (int i = 0; i < 5; ++i) a.send("a");
  b.send("b");
  sleep_ms(50);
  std::optional<int> seen_b_at;
  for (int i = 0; i < 6; ++i) {
    const ServerEvent f = next(s);
    if (f.client == idb) seen_b_at = i;
    else EXPECT_EQ(f.client, ida);
  }
  ASSERT_TRUE(seen_b_at.has_value());
  EXPECT_LE(*seen_b_at, 1);  // served in turn, not after all of a's frames
}

TEST(FrameServer, ClientClosingIsReportedOnce) {
  FrameServer s;
  ClientId id;
  {
    Connection a("127.0.0.1", s.port());
    id = next(s).client;
  }
  const ServerEvent d = next(s);
  EXPECT_EQ(d.kind, ServerEventKind::Disconnected);
  EXPECT_EQ(d.client, id);
  EXPECT_EQ(std::string(d.reason).rfind("connection to client " + std::to_string(id.value) + " (127.0.0.1:", 0), 0u)
      << d.reason;
  EXPECT_NE(std::string(d.reason).find("closed by the peer"), std::string::npos);
  EXPECT_FALSE(s.connected(id));
  EXPECT_FALSE(s.send(id, "x"));
  EXPECT_FALSE(s.poll(0.05).has_value());
}

TEST(FrameServer, BadStreamsDropOnlyThatClient) {
  FrameServer s;
  Connection good("127.0.0.1", s.port());
  const ClientId gid = next(s).client;
  const int oversized = connect_raw(s.port());
  const ClientId oid = next(s).client;
  const int zero = connect_raw(s.port());
  const ClientId zid = next(s).client;
  const int midframe = connect_raw(s.port());
  const ClientId mid = next(s).client;
  send_all(oversized, std::string("\x7f\x00\x00\x00", 4));
  send_all(zero, std::string("\0\0\0\0", 4));
  send_all(midframe, frame_bytes("0123456789").substr(0, 8));
  ::close(midframe);
  good.send("(syn)");
  int frames = 0;
  int drops = 0;
  for (int i = 0; i < 4; ++i) {
    const ServerEvent e = next(s);
    const std::string reason(e.reason);
    if (e.kind == ServerEventKind::Frame) {
      EXPECT_EQ(e.client, gid);
      EXPECT_EQ(e.frame, "(syn)");
      ++frames;
      continue;
    }
    ASSERT_EQ(e.kind, ServerEventKind::Disconnected);
    ++drops;
    if (e.client == oid) EXPECT_NE(reason.find("declares 2130706432 bytes, more than the maximum 1048576; disconnected"), std::string::npos) << reason;
    else if (e.client == zid) EXPECT_NE(reason.find("declares zero length; disconnected"), std::string::npos) << reason;
    else if (e.client == mid) EXPECT_NE(reason.find("in the middle of a frame (8 of 14 bytes)"), std::string::npos) << reason;
    else ADD_FAILURE() << "unexpected client " << e.client.value;
  }
  EXPECT_EQ(frames, 1);
  EXPECT_EQ(drops, 3);
  EXPECT_EQ(s.client_count(), 1u);
  EXPECT_TRUE(s.send(gid, "still here"));
  EXPECT_EQ(good.receive(), "still here");
  ::close(oversized);
  ::close(zero);
}

TEST(FrameServer, CloseDropsAClientSilently) {
  FrameServer s;
  Connection a("127.0.0.1", s.port(), ConnectionOptions{.read_timeout_s = 1.0});
  const ClientId id = next(s).client;
  s.close(id);
  EXPECT_FALSE(s.connected(id));
  EXPECT_FALSE(s.poll(0.05).has_value());
  EXPECT_THROW((void)a.receive(), NetError);
}

TEST(FrameServer, AddressInUseIsAOneLineError) {
  FrameServer first;
  try {
    FrameServerOptions o;
    o.port = first.port();
    FrameServer second(o);
    // SO_REUSEADDR does not allow two listeners on Linux; reaching here would be a surprise.
    ADD_FAILURE() << "bound twice";
  } catch (const NetError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("cannot listen on 127.0.0.1:" + std::to_string(first.port()) + ": ", 0), 0u)
        << e.what();
  }
}

}  // namespace
