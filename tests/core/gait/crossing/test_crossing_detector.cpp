// The crossing-swimmer stage: SilhouetteExtractor, SilhouetteTracks and CrossingDetector on
// painted frames (a dark swimmer over water that brightens with depth).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "gait/cell_grid.h"
#include "gait/crossing/crossing_detector.h"
#include "gait/crossing/silhouette_extractor.h"
#include "gait/crossing/silhouette_tracks.h"
#include "gait/fourier_tracker.h"

namespace {

using divertrack::CellGrid;
using divertrack::CrossingDetector;
using divertrack::CrossingParams;
using divertrack::GaitCandidate;
using divertrack::LumaSource;
using divertrack::Silhouette;
using divertrack::SilhouetteExtractor;
using divertrack::SilhouetteTracks;

constexpr int kWidth = 360, kHeight = 240;
constexpr double kRate = 30.0;

struct Swimmer {
  double x0 = 60.0;      // body centre at t = 0
  double speed = 40.0;   // px/s, positive rightwards
  double beat = 2.4;     // Hz of the legs' vertical reach; 0 = still legs
  int body_width = 90;   // px
  int body_height = 14;  // px
  int legs_width = 30;   // px behind the body
  double reach = 10.0;   // px the legs reach above and below the body at the beat's peak
};

class Frame {
 public:
  Frame() : pixels_(kWidth * kHeight) {}
  LumaSource source() const {
    LumaSource s;
    s.data = pixels_.data();
    s.width = kWidth;
    s.height = kHeight;
    s.stride = kWidth;
    return s;
  }
  // Water brightening with depth, sensor noise, and the swimmer (30 grey levels darker).
  void Paint(const Swimmer &s, double t, std::mt19937 *rng, bool with_swimmer = true) {
    std::normal_distribution<double> noise(0.0, 1.5);
    const double cx = s.x0 + s.speed * t, cy = 110.0;
    const double legs = s.beat > 0.0 ? s.reach * std::fabs(std::sin(M_PI * s.beat * t)) : 0.0;
    const double trailing = s.speed >= 0.0 ? cx - 0.5 * s.body_width : cx + 0.5 * s.body_width;
    const double legs_x0 = s.speed >= 0.0 ? trailing - s.legs_width : trailing;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        double v = 70.0 + 0.25 * y + noise(*rng);
        const bool body =
            std::fabs(x - cx) < 0.5 * s.body_width && std::fabs(y - cy) < 0.5 * s.body_height;
        const bool leg = x >= legs_x0 && x < legs_x0 + s.legs_width &&
                         std::fabs(y - cy) < 0.5 * s.body_height + legs;
        if (with_swimmer && (body || leg))
          v -= 30.0;
        pixels_[y * kWidth + x] = static_cast<uint8_t>(std::clamp(v, 0.0, 255.0));
      }
  }
  void Speck(int x, int y) {
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx)
        pixels_[(y + dy) * kWidth + x + dx] = 250;
  }

 private:
  std::vector<uint8_t> pixels_;
};

TEST(SilhouetteExtractor, FindsTheSwimmerNotTheDepthGradientNorASpeck) {
  SilhouetteExtractor extractor(kWidth, kHeight);
  ASSERT_FALSE(extractor.empty());
  Frame f;
  std::mt19937 rng(1);
  Swimmer s;
  s.beat = 0.0;
  f.Paint(s, 0.0, &rng);
  f.Speck(300, 40);
  const std::vector<Silhouette> &found = extractor.Extract(f.source());
  ASSERT_EQ(found.size(), 1u) << "the gradient and the speck must not stand out";
  const Silhouette &sil = found[0];
  // Body 15..105 and legs -15..15 (cut by the border): 0..105 across, 103..117 down.
  EXPECT_NEAR(sil.box.x, 0, 2);
  EXPECT_NEAR(sil.box.x + sil.box.width, 105, 3);
  EXPECT_NEAR(sil.box.y, 103, 3);
  EXPECT_NEAR(sil.box.height, 14, 3);
  EXPECT_NEAR(sil.spread, 14.0 / std::sqrt(12.0), 1.5) << "the rows of a 14-row bar";
}

