// The control sink's failsafe rules on a fake clock: the stall timeout fires exactly after the
// configured time, neutral commands repeat every 100 ms while it lasts, and the lost latch
// holds through `searching` and clears on re-acquisition (docs/elements/divercontrolsink.md,
// "Failsafe").
#include <gtest/gtest.h>

#include "control/failsafe.h"

using divertrack::kNsPerMs;
using divertrack::LostLatch;
using divertrack::MonotonicNs;
using divertrack::Periodic;
using divertrack::StallFailsafe;
using Action = StallFailsafe::Action;

namespace {

constexpr MonotonicNs kStart = 1234567890123;  // an arbitrary monotonic origin
constexpr uint32_t kTimeoutMs = 500;
constexpr MonotonicNs kTimeoutNs = kTimeoutMs * kNsPerMs;

}  // namespace

TEST(StallFailsafe, FiresExactlyAtTheTimeoutAndNotBefore) {
  StallFailsafe stall;
  stall.OnBuffer(kStart);
  EXPECT_EQ(stall.Poll(kStart, kTimeoutMs), Action::kNone);
  EXPECT_EQ(stall.Poll(kStart + kTimeoutNs - 1, kTimeoutMs), Action::kNone);
  EXPECT_FALSE(stall.stalled());
  EXPECT_EQ(stall.Poll(kStart + kTimeoutNs, kTimeoutMs), Action::kEnter);
  EXPECT_TRUE(stall.stalled());
}

TEST(StallFailsafe, EachBufferRestartsTheCount) {
  StallFailsafe stall;
  stall.OnBuffer(kStart);
  EXPECT_FALSE(stall.OnBuffer(kStart + 400 * kNsPerMs));
  EXPECT_EQ(stall.Poll(kStart + kTimeoutNs, kTimeoutMs), Action::kNone);
  EXPECT_EQ(stall.Poll(kStart + 400 * kNsPerMs + kTimeoutNs - 1, kTimeoutMs), Action::kNone);
  EXPECT_EQ(stall.Poll(kStart + 400 * kNsPerMs + kTimeoutNs, kTimeoutMs), Action::kEnter);
}

TEST(StallFailsafe, ArmsAtTheFirstBufferAndDisarmsAtTheEnd) {
  StallFailsafe stall;
  EXPECT_EQ(stall.Poll(kStart + 100 * kTimeoutNs, kTimeoutMs), Action::kNone);  // slow start-up
  EXPECT_FALSE(stall.armed());
  stall.OnBuffer(kStart);
  EXPECT_TRUE(stall.armed());
  stall.Disarm();  // EOS
  EXPECT_EQ(stall.Poll(kStart + 100 * kTimeoutNs, kTimeoutMs), Action::kNone);
  stall.OnBuffer(kStart + 200 * kTimeoutNs);
  EXPECT_EQ(stall.Poll(kStart + 201 * kTimeoutNs, kTimeoutMs), Action::kEnter);
  stall.Reset();
  EXPECT_FALSE(stall.armed());
  EXPECT_FALSE(stall.stalled());
}

TEST(StallFailsafe, ZeroTimeoutNeverFires) {
  StallFailsafe stall;
  stall.OnBuffer(kStart);
  EXPECT_EQ(stall.Poll(kStart + 1000 * kTimeoutNs, 0), Action::kNone);
  EXPECT_EQ(stall.NextDeadline(kStart + 7, 0), kStart + 7);
}

TEST(StallFailsafe, UsesTheTimeoutOfEachPoll) {
  // `timeout` may change while PLAYING: the current value counts from the last buffer.
  StallFailsafe stall;
  stall.OnBuffer(kStart);
  EXPECT_EQ(stall.Poll(kStart + 600 * kNsPerMs, 1000), Action::kNone);
  EXPECT_EQ(stall.Poll(kStart + 600 * kNsPerMs, 500), Action::kEnter);
}

