// Test scenes for the gait tracker, drawn in the tests themselves: a textured static
// background, patches whose brightness oscillates, global flicker and sensor noise.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace divertrack_test {

struct OscillatingPatch {
  int x, y, width, height;
  double frequency;  // Hz
  double amplitude;  // grey levels
};

class GaitScene {
 public:
  GaitScene(int width, int height, uint32_t seed = 1) : width_(width), height_(height), rng_(seed) {
    // Smooth texture: a few sinusoidal gratings plus per-pixel grain, values ~60..190.
    background_.resize(static_cast<size_t>(width) * height);
    std::uniform_real_distribution<double> grain(-12.0, 12.0);
    for (int y = 0; y < height; ++y)
      for (int x = 0; x < width; ++x) {
        const double v = 125.0 + 30.0 * std::sin(x * 0.031 + y * 0.017) +
                         20.0 * std::sin(x * 0.0071 - y * 0.043) + grain(rng_);
        background_[static_cast<size_t>(y) * width + x] = v;
      }
  }

  std::vector<OscillatingPatch> patches;
  double flicker_frequency = 0.0;  // whole-frame multiplicative flicker, Hz (0 = none)
  double flicker_depth = 0.0;      // relative, e.g. 0.1 = +-10%
  double noise_sigma = 0.0;        // grey levels, fresh every frame

  int width() const { return width_; }
  int height() const { return height_; }

  // Renders the frame at time t seconds into a GRAY8 plane with the given stride.
  void Render(double t, uint8_t *dst, long stride) {
    // Noise: consecutive samples of a fixed pool of unit Gaussians from a random start each
    // frame. Drawing a fresh Gaussian per pixel was 90% of the element tests' time (perf), and
    // under valgrind made fouriergait's test take most of an hour; random starts keep the noise
    // uncorrelated from frame to frame.
    const float *noise = nullptr;
    if (noise_sigma > 0.0) {
      if (noise_pool_.empty()) {
        std::normal_distribution<float> unit(0.0f, 1.0f);
        noise_pool_.resize(kNoisePool + static_cast<size_t>(width_) * height_);
        for (float &n : noise_pool_)
          n = unit(rng_);
      }
      noise = noise_pool_.data() + rng_() % kNoisePool;
    }
    const double gain = flicker_frequency > 0.0
                            ? 1.0 + flicker_depth * std::sin(2 * M_PI * flicker_frequency * t)
                            : 1.0;
    // Each patch's offset once per frame, not per pixel: the element tests render hundreds of
    // 720x480 frames, under valgrind too.
    offsets_.clear();
    for (const OscillatingPatch &p : patches)
      offsets_.push_back(p.amplitude * std::sin(2 * M_PI * p.frequency * t));
    for (int y = 0; y < height_; ++y) {
      uint8_t *row = dst + y * stride;
      for (int x = 0; x < width_; ++x) {
        double v = background_[static_cast<size_t>(y) * width_ + x];
        for (size_t i = 0; i < patches.size(); ++i) {
          const OscillatingPatch &p = patches[i];
          if (x >= p.x && x < p.x + p.width && y >= p.y && y < p.y + p.height)
            v += offsets_[i];
        }
        v *= gain;
        if (noise)
          v += noise_sigma * noise[static_cast<size_t>(y) * width_ + x];
        row[x] = static_cast<uint8_t>(std::lround(std::fmin(255.0, std::fmax(0.0, v))));
      }
    }
  }

 private:
  int width_, height_;
  std::mt19937 rng_;
  std::vector<double> background_;
  std::vector<double> offsets_;  // per patch, this frame
  static constexpr size_t kNoisePool = 1 << 20;
  std::vector<float> noise_pool_;  // kNoisePool + one frame of unit Gaussians
};

}  // namespace divertrack_test
