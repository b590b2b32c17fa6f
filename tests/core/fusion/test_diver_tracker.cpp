#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fusion/diver_tracker.h"

using namespace divertrack;

namespace {

constexpr int kW = 720, kH = 480;
constexpr double kFps = 30.0;

// Evidence for one frame, built by hand: what the gait and colour trackers would report.
struct Scene {
  std::vector<GaitEvidence> gait;
  std::vector<BlobEvidence> blobs;
  std::vector<bool> fins;  // per blob: a kicking fin, whose apparent area swings
  bool gait_analysed = true, blobs_analysed = true;
  std::vector<BlobEvidence> now;  // this frame's blobs

  FrameEvidence At(int frame) {
    now = blobs;
    for (size_t b = 0; b < now.size(); ++b)
      if (b < fins.size() && fins[b])  // two fins in antiphase, +-40% at 1.5 Hz
        now[b].area *= 1.0 + 0.4 * std::sin(2 * M_PI * 1.5 * frame / kFps + M_PI * b);
    FrameEvidence f;
    f.time = frame / kFps;
    f.width = kW;
    f.height = kH;
    f.gait_analysed = gait_analysed;
    f.gait = gait.data();
    f.gait_count = int(gait.size());
    f.blobs_analysed = blobs_analysed;
    f.blobs = now.data();
    f.blob_count = int(now.size());
    return f;
  }
};

// A kick cell's candidate, kicking at 1.5 Hz.
GaitEvidence Gait(int cx, int cy, double score) {
  return {{cx - 90, cy - 60, 180, 120}, score, false, 1.5};
}
BlobEvidence Blob(int cx, int cy, int w, int h) {
  return {{cx - w / 2, cy - h / 2, w, h}, double(cx), double(cy), 0.8 * w * h};
}

// Whether a tracker fed `scene` for `frames` frames ends with an output.
bool OutputAfter(Scene scene, int frames, const DiverTrackerParams &p) {
  DiverTracker t;
  for (int i = 0; i < frames; ++i)
    t.Update(scene.At(i), p);
  return t.output().valid();
}

// The diver's fins at (300, 300), kicking; a plant swaying at (600, 100) in the kick band
// but of the wrong colour; a sponge of the fin colour at (100, 420) that does not kick.
Scene Disagreeing() {
  Scene s;
  s.gait = {Gait(600, 100, 0.8), Gait(300, 290, 0.7)};
  s.blobs = {Blob(100, 420, 50, 40), Blob(305, 305, 40, 26), Blob(285, 300, 36, 24)};
  s.fins = {false, true, true};
  return s;
}

}  // namespace

TEST(DiverTracker, FusedPicksTheDiverWhenTheCuesDisagree) {
  DiverTracker t;
  DiverTrackerParams p;
  Scene s = Disagreeing();
  for (int i = 0; i < 30; ++i)
    t.Update(s.At(i), p);
  const TrackOutput &o = t.output();
  ASSERT_EQ(o.state, TrackState::kTracking);
  EXPECT_EQ(o.source, TrackSource::kFused);
  EXPECT_NEAR(o.cx, 296, 10);
  EXPECT_NEAR(o.cy, 303, 10);
  EXPECT_GT(o.confidence, 0.5);
  EXPECT_EQ(o.id, 1u);
}

TEST(DiverTracker, SingleCuesAreFooledWhereFusionIsNot) {
  Scene s = Disagreeing();
  DiverTrackerParams gait_only, color_only;
  gait_only.mode = FusionMode::kGaitOnly;
  color_only.mode = FusionMode::kColorOnly;
  DiverTracker a, b;
  for (int i = 0; i < 30; ++i) {
    a.Update(s.At(i), gait_only);
    b.Update(s.At(i), color_only);
  }
  // Gait alone cannot tell the plant from the kick (scores 0.8 and 0.7): it says searching.
  EXPECT_FALSE(a.output().valid());
  ASSERT_TRUE(b.output().valid());
  EXPECT_NEAR(b.output().cx, 100, 10);  // the sponge: the largest blob
}

TEST(DiverTracker, ColourHoldsTheTrackWhileTheKickingPauses) {
  DiverTracker t;
  DiverTrackerParams p;
  Scene s = Disagreeing();
  int i = 0;
  for (; i < 30; ++i)
    t.Update(s.At(i), p);
  Scene glide = s;
  glide.gait = {Gait(600, 100, 0.8)};       // only the plant still "kicks"
  glide.blobs[0] = Blob(100, 420, 24, 20);  // a sponge clearly smaller than the fins
  for (; i < 90; ++i) {
    t.Update(glide.At(i), p);
    ASSERT_EQ(t.output().state, TrackState::kTracking) << "frame " << i;
    EXPECT_NEAR(t.output().cx, 296, 15);
  }
  EXPECT_EQ(t.output().source, TrackSource::kColor);
  EXPECT_EQ(t.output().id, 1u);
}

