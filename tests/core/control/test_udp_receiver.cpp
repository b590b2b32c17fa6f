// The UDP receiver against a sender in another process on 127.0.0.1: the commands the sink
// would send (MAVLink and JSON) arrive and decode; binding errors are clear.
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>

#include "control/command_datagram.h"
#include "control/mavlink_encoder.h"
#include "control/udp_receiver.h"
#include "control/udp_sender.h"

namespace divertrack {
namespace {

long Wait(UdpReceiver *r, uint8_t *buf, size_t size) {
  pollfd p{r->fd(), POLLIN, 0};
  if (poll(&p, 1, 5000) != 1)
    return 0;
  return r->Receive(buf, size);
}

TEST(UdpReceiver, CommandsFromAnotherProcessArrive) {
  UdpReceiver rx;
  ASSERT_TRUE(rx.Open("127.0.0.1", 0)) << rx.error();
  ASSERT_GT(rx.port(), 0);
  uint8_t buf[512];
  EXPECT_EQ(rx.Receive(buf, sizeof buf), 0) << "nothing waiting yet";
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    // The controller: a MAVLink MANUAL_CONTROL, then a JSON command.
    UdpSender tx;
    if (!tx.Open("127.0.0.1", rx.port(), true))
      _exit(1);
    mavlink::Encoder e;
    uint8_t packet[mavlink::kMaxPacketLength];
    const size_t n =
        e.EncodeManualControl(mavlink::ArduSubManualControl(0.3, -0.2, 0.6, 1), packet);
    const std::string json = "{\"yaw\": -0.5, \"pitch\": 0.1, \"surge\": 0.2, \"valid\": true}";
    _exit(tx.Send(packet, n) == 0 && tx.Send(json.data(), json.size()) == 0 ? 0 : 2);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  RecordCommand c;
  long n = Wait(&rx, buf, sizeof buf);
  ASSERT_GT(n, 0);
  ASSERT_TRUE(DecodeCommandDatagram(buf, size_t(n), &c));
  EXPECT_NEAR(c.yaw, 0.3, 1e-3);
  EXPECT_NEAR(c.pitch, -0.2, 2e-3);
  EXPECT_NEAR(c.surge, 0.6, 1e-3);
  n = Wait(&rx, buf, sizeof buf);
  ASSERT_GT(n, 0);
  ASSERT_TRUE(DecodeCommandDatagram(buf, size_t(n), &c));
  EXPECT_EQ(c.yaw, -0.5);
  EXPECT_TRUE(c.valid);
}

TEST(UdpReceiver, BindingErrorsAreClear) {
  UdpReceiver a, b;
  ASSERT_TRUE(a.Open("127.0.0.1", 0));
  EXPECT_FALSE(b.Open("127.0.0.1", a.port()));
  EXPECT_NE(b.error().find("cannot bind"), std::string::npos) << b.error();
  EXPECT_FALSE(b.Open("localhost", 14550));
  EXPECT_NE(b.error().find("numeric"), std::string::npos) << b.error();
  EXPECT_FALSE(b.Open("127.0.0.1", 70000));
  EXPECT_FALSE(b.is_open());
  uint8_t buf[8];
  EXPECT_LT(b.Receive(buf, sizeof buf), 0);
}

}  // namespace
}  // namespace divertrack
