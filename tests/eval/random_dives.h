// Randomised dives for the accuracy evaluation (issue 16): divertestsrc configurations drawn
// from a fixed master seed, each dimension of the scene from a documented range a real dive
// has. Plain C++ (no GStreamer): the draws are a pure function of (master seed, index).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace random_dives {

// A deterministic random stream (splitmix64). The <random> distributions are
// implementation-defined, so they would draw other dives on another standard library.
class Stream {
 public:
  explicit Stream(uint64_t seed) : state_(seed) {}
  uint64_t Next();
  double Uniform(double lo, double hi);  // [lo, hi)
  int Integer(int lo, int hi);           // [lo, hi], inclusive
  bool Chance(double p);
  // An index into weights (which need not sum to 1).
  int Pick(const std::vector<double> &weights);

 private:
  uint64_t state_;
};

// One drawn configuration: divertestsrc properties and the caps after it.
struct Dive {
  int index = 0;
  std::vector<std::pair<std::string, std::string>> properties;  // in draw order
  int width = 0, height = 0;
  int fps_n = 0, fps_d = 1;
  double seconds = 0;
  int frames = 0;

  void Set(const std::string &name, const std::string &value);
  void Set(const std::string &name, const char *value) { Set(name, std::string(value)); }
  void Set(const std::string &name, double value);  // two decimals
  void Set(const std::string &name, bool value);
  std::string Get(const std::string &name) const;  // "" when not drawn
  bool HasDiver() const { return Get("diver") != "false"; }

  std::string Properties() const;  // "seed=... fin-color=..." (divertestsrc's syntax)
  std::string Caps() const;        // "video/x-raw,width=...,height=...,framerate=N/D"
};

// One dimension of the scene: its name, what it is drawn from (for the report), and the draw.
// A draw may read what earlier dimensions drew (depth depends on the backdrop). Each dimension
// draws from a stream of its own, seeded by (master seed, dive index, dimension name), so
// adding a dimension, or changing one's range, leaves every other dimension's draws as they
// were.
struct Dimension {
  const char *name;
  const char *range;
  void (*draw)(Stream &stream, Dive *dive);
};

const std::vector<Dimension> &Dimensions();

// Every `kDiverFreeEvery`th dive (indexes 5, 11, ...) has no diver, so a false-output rate
// exists without depending on a draw.
constexpr int kDiverFreeEvery = 6;
// Seconds of video per dive: 20 one-second gait windows, enough for the trackers to settle
// and be scored on most of the clip, and short enough that 36 dives run in a few minutes.
constexpr double kSeconds = 20.0;

Dive Draw(uint64_t master_seed, int index);

}  // namespace random_dives
