#include "control/mavlink_encoder.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace divertrack {
namespace mavlink {

namespace {

void PutU16(uint8_t *p, uint16_t v) {
  p[0] = uint8_t(v & 0xFF);
  p[1] = uint8_t(v >> 8);
}

void PutI16(uint8_t *p, int16_t v) {
  PutU16(p, uint16_t(v));
}

int16_t Axis(double v, double scale, double offset) {
  if (!std::isfinite(v))
    v = 0.0;
  v = std::min(std::max(v, -1.0), 1.0);
  return int16_t(std::lround(offset + v * scale));
}

}  // namespace

uint16_t Crc16Accumulate(uint8_t byte, uint16_t crc) {
  uint8_t tmp = byte ^ uint8_t(crc & 0xFF);
  tmp ^= uint8_t(tmp << 4);
  return uint16_t((crc >> 8) ^ (uint16_t(tmp) << 8) ^ (uint16_t(tmp) << 3) ^ (tmp >> 4));
}

uint16_t Crc16(const uint8_t *data, size_t length, uint16_t crc) {
  for (size_t i = 0; i < length; ++i)
    crc = Crc16Accumulate(data[i], crc);
  return crc;
}

ManualControl ArduSubManualControl(double yaw, double pitch, double surge, uint8_t target) {
  ManualControl m;
  m.target = target;
  m.x = Axis(surge, 1000.0, 0.0);
  m.y = 0;
  m.z = Axis(pitch, 500.0, 500.0);
  m.r = Axis(yaw, 1000.0, 0.0);
  m.buttons = 0;
  return m;
}

size_t Encoder::Frame(uint32_t msgid, uint8_t crc_extra, const uint8_t *payload, size_t length,
                      uint8_t *out) {
  length = std::min<size_t>(length, 255);
  while (length > 1 && payload[length - 1] == 0)
    --length;
  out[0] = kStxV2;
  out[1] = uint8_t(length);
  out[2] = 0;  // incompat_flags: not signed
  out[3] = 0;  // compat_flags
  out[4] = sequence_++;
  out[5] = system_id_;
  out[6] = component_id_;
  out[7] = uint8_t(msgid & 0xFF);
  out[8] = uint8_t((msgid >> 8) & 0xFF);
  out[9] = uint8_t((msgid >> 16) & 0xFF);
  if (length > 0)  // an empty payload may come with a null pointer, which memcpy must not get
    std::memcpy(out + kHeaderLength, payload, length);
  uint16_t crc = Crc16(out + 1, kHeaderLength - 1 + length);
  crc = Crc16Accumulate(crc_extra, crc);
  PutU16(out + kHeaderLength + length, crc);
  return kHeaderLength + length + kChecksumLength;
}

size_t Encoder::EncodeManualControl(const ManualControl &m, uint8_t *out) {
  uint8_t p[kManualControlLength];
  PutI16(p + 0, m.x);
  PutI16(p + 2, m.y);
  PutI16(p + 4, m.z);
  PutI16(p + 6, m.r);
  PutU16(p + 8, m.buttons);
  p[10] = m.target;
  return Frame(kManualControlId, kManualControlCrcExtra, p, sizeof(p), out);
}

size_t Encoder::EncodeHeartbeat(const Heartbeat &h, uint8_t *out) {
  uint8_t p[kHeartbeatLength];
  p[0] = uint8_t(h.custom_mode & 0xFF);
  p[1] = uint8_t((h.custom_mode >> 8) & 0xFF);
  p[2] = uint8_t((h.custom_mode >> 16) & 0xFF);
  p[3] = uint8_t((h.custom_mode >> 24) & 0xFF);
  p[4] = h.type;
  p[5] = h.autopilot;
  p[6] = h.base_mode;
  p[7] = h.system_status;
  p[8] = h.mavlink_version;
  return Frame(kHeartbeatId, kHeartbeatCrcExtra, p, sizeof(p), out);
}

}  // namespace mavlink
}  // namespace divertrack
