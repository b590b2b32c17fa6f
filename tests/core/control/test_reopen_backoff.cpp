// The UDP reopen policy on a fake clock: reopen after 10 consecutive send errors (or at once
// for a name), attempts spaced by a delay that grows, caps and resets on success, and the
// rate limits of the warnings.
#include <gtest/gtest.h>

#include "control/reopen_backoff.h"

using divertrack::kNsPerMs;
using divertrack::kNsPerSecond;
using divertrack::MonotonicNs;
using divertrack::ReopenBackoff;

namespace {

constexpr MonotonicNs kStart = 987654321000;

void FailSends(ReopenBackoff *b, MonotonicNs now, unsigned n) {
  for (unsigned i = 0; i < n; ++i)
    b->OnSendFailed(now);
}

}  // namespace

TEST(ReopenBackoff, AHostNameIsResolvedAtOnce) {
  ReopenBackoff b;
  b.Reset(kStart, true);
  EXPECT_TRUE(b.Due(kStart));
  b.Reset(kStart, false);
  EXPECT_FALSE(b.Due(kStart + 100 * kNsPerSecond));
}

TEST(ReopenBackoff, ReopensAfterTenConsecutiveErrors) {
  ReopenBackoff b;
  b.Reset(kStart, false);
  FailSends(&b, kStart, ReopenBackoff::kReopenAfterErrors - 1);
  EXPECT_EQ(b.OnSendSucceeded(), ReopenBackoff::kReopenAfterErrors - 1);
  FailSends(&b, kStart, ReopenBackoff::kReopenAfterErrors - 1);
  EXPECT_FALSE(b.reopen_wanted());  // a success in between restarted the count
  b.OnSendFailed(kStart + 5);
  EXPECT_TRUE(b.reopen_wanted());
  EXPECT_FALSE(b.Due(kStart + 4));
  EXPECT_TRUE(b.Due(kStart + 5));  // the first attempt is not delayed
  EXPECT_EQ(b.total_errors(), 2 * ReopenBackoff::kReopenAfterErrors - 1);
}

TEST(ReopenBackoff, DelayGrowsAndCaps) {
  ReopenBackoff b;
  b.Reset(kStart, true);
  const MonotonicNs expected[] = {250 * kNsPerMs,  500 * kNsPerMs,  1000 * kNsPerMs,
                                  2000 * kNsPerMs, 2000 * kNsPerMs, 2000 * kNsPerMs};
  MonotonicNs now = kStart;
  for (const MonotonicNs delay : expected) {
    ASSERT_TRUE(b.Due(now));
    b.OnAttempt(now, false);
    EXPECT_FALSE(b.Due(now + delay - 1)) << delay;
    EXPECT_TRUE(b.Due(now + delay)) << delay;
    EXPECT_EQ(b.NextDeadline(now + 100 * kNsPerSecond), now + delay);
    now += delay + 7;  // the attempt may end a little late: the delay counts from its end
  }
  EXPECT_EQ(b.delay(), ReopenBackoff::kMaxDelayNs);
}

TEST(ReopenBackoff, SuccessResetsTheDelay) {
  ReopenBackoff b;
  b.Reset(kStart, true);
  b.OnAttempt(kStart, false);
  b.OnAttempt(kStart + kNsPerSecond, false);
  b.OnAttempt(kStart + 2 * kNsPerSecond, false);
  EXPECT_GT(b.delay(), ReopenBackoff::kFirstDelayNs);
  b.OnAttempt(kStart + 3 * kNsPerSecond, true);
  EXPECT_FALSE(b.reopen_wanted());
  EXPECT_EQ(b.NextDeadline(kStart + 42), kStart + 42);
  EXPECT_EQ(b.delay(), ReopenBackoff::kFirstDelayNs);
  // The next series starts afresh: at once, then after the first delay.
  const MonotonicNs later = kStart + 10 * kNsPerSecond;
  FailSends(&b, later, ReopenBackoff::kReopenAfterErrors);
  EXPECT_TRUE(b.Due(later));
  b.OnAttempt(later, false);
  EXPECT_FALSE(b.Due(later + ReopenBackoff::kFirstDelayNs - 1));
  EXPECT_TRUE(b.Due(later + ReopenBackoff::kFirstDelayNs));
}

TEST(ReopenBackoff, AFailedAttemptIsWarnedOncePerSeries) {
  ReopenBackoff b;
  b.Reset(kStart, true);
  EXPECT_TRUE(b.OnAttempt(kStart, false));
  EXPECT_FALSE(b.OnAttempt(kStart + kNsPerSecond, false));
  EXPECT_FALSE(b.OnAttempt(kStart + 2 * kNsPerSecond, true));
  FailSends(&b, kStart + 3 * kNsPerSecond, ReopenBackoff::kReopenAfterErrors);
  EXPECT_TRUE(b.OnAttempt(kStart + 3 * kNsPerSecond, false));
}

TEST(ReopenBackoff, SendErrorsAreLoggedAtMostEveryFiveSeconds) {
  ReopenBackoff b;
  b.Reset(kStart, false);
  EXPECT_TRUE(b.OnSendFailed(kStart));
  EXPECT_FALSE(b.OnSendFailed(kStart + 1));
  EXPECT_FALSE(b.OnSendFailed(kStart + ReopenBackoff::kWarningIntervalNs - 1));
  EXPECT_TRUE(b.OnSendFailed(kStart + ReopenBackoff::kWarningIntervalNs));
  EXPECT_FALSE(b.OnSendFailed(kStart + ReopenBackoff::kWarningIntervalNs + 1));
  EXPECT_EQ(b.total_errors(), 5u);
}
