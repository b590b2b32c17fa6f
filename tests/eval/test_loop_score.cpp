// The loop's score on frames built by hand: losses and re-acquisitions (timed from the diver's
// latest return to view), identity switches (an id change across any gap, a stay on the buddy,
// counted once), commands acted on without a track, and the centring quantiles.
#include <gtest/gtest.h>

#include <vector>

#include "loop_score.h"

using divertrack_eval::LoopFrame;
using divertrack_eval::LoopScore;
using divertrack_eval::ScoreLoop;

namespace {

constexpr double kFps = 30.0;

// What happens in [from, to) seconds.
struct Span {
  double from, to;
  bool in_view, followed, on_diver, on_buddy;
  unsigned id;
};

std::vector<LoopFrame> Frames(double seconds, const std::vector<Span> &spans) {
  std::vector<LoopFrame> frames;
  for (int i = 0; i < int(seconds * kFps); ++i) {
    LoopFrame f;
    f.t = i / kFps;
    f.in_view = true;
    f.followed = f.on_diver = true;
    f.id = 1;
    f.ex = 0.1;
    f.size = 0.35;
    f.command_valid = true;
    f.yaw = 0.1;
    for (const Span &s : spans)
      if (f.t >= s.from - 1e-9 && f.t < s.to - 1e-9) {
        f.in_view = s.in_view;
        f.followed = s.followed;
        f.on_diver = s.on_diver;
        f.on_buddy = s.on_buddy;
        f.id = s.id;
        f.command_valid = s.followed;
      }
    frames.push_back(f);
  }
  return frames;
}

}  // namespace

TEST(LoopScore, AFollowedDiverScoresNoEvents) {
  const LoopScore s = ScoreLoop(Frames(10, {}), 0.35);
  EXPECT_EQ(s.frames, 300);
  EXPECT_DOUBLE_EQ(s.in_view, 1.0);
  EXPECT_DOUBLE_EQ(s.followed, 1.0);
  EXPECT_NEAR(s.centring_median, 0.1, 1e-12);
  EXPECT_NEAR(s.range_median, 0.0, 1e-12);
  EXPECT_EQ(s.losses + s.reacquisitions + s.not_reacquired + s.id_switches + s.unsafe_commands, 0);
}

TEST(LoopScore, ADiverFarAwayIsNotInView) {
  std::vector<LoopFrame> frames = Frames(10, {{5, 10, true, false, false, false, 1}});
  for (LoopFrame &f : frames)
    if (f.t >= 5.0)
      f.size = 0.35 / 3.5;  // 3.5 times the set distance: a speck in the frame
  const LoopScore s = ScoreLoop(frames, 0.35);
  EXPECT_NEAR(s.in_view, 0.5, 0.01);
  EXPECT_EQ(s.losses, 1);
  EXPECT_EQ(s.not_reacquired, 1);
}

TEST(LoopScore, ALossInViewIsTimedFromTheLoss) {
  // The track gone for 1 s while the diver stays in view: one loss, re-acquired after 1 s.
  const LoopScore s = ScoreLoop(Frames(10, {{4, 5, true, false, false, false, 1}}), 0.35);
  EXPECT_EQ(s.losses, 1);
  EXPECT_EQ(s.reacquisitions, 1);
  EXPECT_EQ(s.not_reacquired, 0);
  EXPECT_NEAR(s.reacquire_max, 1.0, 0.05);
  EXPECT_EQ(s.id_switches, 0);
}

TEST(LoopScore, ALossBehindARockIsTimedFromTheDiversLatestReturn) {
  // Lost in view at 4 s, hidden behind a rock from 4.2 to 7.2 s, the track back at 7.7 s.
  const LoopScore s = ScoreLoop(Frames(10, {{4, 4.2, true, false, false, false, 1},
                                            {4.2, 7.2, false, false, false, false, 1},
                                            {7.2, 7.7, true, false, false, false, 1}}),
                                0.35);
  EXPECT_EQ(s.losses, 1);
  EXPECT_EQ(s.reacquisitions, 1);
  EXPECT_NEAR(s.reacquire_max, 0.5, 0.05);
}

TEST(LoopScore, AShortGapIsNoLossButANewIdIsASwitch) {
  const LoopScore same = ScoreLoop(Frames(10, {{4, 4.2, true, false, false, false, 1}}), 0.35);
  EXPECT_EQ(same.losses, 0);
  EXPECT_EQ(same.id_switches, 0);
  const LoopScore other = ScoreLoop(
      Frames(10, {{4, 4.2, true, false, false, false, 1}, {4.2, 10, true, true, true, false, 2}}),
      0.35);
  EXPECT_EQ(other.losses, 0);
  EXPECT_EQ(other.id_switches, 1);
}

TEST(LoopScore, AStayOnTheBuddyIsOneSwitchEachWay) {
  // Onto the buddy (another id) for 3 s, then back to the diver (another id again).
  const LoopScore s = ScoreLoop(
      Frames(10, {{4, 7, true, true, false, true, 2}, {7, 10, true, true, true, false, 3}}), 0.35);
  EXPECT_EQ(s.id_switches, 2);
  // The same id drifting onto the buddy for 3 s: one switch, once it has stayed 1 s.
  const LoopScore drift = ScoreLoop(Frames(10, {{4, 7, true, true, false, true, 1}}), 0.35);
  EXPECT_EQ(drift.id_switches, 1);
  const LoopScore brief = ScoreLoop(Frames(10, {{4, 4.5, true, true, false, true, 1}}), 0.35);
  EXPECT_EQ(brief.id_switches, 0);
}

TEST(LoopScore, ReacquiringOnTheBuddyIsNoReacquisition) {
  const LoopScore s = ScoreLoop(
      Frames(10, {{4, 5, true, false, false, false, 1}, {5, 10, true, true, false, true, 2}}),
      0.35);
  EXPECT_EQ(s.losses, 1);
  EXPECT_EQ(s.reacquisitions, 0);
  EXPECT_EQ(s.not_reacquired, 1);
  EXPECT_EQ(s.id_switches, 1);
}

TEST(LoopScore, ACommandActedOnWithoutATrackIsUnsafe) {
  std::vector<LoopFrame> frames = Frames(2, {{1, 2, true, false, false, false, 1}});
  EXPECT_EQ(ScoreLoop(frames, 0.35).unsafe_commands, 0);  // neutral while lost
  frames[40].command_valid = true;
  frames[40].surge = 0.2;
  EXPECT_EQ(ScoreLoop(frames, 0.35).unsafe_commands, 1);
}
