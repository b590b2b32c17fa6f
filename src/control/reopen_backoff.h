// What the control sink does about a failing UDP socket, with the time passed in (monotonic
// nanoseconds) so the rules run on a fake clock in the tests: send errors are counted and
// logged at most every kWarningIntervalNs; kReopenAfterErrors consecutive ones (or a host
// name still to resolve) ask for a reopen; reopen attempts are spaced by a delay that starts
// at kFirstDelayNs, doubles after each failure up to kMaxDelayNs, and resets on success.
#pragma once

#include <cstdint>

#include "control/failsafe.h"

namespace divertrack {

class ReopenBackoff {
 public:
  static constexpr unsigned kReopenAfterErrors = 10;
  static constexpr MonotonicNs kWarningIntervalNs = 5 * kNsPerSecond;
  static constexpr MonotonicNs kFirstDelayNs = 250 * kNsPerMs;
  static constexpr MonotonicNs kMaxDelayNs = 2 * kNsPerSecond;

  // A fresh start; `reopen_now`: the host is a name, to be resolved at once.
  void Reset(MonotonicNs now, bool reopen_now);
  // A send worked: returns after how many consecutive errors (0: none), to be logged.
  unsigned OnSendSucceeded();
  // A send failed: returns true when it should be logged (with total_errors()).
  bool OnSendFailed(MonotonicNs now);

  // A reopen is wanted and its time has come.
  bool Due(MonotonicNs now) const { return reopen_wanted_ && now >= next_attempt_; }
  // An attempt ended at `now`. A success ends the series and resets the delay; a failure
  // schedules the next attempt after the delay, which then doubles. Returns true when a
  // failure should be warned about (the first one since the last success).
  bool OnAttempt(MonotonicNs now, bool opened);
  // The latest time at which Due() must be checked again, given the caller's own `limit`.
  MonotonicNs NextDeadline(MonotonicNs limit) const;

  bool reopen_wanted() const { return reopen_wanted_; }
  MonotonicNs delay() const { return delay_; }
  uint64_t total_errors() const { return total_errors_; }

 private:
  bool reopen_wanted_ = false;
  MonotonicNs next_attempt_ = 0;
  MonotonicNs delay_ = kFirstDelayNs;
  bool warned_failure_ = false;
  uint64_t total_errors_ = 0;
  unsigned consecutive_errors_ = 0;
  bool have_warned_send_ = false;
  MonotonicNs last_send_warning_ = 0;
};

}  // namespace divertrack
