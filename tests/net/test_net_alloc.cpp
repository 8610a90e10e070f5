// Once connected and warm, a cycle of the client and the server (send, poll/receive) does not
// touch the heap (both run in this thread; the allocation counter sees every thread anyway).

#include <gtest/gtest.h>

#include <string>

#include "allocation_counter.hpp"
#include "strider/net/connection.hpp"
#include "strider/net/frame_server.hpp"

namespace {

using namespace strider::net;

TEST(NetAllocation, SteadyStateCycleDoesNotAllocate) {
  FrameServer server;
  Connection client("127.0.0.1", server.port());
  const auto connected = server.poll(2.0);
  ASSERT_TRUE(connected.has_value());
  const ClientId id = connected->client;
  const std::string perception(750, 'p');  // about a perception without vision
  const std::string answer(400, 'a');       // about 22 hinge commands and (syn)
  std::size_t bytes = 0;
  const auto cycle = [&] {
    if (!server.send(id, perception)) return false;
    const std::string_view got = client.receive();
    client.send(answer);
    const auto e = server.poll(2.0);
    if (!e || e->kind != ServerEventKind::Frame) return false;
    bytes += got.size() + e->frame.size();
    return true;
  };
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(cycle());
  const strider::testing::AllocationCounter counter;
  bool ok = true;
  for (int i = 0; i < 200; ++i) ok = ok && cycle();
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(ok);
  EXPECT_EQ(bytes, 210u * (750 + 400));
}

}  // namespace