TEST(DiverTracker, AGlideBesideAnEqualLookalikeIsNoOutputUntilTheKickResumes) {
  // While the diver glides, colour alone holds the track; beside a sponge as large as the
  // fins it cannot tell which is the diver, so the track is kept but is no output, and the
  // same track (id 1) is an output again once the fins kick.
  DiverTracker t;
  DiverTrackerParams p;
  Scene s = Disagreeing();
  s.blobs[0] = Blob(100, 420, 40, 26);
  int i = 0;
  for (; i < 30; ++i)
    t.Update(s.At(i), p);
  ASSERT_EQ(t.output().state, TrackState::kTracking);
  Scene glide = s;
  glide.gait = {Gait(600, 100, 0.8)};
  for (; i < 60; ++i) {
    t.Update(glide.At(i), p);
    ASSERT_FALSE(t.output().valid()) << "frame " << i;
  }
  for (; i < 75; ++i)
    t.Update(s.At(i), p);
  ASSERT_EQ(t.output().state, TrackState::kTracking);
  EXPECT_NEAR(t.output().cx, 296, 15);
  EXPECT_EQ(t.output().id, 1u);
}

TEST(DiverTracker, LeavingTheFrameCoastsThenLoses) {
  DiverTracker t;
  DiverTrackerParams p;
  p.coast_time = 0.1;  // shorter than the box allows a still diver: coast-time bounds it
  Scene s = Disagreeing();
  int i = 0;
  for (; i < 30; ++i)
    t.Update(s.At(i), p);
  Scene empty;
  empty.gait = {Gait(600, 100, 0.8)};
  empty.blobs = {Blob(100, 420, 50, 40)};
  int coasting = 0;
  for (; i < 30 + 60; ++i) {
    t.Update(empty.At(i), p);
    if (t.output().state == TrackState::kCoasting)
      coasting++;
  }
  EXPECT_NEAR(coasting, 3, 1);  // a tenth of a second of coasting at 30 fps
  EXPECT_EQ(t.output().state, TrackState::kLost);
  EXPECT_FALSE(t.output().valid());
  // Back again: re-acquired with a new id.
  for (; i < 150; ++i)
    t.Update(s.At(i), p);
  EXPECT_EQ(t.output().state, TrackState::kTracking);
  EXPECT_EQ(t.output().id, 2u);
}

namespace {

// A diver swimming right at `speed` px/s, seen until `last_frame`: the frames the track
// coasted for after that, and its state once coast-time has passed.
// The diver's fins kicking at (x, 300).
Scene KickingAt(int x) {
  Scene s;
  s.gait = {Gait(x, 290, 0.7)};
  s.blobs = {Blob(x, 300, 40, 26)};
  s.fins = {true};
  return s;
}

struct Coast {
  int frames = 0;
  TrackState state = TrackState::kSearching;
};
Coast SwimThenVanish(double speed, int last_frame) {
  DiverTracker t;
  DiverTrackerParams p;  // coast-time 2 s: longer than any coast here
  Coast c;
  for (int i = 0; i < last_frame + int(p.coast_time * kFps) + 10; ++i) {
    const int x = int(std::lround(100 + speed * i / kFps));
    Scene s = i < last_frame ? KickingAt(x) : Scene();
    t.Update(s.At(i), p);
    if (i >= last_frame && t.output().state == TrackState::kCoasting)
      c.frames++;
    if (i == last_frame + int(p.coast_time * kFps) + 9)
      c.state = t.output().state;
  }
  return c;
}

}  // namespace

TEST(DiverTracker, AFastCoastEndsSoonerThanASlowOne) {
  // The prediction of a fast diver runs off him sooner once his evidence stops: the coast
  // stops being an output when the centre is more likely outside the box than in it, not
  // at coast-time.
  const Coast slow = SwimThenVanish(30.0, 60);
  const Coast fast = SwimThenVanish(180.0, 60);
  EXPECT_EQ(slow.state, TrackState::kLost);
  EXPECT_EQ(fast.state, TrackState::kLost);
  EXPECT_GT(fast.frames, 0);
  EXPECT_LT(fast.frames, slow.frames);
  EXPECT_LT(slow.frames, int(DiverTrackerParams().coast_time * kFps));
}

