// The cells' memory budget: the bytes are known before anything is allocated, and past the
// budget the nearest larger cells of the same aspect and overlap are used. What the tracker
// takes for a kick: a compact oscillation, not an incoherent flicker field.
#include <gtest/gtest.h>
#include <malloc.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define DIVERTRACK_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DIVERTRACK_ASAN 1
#endif
#endif
#ifdef DIVERTRACK_ASAN
// The sanitizer runtime's (GCC ships no header for it).
extern "C" size_t __sanitizer_get_current_allocated_bytes();
#endif

#include "gait/fourier_tracker.h"

using namespace divertrack;

namespace {

// The heap in use: glibc's count, or ASan's when its allocator replaces glibc's (mallinfo2
// then reports nothing).
size_t BytesInUse() {
#ifdef DIVERTRACK_ASAN
  return __sanitizer_get_current_allocated_bytes();
#else
  const struct mallinfo2 m = mallinfo2();
  return m.uordblks + m.hblkhd;
#endif
}

}  // namespace

TEST(CellMemory, MatchesWhatTheTrackerAllocates) {
  // Small cells, so that the cells dominate what Configure allocates (the crossing stage's
  // buffers do not depend on them).
  CellLayout layout;
  layout.cell_width = 16;
  layout.cell_height = 12;
  const GaitParams params;
  const size_t before = BytesInUse();
  FourierTracker tracker;
  ASSERT_TRUE(tracker.Configure(640, 480, layout, params));
  const double allocated = double(BytesInUse() - before);
  const double expected = double(CellMemoryBytes(tracker.grid(), params));
  EXPECT_GT(expected, 8e6);
  EXPECT_NEAR(allocated / expected, 1.0, 0.1) << allocated << " allocated";
}

TEST(CellMemory, GrowsWithTheWindow) {
  const CellGrid grid(640, 480, 16, 16, 0.5);
  GaitParams shorter, longer;
  longer.window_seconds = 4.0;
  EXPECT_GT(CellMemoryBytes(grid, longer), 3 * CellMemoryBytes(grid, shorter));
}

TEST(BudgetedGrid, KeepsTheCellsThatFit) {
  const GaitParams params;
  const CellGrid asked(640, 480, 16, 12, 0.5);
  const CellGrid got = BudgetedGrid(640, 480, 16, 12, 0.5, params, CellMemoryBytes(asked, params));
  EXPECT_EQ(got, asked);
}

TEST(BudgetedGrid, UsesTheNearestLargerCellsThatFit) {
  const GaitParams params;
  const CellGrid asked(640, 480, 16, 12, 0.5);
  const size_t budget = CellMemoryBytes(asked, params) / 3;
  const CellGrid got = BudgetedGrid(640, 480, 16, 12, 0.5, params, budget);
  ASSERT_FALSE(got.empty());
  EXPECT_LE(CellMemoryBytes(got, params), budget);
  EXPECT_GT(got.cell_width(), 16);
  // Same aspect (to the pixel) and the same overlap.
  EXPECT_EQ(got.cell_height(), static_cast<int>(std::lround(got.cell_width() * 12.0 / 16.0)));
  EXPECT_EQ(got.step_x(), static_cast<int>(std::lround(got.cell_width() * 0.5)));
  // Nearest: one pixel less wide does not fit.
  const int w = got.cell_width() - 1;
  const CellGrid smaller(640, 480, w, static_cast<int>(std::lround(w * 12.0 / 16.0)), 0.5);
  EXPECT_GT(CellMemoryBytes(smaller, params), budget);
}

TEST(BudgetedGrid, TallCellsKeepTheirAspect) {
  const GaitParams params;
  const CellGrid asked(640, 480, 10, 20, 0.5);
  const CellGrid got =
      BudgetedGrid(640, 480, 10, 20, 0.5, params, CellMemoryBytes(asked, params) / 2);
  ASSERT_FALSE(got.empty());
  EXPECT_GT(got.cell_height(), 20);
  EXPECT_EQ(got.cell_width(), static_cast<int>(std::lround(got.cell_height() * 0.5)));
}

TEST(FourierTracker, TinyDenseCellsStayWithinTheBudget) {
  // The probe: 4x4 px cells overlapping by 0.9 at 640x480 asked for 867 MB.
  CellLayout layout;
  layout.cell_width = 4;
  layout.cell_height = 4;
  layout.overlap = 0.9;
  const GaitParams params;
  ASSERT_GT(CellMemoryBytes(CellGrid(640, 480, 4, 4, 0.9), params), kCellMemoryBudget);
  FourierTracker tracker;
  ASSERT_TRUE(tracker.Configure(640, 480, layout, params));
  EXPECT_GT(tracker.grid().cell_width(), 4);
  EXPECT_EQ(tracker.grid().cell_width(), tracker.grid().cell_height());
  EXPECT_LE(CellMemoryBytes(tracker.grid(), params), kCellMemoryBudget);
}

