// Deterministic randomness for the synthetic scene: a tiny PRNG whose output is defined by
// this code alone (std::*_distribution differ between standard libraries), smooth random
// signals that are closed-form functions of time (so any frame can be rendered on its own),
// and on/off schedules (glide pauses, exits).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace divertrack {

// SplitMix64: a full-period 64-bit generator, identical on every platform.
class SceneRng {
 public:
  explicit SceneRng(uint64_t seed, uint64_t stream = 0)
      : state_(seed * 0x9E3779B97F4A7C15ull ^ (stream + 1) * 0xD1B54A32D192ED03ull) {
    Next();
  }
  uint64_t Next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double Uniform() { return double(Next() >> 11) * (1.0 / 9007199254740992.0); }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Irwin-Hall (sum of 4 uniforms): near-Gaussian, unit variance, no libm involved.
  double Normal() {
    return (Uniform() + Uniform() + Uniform() + Uniform() - 2.0) * 1.7320508075688772;
  }
  bool Chance(double p) { return Uniform() < p; }

 private:
  uint64_t state_;
};

// Mixes several keys into one 64-bit seed (frame index, object id, ...).
inline uint64_t HashKeys(uint64_t a, uint64_t b, uint64_t c = 0) {
  SceneRng r(a ^ (b * 0xA24BAED4963EE407ull) ^ (c * 0x9FB21C651E98DF25ull), b + c);
  return r.Next();
}

// A smooth random signal in [-1, 1]: a normalised sum of sines whose frequencies are drawn in
// [min_hz, max_hz]. Closed form, with a closed-form integral for phase accumulation.
class SmoothSignal {
 public:
  SmoothSignal() = default;
  SmoothSignal(SceneRng &rng, double min_hz, double max_hz, int terms = 3) {
    double total = 0.0;
    for (int i = 0; i < terms && i < kMaxTerms; ++i) {
      omega_[i] = 2.0 * M_PI * rng.Uniform(min_hz, max_hz);
      phase_[i] = rng.Uniform(0.0, 2.0 * M_PI);
      amp_[i] = rng.Uniform(0.5, 1.0);
      total += amp_[i];
    }
    n_ = terms < kMaxTerms ? terms : kMaxTerms;
    for (int i = 0; i < n_; ++i)
      amp_[i] /= total;
  }
  double operator()(double t) const {
    double v = 0.0;
    for (int i = 0; i < n_; ++i)
      v += amp_[i] * std::sin(omega_[i] * t + phase_[i]);
    return v;
  }
  // Integral from 0 to t.
  double Integral(double t) const {
    double v = 0.0;
    for (int i = 0; i < n_; ++i)
      v += amp_[i] * (std::cos(phase_[i]) - std::cos(omega_[i] * t + phase_[i])) / omega_[i];
    return v;
  }

 private:
  static constexpr int kMaxTerms = 4;
  int n_ = 0;
  double omega_[kMaxTerms] = {};
  double phase_[kMaxTerms] = {};
  double amp_[kMaxTerms] = {};
};

// Alternating on/off intervals ("off" = gliding, or away from the view) with smooth ramps,
// laid out once for an hour and repeated after that.
class OnOffSchedule {
 public:
  OnOffSchedule() = default;
  // on_s/off_s: ranges of the interval lengths; first_on_max: the first "off" starts no later.
  OnOffSchedule(SceneRng &rng, double on_min, double on_max, double off_min, double off_max,
                double first_on_max);
  // 1 while on, 0 while off, a smooth (raised-cosine) ramp of `ramp` seconds around the edges.
  double Level(double t, double ramp_down, double ramp_up) const;
  // Which way the current/last "off" went (+1/-1), for exits to either side.
  int Side(double t) const;
  bool empty() const { return offs_.empty(); }

 private:
  struct Off {
    double start, end;
    int side;
  };
  std::vector<Off> offs_;
  double period_ = 0.0;
};

}  // namespace divertrack
