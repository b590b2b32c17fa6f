// Reading a vehicle command back from a datagram (issue 17): what divercontrolsink, or a
// controller in another process, sends to a simulated vehicle over UDP. Either protocol the
// sink speaks:
// - MAVLink MANUAL_CONTROL, v2 or v1 framing, its checksum checked with the message's
//   CRC_EXTRA; the axes read back as ArduSub reads them (ArduSubManualControl's inverse:
//   surge = x / 1000, pitch = (z - 500) / 500, yaw = r / 1000). A datagram may hold several
//   packets; the last MANUAL_CONTROL counts. Packets are found by their checksum, scanning a
//   byte at a time past anything else (other messages, stray start bytes). MANUAL_CONTROL
//   has no validity: every one is a command (ArduSub's neutral is x = r = 0, z = 500).
// - JSON: the sink's record (its "command" object) or a bare object with the same fields,
//   {"yaw": .., "pitch": .., "surge": .., "valid": ..}; "valid" defaults to true.
#pragma once

#include <cstddef>
#include <cstdint>

#include "control/mavlink_encoder.h"
#include "control/track_record.h"

namespace divertrack {

namespace mavlink {
// The last MANUAL_CONTROL among the well-formed packets of `data`; false when there is none.
bool DecodeManualControl(const uint8_t *data, size_t size, ManualControl *out);
}  // namespace mavlink

// The command a JSON object carries; false unless `data` is one JSON object with finite
// numbers for all of yaw, pitch and surge (at its top level or in its "command" object).
bool ParseCommandJson(const char *data, size_t size, RecordCommand *out);

// Either protocol, told apart by the first byte (MAVLink's start bytes, or '{' after
// whitespace). Commands come out clamped to -1..1.
bool DecodeCommandDatagram(const uint8_t *data, size_t size, RecordCommand *out);

}  // namespace divertrack
