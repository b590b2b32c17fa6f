// The command link: lockstep waits for the command of frame - latency and takes exactly it,
// starves on a timeout and stops waiting until a command comes, flushing wakes a wait; live
// takes the newest.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "scene/command_link.h"

namespace divertrack {
namespace {

using std::chrono::milliseconds;

VehicleCommand Yaw(double yaw) {
  VehicleCommand c;
  c.yaw = yaw;
  c.valid = true;
  return c;
}

TEST(CommandLink, LockstepTakesTheCommandOfFrameMinusLatency) {
  CommandLink link;
  VehicleCommand c;
  // Frames 0..2 at latency 3: no frame has had a command computed yet.
  EXPECT_EQ(link.Await(2, 3, true, milliseconds(1), &c), CommandLink::Wait::kReady);
  EXPECT_FALSE(c.valid);
  for (int f = 0; f < 5; ++f)
    link.Deliver(Yaw(0.1 * f), f);
  EXPECT_EQ(link.Await(6, 3, true, milliseconds(1), &c), CommandLink::Wait::kReady);
  EXPECT_DOUBLE_EQ(c.yaw, 0.3);  // frame 3's, not the newest (frame 4's)
  EXPECT_EQ(link.Await(7, 3, true, milliseconds(1), &c), CommandLink::Wait::kReady);
  EXPECT_DOUBLE_EQ(c.yaw, 0.4);
  EXPECT_EQ(link.Await(7, 3, false, milliseconds(1), &c), CommandLink::Wait::kReady);
  EXPECT_DOUBLE_EQ(c.yaw, 0.4);  // live: the newest
}

TEST(CommandLink, LockstepWaitsForTheCommandFromAnotherThread) {
  CommandLink link;
  std::thread loop([&] {
    std::this_thread::sleep_for(milliseconds(50));
    link.Deliver(Yaw(0.7), 9);
  });
  VehicleCommand c;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(link.Await(10, 1, true, milliseconds(5000), &c), CommandLink::Wait::kReady);
  EXPECT_GE(std::chrono::steady_clock::now() - t0, milliseconds(40));
  EXPECT_DOUBLE_EQ(c.yaw, 0.7);
  loop.join();
}

TEST(CommandLink, AMissingCommandStarvesTheLinkUntilOneComes) {
  CommandLink link;
  link.Deliver(Yaw(0.2), -1);  // unframed: the newest, but not what lockstep waits for
  VehicleCommand c;
  EXPECT_EQ(link.Await(5, 1, true, milliseconds(20), &c), CommandLink::Wait::kTimedOut);
  EXPECT_DOUBLE_EQ(c.yaw, 0.2);
  EXPECT_TRUE(link.starved());
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(link.Await(6, 1, true, milliseconds(5000), &c), CommandLink::Wait::kTimedOut);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, milliseconds(1000)) << "starved: no wait";
  link.Deliver(Yaw(0.5), 6);
  EXPECT_FALSE(link.starved());
  EXPECT_EQ(link.Await(7, 1, true, milliseconds(20), &c), CommandLink::Wait::kReady);
  EXPECT_DOUBLE_EQ(c.yaw, 0.5);
}

TEST(CommandLink, ACommandCarryingARenderedFramesPtsIsThatFrames) {
  CommandLink link;
  for (int f = 0; f < 4; ++f)
    link.Rendered(f, 1000u + 33u * f);
  link.DeliverForPts(Yaw(0.6), true, 1000u + 33u * 2);
  VehicleCommand c;
  EXPECT_EQ(link.Await(3, 1, true, milliseconds(10), &c), CommandLink::Wait::kReady);
  EXPECT_DOUBLE_EQ(c.yaw, 0.6);
  // An unknown pts, or none: on no frame (the newest, never awaited).
  link.DeliverForPts(Yaw(0.8), true, 5);
  link.DeliverForPts(Yaw(0.9), false, 0);
  EXPECT_EQ(link.Await(4, 1, true, milliseconds(10), &c), CommandLink::Wait::kTimedOut);
  EXPECT_DOUBLE_EQ(c.yaw, 0.9);
}

TEST(CommandLink, AFrameTheLoopDroppedTakesTheCommandBeforeIt) {
  CommandLink link;
  for (int f : {0, 1, 3})  // frame 2 never reached the sink (videorate, QoS, a leaky queue)
    link.Deliver(Yaw(0.1 * f), f);
  VehicleCommand c;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(link.Await(5, 3, true, milliseconds(5000), &c), CommandLink::Wait::kReady);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, milliseconds(1000)) << "frame 3 passed it";
  EXPECT_DOUBLE_EQ(c.yaw, 0.1);  // frame 1's: the last before the dropped one
}

TEST(CommandLink, TheWaitCountsDownOnlyWhilePlaying) {
  CommandLink link;
  link.SetPlaying(false);  // prerolled, or paused
  std::thread play([&] {
    std::this_thread::sleep_for(milliseconds(150));
    link.SetPlaying(true);
  });
  VehicleCommand c;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(link.Await(4, 1, true, milliseconds(50), &c), CommandLink::Wait::kTimedOut);
  // 150 ms paused, then the 50 ms countdown: not 50 ms from the call.
  EXPECT_GE(std::chrono::steady_clock::now() - t0, milliseconds(190));
  play.join();
}

TEST(CommandLink, AfterASeekTheFirstFramesHaveNoCommandToWaitFor) {
  CommandLink link;
  link.Reset(150);  // the run now starts at frame 150
  VehicleCommand c;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(link.Await(152, 3, true, milliseconds(5000), &c), CommandLink::Wait::kReady);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, milliseconds(1000));
  EXPECT_FALSE(c.valid);
}

TEST(CommandLink, FlushingWakesAWaitAndResetForgets) {
  CommandLink link;
  std::thread unlock([&] {
    std::this_thread::sleep_for(milliseconds(30));
    link.SetFlushing(true);
  });
  VehicleCommand c;
  EXPECT_EQ(link.Await(3, 1, true, milliseconds(5000), &c), CommandLink::Wait::kFlushing);
  unlock.join();
  link.SetFlushing(false);
  link.Deliver(Yaw(0.3), 2);
  link.Reset();
  EXPECT_EQ(link.Await(3, 1, true, milliseconds(10), &c), CommandLink::Wait::kTimedOut);
  EXPECT_FALSE(c.valid);
  // A frame far beyond the ring's size is not confused with an old one in its slot.
  link.Deliver(Yaw(0.9), 1);
  EXPECT_EQ(link.Await(258, 1, true, milliseconds(10), &c), CommandLink::Wait::kTimedOut);
}

}  // namespace
}  // namespace divertrack
