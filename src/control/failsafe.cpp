#include "control/failsafe.h"

#include <algorithm>

namespace divertrack {

bool Periodic::Fire(MonotonicNs now) {
  if (now < next_)
    return false;
  next_ = now + period_;
  return true;
}

void StallFailsafe::Reset() {
  armed_ = false;
  stalled_ = false;
}

bool StallFailsafe::OnBuffer(MonotonicNs now) {
  armed_ = true;
  last_buffer_ = now;
  const bool resumed = stalled_;
  stalled_ = false;
  return resumed;
}

void StallFailsafe::Disarm() {
  armed_ = false;
  stalled_ = false;
}

StallFailsafe::Action StallFailsafe::Poll(MonotonicNs now, uint32_t timeout_ms) {
  if (timeout_ms > 0 && armed_ && !stalled_ && now - last_buffer_ >= timeout_ms * kNsPerMs) {
    stalled_ = true;
    repeat_.Start(now);
    repeat_.Fire(now);
    return Action::kEnter;
  }
  if (stalled_ && repeat_.Fire(now))
    return Action::kRepeat;
  return Action::kNone;
}

MonotonicNs StallFailsafe::NextDeadline(MonotonicNs limit, uint32_t timeout_ms) const {
  if (timeout_ms > 0 && armed_ && !stalled_)
    limit = std::min(limit, last_buffer_ + timeout_ms * kNsPerMs);
  if (stalled_)
    limit = std::min(limit, repeat_.next());
  return limit;
}

LostLatch::Change LostLatch::Update(bool following, bool lost) {
  if (following) {
    if (!latched_)
      return Change::kNone;
    latched_ = false;
    return Change::kCleared;
  }
  if (!lost || latched_)
    return Change::kNone;
  latched_ = true;
  return Change::kEntered;
}

}  // namespace divertrack
