// The non-blocking UDP sender against a local socket.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <string>

#include "control/udp_sender.h"
#include "loopback_udp.h"

using divertrack::UdpSender;

namespace {

// A bound receiving socket on 127.0.0.1 with an ephemeral port.
struct Receiver {
  int fd = -1;
  int port = 0;
  Receiver() { fd = divertrack_test::BindLoopbackUdp(&port); }
  ~Receiver() { close(fd); }
  std::string Receive(int timeout_ms = 1000) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, timeout_ms) != 1)
      return "";
    char buf[2048];
    const ssize_t n = recv(fd, buf, sizeof(buf), 0);
    return n > 0 ? std::string(buf, size_t(n)) : "";
  }
};

}  // namespace

TEST(UdpSender, SendsDatagramsToALocalSocket) {
  Receiver rx;
  UdpSender tx;
  ASSERT_TRUE(tx.Open("127.0.0.1", rx.port, true)) << tx.error();
  EXPECT_EQ(tx.Send("hello", 5), 0);
  EXPECT_EQ(rx.Receive(), "hello");
  UdpSender moved = std::move(tx);
  EXPECT_FALSE(tx.is_open());
  EXPECT_EQ(moved.Send("again", 5), 0);
  EXPECT_EQ(rx.Receive(), "again");
}

TEST(UdpSender, NumericOnlyRefusesNamesAndBadPorts) {
  UdpSender tx;
  EXPECT_FALSE(tx.Open("localhost", 14660, true));
  EXPECT_FALSE(tx.error().empty());
  EXPECT_FALSE(tx.Open("127.0.0.1", 0));
  EXPECT_FALSE(tx.Open("", 14660));
  EXPECT_NE(tx.Send("x", 1), 0);  // not open: an error, not a crash
  EXPECT_TRUE(tx.Open("localhost", 14660)) << tx.error();
}

TEST(UdpSender, NeverBlocksWithoutAReceiver) {
  Receiver rx;
  const int port = rx.port;
  close(rx.fd);  // nobody listens any more
  rx.fd = socket(AF_INET, SOCK_DGRAM, 0);
  UdpSender tx;
  ASSERT_TRUE(tx.Open("127.0.0.1", port, true));
  const char payload[1400] = {};
  const auto t0 = std::chrono::steady_clock::now();
  int errors = 0;
  for (int i = 0; i < 20000; ++i)
    errors += tx.Send(payload, sizeof(payload)) != 0;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(seconds, 5.0);
  (void)errors;  // loopback may or may not report anything; it must just return
}
