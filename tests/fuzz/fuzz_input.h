// Turns a fuzzer's bytes into the values a target needs. Reading past the end yields zeros,
// so every input, however short, is a complete (if dull) case, and the same bytes always
// decode to the same case: what libFuzzer needs to minimise and replay.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

namespace fuzz {

class FuzzInput {
 public:
  FuzzInput(const uint8_t *data, size_t size) : data_(data), size_(size) {}

  size_t remaining() const { return size_ - pos_; }

  uint8_t Byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  uint16_t U16() { return uint16_t(Byte() | (Byte() << 8)); }
  uint32_t U32() { return uint32_t(U16()) | (uint32_t(U16()) << 16); }
  uint64_t U64() { return uint64_t(U32()) | (uint64_t(U32()) << 32); }
  bool Bool() { return Byte() & 1; }

  // lo..hi inclusive, any 32-bit range.
  int IntIn(int lo, int hi) {
    const uint64_t span = uint64_t(int64_t(hi) - int64_t(lo)) + 1;
    return int(int64_t(lo) + int64_t(U32() % span));
  }
  // lo..hi with 16-bit resolution, endpoints included.
  double DoubleIn(double lo, double hi) { return lo + (hi - lo) * (U16() / 65535.0); }
  // lo..hi spread evenly in log scale (rates, durations over several decades); lo > 0.
  double LogIn(double lo, double hi) { return std::exp(DoubleIn(std::log(lo), std::log(hi))); }
  // Any double bit pattern: NaN, infinities, denormals, -0, huge values.
  double AnyDouble() {
    const uint64_t bits = U64();
    double v;
    std::memcpy(&v, &bits, sizeof(v));
    return v;
  }
  // A double that is often ordinary (lo..hi) and sometimes any bit pattern.
  double MostlyIn(double lo, double hi) {
    return (Byte() & 7) == 0 ? AnyDouble() : DoubleIn(lo, hi);
  }
  // Up to max_length bytes as a string (any byte but NUL, which ends a C string).
  std::string String(size_t max_length) {
    std::string s(Byte() % (max_length + 1), '\0');
    for (char &c : s)
      c = char(Byte() | 1);
    return s;
  }

  // Fills out[0..n) with the unread bytes, repeated when there are fewer than n (zeros when
  // none are left). Consumes at most n bytes.
  void Fill(uint8_t *out, size_t n) {
    if (n == 0)
      return;  // out may be null (an empty vector's data())
    const size_t available = remaining();
    if (available == 0) {
      std::memset(out, 0, n);
      return;
    }
    const uint8_t *src = data_ + pos_;
    for (size_t i = 0; i < n; ++i)
      out[i] = src[i % available];
    pos_ += std::min(n, available);
  }

 private:
  const uint8_t *data_;
  size_t size_;
  size_t pos_ = 0;
};

}  // namespace fuzz
