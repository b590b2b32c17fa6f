#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "gait/gait_detector.h"

using namespace divertrack;

namespace {

// Cell signals of a 7x7 grid: a level per cell, sensor-like noise, and optional
// oscillations, fed straight into the detector (no image).
struct SignalBench {
  CellGrid grid{720, 480, 180, 120, 0.5};
  GaitParams params;
  GaitSelection selection;
  std::mt19937 rng{5};
  std::vector<float> levels;

  SignalBench() {
    std::uniform_real_distribution<float> u(60.0f, 190.0f);
    for (int i = 0; i < grid.size(); ++i)
      levels.push_back(u(rng));
  }

  // Runs `frames` frames at `fps`; value(cell, t) adds to each cell's level.
  template <typename F>
  int Run(GaitDetector &d, int frames, double fps, F value, double noise = 0.02) {
    std::normal_distribution<float> n(0.0f, float(noise));
    std::vector<float> means(grid.size());
    int outputs = 0;
    for (int f = 0; f < frames; ++f) {
      const double t = f / fps;
      for (int c = 0; c < grid.size(); ++c)
        means[c] = levels[c] + float(value(c, t)) + n(rng);
      outputs += d.Push(means.data(), t, selection);
    }
    return outputs;
  }
};

}  // namespace

TEST(GaitDetector, FindsTheKickingCellAndItsFrequency) {
  SignalBench b;
  GaitDetector d(b.grid, b.params);
  b.Run(d, 60, 30.0,
        [](int c, double t) { return c == 24 ? 1.5 * std::sin(2 * M_PI * 1.5 * t) : 0.0; });
  const GaitResult &r = d.result();
  ASSERT_FALSE(r.candidates.empty());
  EXPECT_EQ(r.candidates[0].row * 7 + r.candidates[0].column, 24);
  EXPECT_NEAR(r.candidates[0].frequency, 1.5, 0.1);
  EXPECT_GT(r.candidates[0].score, 0.5);
}

TEST(GaitDetector, BandPowerOfASinusoidIsHalfItsSquaredAmplitude) {
  // Over a window of many cycles; a 1 s window loses part of a 1.5 Hz wave to the detrend.
  SignalBench b;
  b.params.window_seconds = 4.0;
  b.params.decay_seconds = 0.0;
  GaitDetector d(b.grid, b.params);
  b.Run(d, 150, 30.0,
        [](int c, double t) { return c == 24 ? 1.5 * std::sin(2 * M_PI * 1.5 * t) : 0.0; });
  ASSERT_FALSE(d.result().candidates.empty());
  EXPECT_NEAR(d.result().candidates[0].energy, 1.5 * 1.5 / 2, 0.1);
}

TEST(GaitDetector, FrequencyAcrossTheBand) {
  for (double f : {0.8, 1.2, 1.9, 2.6}) {
    SignalBench b;
    b.params.window_seconds = 2.0;
    GaitDetector d(b.grid, b.params);
    b.Run(d, 90, 30.0,
          [f](int c, double t) { return c == 10 ? 2.0 * std::sin(2 * M_PI * f * t) : 0.0; });
    ASSERT_FALSE(d.result().candidates.empty()) << f;
    EXPECT_NEAR(d.result().candidates[0].frequency, f, 0.1) << f;
  }
}

TEST(GaitDetector, QuietScenesGiveNoCandidates) {
  SignalBench b;
  GaitDetector d(b.grid, b.params);
  b.Run(d, 90, 30.0, [](int, double) { return 0.0; });
  EXPECT_TRUE(d.result().candidates.empty());
  for (float s : d.result().score)
    EXPECT_LT(s, b.selection.threshold);
}

TEST(GaitDetector, OutOfBandFlickerScoresLow) {
  SignalBench b;
  GaitDetector d(b.grid, b.params);
  b.Run(d, 60, 30.0,
        [](int c, double t) { return c == 30 ? 3.0 * std::sin(2 * M_PI * 8.0 * t) : 0.0; });
  EXPECT_LT(d.result().score[30], b.selection.threshold);
}

TEST(GaitDetector, CommonModeRejectionRemovesGlobalFlicker) {
  auto flicker = [](SignalBench &b) {
    return [&b](int c, double t) { return 0.05 * b.levels[c] * std::sin(2 * M_PI * 1.5 * t); };
  };
  {
    SignalBench b;
    GaitDetector d(b.grid, b.params);
    b.Run(d, 60, 30.0, flicker(b));
    EXPECT_TRUE(d.result().candidates.empty());
  }
  {
    SignalBench b;
    b.params.common_mode_rejection = false;
    GaitDetector d(b.grid, b.params);
    b.Run(d, 60, 30.0, flicker(b));
    EXPECT_FALSE(d.result().candidates.empty());  // the test scene really does flicker
  }
}

