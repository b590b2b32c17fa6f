// MAVLink v2 framing: CRC known vectors, CRC_EXTRA derived from the message definitions,
// golden packets from an independent implementation, payload truncation and sequencing.
#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "control/mavlink_encoder.h"

namespace ml = divertrack::mavlink;

namespace {

std::string Hex(const uint8_t *p, size_t n) {
  static const char *digits = "0123456789abcdef";
  std::string s;
  for (size_t i = 0; i < n; ++i) {
    s += digits[p[i] >> 4];
    s += digits[p[i] & 15];
  }
  return s;
}

// CRC_EXTRA as MAVLink's generator computes it: the CRC of "NAME " and of "type name " for
// each base (non-extension) field in wire order, folded to a byte.
uint8_t CrcExtra(const std::string &name,
                 const std::vector<std::pair<std::string, std::string>> &fields) {
  auto add = [](const std::string &s, uint16_t crc) {
    return ml::Crc16(reinterpret_cast<const uint8_t *>(s.data()), s.size(), crc);
  };
  uint16_t crc = add(name + " ", 0xFFFF);
  for (const auto &f : fields)
    crc = add(f.first + " " + f.second + " ", crc);
  return uint8_t((crc & 0xFF) ^ (crc >> 8));
}

}  // namespace

TEST(MavlinkCrc, CheckValueOfCrc16Mcrf4xx) {
  const char *check = "123456789";
  EXPECT_EQ(ml::Crc16(reinterpret_cast<const uint8_t *>(check), 9), 0x6F91);
  EXPECT_EQ(ml::Crc16(nullptr, 0), 0xFFFF);
}

TEST(MavlinkCrc, CrcExtraMatchesTheMessageDefinitions) {
  // common.xml MANUAL_CONTROL, base fields sorted by type size (stable).
  EXPECT_EQ(CrcExtra("MANUAL_CONTROL", {{"int16_t", "x"},
                                        {"int16_t", "y"},
                                        {"int16_t", "z"},
                                        {"int16_t", "r"},
                                        {"uint16_t", "buttons"},
                                        {"uint8_t", "target"}}),
            ml::kManualControlCrcExtra);
  EXPECT_EQ(ml::kManualControlCrcExtra, 243);
  // minimal.xml HEARTBEAT; mavlink_version is a uint8_t_mavlink_version, hashed as uint8_t.
  EXPECT_EQ(CrcExtra("HEARTBEAT", {{"uint32_t", "custom_mode"},
                                   {"uint8_t", "type"},
                                   {"uint8_t", "autopilot"},
                                   {"uint8_t", "base_mode"},
                                   {"uint8_t", "system_status"},
                                   {"uint8_t", "mavlink_version"}}),
            ml::kHeartbeatCrcExtra);
  EXPECT_EQ(ml::kHeartbeatCrcExtra, 50);
}

// Golden packets serialised by node-mavlink 2.3.0 (MavLinkProtocolV2(255, 190).serialize).
TEST(MavlinkEncoder, ManualControlMatchesAnIndependentSerialiser) {
  ml::Encoder enc(255, 190);
  uint8_t out[ml::kMaxPacketLength];
  for (int i = 0; i < 7; ++i)
    enc.EncodeHeartbeat(ml::Heartbeat(), out);  // advance the sequence to 7
  ml::ManualControl mc;
  mc.target = 1;
  mc.x = 400;
  mc.y = 0;
  mc.z = 475;
  mc.r = -120;
  const size_t n = enc.EncodeManualControl(mc, out);
  EXPECT_EQ(Hex(out, n), "fd0b000007ffbe45000090010000db0188ff0000015971");
}

TEST(MavlinkEncoder, HeartbeatMatchesAnIndependentSerialiser) {
  ml::Encoder enc(255, 190);
  uint8_t out[ml::kMaxPacketLength];
  const size_t n = enc.EncodeHeartbeat(ml::Heartbeat(), out);
  EXPECT_EQ(Hex(out, n), "fd09000000ffbe0000000000000006080004033d48");
}

TEST(MavlinkEncoder, TrailingZerosAreTruncatedButOneByteKept) {
  ml::Encoder enc(1, 1);
  uint8_t out[ml::kMaxPacketLength];
  ml::ManualControl mc;
  mc.target = 0;
  mc.x = 261;  // 05 01: both bytes kept
  mc.z = 0;
  size_t n = enc.EncodeManualControl(mc, out);
  EXPECT_EQ(out[1], 2);  // x only
  EXPECT_EQ(n, ml::kHeaderLength + 2 + ml::kChecksumLength);
  const uint8_t zeros[4] = {0, 0, 0, 0};
  n = enc.Frame(ml::kManualControlId, ml::kManualControlCrcExtra, zeros, 4, out);
  EXPECT_EQ(out[1], 1);
  EXPECT_EQ(n, ml::kHeaderLength + 1 + ml::kChecksumLength);
}

TEST(MavlinkEncoder, HeaderFieldsSequenceAndChecksum) {
  ml::Encoder enc(42, 7);
  uint8_t out[ml::kMaxPacketLength];
  const uint8_t payload[3] = {1, 2, 3};
  for (int i = 0; i < 300; ++i) {
    const size_t n = enc.Frame(0x123456, 99, payload, 3, out);
    ASSERT_EQ(n, ml::kHeaderLength + 3 + ml::kChecksumLength);
    EXPECT_EQ(out[0], 0xFD);
    EXPECT_EQ(out[2], 0);
    EXPECT_EQ(out[3], 0);
    EXPECT_EQ(out[4], uint8_t(i));  // wraps at 256
    EXPECT_EQ(out[5], 42);
    EXPECT_EQ(out[6], 7);
    EXPECT_EQ(out[7], 0x56);
    EXPECT_EQ(out[8], 0x34);
    EXPECT_EQ(out[9], 0x12);
    uint16_t crc = ml::Crc16(out + 1, ml::kHeaderLength - 1 + 3);
    crc = ml::Crc16Accumulate(99, crc);
    EXPECT_EQ(out[n - 2], crc & 0xFF);
    EXPECT_EQ(out[n - 1], crc >> 8);
  }
}

TEST(MavlinkMapping, ArduSubAxes) {
  ml::ManualControl m = ml::ArduSubManualControl(0.0, 0.0, 0.0, 1);
  EXPECT_EQ(m.x, 0);
  EXPECT_EQ(m.y, 0);
  EXPECT_EQ(m.z, 500);  // neutral vertical
  EXPECT_EQ(m.r, 0);
  EXPECT_EQ(m.buttons, 0);
  EXPECT_EQ(m.target, 1);
  m = ml::ArduSubManualControl(0.25, -0.5, 0.4, 3);
  EXPECT_EQ(m.r, 250);
  EXPECT_EQ(m.z, 250);
  EXPECT_EQ(m.x, 400);
  EXPECT_EQ(m.target, 3);
  m = ml::ArduSubManualControl(-2.0, 2.0, -1.0, 1);  // clamped
  EXPECT_EQ(m.r, -1000);
  EXPECT_EQ(m.z, 1000);
  EXPECT_EQ(m.x, -1000);
  m = ml::ArduSubManualControl(0.0005, -0.0005, -0.0005, 1);  // half away from zero
  EXPECT_EQ(m.r, 1);
  EXPECT_EQ(m.x, -1);
}