TEST(StallFailsafe, RepeatsEvery100msWhileStalledAndClearsOnABuffer) {
  StallFailsafe stall;
  stall.OnBuffer(kStart);
  const MonotonicNs entered = kStart + kTimeoutNs;
  ASSERT_EQ(stall.Poll(entered, kTimeoutMs), Action::kEnter);
  EXPECT_EQ(stall.Poll(entered + StallFailsafe::kRepeatNs - 1, kTimeoutMs), Action::kNone);
  EXPECT_EQ(stall.Poll(entered + StallFailsafe::kRepeatNs, kTimeoutMs), Action::kRepeat);
  EXPECT_EQ(stall.Poll(entered + StallFailsafe::kRepeatNs + 50 * kNsPerMs, kTimeoutMs),
            Action::kNone);
  EXPECT_EQ(stall.Poll(entered + 2 * StallFailsafe::kRepeatNs, kTimeoutMs), Action::kRepeat);
  // The stall is entered once, however long it lasts.
  EXPECT_EQ(stall.Poll(entered + 20 * kTimeoutNs, kTimeoutMs), Action::kRepeat);
  EXPECT_TRUE(stall.OnBuffer(entered + 21 * kTimeoutNs));  // cleared, said once
  EXPECT_FALSE(stall.stalled());
  EXPECT_FALSE(stall.OnBuffer(entered + 21 * kTimeoutNs + 1));
  EXPECT_EQ(stall.Poll(entered + 21 * kTimeoutNs + 2, kTimeoutMs), Action::kNone);
}

TEST(StallFailsafe, NextDeadlineIsTheTimeoutOrTheRepeat) {
  StallFailsafe stall;
  const MonotonicNs far = kStart + 100 * kTimeoutNs;
  EXPECT_EQ(stall.NextDeadline(far, kTimeoutMs), far);  // not armed
  stall.OnBuffer(kStart);
  EXPECT_EQ(stall.NextDeadline(far, kTimeoutMs), kStart + kTimeoutNs);
  EXPECT_EQ(stall.NextDeadline(kStart + 1, kTimeoutMs), kStart + 1);
  ASSERT_EQ(stall.Poll(kStart + kTimeoutNs, kTimeoutMs), Action::kEnter);
  EXPECT_EQ(stall.NextDeadline(far, kTimeoutMs), kStart + kTimeoutNs + StallFailsafe::kRepeatNs);
}

TEST(Periodic, FiresOncePerPeriod) {
  Periodic heartbeat(1000 * kNsPerMs);
  heartbeat.Start(kStart);
  EXPECT_TRUE(heartbeat.Fire(kStart));  // due at once
  EXPECT_FALSE(heartbeat.Fire(kStart));
  EXPECT_EQ(heartbeat.next(), kStart + 1000 * kNsPerMs);
  EXPECT_FALSE(heartbeat.Fire(kStart + 1000 * kNsPerMs - 1));
  EXPECT_TRUE(heartbeat.Fire(kStart + 1000 * kNsPerMs + 30));
  // The next period counts from when it fired.
  EXPECT_EQ(heartbeat.next(), kStart + 2000 * kNsPerMs + 30);
}

TEST(LostLatch, HoldsThroughSearchingAndClearsOnReacquisition) {
  LostLatch latch;
  using Change = LostLatch::Change;
  EXPECT_EQ(latch.Update(true, false), Change::kNone);  // tracking
  EXPECT_EQ(latch.Update(false, true), Change::kEntered);
  EXPECT_TRUE(latch.latched());
  EXPECT_EQ(latch.Update(false, true), Change::kNone);   // said once
  EXPECT_EQ(latch.Update(false, false), Change::kNone);  // searching keeps it
  EXPECT_TRUE(latch.latched());
  EXPECT_EQ(latch.Update(true, false), Change::kCleared);  // tracked (or coasting) again
  EXPECT_FALSE(latch.latched());
  EXPECT_EQ(latch.Update(true, false), Change::kNone);
}

TEST(LostLatch, SearchingWithoutALossIsNoFailsafe) {
  LostLatch latch;
  EXPECT_EQ(latch.Update(false, false), LostLatch::Change::kNone);
  EXPECT_FALSE(latch.latched());
}

TEST(LostLatch, ForgetReleasesSilently) {
  LostLatch latch;
  latch.Update(false, true);
  latch.Forget();  // a new stream, a discontinuity
  EXPECT_FALSE(latch.latched());
  EXPECT_EQ(latch.Update(true, false), LostLatch::Change::kNone);
}
