#include "control/command_datagram.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstring>
#include <string_view>

namespace divertrack {

namespace mavlink {

namespace {

constexpr uint8_t kStxV1 = 0xFE;
constexpr size_t kV1HeaderLength = 6;  // STX, len, seq, sysid, compid, msgid
constexpr uint8_t kSignedFlag = 0x01;  // v2 incompat_flags: a 13-byte signature follows
constexpr size_t kSignatureLength = 13;

int16_t I16(const uint8_t *p) {
  return int16_t(uint16_t(p[0] | (p[1] << 8)));
}

}  // namespace

bool DecodeManualControl(const uint8_t *data, size_t size, ManualControl *out) {
  bool found = false;
  size_t at = 0;
  while (at < size) {
    const uint8_t stx = data[at];
    if (stx != kStxV2 && stx != kStxV1) {
      ++at;  // not a packet start: resynchronise on the next byte
      continue;
    }
    const bool v2 = stx == kStxV2;
    const size_t header = v2 ? kHeaderLength : kV1HeaderLength;
    if (at + header > size) {
      ++at;  // too short for a header: a stray start byte, or a cut packet
      continue;
    }
    const size_t length = data[at + 1];
    const size_t signature = v2 && (data[at + 2] & kSignedFlag) ? kSignatureLength : 0;
    const size_t total = header + length + kChecksumLength + signature;
    if (at + total > size) {
      ++at;  // runs past the end: a stray start byte (a real packet may follow)
      continue;
    }
    const uint32_t msgid =
        v2 ? uint32_t(data[at + 7]) | (uint32_t(data[at + 8]) << 8) | (uint32_t(data[at + 9]) << 16)
           : data[at + 5];
    if (msgid == kManualControlId) {
      uint16_t crc = Crc16(data + at + 1, header - 1 + length);
      crc = Crc16Accumulate(kManualControlCrcExtra, crc);
      const uint8_t *sum = data + at + header + length;
      if (crc == uint16_t(sum[0] | (sum[1] << 8))) {
        // v2 drops the payload's trailing zeros: put them back.
        uint8_t p[kManualControlLength] = {};
        std::memcpy(p, data + at + header, std::min(length, kManualControlLength));
        out->x = I16(p + 0);
        out->y = I16(p + 2);
        out->z = I16(p + 4);
        out->r = I16(p + 6);
        out->buttons = uint16_t(p[8] | (p[9] << 8));
        out->target = p[10];
        found = true;
        at += total;
        continue;
      }
      ++at;  // a bad checksum: this was not a packet start after all
      continue;
    }
    // Another message, or a stray start byte: its CRC_EXTRA is not ours to know, so its
    // claimed length cannot be trusted to skip by; go on a byte at a time.
    ++at;
  }
  return found;
}

}  // namespace mavlink

namespace {

// A small JSON reader for one datagram: it walks any value, keeping the command's fields.
class JsonReader {
 public:
  JsonReader(const char *data, size_t size) : text_(data, size) {}

  bool ReadTop(RecordCommand *out) {
    SkipSpace();
    if (!ReadObject(0, false))
      return false;
    SkipSpace();
    if (at_ != text_.size())
      return false;
    const Fields &f = command_.found ? command_ : top_;
    if (!f.yaw || !f.pitch || !f.surge)
      return false;
    out->yaw = f.values[0];
    out->pitch = f.values[1];
    out->surge = f.values[2];
    out->valid = f.has_valid ? f.valid : true;
    return true;
  }

 private:
  static constexpr int kMaxDepth = 16;
  struct Fields {
    bool found = false, yaw = false, pitch = false, surge = false, has_valid = false;
    bool valid = true;
    double values[3] = {0, 0, 0};
  };

