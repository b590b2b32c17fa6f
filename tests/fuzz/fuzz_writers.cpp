// libFuzzer target over divercontrolsink's writers: the JSON-lines record
// (src/control/track_record) and the MAVLink v2 framing (src/control/mavlink_encoder), with
// any field value (NaN, infinities, extreme integers, any enum, a failsafe string with quotes
// and control characters, any list length). Every line must be one strict-JSON object ending in
// '\n' that reads back to the record; every packet must be well framed, carry the (trimmed) payload
// and a correct CRC.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "control/mavlink_encoder.h"
#include "control/track_record.h"
#include "fuzz_check.h"
#include "fuzz_input.h"
#include "json_value.h"

namespace {

using namespace divertrack;
using fuzz::FuzzInput;
using fuzz::JsonValue;
using Type = JsonValue::Type;

// The failsafe reason is a static string; any NUL-free string must still come out valid.
const char *PickString(FuzzInput &in, std::vector<std::string> &storage) {
  static const char *const kNicks[] = {"lost", "timeout", nullptr};
  const uint8_t pick = in.Byte();
  if (pick % 4 != 0)
    return kNicks[pick % 3];
  storage.push_back(in.String(24));
  return storage.back().c_str();
}

Box ReadBox(FuzzInput &in) {
  return {int(in.U32()), int(in.U32()), int(in.U32()), int(in.U32())};
}

void ExpectInt(const JsonValue *v, int64_t expected) {
  FUZZ_CHECK(v && v->type == Type::kNumber);
  FUZZ_CHECK(v->text == std::to_string(expected));
}

void ExpectUint(const JsonValue *v, uint64_t expected) {
  FUZZ_CHECK(v && v->type == Type::kNumber);
  FUZZ_CHECK(v->text == std::to_string(expected));
}

// Written with 7 significant digits; non-finite as null.
void ExpectDouble(const JsonValue *v, double expected) {
  FUZZ_CHECK(v);
  if (!std::isfinite(expected)) {
    FUZZ_CHECK(v->type == Type::kNull);
    return;
  }
  FUZZ_CHECK(v->type == Type::kNumber);
  FUZZ_CHECK(std::isfinite(v->number));
  FUZZ_CHECK(std::fabs(v->number - expected) <= 1e-6 * std::fabs(expected) + 1e-300);
}

void ExpectString(const JsonValue *v, const char *expected) {
  FUZZ_CHECK(v);
  if (!expected) {
    FUZZ_CHECK(v->type == Type::kNull);
    return;
  }
  FUZZ_CHECK(v->type == Type::kString && v->text == expected);
}

void ExpectBool(const JsonValue *v, bool expected) {
  FUZZ_CHECK(v && v->type == Type::kBool && v->boolean == expected);
}

void ExpectBox(const JsonValue *v, const Box &b) {
  FUZZ_CHECK(v && v->type == Type::kObject);
  ExpectInt(v->Find("x"), b.x);
  ExpectInt(v->Find("y"), b.y);
  ExpectInt(v->Find("w"), b.width);
  ExpectInt(v->Find("h"), b.height);
}

void ExpectTrack(const JsonValue *v, const TrackOutput &t) {
  ExpectBox(v, t.box);
  ExpectString(v->Find("state"), TrackStateName(t.state));
  ExpectDouble(v->Find("cx"), t.cx);
  ExpectDouble(v->Find("cy"), t.cy);
  ExpectDouble(v->Find("confidence"), t.confidence);
  ExpectString(v->Find("source"), TrackSourceName(t.source));
  ExpectUint(v->Find("id"), t.id);
}

TrackOutput ReadTrack(FuzzInput &in) {
  TrackOutput t;
  t.state = TrackState(in.Byte() % 4);
  t.box = ReadBox(in);
  t.cx = in.MostlyIn(-1e4, 1e4);
  t.cy = in.MostlyIn(-1e4, 1e4);
  t.confidence = in.MostlyIn(0.0, 1.0);
  t.source = TrackSource(in.Byte() % 3);
  t.id = in.U32();
  return t;
}

void FuzzRecord(FuzzInput &in, TrackRecordWriter &writer) {
  std::vector<std::string> strings;
  strings.reserve(16);  // PickString hands out c_str() pointers: no reallocation
  TrackRecord r;
  r.frame = in.U64();
  r.has_pts = in.Bool();
  r.pts = in.U64();
  r.width = int(in.U32());
  r.height = int(in.U32());
  DiverFrame &a = r.analysis;
  a.has_track = in.Bool();
  a.track = ReadTrack(in);
  a.gait.resize(in.Byte() % 12);
  for (GaitCandidate &g : a.gait) {
    g.box = ReadBox(in);
    g.score = in.MostlyIn(0.0, 1.0);
    g.frequency = in.MostlyIn(0.0, 100.0);
    g.kind = in.Bool() ? GaitKind::kCrossing : GaitKind::kCell;
  }
  a.blobs.resize(in.Byte() % 12);
  for (FrameBlob &b : a.blobs) {
    b.box = ReadBox(in);
    b.area = in.U32();
  }
  r.command = {in.MostlyIn(-1, 1), in.MostlyIn(-1, 1), in.MostlyIn(-1, 1), in.Bool()};
  r.failsafe = PickString(in, strings);
  a.has_truth = in.Bool();
  a.truth.visible = in.Bool();
  a.truth.kicking = in.Bool();
  a.truth.diver = ReadBox(in);
  a.truth.fins = ReadBox(in);
  // Other divers' tracks (read last, so the corpus's earlier fields keep their bytes).
  a.tracks.resize(in.Byte() % 4);
  for (TrackOutput &t : a.tracks)
    t = ReadTrack(in);
  if (!a.tracks.empty())
    a.tracks[0] = a.track;

  const std::string &line = writer.Write(r);
  FUZZ_CHECK(!line.empty() && line.back() == '\n');
  FUZZ_CHECK(line.find('\n') == line.size() - 1);  // one record, one line
  JsonValue v;
  std::string error;
  if (!ParseJson(line, &v, &error)) {
    std::fprintf(stderr, "not JSON (%s): %s", error.c_str(), line.c_str());
    FUZZ_CHECK(false);
  }
  FUZZ_CHECK(v.type == Type::kObject);
  for (const auto &m : v.members)
    FUZZ_CHECK(v.Count(m.first) == 1);
  ExpectUint(v.Find("frame"), r.frame);
  if (r.has_pts)
    ExpectUint(v.Find("pts"), r.pts);
  else
    FUZZ_CHECK(v.Find("pts") && v.Find("pts")->type == Type::kNull);
  ExpectInt(v.Find("width"), r.width);
  ExpectInt(v.Find("height"), r.height);

  const JsonValue *diver = v.Find("diver");
  FUZZ_CHECK(diver);
  if (a.has_track && a.track.valid())
    ExpectTrack(diver, a.track);
  else
    FUZZ_CHECK(diver->type == Type::kNull);
  // Several divers: every valid one listed, in order; one or none: no list.
  const JsonValue *divers = v.Find("divers");
  if (a.tracks.size() > 1) {
    FUZZ_CHECK(divers && divers->type == Type::kArray);
    size_t listed = 0;
    for (const TrackOutput &t : a.tracks) {
      if (!t.valid())
        continue;
      FUZZ_CHECK(listed < divers->items.size());
      ExpectTrack(&divers->items[listed++], t);
    }
    FUZZ_CHECK(listed == divers->items.size());
  } else {
    FUZZ_CHECK(!divers);
  }

  const JsonValue *gait = v.Find("gait");
  FUZZ_CHECK(gait && gait->type == Type::kArray && gait->items.size() == a.gait.size());
  for (size_t i = 0; i < a.gait.size(); ++i) {
    ExpectBox(&gait->items[i], a.gait[i].box);
    ExpectDouble(gait->items[i].Find("score"), a.gait[i].score);
    ExpectDouble(gait->items[i].Find("frequency"), a.gait[i].frequency);
    ExpectString(gait->items[i].Find("kind"), GaitKindName(a.gait[i].kind));
  }
  const JsonValue *blobs = v.Find("blobs");
  FUZZ_CHECK(blobs && blobs->type == Type::kArray && blobs->items.size() == a.blobs.size());
  for (size_t i = 0; i < a.blobs.size(); ++i) {
    ExpectBox(&blobs->items[i], a.blobs[i].box);
    ExpectUint(blobs->items[i].Find("area"), a.blobs[i].area);
  }

  const JsonValue *command = v.Find("command");
  FUZZ_CHECK(command && command->type == Type::kObject);
  ExpectDouble(command->Find("yaw"), r.command.yaw);
  ExpectDouble(command->Find("pitch"), r.command.pitch);
  ExpectDouble(command->Find("surge"), r.command.surge);
  ExpectBool(command->Find("valid"), r.command.valid);
  ExpectString(v.Find("state"), a.has_track ? TrackStateName(a.track.state) : nullptr);
  ExpectString(v.Find("failsafe"), r.failsafe);

  const JsonValue *truth = v.Find("truth");
  FUZZ_CHECK(truth);
  if (a.has_truth) {
    ExpectBool(truth->Find("visible"), a.truth.visible);
    ExpectBool(truth->Find("kicking"), a.truth.kicking);
    ExpectBox(truth->Find("diver"), a.truth.diver);
    ExpectBox(truth->Find("fins"), a.truth.fins);
  } else {
    FUZZ_CHECK(truth->type == Type::kNull);
  }
}

// Checks one packet's framing against what was sent; returns the payload length on the wire.
size_t CheckPacket(const std::vector<uint8_t> &packet, size_t n, uint8_t sequence, uint8_t sysid,
                   uint8_t compid, uint32_t msgid, uint8_t crc_extra, const uint8_t *payload,
                   size_t length) {
  using namespace mavlink;
  FUZZ_CHECK(n >= kHeaderLength + kChecksumLength && n <= kMaxPacketLength);
  const size_t wire = packet[1];
  FUZZ_CHECK(n == kHeaderLength + wire + kChecksumLength);
  FUZZ_CHECK(packet[0] == kStxV2 && packet[2] == 0 && packet[3] == 0);
  FUZZ_CHECK(packet[4] == sequence && packet[5] == sysid && packet[6] == compid);
  FUZZ_CHECK((packet[7] | (packet[8] << 8) | (packet[9] << 16)) == int(msgid & 0xFFFFFF));
  // Trailing zeros trimmed (the first byte kept), nothing else changed.
  const size_t sent = std::min<size_t>(length, 255);
  FUZZ_CHECK(wire <= sent && (sent == 0 || wire >= 1));
  for (size_t i = 0; i < sent; ++i)
    FUZZ_CHECK((i < wire ? packet[kHeaderLength + i] : 0) == payload[i]);
  uint16_t crc = Crc16(packet.data() + 1, kHeaderLength - 1 + wire);
  crc = Crc16Accumulate(crc_extra, crc);
  FUZZ_CHECK(packet[kHeaderLength + wire] == (crc & 0xFF));
  FUZZ_CHECK(packet[kHeaderLength + wire + 1] == (crc >> 8));
  return wire;
}

void FuzzMavlink(FuzzInput &in) {
  using namespace mavlink;
  const uint8_t sysid = in.Byte(), compid = in.Byte();
  Encoder encoder(sysid, compid);
  // Exactly the documented size: a sanitizer sees any write past a maximal packet.
  std::vector<uint8_t> packet(kMaxPacketLength);
  const int messages = in.Byte() % 8 + 1;
  for (int i = 0; i < messages; ++i) {
    const uint8_t sequence = encoder.next_sequence();
    switch (in.Byte() % 3) {
      case 0: {
        const ManualControl m = ArduSubManualControl(in.MostlyIn(-2, 2), in.MostlyIn(-2, 2),
                                                     in.MostlyIn(-2, 2), in.Byte());
        FUZZ_CHECK(m.x >= -1000 && m.x <= 1000 && m.r >= -1000 && m.r <= 1000);
        FUZZ_CHECK(m.z >= 0 && m.z <= 1000 && m.y == 0 && m.buttons == 0);
        const size_t n = encoder.EncodeManualControl(m, packet.data());
        const uint8_t payload[kManualControlLength] = {uint8_t(m.x),
                                                       uint8_t(uint16_t(m.x) >> 8),
                                                       uint8_t(m.y),
                                                       uint8_t(uint16_t(m.y) >> 8),
                                                       uint8_t(m.z),
                                                       uint8_t(uint16_t(m.z) >> 8),
                                                       uint8_t(m.r),
                                                       uint8_t(uint16_t(m.r) >> 8),
                                                       uint8_t(m.buttons),
                                                       uint8_t(m.buttons >> 8),
                                                       m.target};
        CheckPacket(packet, n, sequence, sysid, compid, kManualControlId, kManualControlCrcExtra,
                    payload, sizeof(payload));
        break;
      }
      case 1: {
        Heartbeat h;
        h.custom_mode = in.U32();
        h.type = in.Byte();
        h.base_mode = in.Byte();
        const size_t n = encoder.EncodeHeartbeat(h, packet.data());
        const uint8_t payload[kHeartbeatLength] = {uint8_t(h.custom_mode),
                                                   uint8_t(h.custom_mode >> 8),
                                                   uint8_t(h.custom_mode >> 16),
                                                   uint8_t(h.custom_mode >> 24),
                                                   h.type,
                                                   h.autopilot,
                                                   h.base_mode,
                                                   h.system_status,
                                                   h.mavlink_version};
        CheckPacket(packet, n, sequence, sysid, compid, kHeartbeatId, kHeartbeatCrcExtra, payload,
                    sizeof(payload));
        break;
      }
      default: {
        const uint32_t msgid = in.U32() & 0xFFFFFF;
        const uint8_t crc_extra = in.Byte();
        std::vector<uint8_t> payload(in.Byte() % 2 ? in.Byte() : in.IntIn(0, 300));
        in.Fill(payload.data(), payload.size());
        const size_t n =
            encoder.Frame(msgid, crc_extra, payload.data(), payload.size(), packet.data());
        CheckPacket(packet, n, sequence, sysid, compid, msgid, crc_extra, payload.data(),
                    payload.size());
        break;
      }
    }
    FUZZ_CHECK(encoder.next_sequence() == uint8_t(sequence + 1));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
  FuzzInput in(data, size);
  TrackRecordWriter writer;  // one writer reused: lines must not leak into each other
  const int records = in.Byte() % 4 + 1;
  for (int i = 0; i < records; ++i)
    FuzzRecord(in, writer);
  FuzzMavlink(in);
  return 0;
}