TEST(DiverTracker, ACoastFollowsTheBodyNotTheFinsSwing) {
  // One fin is seen: it swims right at 30 px/s and sweeps up and down by 20 px at 1.5 Hz (a
  // flutter kick), so its centroid's vertical velocity peaks at 190 px/s. The evidence stops
  // as the fin sweeps down at full speed. The coast goes on as the body does: right at about
  // 30 px/s, and level with the sweep's middle, not down at the sweep's speed.
  DiverTracker t;
  const DiverTrackerParams p;
  constexpr int kLastSeen = 120;  // t = 4 s: the sweep is at its middle, moving down
  double max_dy = 0.0, max_vy = 0.0, x_end = 0.0;
  int coasting = 0;
  for (int i = 0; i <= kLastSeen + 12; ++i) {
    const double time = i / kFps;
    const int x = int(std::lround(100 + 30.0 * time));
    const int y = int(std::lround(300 + 20.0 * std::sin(2 * M_PI * 1.5 * time)));
    Scene s;
    if (i <= kLastSeen) {
      s.gait = {Gait(x, y - 10, 0.7)};
      s.blobs = {Blob(x, y, 40, 26)};
      s.fins = {true};
    }
    const TrackOutput &o = t.Update(s.At(i), p);
    if (i > kLastSeen && o.state == TrackState::kCoasting) {
      coasting++;
      max_dy = std::max(max_dy, std::abs(o.cy - 300.0));
      max_vy = std::max(max_vy, std::abs(o.vy));
      x_end = o.cx;
    }
  }
  ASSERT_GE(coasting, 6);
  EXPECT_LT(max_dy, 10.0);
  EXPECT_LT(max_vy, 40.0) << "the velocity reported is the body's too";
  const double swum = x_end - (100 + 30.0 * kLastSeen / kFps);
  EXPECT_GT(swum, 0.0);
  EXPECT_LT(swum, 30.0 * coasting / kFps + 10.0);
}

TEST(DiverTracker, ACoastThatLeavesTheFrameIsNoOutput) {
  // A diver cruising right at 30 px/s sprints at 200 px/s for the last 0.4 s, and his fins
  // vanish 20 px from the edge (he is leaving the view). The body's velocity still lags the
  // sprint, so the centre a coast reports is inside the frame when the filter's prediction,
  // at the sprint's speed, crosses the edge (0.1 s after the last sighting). From then on the
  // diver may be out of view, and nothing there is steered on.
  DiverTracker t;
  const DiverTrackerParams p;
  constexpr int kLastSeen = 300, kSprint = 12;
  const auto x_at = [&](int i) {
    const double sprint_start = 700.0 - 200.0 * kSprint / kFps;
    return i >= kLastSeen - kSprint ? 700.0 - 200.0 * (kLastSeen - i) / kFps
                                    : sprint_start - 30.0 * (kLastSeen - kSprint - i) / kFps;
  };
  int coasting = 0, coasting_after_crossing = 0;
  for (int i = 0; i < kLastSeen + 60; ++i) {
    t.Update((i <= kLastSeen ? KickingAt(int(std::lround(x_at(i)))) : Scene()).At(i), p);
    if (i > kLastSeen && t.output().state == TrackState::kCoasting) {
      coasting++;
      coasting_after_crossing += i >= kLastSeen + 3;  // 700 + 200 px/s * 0.1 s = 720
    }
  }
  EXPECT_GT(coasting, 0);
  EXPECT_EQ(coasting_after_crossing, 0);
  EXPECT_FALSE(t.output().valid());
}

TEST(DiverTracker, ACoastReportedPastTheFramesEdgeIsNoOutput) {
  // A diver swims right at 200 px/s, stops 30 px from the edge for a third of a second, and
  // his fins vanish. The filter's prediction holds there, but a coast reports the body's
  // velocity, which still remembers the swim and carries the reported centre past the edge:
  // that is no output either.
  DiverTracker t;
  const DiverTrackerParams p;
  int coasting = 0, outputs_outside = 0;
  double last_coast_cx = 0.0;
  for (int i = 0; i < 140; ++i) {
    const int x = std::min(690, 100 + int(std::lround(200.0 * i / kFps)));
    t.Update((i < 99 ? KickingAt(x) : Scene()).At(i), p);
    const TrackOutput &o = t.output();
    if (i >= 99 && o.state == TrackState::kCoasting) {
      coasting++;
      last_coast_cx = o.cx;
    }
    outputs_outside += o.valid() && o.cx >= kW;
  }
  EXPECT_GT(coasting, 0);
  EXPECT_EQ(outputs_outside, 0);
  EXPECT_GT(last_coast_cx, kW - 15.0) << "the coast ends at the edge, not before it";
}

