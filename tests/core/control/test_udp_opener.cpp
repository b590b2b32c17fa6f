// The background opener: a lookup runs off the caller's thread, and abandoning it (what the
// sink's stop() does) never waits, even for a resolver that blocks until released.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "control/udp_opener.h"
#include "loopback_udp.h"

using divertrack::UdpOpener;
using divertrack::UdpSender;

namespace {

// A resolver that blocks until Release(), or until a watchdog gives up (so a test that
// waits on it fails instead of hanging).
struct Gate {
  std::mutex mutex;
  std::condition_variable cv;
  bool released = false;
  std::atomic<int> calls{0};
  std::atomic<bool> returned{false};
  void Wait() {
    std::unique_lock<std::mutex> lock(mutex);
    cv.wait_for(lock, std::chrono::seconds(3), [this] { return released; });
  }
  void Release() {
    std::lock_guard<std::mutex> lock(mutex);
    released = true;
    cv.notify_all();
  }
};

UdpOpener::OpenFunction BlockingOpen(const std::shared_ptr<Gate> &gate) {
  return [gate](const std::string &, int) {
    gate->calls++;
    gate->Wait();
    gate->returned = true;
    return UdpSender();
  };
}

bool TakeWithin(UdpOpener *opener, UdpSender *sender, std::chrono::milliseconds limit) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < deadline) {
    if (opener->Take(sender))
      return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

}  // namespace

TEST(UdpOpener, OpensInTheBackground) {
  int port = 0;
  const int rx = divertrack_test::BindLoopbackUdp(&port);
  ASSERT_GE(rx, 0);

  UdpOpener opener;
  ASSERT_TRUE(opener.Start("127.0.0.1", port));  // "localhost" may be ::1 first
  EXPECT_TRUE(opener.busy());
  UdpSender sender;
  ASSERT_TRUE(TakeWithin(&opener, &sender, std::chrono::milliseconds(5000)));
  EXPECT_FALSE(opener.busy());
  ASSERT_TRUE(sender.is_open()) << sender.error();
  EXPECT_EQ(sender.Send("hi", 2), 0);
  pollfd p{rx, POLLIN, 0};
  EXPECT_EQ(poll(&p, 1, 1000), 1);
  close(rx);
}

TEST(UdpOpener, AFailedOpenIsAResultToo) {
  UdpOpener opener([](const std::string &, int) { return UdpSender(); });
  ASSERT_TRUE(opener.Start("anything", 1));
  UdpSender sender;
  ASSERT_TRUE(TakeWithin(&opener, &sender, std::chrono::milliseconds(2000)));
  EXPECT_FALSE(sender.is_open());
}

TEST(UdpOpener, OneLookupAtATime) {
  auto gate = std::make_shared<Gate>();
  UdpOpener opener(BlockingOpen(gate));
  ASSERT_TRUE(opener.Start("slow.example", 1));
  ASSERT_TRUE(opener.Start("slow.example", 1));
  UdpSender sender;
  EXPECT_FALSE(opener.Take(&sender));  // still resolving
  gate->Release();
  ASSERT_TRUE(TakeWithin(&opener, &sender, std::chrono::milliseconds(2000)));
  EXPECT_EQ(gate->calls, 1);
}

TEST(UdpOpener, AbandonNeverWaitsForTheLookup) {
  auto gate = std::make_shared<Gate>();
  {
    UdpOpener opener(BlockingOpen(gate));
    ASSERT_TRUE(opener.Start("hung-resolver.example", 14660));
    while (gate->calls == 0)
      std::this_thread::yield();
    opener.Abandon();
    EXPECT_FALSE(opener.busy());
    EXPECT_FALSE(gate->returned) << "Abandon() waited for the lookup";
    ASSERT_TRUE(opener.Start("hung-resolver.example", 14660));  // a new one may start
  }  // and destroying the opener does not wait either
  EXPECT_FALSE(gate->returned) << "~UdpOpener() waited for the lookup";
  // The abandoned lookups finish later into results nobody reads.
  gate->Release();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (gate->calls < 2 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(gate->calls, 2);
}
