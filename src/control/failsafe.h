// The control sink's failsafe policy, with the time passed in on each call (monotonic
// nanoseconds), so every timing rule runs on a fake clock in the tests: the stall timeout and
// the repeat of neutral commands while it lasts, the lost latch, and a periodic deadline (the
// MAVLink heartbeat, the repeat).
#pragma once

#include <cstdint>

namespace divertrack {

// Monotonic time in nanoseconds (the sink's clock is std::chrono::steady_clock).
using MonotonicNs = int64_t;

constexpr MonotonicNs kNsPerMs = 1000000;
constexpr MonotonicNs kNsPerSecond = 1000000000;

// A deadline that recurs every `period` after it fires.
class Periodic {
 public:
  explicit Periodic(MonotonicNs period) : period_(period) {}
  // Due from `now` on.
  void Start(MonotonicNs now) { next_ = now; }
  // True when the deadline has come, and then schedules the next one a period from now.
  bool Fire(MonotonicNs now);
  MonotonicNs next() const { return next_; }

 private:
  MonotonicNs period_;
  MonotonicNs next_ = 0;
};

// The stall failsafe: after `timeout_ms` without a buffer, neutral commands, repeated every
// kRepeatNs while the stall lasts. Armed by the first buffer (a slow start is no stall),
// disarmed at the end of the stream.
class StallFailsafe {
 public:
  static constexpr MonotonicNs kRepeatNs = 100 * kNsPerMs;

  enum class Action {
    kNone,
    kEnter,   // the stall starts: one neutral line, a datagram, the messages
    kRepeat,  // the stall goes on: another neutral datagram
  };

  // Back to the state of a fresh start: disarmed, no stall.
  void Reset();
  // A buffer arrived: arms the timeout. Returns true when it ends a stall.
  bool OnBuffer(MonotonicNs now);
  // The stream ended on purpose: no stall until the next buffer.
  void Disarm();
  // What the timer thread must do at `now` (timeout_ms 0: never stalls).
  Action Poll(MonotonicNs now, uint32_t timeout_ms);
  // The latest time at which Poll() must run next, given the timer's own wake-up `limit`.
  MonotonicNs NextDeadline(MonotonicNs limit, uint32_t timeout_ms) const;

  bool armed() const { return armed_; }
  bool stalled() const { return stalled_; }

 private:
  bool armed_ = false;
  bool stalled_ = false;
  MonotonicNs last_buffer_ = 0;
  Periodic repeat_{kRepeatNs};
};

// The lost latch: once the track is lost, commands stay neutral with failsafe "lost" until
// the diver is followed again; `searching` after a loss keeps it. Said once on entering and
// once on clearing.
class LostLatch {
 public:
  enum class Change { kNone, kEntered, kCleared };

  // One buffer: `following` when a diver is tracked or coasting, `lost` when the track state
  // is lost.
  Change Update(bool following, bool lost);
  // A new stream or a discontinuity: forget a loss without saying so.
  void Forget() { latched_ = false; }
  bool latched() const { return latched_; }

 private:
  bool latched_ = false;
};

}  // namespace divertrack
