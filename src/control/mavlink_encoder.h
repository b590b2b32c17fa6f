// MAVLink v2 framing of the two messages divercontrolsink sends an ArduSub vehicle:
// MANUAL_CONTROL (joystick axes) and HEARTBEAT (so the vehicle sees a ground station).
//
// Constants from MAVLink's message_definitions/v1.0/common.xml (and minimal.xml), as the
// generated C headers give them: MANUAL_CONTROL id 69, CRC_EXTRA 243, base payload 11 bytes
// (x, y, z, r: int16; buttons: uint16; target: uint8 — wire order, by type size);
// HEARTBEAT id 0, CRC_EXTRA 50, payload 9 bytes (custom_mode: uint32; type, autopilot,
// base_mode, system_status, mavlink_version: uint8).
#pragma once

#include <cstddef>
#include <cstdint>

namespace divertrack {
namespace mavlink {

constexpr uint8_t kStxV2 = 0xFD;
constexpr size_t kHeaderLength = 10;  // STX .. msgid
constexpr size_t kChecksumLength = 2;
constexpr size_t kMaxPacketLength = kHeaderLength + 255 + kChecksumLength;

constexpr uint32_t kManualControlId = 69;
constexpr uint8_t kManualControlCrcExtra = 243;
constexpr size_t kManualControlLength = 11;
constexpr uint32_t kHeartbeatId = 0;
constexpr uint8_t kHeartbeatCrcExtra = 50;
constexpr size_t kHeartbeatLength = 9;

// MAV_TYPE_GCS, MAV_AUTOPILOT_INVALID, MAV_STATE_ACTIVE; wire protocol version 3.
constexpr uint8_t kMavTypeGcs = 6;
constexpr uint8_t kMavAutopilotInvalid = 8;
constexpr uint8_t kMavStateActive = 4;
constexpr uint8_t kMavlinkVersion = 3;

// CRC-16/MCRF4XX (MAVLink's "X.25"): poly 0x1021 reflected, init 0xFFFF, no final xor.
uint16_t Crc16(const uint8_t *data, size_t length, uint16_t crc = 0xFFFF);
uint16_t Crc16Accumulate(uint8_t byte, uint16_t crc);

struct ManualControl {
  uint8_t target = 1;  // system id of the vehicle
  int16_t x = 0;       // forward
  int16_t y = 0;       // lateral
  int16_t z = 500;     // vertical; ArduSub: 0..1000, 500 neutral
  int16_t r = 0;       // yaw
  uint16_t buttons = 0;
};

struct Heartbeat {
  uint32_t custom_mode = 0;
  uint8_t type = kMavTypeGcs;
  uint8_t autopilot = kMavAutopilotInvalid;
  uint8_t base_mode = 0;
  uint8_t system_status = kMavStateActive;
  uint8_t mavlink_version = kMavlinkVersion;
};

// The axes as ArduSub's joystick code reads MANUAL_CONTROL (ArduSub/joystick.cpp,
// transform_manual_control_to_rc_override): x = surge * 1000 (forward), y = 0 (lateral,
// unused), z = 500 + pitch * 500 (vertical throttle, 500 neutral), r = yaw * 1000 (yaw right
// positive), buttons 0. Inputs are clamped to -1..1; rounding is half away from zero.
ManualControl ArduSubManualControl(double yaw, double pitch, double surge, uint8_t target);

// Frames messages with one sender's ids and its packet sequence (shared by all messages of the
// sender, wrapping at 256). Not thread-safe: one encoder per sender, used under its lock.
class Encoder {
 public:
  Encoder(uint8_t system_id = 255, uint8_t component_id = 190)
      : system_id_(system_id), component_id_(component_id) {}
  void SetIds(uint8_t system_id, uint8_t component_id) {
    system_id_ = system_id;
    component_id_ = component_id;
  }
  // Each writes one complete packet into `out` (at least kMaxPacketLength bytes) and returns
  // its length.
  size_t EncodeManualControl(const ManualControl &m, uint8_t *out);
  size_t EncodeHeartbeat(const Heartbeat &h, uint8_t *out);
  // Frames any payload: v2 header, trailing zero bytes of the payload removed (the first byte
  // is always kept), checksum over header and payload plus crc_extra.
  size_t Frame(uint32_t msgid, uint8_t crc_extra, const uint8_t *payload, size_t length,
               uint8_t *out);
  uint8_t next_sequence() const { return sequence_; }

 private:
  uint8_t system_id_, component_id_;
  uint8_t sequence_ = 0;
};

}  // namespace mavlink
}  // namespace divertrack