TEST(SilhouetteExtractor, RejectsFramesOfAnotherSize) {
  SilhouetteExtractor extractor(kWidth, kHeight);
  Frame f;
  LumaSource src = f.source();
  src.width = kWidth / 2;
  EXPECT_TRUE(extractor.Extract(src).empty());
}

TEST(SilhouetteTracks, FollowsOneSilhouetteAndDropsItWhenGone) {
  SilhouetteTracks tracks(10, 3, 4);
  std::vector<Silhouette> frame(1);
  frame[0].box = {100, 100, 60, 20};
  frame[0].spread = 5.0;
  for (int i = 0; i < 12; ++i) {
    frame[0].box.x = 100 + 2 * i;
    tracks.Update(frame);
  }
  auto active = [&] {
    return std::count_if(tracks.tracks().begin(), tracks.tracks().end(),
                         [](const divertrack::SilhouetteTrack &t) { return t.active; });
  };
  ASSERT_EQ(active(), 1);
  const auto &t = *std::find_if(tracks.tracks().begin(), tracks.tracks().end(),
                                [](const divertrack::SilhouetteTrack &t) { return t.active; });
  EXPECT_EQ(t.samples, 12);
  // The window (10 samples) ends with the newest: left edges 104 .. 122.
  EXPECT_DOUBLE_EQ(t.History(t.left)[0], 104.0);
  EXPECT_DOUBLE_EQ(t.History(t.left)[9], 122.0);
  EXPECT_DOUBLE_EQ(t.History(t.right)[9], 182.0);
  const std::vector<Silhouette> none;
  for (int i = 0; i < 3; ++i)
    tracks.Update(none);
  EXPECT_EQ(active(), 1) << "held through three misses";
  EXPECT_DOUBLE_EQ(t.History(t.left)[9], 122.0) << "a miss repeats the last sample";
  tracks.Update(none);
  EXPECT_EQ(active(), 0);
}

// Runs `seconds` of a swimmer through a detector; returns the candidates of the last frame.
std::vector<GaitCandidate> Detections(const Swimmer &s, double seconds,
                                      const CrossingParams &params = CrossingParams()) {
  CrossingDetector detector(kWidth, kHeight, kRate, 0.5, 3.0, params);
  EXPECT_EQ(detector.empty(), !params.enabled);
  const CellGrid grid(kWidth, kHeight, 90, 60, 0.5);
  Frame f;
  std::mt19937 rng(7);
  std::vector<GaitCandidate> candidates;
  const int frames = static_cast<int>(seconds * kRate);
  for (int i = 0; i < frames; ++i) {
    f.Paint(s, i / kRate, &rng);
    detector.Push(f.source());
  }
  detector.Update();
  detector.Detect(grid, &candidates);
  return candidates;
}

TEST(CrossingDetector, FindsASwimmerWhoseOutlineBeats) {
  Swimmer s;
  const std::vector<GaitCandidate> c = Detections(s, 3.5);
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].kind, divertrack::GaitKind::kCrossing);
  // |sin(pi f t)| repeats at f: the legs reach out twice per cycle of sin(pi f t).
  EXPECT_NEAR(c[0].frequency, s.beat, 0.1);
  EXPECT_GT(c[0].score, 0.5);
  const double cx = s.x0 + s.speed * (3.5 - 1.0 / kRate);
  EXPECT_TRUE(c[0].box.Contains(cx, 110.0));
  EXPECT_GT(c[0].energy, 0.0);
}

TEST(CrossingDetector, FindsOneSwimmingLeftToo) {
  Swimmer s;
  s.x0 = 300.0;
  s.speed = -40.0;
  ASSERT_EQ(Detections(s, 3.5).size(), 1u);
}

TEST(CrossingDetector, NeedsAFullWindow) {
  EXPECT_TRUE(Detections(Swimmer(), 2.5).empty());
}

TEST(CrossingDetector, IgnoresStillLegs) {
  Swimmer s;
  s.beat = 0.0;
  EXPECT_TRUE(Detections(s, 3.5).empty());
}

TEST(CrossingDetector, IgnoresWhatBeatsInPlace) {
  Swimmer s;
  s.x0 = 180.0;
  s.speed = 0.0;  // a plant swaying, a diver seen from behind: left to the cells
  EXPECT_TRUE(Detections(s, 3.5).empty());
}