TEST(DiverTracker, AStillDiverSeenAgainWithinCoastTimeResumesTheTrack) {
  // The kick stops for a second: the coast stops being an output well before that (the
  // robot holds), but the diver seen again where he was resumes the same track at once.
  DiverTracker t;
  const DiverTrackerParams p;
  Scene diver = KickingAt(300), nothing;
  for (int i = 0; i <= 60; ++i) {
    t.Update((i < 30 || i == 60 ? diver : nothing).At(i), p);
    if (i == 59) {
      EXPECT_EQ(t.output().state, TrackState::kLost);
      EXPECT_FALSE(t.output().valid());
    }
  }
  EXPECT_EQ(t.output().state, TrackState::kTracking);
  EXPECT_EQ(t.output().id, 1u);
}

namespace {

// Frames a still diver's track coasts as an output once the fins at (300, 300) vanish (a
// side-on diver turning: the fins go edge-on), with `body` the gait evidence seen meanwhile.
int CoastOutputsAfterTheFinsVanish(const std::vector<GaitEvidence> &body) {
  DiverTracker t;
  const DiverTrackerParams p;
  Scene diver = KickingAt(300), turned;
  turned.gait = body;
  int outputs = 0;
  for (int i = 0; i < 60; ++i) {
    t.Update((i < 30 ? diver : turned).At(i), p);
    if (i >= 30 && t.output().valid())
      outputs++;
  }
  return outputs;
}

}  // namespace

TEST(DiverTracker, ACoastIsNoOutputWhileTheSwimmerIsSeenElsewhere) {
  // The fins vanish; a swimmer's silhouette is seen 200 px away, clear of the prediction: a
  // coast would steer the robot off him, so it is no output.
  const GaitEvidence elsewhere{{380, 260, 260, 80}, 0.8, true};
  EXPECT_EQ(CoastOutputsAfterTheFinsVanish({elsewhere}), 0);
  // With no silhouette, or one that holds the prediction, the coast is an output as before.
  const GaitEvidence around{{200, 250, 260, 100}, 0.8, true};
  EXPECT_GT(CoastOutputsAfterTheFinsVanish({}), 3);
  EXPECT_GT(CoastOutputsAfterTheFinsVanish({around}), 3);
}

TEST(DiverTracker, WhereTheCuesRarelyAgreeTheirMeetingStartsNoTrack) {
  // A fin-coloured fish whose tail beats (its area swings) under a weak kick cell, while a
  // swaying plant of another colour out-kicks it in every frame: in this stream the cues see
  // different things, and their meeting on the fish is a coincidence. With the kick on the
  // blob among the strongest, the same evidence starts a fused track.
  const auto fused_outputs = [](double kick_on_blob) {
    DiverTracker t;
    const DiverTrackerParams p;
    Scene s;
    s.gait = {Gait(600, 100, 0.8), Gait(300, 290, kick_on_blob)};
    s.blobs = {Blob(305, 305, 40, 26)};
    s.fins = {true};
    int outputs = 0;
    for (int i = 0; i < 150; ++i) {
      t.Update(s.At(i), p);
      outputs += t.output().valid();
    }
    return outputs;
  };
  EXPECT_EQ(fused_outputs(0.55), 0);  // under 0.8 of the plant's kick
  EXPECT_GT(fused_outputs(0.7), 100);
}

TEST(DiverTracker, AOneFrameGapKeepsCoastingEvenWhenFast) {
  // Every fourth frame misses the diver: the track coasts through each gap with its id,
  // rather than flickering to lost and back.
  for (const double speed : {30.0, 180.0}) {
    DiverTracker t;
    DiverTrackerParams p;
    for (int i = 0; i < 80; ++i) {
      const int x = int(std::lround(100 + speed * i / kFps));
      const bool gap = i > 20 && i % 4 == 0;
      Scene s = gap ? Scene() : KickingAt(x);
      t.Update(s.At(i), p);
      if (i > 20) {
        ASSERT_EQ(t.output().state, gap ? TrackState::kCoasting : TrackState::kTracking)
            << "speed " << speed << ", frame " << i;
        ASSERT_EQ(t.output().id, 1u) << "speed " << speed << ", frame " << i;
      }
    }
  }
}

TEST(DiverTracker, OneOutlierFrameDoesNotMoveTheTrack) {
  // Two trackers see the same dive; one of them also sees one frame where both cues jump
  // across the frame. Their tracks must stay together.
  DiverTracker t, twin;
  DiverTrackerParams p;
  Scene s = Disagreeing();
  int i = 0;
  for (; i < 60; ++i) {
    t.Update(s.At(i), p);
    twin.Update(s.At(i), p);
  }
  Scene jump;
  jump.gait = {Gait(620, 380, 0.9)};
  jump.blobs = {Blob(620, 390, 40, 26)};
  jump.fins = {true};
  t.Update(jump.At(i), p);
  twin.Update(s.At(i), p);
  EXPECT_LT(std::hypot(t.output().cx - twin.output().cx, t.output().cy - twin.output().cy), 5.0);
  for (++i; i < 70; ++i) {
    t.Update(s.At(i), p);
    twin.Update(s.At(i), p);
  }
  EXPECT_LT(std::hypot(t.output().cx - twin.output().cx, t.output().cy - twin.output().cy), 5.0);
  EXPECT_EQ(t.output().id, 1u);
}

