#include "control/reopen_backoff.h"

#include <algorithm>

namespace divertrack {

void ReopenBackoff::Reset(MonotonicNs now, bool reopen_now) {
  *this = ReopenBackoff();
  reopen_wanted_ = reopen_now;
  next_attempt_ = now;
}

unsigned ReopenBackoff::OnSendSucceeded() {
  const unsigned recovered = consecutive_errors_;
  consecutive_errors_ = 0;
  return recovered;
}

bool ReopenBackoff::OnSendFailed(MonotonicNs now) {
  total_errors_++;
  consecutive_errors_++;
  if (consecutive_errors_ >= kReopenAfterErrors && !reopen_wanted_) {
    reopen_wanted_ = true;
    next_attempt_ = now;  // the first attempt of a series is not delayed
  }
  if (have_warned_send_ && now - last_send_warning_ < kWarningIntervalNs)
    return false;
  have_warned_send_ = true;
  last_send_warning_ = now;
  return true;
}

bool ReopenBackoff::OnAttempt(MonotonicNs now, bool opened) {
  if (opened) {
    reopen_wanted_ = false;
    consecutive_errors_ = 0;
    warned_failure_ = false;
    delay_ = kFirstDelayNs;
    return false;
  }
  next_attempt_ = now + delay_;
  delay_ = std::min(2 * delay_, kMaxDelayNs);
  const bool warn = !warned_failure_;
  warned_failure_ = true;
  return warn;
}

MonotonicNs ReopenBackoff::NextDeadline(MonotonicNs limit) const {
  return reopen_wanted_ ? std::min(limit, next_attempt_) : limit;
}

}  // namespace divertrack
