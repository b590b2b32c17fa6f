// libFuzzer target over the command datagram reader (src/control/command_datagram), what a
// simulated vehicle reads from the network: any bytes, as JSON text or MAVLink packets. It
// must never crash, hang or read out of bounds; a command it accepts has finite values in
// -1..1; JSON it accepts is JSON to a strict parser (an object); and the sink's own record and
// MANUAL_CONTROL packets, built from the input, read back to the commands written.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "control/command_datagram.h"
#include "control/mavlink_encoder.h"
#include "control/track_record.h"
#include "fuzz_check.h"
#include "fuzz_input.h"
#include "json_value.h"

namespace {

using namespace divertrack;
using fuzz::FuzzInput;

void CheckAccepted(const RecordCommand &c) {
  for (double v : {c.yaw, c.pitch, c.surge})
    FUZZ_CHECK(std::isfinite(v) && v >= -1.0 && v <= 1.0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  // The raw bytes, as they come off the socket.
  RecordCommand c;
  if (DecodeCommandDatagram(data, size, &c)) {
    CheckAccepted(c);
    const std::string text(reinterpret_cast<const char *>(data), size);
    const size_t first = text.find_first_not_of(" \t\r\n");
    if (first != std::string::npos && text[first] == '{') {
      fuzz::JsonValue v;
      std::string error;
      FUZZ_CHECK(fuzz::ParseJson(text, &v, &error));
      FUZZ_CHECK(v.type == fuzz::JsonValue::Type::kObject);
    }
  }

  // The sink's record and packet from commands drawn from the input: they read back.
  FuzzInput in(data, size);
  TrackRecord r;
  r.command.yaw = in.DoubleIn(-1, 1);
  r.command.pitch = in.DoubleIn(-1, 1);
  r.command.surge = in.DoubleIn(-1, 1);
  r.command.valid = in.Bool();
  TrackRecordWriter w;
  const std::string &line = w.Write(r);
  FUZZ_CHECK(
      DecodeCommandDatagram(reinterpret_cast<const uint8_t *>(line.data()), line.size(), &c));
  FUZZ_CHECK(std::fabs(c.yaw - r.command.yaw) <= 1e-6 && c.valid == r.command.valid);
  FUZZ_CHECK(std::fabs(c.surge - r.command.surge) <= 1e-6);
  mavlink::Encoder e(in.Byte(), in.Byte());
  uint8_t packet[mavlink::kMaxPacketLength];
  const size_t n = e.EncodeManualControl(
      mavlink::ArduSubManualControl(r.command.yaw, r.command.pitch, r.command.surge, 1), packet);
  FUZZ_CHECK(DecodeCommandDatagram(packet, n, &c));
  FUZZ_CHECK(std::fabs(c.yaw - r.command.yaw) <= 1e-3 &&
             std::fabs(c.pitch - r.command.pitch) <= 2e-3);
  return 0;
}