TEST(DiverTracker, GaitEveryNthFrameStillFuses) {
  DiverTracker t;
  DiverTrackerParams p;
  Scene s = Disagreeing();
  Scene between = s;
  between.gait_analysed = false;
  between.gait.clear();
  for (int i = 0; i < 90; ++i) {
    t.Update(i % 15 == 14 ? s.At(i) : between.At(i), p);
    if (i > 60) {
      ASSERT_EQ(t.output().state, TrackState::kTracking) << i;
      EXPECT_NEAR(t.output().cx, 296, 10);
    }
  }
}

TEST(DiverTracker, FollowsAMovingDiver) {
  DiverTracker t;
  DiverTrackerParams p;
  for (int i = 0; i < 120; ++i) {
    const int x = 200 + 2 * i;  // 60 px/s to the right
    Scene s;
    s.gait = {Gait(x, 290, 0.7)};
    s.blobs = {Blob(x, 300, 40, 26)};
    s.fins = {true};
    t.Update(s.At(i), p);
  }
  ASSERT_EQ(t.output().state, TrackState::kTracking);
  EXPECT_NEAR(t.output().cx, 200 + 2 * 119, 8);
  EXPECT_NEAR(t.output().vx, 60.0, 15.0);
}

TEST(DiverTracker, AStaticBlobBesideAPeriodicDistractorIsNotTheDiver) {
  // A sponge of the fin colour at the foot of a swaying plant: both cues agree on the
  // place, but the blob never changes shape as a kicking fin does.
  DiverTracker t;
  DiverTrackerParams p;
  Scene reef;
  reef.gait = {Gait(600, 100, 0.8)};
  reef.blobs = {Blob(610, 120, 50, 36)};
  for (int i = 0; i < 150; ++i)
    t.Update(reef.At(i), p);
  EXPECT_FALSE(t.output().valid());
  // The same place with a kicking fin is a diver.
  DiverTracker u;
  reef.fins = {true};
  for (int i = 0; i < 150; ++i)
    u.Update(reef.At(i), p);
  EXPECT_TRUE(u.output().valid());
}

TEST(DiverTracker, AWeakCoincidenceDoesNotStartATrack) {
  // A faint in-band score over a small lively blob (a fish's tail) is not a diver; the same
  // blob under a strong kick is.
  DiverTrackerParams p;
  Scene weak;
  weak.gait = {Gait(400, 300, 0.3)};
  weak.blobs = {Blob(400, 305, 24, 12)};
  weak.fins = {true};
  EXPECT_FALSE(OutputAfter(weak, 90, p));
  Scene strong = weak;
  strong.gait = {Gait(400, 300, 0.8)};
  strong.blobs = {Blob(400, 305, 40, 26)};
  EXPECT_TRUE(OutputAfter(strong, 90, p));
}

TEST(DiverTracker, NothingToTrackKeepsSearching) {
  DiverTracker t;
  DiverTrackerParams p;
  Scene reef;
  reef.blobs = {Blob(100, 420, 50, 40), Blob(500, 400, 60, 30)};
  for (int i = 0; i < 90; ++i)
    t.Update(reef.At(i), p);
  EXPECT_EQ(t.output().state, TrackState::kSearching);
  EXPECT_EQ(t.output().id, 0u);
}

namespace {

// A side-on diver's silhouette crossing the view from (150, 200) at 50 px/s.
GaitEvidence Crossing(int frame, double score) {
  const int cx = 150 + int(std::lround(50.0 * frame / kFps));
  return {{cx - 130, 170, 260, 60}, score, true};
}

}  // namespace

