// Reading commands back from datagrams: MAVLink MANUAL_CONTROL as the sink frames it (and v1,
// signed v2, several packets, corruption), JSON as the sink writes its record or as another
// controller would, and what is refused.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "control/command_datagram.h"
#include "control/mavlink_encoder.h"
#include "control/track_record.h"

namespace divertrack {
namespace {

using mavlink::Encoder;
using mavlink::ManualControl;

bool Decode(const std::vector<uint8_t> &d, RecordCommand *c) {
  return DecodeCommandDatagram(d.data(), d.size(), c);
}

bool Decode(const std::string &s, RecordCommand *c) {
  return DecodeCommandDatagram(reinterpret_cast<const uint8_t *>(s.data()), s.size(), c);
}

std::vector<uint8_t> Packet(Encoder *e, const ManualControl &m) {
  std::vector<uint8_t> out(mavlink::kMaxPacketLength);
  out.resize(e->EncodeManualControl(m, out.data()));
  return out;
}

TEST(CommandDatagram, ManualControlReadsBackAsArduSubReadsIt) {
  Encoder e;
  RecordCommand c;
  for (double v : {-1.0, -0.37, 0.0, 0.5, 1.0}) {
    ASSERT_TRUE(Decode(Packet(&e, mavlink::ArduSubManualControl(v, -v, 0.8 * v, 1)), &c));
    EXPECT_NEAR(c.yaw, v, 1e-3);
    EXPECT_NEAR(c.pitch, -v, 2e-3);
    EXPECT_NEAR(c.surge, 0.8 * v, 1e-3);
    EXPECT_TRUE(c.valid);
  }
  // Neutral (x = r = 0, z = 500) drops every trailing zero byte of the payload but the first.
  const std::vector<uint8_t> neutral = Packet(&e, mavlink::ArduSubManualControl(0, 0, 0, 0));
  ASSERT_LT(neutral.size(), mavlink::kHeaderLength + mavlink::kManualControlLength + 2);
  ASSERT_TRUE(Decode(neutral, &c));
  EXPECT_EQ(c.yaw, 0.0);
  EXPECT_EQ(c.pitch, 0.0);
  EXPECT_EQ(c.surge, 0.0);
}

TEST(CommandDatagram, OtherMessagesAreSkippedAndTheLastManualControlCounts) {
  Encoder e;
  std::vector<uint8_t> d(mavlink::kMaxPacketLength);
  d.resize(e.EncodeHeartbeat(mavlink::Heartbeat(), d.data()));
  for (double v : {0.2, 0.6}) {
    const std::vector<uint8_t> p = Packet(&e, mavlink::ArduSubManualControl(v, 0, 0, 1));
    d.insert(d.end(), p.begin(), p.end());
  }
  RecordCommand c;
  ASSERT_TRUE(Decode(d, &c));
  EXPECT_NEAR(c.yaw, 0.6, 1e-3);
  // A heartbeat alone is no command.
  std::vector<uint8_t> h(mavlink::kMaxPacketLength);
  h.resize(e.EncodeHeartbeat(mavlink::Heartbeat(), h.data()));
  EXPECT_FALSE(Decode(h, &c));
}

TEST(CommandDatagram, StrayStartBytesDoNotHideAPacketAfterThem) {
  Encoder e;
  const std::vector<uint8_t> good = Packet(&e, mavlink::ArduSubManualControl(0.4, 0, 0, 1));
  RecordCommand c;
  // A v2 start byte claiming 200 bytes, and one claiming another message of 5 bytes that
  // would swallow the real packet's start: the packet is still found.
  for (std::vector<uint8_t> junk : {std::vector<uint8_t>{0xFD, 200, 0, 0},
                                    std::vector<uint8_t>{0xFD, 5, 0, 0, 0, 1, 1, 0, 0, 0}}) {
    std::vector<uint8_t> d = junk;
    d.insert(d.end(), good.begin(), good.end());
    ASSERT_TRUE(Decode(d, &c)) << junk.size();
    EXPECT_NEAR(c.yaw, 0.4, 1e-3);
  }
}

TEST(CommandDatagram, ACorruptedOrTruncatedPacketIsRefused) {
  Encoder e;
  const std::vector<uint8_t> good = Packet(&e, mavlink::ArduSubManualControl(0.5, 0, 0.5, 1));
  RecordCommand c;
  for (size_t i = 1; i < good.size(); ++i) {
    std::vector<uint8_t> bad = good;
    bad[i] ^= 0x10;
    EXPECT_FALSE(Decode(bad, &c)) << "byte " << i;
  }
  for (size_t n = 0; n < good.size(); ++n)
    EXPECT_FALSE(Decode(std::vector<uint8_t>(good.begin(), good.begin() + n), &c)) << n;
}

TEST(CommandDatagram, MavlinkV1AndSignedV2PacketsAreRead) {
  // v1: STX 0xFE, len, seq, sysid, compid, msgid; the full 11-byte payload.
  std::vector<uint8_t> v1 = {0xFE, 11, 0, 255, 190, 69};
  const uint8_t payload[11] = {0x2C, 0x01, 0, 0, 0xF4, 0x01, 0x9C, 0xFF, 0, 0, 1};  // x 300, r -100
  v1.insert(v1.end(), payload, payload + 11);
  uint16_t crc = mavlink::Crc16(v1.data() + 1, v1.size() - 1);
  crc = mavlink::Crc16Accumulate(mavlink::kManualControlCrcExtra, crc);
  v1.push_back(uint8_t(crc & 0xFF));
  v1.push_back(uint8_t(crc >> 8));
  RecordCommand c;
  ASSERT_TRUE(Decode(v1, &c));
  EXPECT_NEAR(c.surge, 0.3, 1e-9);
  EXPECT_NEAR(c.yaw, -0.1, 1e-9);
  EXPECT_NEAR(c.pitch, 0.0, 1e-9);

  // Signed v2: incompat flag 1 and 13 bytes of signature after the checksum (not checked:
  // the checksum still is, and covers the flag).
  Encoder e;
  std::vector<uint8_t> s(mavlink::kMaxPacketLength);
  ManualControl m = mavlink::ArduSubManualControl(0.25, 0, 0, 1);
  uint8_t p[mavlink::kManualControlLength] = {};
  std::memcpy(p + 6, &m.r, 2);
  p[4] = uint8_t(m.z & 0xFF);
  p[5] = uint8_t(m.z >> 8);
  s.resize(
      e.Frame(mavlink::kManualControlId, mavlink::kManualControlCrcExtra, p, sizeof(p), s.data()));
  s[2] = 0x01;  // signed: recompute the checksum over the changed header
  const size_t length = s[1];
  crc = mavlink::Crc16(s.data() + 1, mavlink::kHeaderLength - 1 + length);
  crc = mavlink::Crc16Accumulate(mavlink::kManualControlCrcExtra, crc);
  s[mavlink::kHeaderLength + length] = uint8_t(crc & 0xFF);
  s[mavlink::kHeaderLength + length + 1] = uint8_t(crc >> 8);
  s.insert(s.end(), 13, 0xAB);
  ASSERT_TRUE(Decode(s, &c));
  EXPECT_NEAR(c.yaw, 0.25, 1e-9);
}

TEST(CommandDatagram, TheSinksOwnJsonRecordIsRead) {
  TrackRecord r;
  r.frame = 12;
  r.width = 720;
  r.height = 480;
  r.command.yaw = 0.125;
  r.command.pitch = -0.25;
  r.command.surge = 0.5;
  r.command.valid = true;
  TrackRecordWriter w;
  RecordCommand c;
  ASSERT_TRUE(Decode(w.Write(r), &c)) << w.line();
  EXPECT_EQ(c.yaw, 0.125);
  EXPECT_EQ(c.pitch, -0.25);
  EXPECT_EQ(c.surge, 0.5);
  EXPECT_TRUE(c.valid);
  r.command = RecordCommand();
  r.failsafe = "timeout";
  ASSERT_TRUE(Decode(w.Write(r), &c)) << w.line();
  EXPECT_FALSE(c.valid);
}

TEST(CommandDatagram, ABareJsonCommandIsReadAndValidDefaultsToTrue) {
  RecordCommand c;
  ASSERT_TRUE(Decode(std::string(" {\"surge\": 0.4, \"yaw\": -2e-1, \"pitch\": 0, \"x\": "
                                 "[1, {\"yaw\": 9}], \"s\": \"a\\\"b\"}\n"),
                     &c));
  EXPECT_DOUBLE_EQ(c.yaw, -0.2);
  EXPECT_DOUBLE_EQ(c.surge, 0.4);
  EXPECT_TRUE(c.valid);
  ASSERT_TRUE(
      Decode(std::string("{\"yaw\": 3, \"pitch\": -7, \"surge\": 1, \"valid\": false}"), &c));
  EXPECT_EQ(c.yaw, 1.0);  // clamped
  EXPECT_EQ(c.pitch, -1.0);
  EXPECT_FALSE(c.valid);
}

TEST(CommandDatagram, MalformedJsonIsRefused) {
  RecordCommand c;
  for (const char *bad : {"{", "{}", "{\"yaw\": 0.1, \"pitch\": 0}",
                          "{\"yaw\": 0.1, \"pitch\": 0, "
                          "\"surge\": nan}",
                          "{\"yaw\": 1e999, \"pitch\": 0, \"surge\": 0}",
                          "{\"yaw\": 0, \"pitch\": 0, \"surge\": 0} trailing",
                          "{\"yaw\": 0, \"pitch\": 0, \"surge\": 0,}", "{\"yaw\" 0}", "[1, 2]",
                          "{\"yaw\": \"0.1\", \"pitch\": 0, \"surge\": 0}", "   ", ""}) {
    EXPECT_FALSE(Decode(std::string(bad), &c)) << bad;
  }
  // Deep nesting ends at the depth limit, not the stack's.
  std::string deep = "{\"a\": ";
  for (int i = 0; i < 100000; ++i)
    deep += "[";
  EXPECT_FALSE(Decode(deep, &c));
}

}  // namespace
}  // namespace divertrack