  void SkipSpace() {
    while (at_ < text_.size() &&
           (text_[at_] == ' ' || text_[at_] == '\t' || text_[at_] == '\n' || text_[at_] == '\r'))
      ++at_;
  }
  bool Consume(char c) {
    SkipSpace();
    if (at_ < text_.size() && text_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }
  // A string by RFC 8259: no raw control characters, only the defined escapes. Keys are
  // compared as written (no key we look for has an escape).
  bool ReadString(std::string_view *s) {
    SkipSpace();
    if (at_ >= text_.size() || text_[at_] != '"')
      return false;
    const size_t start = ++at_;
    while (at_ < text_.size() && text_[at_] != '"') {
      const unsigned char c = static_cast<unsigned char>(text_[at_++]);
      if (c < 0x20)
        return false;
      if (c != '\\')
        continue;
      if (at_ >= text_.size())
        return false;
      const char e = text_[at_++];
      if (e == 'u') {
        for (int i = 0; i < 4; ++i, ++at_)
          if (at_ >= text_.size() || !std::isxdigit(static_cast<unsigned char>(text_[at_])))
            return false;
      } else if (!std::strchr("\"\\/bfnrt", e) || e == '\0') {
        return false;
      }
    }
    if (at_ >= text_.size())
      return false;
    *s = text_.substr(start, at_ - start);
    ++at_;
    return true;
  }
  // A number by RFC 8259's grammar (from_chars alone would take ".5", "1." or "inf").
  bool ReadNumber(double *v) {
    SkipSpace();
    const size_t start = at_;
    auto digits = [&]() {
      const size_t from = at_;
      while (at_ < text_.size() && text_[at_] >= '0' && text_[at_] <= '9')
        ++at_;
      return at_ - from;
    };
    if (at_ < text_.size() && text_[at_] == '-')
      ++at_;
    if (at_ < text_.size() && text_[at_] == '0')
      ++at_;
    else if (digits() == 0)
      return false;
    if (at_ < text_.size() && text_[at_] == '.') {
      ++at_;
      if (digits() == 0)
        return false;
    }
    if (at_ < text_.size() && (text_[at_] == 'e' || text_[at_] == 'E')) {
      ++at_;
      if (at_ < text_.size() && (text_[at_] == '+' || text_[at_] == '-'))
        ++at_;
      if (digits() == 0)
        return false;
    }
    const char *first = text_.data() + start, *last = text_.data() + at_;
    const auto r = std::from_chars(first, last, *v);
    return r.ec == std::errc() && r.ptr == last && std::isfinite(*v);
  }
  bool ReadLiteral(const char *word) {
    const size_t n = std::strlen(word);
    if (text_.substr(at_, n) != word)
      return false;
    at_ += n;
    return true;
  }
  // Any value; where `fields` is given and the value is a number or boolean, it is stored
  // under `key`.
  bool ReadValue(int depth, Fields *fields, std::string_view key) {
    SkipSpace();
    if (at_ >= text_.size() || depth > kMaxDepth)
      return false;
    const char c = text_[at_];
    if (c == '{')
      return ReadObject(depth + 1, depth == 0 && key == "command");
    if (c == '[') {
      ++at_;
      if (Consume(']'))
        return true;
      do {
        if (!ReadValue(depth + 1, nullptr, {}))
          return false;
      } while (Consume(','));
      return Consume(']');
    }
    if (c == '"') {
      std::string_view s;
      return ReadString(&s);
    }
    if (c == 't' || c == 'f') {
      const bool v = c == 't';
      if (!ReadLiteral(v ? "true" : "false"))
        return false;
      if (fields && key == "valid") {
        fields->has_valid = true;
        fields->valid = v;
      }
      return true;
    }
    if (c == 'n')
      return ReadLiteral("null");
    double v;
    if (!ReadNumber(&v))
      return false;
    if (fields) {
      const char *names[3] = {"yaw", "pitch", "surge"};
      bool *seen[3] = {&fields->yaw, &fields->pitch, &fields->surge};
      for (int i = 0; i < 3; ++i)
        if (key == names[i]) {
          fields->values[i] = v;
          *seen[i] = true;
        }
    }
    return true;
  }
  // An object: the top level's fields go to top_, the top-level "command" object's to
  // command_, deeper ones nowhere.
  bool ReadObject(int depth, bool is_command) {
    if (!Consume('{'))
      return false;
    Fields *fields = depth == 0 ? &top_ : is_command ? &command_ : nullptr;
    if (is_command)
      command_.found = true;
    if (Consume('}'))
      return true;
    do {
      std::string_view key;
      if (!ReadString(&key) || !Consume(':') || !ReadValue(depth, fields, key))
        return false;
    } while (Consume(','));
    return Consume('}');
  }

  std::string_view text_;
  size_t at_ = 0;
  Fields top_, command_;
};

double Clamped(double v) {
  return std::clamp(v, -1.0, 1.0);
}

}  // namespace

bool ParseCommandJson(const char *data, size_t size, RecordCommand *out) {
  RecordCommand c;
  if (!JsonReader(data, size).ReadTop(&c))
    return false;
  *out = c;
  return true;
}

bool DecodeCommandDatagram(const uint8_t *data, size_t size, RecordCommand *out) {
  size_t first = 0;
  while (first < size &&
         (data[first] == ' ' || data[first] == '\t' || data[first] == '\n' || data[first] == '\r'))
    ++first;
  if (first >= size)
    return false;
  RecordCommand c;
  if (data[first] == '{') {
    if (!ParseCommandJson(reinterpret_cast<const char *>(data), size, &c))
      return false;
  } else {
    mavlink::ManualControl m;
    if (!mavlink::DecodeManualControl(data, size, &m))
      return false;
    c.surge = m.x / 1000.0;
    c.pitch = (m.z - 500) / 500.0;
    c.yaw = m.r / 1000.0;
    c.valid = true;
  }
  c.yaw = Clamped(c.yaw);
  c.pitch = Clamped(c.pitch);
  c.surge = Clamped(c.surge);
  *out = c;
  return true;
}

}  // namespace divertrack