TEST(DiverTracker, ACrossingSwimmerStartsAFusedTrackWhereColourSeesNothing) {
  // The colour tracker ran and saw nothing (side-on fins washed to the water's colour): the
  // crossing swimmer starts the fused track on its own, once it has been seen for a second.
  DiverTrackerParams p;
  Scene s;
  DiverTracker t;
  int started = -1;
  for (int i = 0; i < 90; ++i) {
    s.gait = {Crossing(i, 0.9), Gait(600, 380, 0.8)};  // and a swaying plant's cell
    t.Update(s.At(i), p);
    if (started < 0 && t.output().valid())
      started = i;
  }
  ASSERT_GE(started, 0);
  EXPECT_GE(started / kFps, 1.0 - 1e-9);
  EXPECT_LT(started / kFps, 1.5);
  const TrackOutput &o = t.output();
  EXPECT_EQ(o.state, TrackState::kTracking);
  EXPECT_EQ(o.source, TrackSource::kGait);
  EXPECT_NEAR(o.cx, Crossing(89, 0.9).box.cx(), 20);
  EXPECT_NEAR(o.cy, 200, 10);
  EXPECT_GT(o.vx, 25.0);  // it follows the swimmer, not the plant
}

TEST(DiverTracker, ABriefCrossingDoesNotStartAFusedTrack) {
  // Under a second of crossing evidence (a rock the camera carries past for a moment), then
  // nothing: no track. The same evidence starts one in gait-only mode, where it always did.
  DiverTrackerParams fused, gait_only;
  gait_only.mode = FusionMode::kGaitOnly;
  DiverTracker t, u;
  bool fused_valid = false, gait_valid = false;
  for (int i = 0; i < 120; ++i) {
    Scene s;
    if (i < 25)
      s.gait = {Crossing(i, 0.9)};
    t.Update(s.At(i), fused);
    u.Update(s.At(i), gait_only);
    fused_valid = fused_valid || t.output().valid();
    gait_valid = gait_valid || u.output().valid();
  }
  EXPECT_FALSE(fused_valid);
  EXPECT_TRUE(gait_valid);
}

TEST(DiverTracker, WhereColourSeesSomethingACrossingMustAgreeWithIt) {
  // A fin-coloured sponge inside the crossing silhouette that never changes shape: colour
  // sees something there and does not agree (no kicking fin), so fused does not start; with
  // kicking fins there it starts on the fused evidence.
  DiverTrackerParams p;
  DiverTracker t, u;
  Scene sponge, fins;
  sponge.blobs = {Blob(300, 200, 40, 30)};
  fins.blobs = {Blob(300, 195, 30, 20), Blob(300, 210, 30, 20)};
  fins.fins = {true, true};
  for (int i = 0; i < 150; ++i) {
    // The silhouette stays over the blobs (a diver swimming on the spot, seen side-on).
    const GaitEvidence still{{170, 170, 260, 60}, 0.9, true};
    sponge.gait = {still};
    fins.gait = {still};
    t.Update(sponge.At(i), p);
    u.Update(fins.At(i), p);
  }
  EXPECT_FALSE(t.output().valid());
  ASSERT_TRUE(u.output().valid());
  EXPECT_EQ(u.output().source, TrackSource::kFused);
}

TEST(DiverTracker, CellsAloneStillDoNotStartAFusedTrack) {
  // The paper's rule for the cells: where colour was looked for and saw nothing, a kick is
  // as likely a plant or a caustic.
  DiverTrackerParams p;
  DiverTracker t;
  Scene s;
  s.gait = {Gait(300, 300, 0.9)};
  for (int i = 0; i < 150; ++i)
    t.Update(s.At(i), p);
  EXPECT_FALSE(t.output().valid());
}

TEST(DiverTracker, AStalkOfTheFinColourIsNotAFin) {
  // A kelp stalk of the fin colour swaying under an in-band kick score: its blob is far
  // longer than any fin's and its area flickers, yet it is not a diver. The same kick over a
  // fin-shaped blob is.
  DiverTrackerParams p;
  Scene kelp;
  kelp.gait = {Gait(400, 300, 0.8)};
  kelp.blobs = {Blob(400, 300, 24, 200)};
  kelp.fins = {true};
  EXPECT_FALSE(OutputAfter(kelp, 90, p));
  Scene fin = kelp;
  fin.blobs = {Blob(400, 300, 40, 70)};
  EXPECT_TRUE(OutputAfter(fin, 90, p));
}

TEST(DiverTracker, TwoEqualCandidatesAreAmbiguousAndNotAGuess) {
  // The reject option: two kicking fin pairs of the same strength, far apart, cannot be
  // told apart, so neither starts a track; when one stands out, it does.
  DiverTrackerParams p;
  Scene twins;
  twins.gait = {Gait(150, 300, 0.8), Gait(570, 300, 0.8)};
  // Blobs 0 and 2 kick in phase (Scene::At alternates the phase by index); the speck
  // between them is below the size that counts.
  twins.blobs = {Blob(150, 300, 40, 26), Blob(360, 100, 4, 4), Blob(570, 300, 40, 26)};
  twins.fins = {true, false, true};
  DiverTracker t;
  for (int i = 0; i < 90; ++i) {
    t.Update(twins.At(i), p);
    ASSERT_FALSE(t.output().valid()) << "frame " << i;
  }
  Scene one = twins;
  one.gait = {Gait(150, 300, 0.8), Gait(570, 300, 0.3)};
  DiverTracker u;
  for (int i = 0; i < 90; ++i)
    u.Update(one.At(i), p);
  ASSERT_TRUE(u.output().valid());
  EXPECT_NEAR(u.output().cx, 150, 10);
}

