// One track per diver: two kicking divers get two tracks with their own ids; the first one
// acquired stays first (the followed diver) when the other is acquired, when it is lost while
// the other stays, and when it comes back; with one slot the set is the tracker alone.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fusion/diver_track_set.h"

using namespace divertrack;

namespace {

constexpr int kW = 720, kH = 480;
constexpr double kFps = 30.0;

// A diver whose fins kick at (cx, cy): a kick cell there and two fin blobs whose areas swing
// in antiphase.
struct Diver {
  int cx, cy;
  bool present = true;
};

struct Frame {
  std::vector<GaitEvidence> gait;
  std::vector<BlobEvidence> blobs;
  FrameEvidence At(int frame, const std::vector<Diver> &divers) {
    gait.clear();
    blobs.clear();
    for (const Diver &d : divers) {
      if (!d.present)
        continue;
      gait.push_back({{d.cx - 90, d.cy - 60, 180, 120}, 0.8, false, 1.5});
      for (int fin = 0; fin < 2; ++fin) {
        const int x = d.cx + (fin == 0 ? -12 : 12), w = 38, h = 25;
        const double swing = 1.0 + 0.4 * std::sin(2 * M_PI * 1.5 * frame / kFps + M_PI * fin);
        blobs.push_back(
            {{x - w / 2, d.cy - h / 2, w, h}, double(x), double(d.cy), 0.8 * w * h * swing});
      }
    }
    FrameEvidence f;
    f.time = frame / kFps;
    f.width = kW;
    f.height = kH;
    f.gait_analysed = f.blobs_analysed = true;
    f.gait = gait.data();
    f.gait_count = int(gait.size());
    f.blobs = blobs.data();
    f.blob_count = int(blobs.size());
    return f;
  }
};

bool Near(const TrackOutput &o, const Diver &d) {
  return o.valid() && std::hypot(o.cx - d.cx, o.cy - d.cy) < 40.0;
}

}  // namespace

TEST(DiverTrackSet, KeepsOneTrackPerDiverAndTheFirstAcquiredFirst) {
  DiverTrackSet set;
  DiverTrackerParams p;
  Frame frame;
  Diver a{200, 240}, b{520, 260};
  b.present = false;
  int f = 0;
  for (; f < 45; ++f)  // A alone: the first track
    set.Update(frame.At(f, {a, b}), p, 2);
  ASSERT_TRUE(Near(set.primary(), a));
  const unsigned id_a = set.primary().id;
  EXPECT_TRUE(set.others().empty());

  b.present = true;  // B joins: a second track, A still first
  for (; f < 90; ++f)
    set.Update(frame.At(f, {a, b}), p, 2);
  ASSERT_TRUE(Near(set.primary(), a));
  EXPECT_EQ(set.primary().id, id_a);
  ASSERT_EQ(set.others().size(), 1u);
  EXPECT_TRUE(Near(set.others()[0], b));
  const unsigned id_b = set.others()[0].id;
  EXPECT_NE(id_b, id_a);

  a.present = false;  // A gone for 6 s: its track ends; the first slot does not take B
  for (; f < 270; ++f) {
    set.Update(frame.At(f, {a, b}), p, 2);
    EXPECT_FALSE(Near(set.primary(), b)) << f;
  }
  EXPECT_FALSE(set.primary().valid());
  ASSERT_EQ(set.others().size(), 1u);
  EXPECT_EQ(set.others()[0].id, id_b);

  a.present = true;  // A back: re-acquired first, with a new id; B keeps its own
  for (; f < 330; ++f)
    set.Update(frame.At(f, {a, b}), p, 2);
  ASSERT_TRUE(Near(set.primary(), a));
  EXPECT_NE(set.primary().id, id_a);
  EXPECT_NE(set.primary().id, id_b);
  ASSERT_EQ(set.others().size(), 1u);
  EXPECT_EQ(set.others()[0].id, id_b);
}

TEST(DiverTrackSet, WithOneSlotIsTheTrackerAlone) {
  DiverTrackSet set;
  DiverTracker alone;
  DiverTrackerParams p;
  Frame frame_set, frame_alone;
  const std::vector<Diver> divers{{200, 240}, {520, 260}};
  for (int f = 0; f < 240; ++f) {
    if (f == 120) {  // a discontinuity: both forget, and number on from where they were
      set.Reset();
      alone.Reset();
    }
    set.Update(frame_set.At(f, divers), p, 1);
    const TrackOutput &o = alone.Update(frame_alone.At(f, divers), p);
    EXPECT_EQ(set.primary().state, o.state);
    EXPECT_EQ(set.primary().cx, o.cx);
    EXPECT_EQ(set.primary().id, o.id);
    EXPECT_TRUE(set.others().empty());
  }
}

TEST(DiverTrackSet, TwoSlotsNeverStartOnOneDiver) {
  DiverTrackSet set;
  DiverTrackerParams p;
  Frame frame;
  const Diver a{360, 240};
  for (int f = 0; f < 150; ++f) {
    set.Update(frame.At(f, {a}), p, 2);
    EXPECT_TRUE(set.others().empty()) << f;
  }
  EXPECT_TRUE(Near(set.primary(), a));
}
