// The steering listener with real loopback datagrams sent through plain POSIX sockets.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "allocation_counter.hpp"
#include "strider/net/net_error.hpp"
#include "loopback_udp.hpp"
#include "strider/net/udp_command.hpp"
#include "strider/net/udp_sender.hpp"

namespace strider::net {
namespace {

class Sender {
 public:
  explicit Sender(std::uint16_t port) : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {
    to_.sin_family = AF_INET;
    to_.sin_port = htons(port);
    to_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  }
  ~Sender() { ::close(fd_); }
  void send(const std::string& text) const {
    const auto n = ::sendto(fd_, text.data(), text.size(), 0, reinterpret_cast<const sockaddr*>(&to_), sizeof to_);
    ASSERT_EQ(n, static_cast<ssize_t>(text.size()));
  }

 private:
  int fd_;
  sockaddr_in to_{};
};

// Polls until a datagram arrives (loopback delivery is immediate but not synchronous).
std::optional<SteeringDatagram> poll_wait(UdpCommandListener& l) {
  for (int i = 0; i < 2000; ++i) {
    if (auto d = l.poll()) return d;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  return std::nullopt;
}

TEST(UdpCommandListener, ReceivesDatagramsInOrderWithoutBlocking) {
  UdpCommandListener listener({"127.0.0.1", 0});
  ASSERT_GT(listener.port(), 0);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(listener.poll().has_value());
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(50));  // no wait

  Sender sender(listener.port());
  sender.send("walk 0.5 0 0.1 1.00");
  sender.send("walk 0.6 0 0.1 1.02\n");
  sender.send("stop");
  auto a = poll_wait(listener);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->text, "walk 0.5 0 0.1 1.00");
  EXPECT_FALSE(a->truncated);
  auto b = poll_wait(listener);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->text, "walk 0.6 0 0.1 1.02\n");
  auto c = poll_wait(listener);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->text, "stop");
  EXPECT_FALSE(listener.poll().has_value());
  EXPECT_EQ(listener.received(), 3u);
  EXPECT_EQ(listener.errors(), 0u);
}

TEST(UdpCommandListener, OversizedDatagramIsCutAndFlagged) {
  UdpCommandListener listener({"127.0.0.1", 0});
  Sender sender(listener.port());
  sender.send(std::string(kMaxSteeringDatagramBytes + 88, 'w'));
  sender.send(std::string(kMaxSteeringDatagramBytes, 'x'));  // exactly the limit: whole
  auto big = poll_wait(listener);
  ASSERT_TRUE(big);
  EXPECT_TRUE(big->truncated);
  EXPECT_EQ(big->text.size(), kMaxSteeringDatagramBytes);
  auto fits = poll_wait(listener);
  ASSERT_TRUE(fits);
  EXPECT_FALSE(fits->truncated);
  EXPECT_EQ(fits->text, std::string(kMaxSteeringDatagramBytes, 'x'));
}

TEST(UdpCommandListener, NoAllocationPerDatagram) {
  UdpCommandListener listener({"127.0.0.1", 0});
  Sender sender(listener.port());
  sender.send("walk 0 0 0");
  ASSERT_TRUE(poll_wait(listener));  // warm-up
  for (int i = 0; i < 20; ++i) sender.send("walk 0.1 0.2 0.3 " + std::to_string(i));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  strider::testing::AllocationCounter counter;
  int got = 0;
  for (int spin = 0; spin < 2000 && got < 20; ++spin) {
    if (listener.poll()) ++got;
    else std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_EQ(got, 20);
}

TEST(UdpCommandListener, BindErrorsNameTheAddress) {
  UdpCommandListener first({"127.0.0.1", 0});
  try {
    UdpCommandListener second({"127.0.0.1", first.port()});
    FAIL() << "second bind on the same port succeeded";
  } catch (const NetError& e) {
    EXPECT_EQ(e.kind(), NetErrorKind::Io);
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(first.port())), std::string::npos) << e.what();
  }
  EXPECT_THROW(UdpCommandListener({"not-an-address", 0}), NetError);
}

TEST(UdpSender, SendsEachDatagramWholeWithoutAllocating) {
  const strider::testing::LoopbackReceiver receiver;
  UdpSender sender({"127.0.0.1", receiver.port()});
  std::vector<std::uint8_t> datagram(1400);
  for (std::size_t i = 0; i < datagram.size(); ++i) datagram[i] = static_cast<std::uint8_t>(i * 7);
  {
    const strider::testing::AllocationCounter counter;
    for (int k = 0; k < 5; ++k) EXPECT_TRUE(sender.send(datagram));
    EXPECT_EQ(counter.count(), 0u);
  }
  for (int k = 0; k < 5; ++k) {
    const auto got = receiver.receive();
    ASSERT_TRUE(got) << k;
    EXPECT_EQ(*got, datagram);
  }
  EXPECT_EQ(sender.sent(), 5u);
  EXPECT_EQ(sender.errors(), 0u);
}

TEST(UdpSender, AnAddressThatIsNoIpIsAnErrorNamingIt) {
  try {
    UdpSender sender({"roboviz.example", 32769});
    FAIL() << "a host name was taken for an address";
  } catch (const NetError& e) {
    EXPECT_EQ(e.kind(), NetErrorKind::Io);
    EXPECT_NE(std::string(e.what()).find("roboviz.example"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace strider::net