TEST(DiverTracker, ColourAloneAmongLookalikesSaysSearching) {
  // Colour-only on a reef of equally large fin-coloured blobs: the track it holds is no
  // output while a lookalike is as strong, and is one again once the lookalike is gone.
  DiverTrackerParams p;
  p.mode = FusionMode::kColorOnly;
  Scene reef;
  reef.blobs = {Blob(150, 300, 50, 40), Blob(570, 300, 50, 40)};
  DiverTracker t;
  for (int i = 0; i < 60; ++i) {
    t.Update(reef.At(i), p);
    ASSERT_FALSE(t.output().valid()) << "frame " << i;
  }
  Scene alone = reef;
  alone.blobs = {Blob(150, 300, 50, 40)};
  for (int i = 60; i < 90; ++i)
    t.Update(alone.At(i), p);
  ASSERT_EQ(t.output().state, TrackState::kTracking);
  EXPECT_NEAR(t.output().cx, 150, 5);
}

TEST(DiverTracker, FinsCutByTheFrameEdgeDoNotStartATrack) {
  // A blob sliding across the frame's edge changes its area as a fin does; under a kick
  // score it still starts no track. The same fins inside the frame do.
  DiverTrackerParams p;
  Scene edge;
  edge.gait = {Gait(60, 300, 0.8)};
  edge.blobs = {{{0, 287, 20, 26}, 10.0, 300.0, 0.8 * 20 * 26}};
  edge.fins = {true};
  EXPECT_FALSE(OutputAfter(edge, 90, p));
  Scene inside = edge;
  inside.blobs = {Blob(60, 300, 40, 26)};
  EXPECT_TRUE(OutputAfter(inside, 90, p));
}

TEST(DiverTracker, ACoastFromAnAmbiguousHitIsNoOutput) {
  // Colour-only among lookalikes, then a frame without blobs: the prediction from a hit
  // that was no output is no output either.
  DiverTrackerParams p;
  p.mode = FusionMode::kColorOnly;
  Scene reef;
  reef.blobs = {Blob(150, 300, 50, 40)};
  DiverTracker t;
  int i = 0;
  for (; i < 30; ++i)
    t.Update(reef.At(i), p);
  ASSERT_EQ(t.output().state, TrackState::kTracking);
  Scene twins = reef;
  twins.blobs.push_back(Blob(570, 300, 50, 40));
  for (; i < 40; ++i)
    t.Update(twins.At(i), p);
  ASSERT_FALSE(t.output().valid());
  Scene nothing;
  for (; i < 45; ++i) {
    t.Update(nothing.At(i), p);
    ASSERT_FALSE(t.output().valid()) << "frame " << i;
  }
  // Without the lookalike the same gap is coasting.
  DiverTracker u;
  for (i = 0; i < 30; ++i)
    u.Update(reef.At(i), p);
  u.Update(nothing.At(i), p);
  EXPECT_EQ(u.output().state, TrackState::kCoasting);
}

TEST(DiverTracker, ACrossingThatJumpsInSizeIsNotOneSwimmer) {
  // In fused mode a crossing starts a track alone where colour sees nothing, once it has
  // persisted. Outlines of the floor's texture in surge persist in place but jump in size
  // from frame to frame; a swimmer's silhouette does not.
  DiverTrackerParams p;
  auto crossing = [](int frame, bool jumping) {
    const int w = jumping && frame % 2 ? 40 : 120, h = jumping && frame % 2 ? 100 : 50;
    GaitEvidence g{{100 + 4 * frame - w / 2, 200 - h / 2, w, h}, 0.8};
    g.crossing = true;
    return g;
  };
  for (bool jumping : {true, false}) {
    DiverTracker t;
    Scene s;
    for (int i = 0; i < 60; ++i) {
      s.gait = {crossing(i, jumping)};
      t.Update(s.At(i), p);
    }
    EXPECT_EQ(t.output().valid(), !jumping) << (jumping ? "jumping" : "steady");
  }
}

