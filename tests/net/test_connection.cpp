// Connection against scripted loopback servers (raw POSIX sockets, ephemeral ports). Every test
// is bounded: short timeouts, and every server script ends on its own.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <future>
#include <string>

#include "raw_peer.hpp"
#include "strider/net/connection.hpp"

namespace {

using namespace strider::net;
using namespace strider::net::testing;
using Clock = std::chrono::steady_clock;

ConnectionOptions quick(double read_timeout_s = 2.0) {
  ConnectionOptions o;
  o.connect_timeout_s = 2.0;
  o.read_timeout_s = read_timeout_s;
  o.write_timeout_s = 2.0;
  return o;
}

// The NetError receive() throws (kind and message), failing the test if it returns a frame.
NetError receive_error(Connection& c) {
  try {
    const std::string_view f = c.receive();
    ADD_FAILURE() << "received a frame: " << f;
  } catch (const NetError& e) {
    return e;
  }
  return NetError(NetErrorKind::Io, "no error");
}

TEST(Connection, FramesSplitByteByByte) {
  ScriptedServer server([](int& fd) {
    const std::string bytes = frame_bytes("(time (now 1.00))") + frame_bytes("(GS (t 0.00))");
    for (char b : bytes) {
      send_all(fd, std::string_view(&b, 1));
      sleep_ms(1);
    }
    sleep_ms(200);
  });
  Connection c("127.0.0.1", server.port(), quick());
  EXPECT_EQ(c.receive(), "(time (now 1.00))");
  EXPECT_EQ(c.receive(), "(GS (t 0.00))");
}

TEST(Connection, SeveralFramesInOneRead) {
  ScriptedServer server([](int& fd) {
    send_all(fd, frame_bytes("one") + frame_bytes("two") + frame_bytes("three"));
    sleep_ms(200);
  });
  Connection c("127.0.0.1", server.port(), quick());
  EXPECT_EQ(c.receive(), "one");
  EXPECT_EQ(c.receive(), "two");
  EXPECT_EQ(c.receive(), "three");
  EXPECT_EQ(c.frames_skipped(), 0u);
}

TEST(Connection, KeepNewestDrainsWhatHasArrived) {
  std::promise<void> sent;
  std::future<void> sent_f = sent.get_future();
  ScriptedServer server([&sent](int& fd) {
    send_all(fd, frame_bytes("old1") + frame_bytes("old2") + frame_bytes("new"));
    sent.set_value();
    sleep_ms(100);
    send_all(fd, frame_bytes("later"));
    sleep_ms(200);
  });
  ConnectionOptions o = quick();
  o.keep_newest = true;
  Connection c("127.0.0.1", server.port(), o);
  sent_f.wait();
  sleep_ms(50);  // let the bytes reach our socket
  EXPECT_EQ(c.receive(), "new");
  EXPECT_EQ(c.frames_skipped(), 2u);
  EXPECT_EQ(c.receive(), "later");  // nothing queued: waits for the next frame
  EXPECT_EQ(c.frames_skipped(), 2u);
}

TEST(Connection, LargestFrameInBothDirections) {
  const std::string big(kMaxFrameBytes, 'z');
  std::string echoed;
  ScriptedServer server([&](int& fd) {
    echoed = recv_frame(fd);
    send_all(fd, frame_bytes(echoed));
    sleep_ms(100);
  });
  Connection c("127.0.0.1", server.port(), quick());
  c.send(big);
  EXPECT_EQ(c.receive(), big);
}

TEST(Connection, SendWritesHeaderAndPayload) {
  std::promise<std::string> received;
  std::future<std::string> received_f = received.get_future();
  ScriptedServer server([&](int& fd) { received.set_value(recv_exactly(fd, 4 + 5 + 4 + 7)); });
  Connection c("127.0.0.1", server.port(), quick());
  c.send("(syn)");
  c.send("(he1 1)");
  const std::string got = received_f.get();
  ASSERT_EQ(got.size(), 20u);
  // Written out by hand: 4-byte big-endian length, then the bytes.
  EXPECT_EQ(got.substr(0, 9), std::string("\x00\x00\x00\x05(syn)", 9));
  EXPECT_EQ(got.substr(9), std::string("\x00\x00\x00\x07(he1 1)", 11));
}

TEST(Connection, EmptyOrOversizedSendIsRejected) {
  ScriptedServer server([](int&) { sleep_ms(100); });
  Connection c("127.0.0.1", server.port(), quick());
  try {
    c.send("");
    FAIL();
  } catch (const NetError& e) {
    EXPECT_EQ(e.kind(), NetErrorKind::BadFrame);
    EXPECT_STREQ(e.what(), ("cannot send an empty frame to 127.0.0.1:" + std::to_string(server.port())).c_str());
  }
  EXPECT_THROW(c.send(std::string(kMaxFrameBytes + 1, 'x')), NetError);
}

TEST(Connection, OversizedFrameIsRejected) {
  ScriptedServer server([](int& fd) {
    send_all(fd, std::string("\x00\x20\x00\x00", 4));  // 2 MiB
    sleep_ms(300);
  });
  Connection c("127.0.0.1", server.port(), quick());
  const NetError e = receive_error(c);
  EXPECT_EQ(e.kind(), NetErrorKind::BadFrame);
  EXPECT_EQ(std::string(e.what()), "frame from 127.0.0.1:" + std::to_string(server.port()) +
                                       " declares 2097152 bytes, more than the maximum 1048576");
}

TEST(Connection, ZeroLengthFrameIsRejected) {
  ScriptedServer server([](int& fd) {
    send_all(fd, frame_bytes("fine") + std::string("\0\0\0\0", 4));
    sleep_ms(300);
  });
  Connection c("127.0.0.1", server.port(), quick());
  EXPECT_EQ(c.receive(), "fine");
  const NetError e = receive_error(c);
  EXPECT_EQ(e.kind(), NetErrorKind::BadFrame);
  EXPECT_EQ(std::string(e.what()), "frame from 127.0.0.1:" + std::to_string(server.port()) + " declares zero length");
}

TEST(Connection, ServerClosingMidFrame) {
  ScriptedServer server([](int& fd) {
    send_all(fd, frame_bytes(std::string(100, 'p')).substr(0, 14));
    sleep_ms(50);
  });
  Connection c("127.0.0.1", server.port(), quick());
  const NetError e = receive_error(c);
  EXPECT_EQ(e.kind(), NetErrorKind::Closed);
  EXPECT_EQ(std::string(e.what()), "connection to 127.0.0.1:" + std::to_string(server.port()) +
                                       " closed by the peer in the middle of a frame (14 of 104 bytes)");
}

TEST(Connection, ServerClosingMidHeader) {
  ScriptedServer server([](int& fd) { send_all(fd, std::string("\0\0", 2)); });
  Connection c("127.0.0.1", server.port(), quick());
  const NetError e = receive_error(c);
  EXPECT_EQ(e.kind(), NetErrorKind::Closed);
  EXPECT_NE(std::string(e.what()).find("in the middle of a frame header (2 of 4 bytes)"), std::string::npos) << e.what();
}

TEST(Connection, ServerClosingBetweenFrames) {
  ScriptedServer server([](int& fd) { send_all(fd, frame_bytes("bye")); });
  Connection c("127.0.0.1", server.port(), quick());
  EXPECT_EQ(c.receive(), "bye");
  const NetError e = receive_error(c);
  EXPECT_EQ(e.kind(), NetErrorKind::Closed);
  EXPECT_EQ(std::string(e.what()), "connection to 127.0.0.1:" + std::to_string(server.port()) + " closed by the peer");
}

TEST(Connection, ServerResetting) {
  ScriptedServer server([](int& fd) {
    send_all(fd, frame_bytes("x").substr(0, 3));
    sleep_ms(50);
    close_with_reset(fd);
    fd = -1;
  });
  Connection c("127.0.0.1", server.port(), quick());
  const NetError e = receive_error(c);
  EXPECT_EQ(e.kind(), NetErrorKind::Reset);
  EXPECT_EQ(std::string(e.what()), "connection to 127.0.0.1:" + std::to_string(server.port()) + " reset by the peer");
}

TEST(Connection, SilentServerTimesOut) {
  std::atomic<bool> done{false};
  ScriptedServer server([&done](int&) {
    while (!done) sleep_ms(5);
  });
  Connection c("127.0.0.1", server.port(), quick(0.2));
  const auto t0 = Clock::now();
  const NetError e = receive_error(c);
  const double waited_s = std::chrono::duration<double>(Clock::now() - t0).count();
  done = true;
  EXPECT_EQ(e.kind(), NetErrorKind::Timeout);
  EXPECT_EQ(std::string(e.what()),
            "no complete frame from 127.0.0.1:" + std::to_string(server.port()) + " within 0.2 s (read timeout)");
  EXPECT_GE(waited_s, 0.2);
  EXPECT_LT(waited_s, 1.5);
}

TEST(Connection, TimeoutMidFrameSaysHowMuchArrived) {
  std::atomic<bool> done{false};
  ScriptedServer server([&done](int& fd) {
    send_all(fd, frame_bytes("abcdef").substr(0, 7));
    while (!done) sleep_ms(5);
  });
  Connection c("127.0.0.1", server.port(), quick(0.1));
  const NetError e = receive_error(c);
  done = true;
  EXPECT_EQ(e.kind(), NetErrorKind::Timeout);
  EXPECT_NE(std::string(e.what()).find("; 7 bytes of a frame received"), std::string::npos) << e.what();
}

TEST(Connection, ConnectionRefused) {
  const std::uint16_t port = unused_port();
  try {
    Connection c("127.0.0.1", port, quick());
    FAIL() << "connected";
  } catch (const NetError& e) {
    EXPECT_EQ(e.kind(), NetErrorKind::Refused);
    EXPECT_EQ(std::string(e.what()), "cannot connect to 127.0.0.1:" + std::to_string(port) + ": connection refused");
  }
}

TEST(Connection, UnknownHostIsAOneLineError) {
  try {
    Connection c("no-such-host.invalid", 3100, quick());
    FAIL() << "connected";
  } catch (const NetError& e) {
    EXPECT_TRUE(e.kind() == NetErrorKind::Resolve || e.kind() == NetErrorKind::Timeout) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("cannot connect to no-such-host.invalid:3100: ", 0), 0u) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

TEST(Connection, SendingToAClosedPeerFailsWithoutSignal) {
  std::promise<void> closed;
  std::future<void> closed_f = closed.get_future();
  ScriptedServer server([&closed](int& fd) {
    ::close(fd);
    fd = -1;
    closed.set_value();
  });
  Connection c("127.0.0.1", server.port(), quick());
  closed_f.wait();
  sleep_ms(50);
  bool failed = false;
  for (int i = 0; i < 100 && !failed; ++i) {  // the first write may still be accepted by the kernel
    try {
      c.send("(syn)");
      sleep_ms(5);
    } catch (const NetError& e) {
      failed = true;
      EXPECT_EQ(e.kind(), NetErrorKind::Closed) << e.what();
    }
  }
  EXPECT_TRUE(failed);
}

}  // namespace