TEST(GaitDetector, KickStillFoundUnderGlobalFlicker) {
  SignalBench b;
  GaitDetector d(b.grid, b.params);
  b.Run(d, 60, 30.0, [&b](int c, double t) {
    return 0.05 * b.levels[c] * std::sin(2 * M_PI * 1.2 * t) +
           (c == 17 ? 2.0 * std::sin(2 * M_PI * 1.7 * t) : 0.0);
  });
  ASSERT_FALSE(d.result().candidates.empty());
  EXPECT_EQ(d.result().candidates[0].row * 7 + d.result().candidates[0].column, 17);
}

TEST(GaitDetector, IntervalGivesOneOutputPerInterval) {
  SignalBench b;
  b.params.window_seconds = 0.5;  // the paper: 15 frames at 30 fps
  b.selection.interval = 15;
  GaitDetector d(b.grid, b.params);
  EXPECT_EQ(d.window_frames(), 15);
  // Outputs at frames 15, 30, ..., 90.
  EXPECT_EQ(b.Run(d, 90, 30.0, [](int, double) { return 0.0; }), 6);
}

TEST(GaitDetector, SlidingWindowOutputsEveryFrameOnceFull) {
  SignalBench b;
  GaitDetector d(b.grid, b.params);
  EXPECT_EQ(b.Run(d, 100, 30.0, [](int, double) { return 0.0; }), 100 - 30 + 1);
  d.Reset();
  EXPECT_FALSE(d.filled());
  EXPECT_EQ(b.Run(d, 29, 30.0, [](int, double) { return 0.0; }), 0);
}

TEST(GaitDetector, FrequencyAxisFollowsTimestamps) {
  // Nominal rate 30 fps but frames really arrive at 24 fps: the spectrum must use the
  // timestamps, or a 1.5 Hz kick would read as 1.875 Hz.
  SignalBench b;
  b.params.window_seconds = 1.5;
  GaitDetector d(b.grid, b.params);
  b.Run(d, 80, 24.0,
        [](int c, double t) { return c == 3 ? 2.0 * std::sin(2 * M_PI * 1.5 * t) : 0.0; });
  ASSERT_FALSE(d.result().candidates.empty());
  EXPECT_NEAR(d.result().candidates[0].frequency, 1.5, 0.1);
  EXPECT_NEAR(d.result().sample_rate, 24.0, 0.01);
}

TEST(GaitDetector, BestSpectrumPeaksAtTheKick) {
  SignalBench b;
  GaitDetector d(b.grid, b.params);
  b.Run(d, 60, 30.0,
        [](int c, double t) { return c == 24 ? 2.0 * std::sin(2 * M_PI * 2.0 * t) : 0.0; });
  const GaitResult &r = d.result();
  ASSERT_EQ(r.best_cell, 24);
  size_t peak = 1;
  for (size_t k = 1; k < r.best_spectrum.size(); ++k)
    if (r.best_spectrum[k] > r.best_spectrum[peak])
      peak = k;
  EXPECT_NEAR(r.spectrum_frequency[peak], 2.0, 0.25);
  EXPECT_EQ(r.best_spectrum[0], 0.0);  // DC removed
}

TEST(GaitDetector, CompactKickOutscoresARegionInMotion) {
  // Caustics on a pool floor: the bottom three rows oscillate in the band with random
  // phases, as strongly as the kick. Only the kick is compact.
  SignalBench b;
  GaitDetector d(b.grid, b.params);
  std::vector<double> phase(b.grid.size());
  std::uniform_real_distribution<double> u(0.0, 2 * M_PI);
  for (double &p : phase)
    p = u(b.rng);
  b.Run(d, 60, 30.0, [&](int c, double t) {
    if (c >= 28)
      return 1.5 * std::sin(2 * M_PI * 1.6 * t + phase[c]);
    return c == 10 ? 1.5 * std::sin(2 * M_PI * 1.5 * t) : 0.0;
  });
  ASSERT_FALSE(d.result().candidates.empty());
  EXPECT_EQ(d.result().candidates[0].row * 7 + d.result().candidates[0].column, 10);
  EXPECT_GT(d.result().score[10], 1.5 * d.result().score[38]);
}