TEST(DiverTracker, ADartingFishOfTheFinColourIsNotAFin) {
  // A fish beats its tail (its area swings like a fin's) under an in-band score, but it
  // travels ten of its lengths a second; fins oscillate about a body that swims slowly.
  DiverTrackerParams p;
  auto run = [&](double pixels_per_frame) {
    Scene s;
    s.fins = {true};
    DiverTracker t;
    for (int i = 0; i < 60; ++i) {
      const int x = 100 + int(pixels_per_frame * i);
      s.gait = {Gait(x, 300, 0.8)};
      s.blobs = {Blob(x, 300, 40, 26)};
      t.Update(s.At(i), p);
    }
    return t.output().valid();
  };
  EXPECT_FALSE(run(10.0));  // 300 px/s: 7.5 lengths a second
  EXPECT_TRUE(run(1.0));    // 30 px/s: a diver crossing slowly
}

TEST(DiverTracker, AFishCruisingThroughTheKickCellsIsNotKicking) {
  // A fish of the fin colour, 60 px long, cruises at 220 px/s (3.7 of its lengths a second,
  // slower than a dart). Once it reaches the kick cells the strongest one follows it: it
  // brightens each cell once as it passes, which reads as a 1 Hz kick. Within that period
  // it travels through a cell's 120 px side and its own length (180 px), so no cell saw it
  // oscillate. Fins stay in the cell for a period: drifting at 40 px/s, crossing at
  // 150 px/s (more than the side alone, less than side and length), or crossing at
  // 220 px/s while they kick at 2 Hz.
  DiverTrackerParams p;
  auto run = [&](double pixels_per_second, double hz, bool crossing = false, int frames = 150) {
    Scene s;
    s.fins = {true};
    DiverTracker t;
    bool output = false;
    for (int i = 0; i < frames; ++i) {
      const int x = 20 + int(pixels_per_second * i / kFps);
      s.gait.clear();
      if (i >= 60) {  // seen cruising for two seconds before the cells: its speed has settled
        GaitEvidence g = Gait(x, 300, 0.8);
        g.frequency = hz;
        if (crossing)  // a swimmer's silhouette around the same blob
          g = {{x - 130, 270, 260, 60}, 0.8, true, hz};
        s.gait = {g};
      }
      s.blobs = {Blob(x, 300, 60, 30)};
      output = t.Update(s.At(i), p).valid() || output;
    }
    return output;
  };
  EXPECT_FALSE(run(220.0, 1.0));
  EXPECT_TRUE(run(40.0, 1.0));
  EXPECT_TRUE(run(150.0, 1.0));
  EXPECT_TRUE(run(220.0, 2.0));
  EXPECT_TRUE(run(220.0, 0.0)) << "no frequency known: no judgement";
  // Within 2/3 s of the silhouette, before a crossing could start a track alone (1 s): only
  // the fins it holds start one.
  EXPECT_TRUE(run(220.0, 1.0, true, 80)) << "a crossing silhouette travels with its swimmer";
}

TEST(DiverTracker, TwoKickCellsAreRivalsAtTheFixedReach) {
  // A kick cell's box is the window it sampled (180 x 120 here), not the extent of what kicks:
  // two equal cells 200 px apart (beyond a fifth of the diagonal, less than either box's
  // diagonal) are two candidates, so gait alone says searching rather than guess; one cell
  // alone is tracked.
  DiverTrackerParams p;
  p.mode = FusionMode::kGaitOnly;
  Scene kelp;
  kelp.gait = {Gait(260, 300, 0.8), Gait(460, 300, 0.8)};
  EXPECT_FALSE(OutputAfter(kelp, 60, p));
  Scene one = kelp;
  one.gait.pop_back();
  EXPECT_TRUE(OutputAfter(one, 60, p));
}

TEST(DiverTracker, ABuddyBesideTheDiverIsStillALookalike) {
  // A buddy pair 2.5 m away at 720x480 (about 190 px a metre): each diver's fins (two blobs
  // 70 x 45, 100 px apart) under a kick, the buddy 1.2 m (230 px) to the side, equally strong.
  // Neither is the near-diver case: the reject option holds, in fused mode and colour alone.
  Scene pair;
  pair.gait = {Gait(250, 300, 0.8), Gait(480, 300, 0.8)};
  pair.blobs = {Blob(250, 250, 70, 45), Blob(250, 350, 70, 45), Blob(480, 250, 70, 45),
                Blob(480, 350, 70, 45)};
  pair.fins = {true, true, true, true};
  DiverTrackerParams fused, colour;
  colour.mode = FusionMode::kColorOnly;
  EXPECT_FALSE(OutputAfter(pair, 90, fused));
  EXPECT_FALSE(OutputAfter(pair, 90, colour));
  Scene one = pair;  // the buddy gone: the diver is tracked
  one.gait.pop_back();
  one.blobs.resize(2);
  EXPECT_TRUE(OutputAfter(one, 90, fused));
}