TEST(CrossingDetector, IgnoresABeatOutsideTheBand) {
  Swimmer s;
  s.beat = 6.0;
  EXPECT_TRUE(Detections(s, 3.5).empty());
}

TEST(CrossingDetector, IgnoresWhatIsTallerThanLong) {
  Swimmer s;
  s.body_width = 20;
  s.body_height = 60;
  s.legs_width = 10;
  EXPECT_TRUE(Detections(s, 3.5).empty());
}

TEST(CrossingDetector, IgnoresSpecks) {
  Swimmer s;
  s.body_width = 20;  // 30 px with the legs, under a tenth of the frame: a fish
  s.legs_width = 10;
  EXPECT_TRUE(Detections(s, 3.5).empty());
}

TEST(CrossingDetector, HoldsASwimmerThatStopsWhileItsEdgesStayCoherent) {
  // A swimmer crosses for 3.5 s, then stops (a turn) still kicking: it stays a swimmer. Then
  // its outline starts jumping sideways by more than its height (90 px against about 34, as
  // a plant's outline does once a rock the camera carried past merged with it): it is
  // dropped within a window.
  CrossingDetector detector(kWidth, kHeight, kRate, 0.5, 3.0, CrossingParams());
  const CellGrid grid(kWidth, kHeight, 90, 60, 0.5);
  Frame f;
  std::mt19937 rng(7);
  Swimmer s;
  const double crossed = 3.5, stopped = 7.0, jumping = 10.5;
  const double stop_x = s.x0 + s.speed * crossed;
  std::vector<GaitCandidate> c;
  auto run = [&](double from, double to, double jump) {
    int found = 0;
    for (int i = static_cast<int>(from * kRate); i < static_cast<int>(to * kRate); ++i) {
      const double t = i / kRate;
      Swimmer now = s;
      if (t >= crossed) {
        now.speed = 0.0;  // legs still trailing on the left
        now.x0 = stop_x + ((i / 3) % 2 ? jump : 0.0);
      }
      f.Paint(now, t, &rng);
      detector.Push(f.source());
      c.clear();
      detector.Update();
      detector.Detect(grid, &c);
      found += !c.empty();
    }
    return found;
  };
  EXPECT_GT(run(0.0, crossed, 0.0), 0) << "it crossed";
  const int frames = static_cast<int>((stopped - crossed) * kRate);
  EXPECT_EQ(run(crossed, stopped, 0.0), frames) << "held while it stops, kicking";
  run(stopped, jumping, 90.0);
  EXPECT_TRUE(c.empty()) << "not held once its edges jump";
}

TEST(CrossingDetector, DisabledFindsNothing) {
  CrossingParams off;
  off.enabled = false;
  CrossingDetector detector(kWidth, kHeight, kRate, 0.5, 3.0, off);
  EXPECT_TRUE(detector.empty());
  EXPECT_TRUE(Detections(Swimmer(), 3.5, off).empty());
}

TEST(FourierTracker, TogglingCrossingKeepsTheCellsHistory) {
  divertrack::FourierTracker tracker;
  divertrack::GaitParams params;
  params.sample_rate = kRate;
  ASSERT_TRUE(tracker.Configure(kWidth, kHeight, divertrack::CellLayout(), params));
  Frame f;
  std::mt19937 rng(3);
  const divertrack::GaitSelection selection;
  int i = 0;
  for (; i < 40; ++i) {
    f.Paint(Swimmer(), i / kRate, &rng);
    tracker.Process(f.source(), i / kRate, selection);
  }
  CrossingParams off;
  off.enabled = false;
  ASSERT_TRUE(tracker.Configure(kWidth, kHeight, divertrack::CellLayout(), params, off));
  f.Paint(Swimmer(), i / kRate, &rng);
  EXPECT_TRUE(tracker.Process(f.source(), i / kRate, selection)) << "the 1 s window restarted";
  params.window_seconds = 2.0;
  ASSERT_TRUE(tracker.Configure(kWidth, kHeight, divertrack::CellLayout(), params, off));
  ++i;
  f.Paint(Swimmer(), i / kRate, &rng);
  EXPECT_FALSE(tracker.Process(f.source(), i / kRate, selection)) << "a new window must refill";
}

}  // namespace