namespace {

constexpr int kFieldWidth = 360, kFieldHeight = 240;
constexpr double kFieldRate = 30.0;

// A lit sea floor under water: below `floor_top` every 4x4 patch flickers in the kick band
// with its own frequencies and phases (caustics: bright, in the band, spatially incoherent);
// `kick` adds a dark 24x16 patch oscillating coherently at 1.5 Hz (a fin) above the floor.
class FloorScene {
 public:
  FloorScene(int floor_top, bool kick, double kick_amplitude = 60.0)
      : floor_top_(floor_top), kick_(kick), kick_amplitude_(kick_amplitude) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> hz(0.5, 3.0), phase(0.0, 2.0 * M_PI);
    for (int i = 0; i < (kFieldWidth / kPatch) * (kFieldHeight / kPatch); ++i) {
      Patch p;
      for (int k = 0; k < kWaves; ++k) {
        p.hz[k] = hz(rng);
        p.phase[k] = phase(rng);
      }
      patches_.push_back(p);
    }
    pixels_.resize(kFieldWidth * kFieldHeight);
  }
  LumaSource Frame(int frame) {
    const double t = frame / kFieldRate;
    std::normal_distribution<double> noise(0.0, 1.0);
    for (int y = 0; y < kFieldHeight; ++y)
      for (int x = 0; x < kFieldWidth; ++x) {
        double v = 90.0 + noise(rng_);
        if (y >= floor_top_) {
          const Patch &p = patches_[(y / kPatch) * (kFieldWidth / kPatch) + x / kPatch];
          v += 40.0;
          for (int k = 0; k < kWaves; ++k)
            v += 20.0 * std::sin(2.0 * M_PI * p.hz[k] * t + p.phase[k]);
        }
        if (kick_ && std::abs(x - kKickX) < 12 && std::abs(y - kKickY) < 8)
          v -= kick_amplitude_ * (1.0 + std::sin(2.0 * M_PI * 1.5 * t));
        pixels_[y * kFieldWidth + x] = static_cast<uint8_t>(std::clamp(v, 0.0, 255.0));
      }
    LumaSource s;
    s.data = pixels_.data();
    s.width = kFieldWidth;
    s.height = kFieldHeight;
    s.stride = kFieldWidth;
    return s;
  }
  static constexpr int kKickX = 250, kKickY = 110;

 private:
  // Each patch's light is a few waves of the band's frequencies (the water's surface).
  static constexpr int kWaves = 3;
  static constexpr int kPatch = 4;  // pixels: finer than the localiser's tiles, as caustics are
  struct Patch {
    double hz[kWaves], phase[kWaves];
  };
  int floor_top_;
  bool kick_;
  double kick_amplitude_;
  std::vector<Patch> patches_;
  std::vector<uint8_t> pixels_;
  std::mt19937 rng_{9};
};

// The candidates of the last of `frames` frames.
std::vector<GaitCandidate> Candidates(FloorScene *scene, int frames) {
  FourierTracker tracker;
  GaitParams params;
  params.sample_rate = kFieldRate;
  EXPECT_TRUE(tracker.Configure(kFieldWidth, kFieldHeight, CellLayout(), params));
  const GaitSelection selection;
  for (int i = 0; i < frames; ++i)
    tracker.Process(scene->Frame(i), i / kFieldRate, selection);
  return tracker.candidates();
}

}  // namespace

TEST(FourierTracker, AnIncoherentFlickerFieldLosesToAFainterCompactKick) {
  // The floor's cells score about as high as the fin's (the cells alone put the floor first
  // on 13 of the 31 analysed frames, and so did the tracker before the weighting), but the
  // floor's in-band power is spread over every tile of its region: the compact kick comes
  // first on every frame.
  FloorScene scene(kFieldHeight * 3 / 5, true, 30.0);
  FourierTracker tracker;
  GaitParams params;
  params.sample_rate = kFieldRate;
  ASSERT_TRUE(tracker.Configure(kFieldWidth, kFieldHeight, CellLayout(), params));
  const GaitSelection selection;
  int analysed = 0, floor_first_in_cells = 0;
  for (int i = 0; i < 60; ++i) {
    if (!tracker.Process(scene.Frame(i), i / kFieldRate, selection))
      continue;
    ++analysed;
    ASSERT_FALSE(tracker.cells().candidates.empty());
    floor_first_in_cells += tracker.cells().candidates[0].box.cy() > kFieldHeight * 3 / 5;
    ASSERT_FALSE(tracker.candidates().empty()) << "frame " << i;
    const GaitCandidate &best = tracker.candidates()[0];
    EXPECT_NEAR(best.box.cx(), FloorScene::kKickX, 30.0) << "frame " << i;
    EXPECT_NEAR(best.box.cy(), FloorScene::kKickY, 30.0) << "frame " << i;
  }
  EXPECT_EQ(analysed, 31);
  EXPECT_GT(floor_first_in_cells, analysed / 3);
}

TEST(FourierTracker, ACompactKickAboveAFlickeringFloorIsFound) {
  FloorScene scene(kFieldHeight * 3 / 5, true, 60.0);
  const std::vector<GaitCandidate> c = Candidates(&scene, 40);
  ASSERT_FALSE(c.empty());
  EXPECT_NEAR(c[0].box.cx(), FloorScene::kKickX, 30.0);
  EXPECT_NEAR(c[0].box.cy(), FloorScene::kKickY, 30.0);
  EXPECT_NEAR(c[0].frequency, 1.5, 0.2);
  EXPECT_GT(c[0].score, 0.5);
}
