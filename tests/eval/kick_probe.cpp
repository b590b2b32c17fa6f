// kick_probe: a research probe for the side-on (lateral) diver, docs/lateral.md. Not a test and
// not a tracker: it asks how well *any* detector built on moving fine tiles could do, so that
// the next detector is designed from measurements rather than guesses.
//
//   kick_probe [--scenario S] [--seed K] [--frames N] [--window-seconds W] [--tile WxH]
//              [--max-speed V] [--speeds N] [--normalise none|cfar] [--min-frequency F]
//              [--max-frequency F] [--step N] [--pool P] [--link K]
//              [--channel luma|contrast|both] [--quantile Q] [--misses]
//   kick_probe --diver-contrast [--scenario S] [--seed K] [--frames N]
//
// Renders the scenario with divertestsrc's renderer (GRAY8, 720x480), keeps the last W
// seconds of 4x4-pixel block means, and every `step` frames scores every tile (WxH pixels,
// half a tile apart) along every horizontal speed hypothesis (N speeds evenly spaced in
// [-V, V] px/s): the tile's mean over the window, sampled along the path it would take if it
// moved with the diver, detrended, fitted with a sinusoid at each probe frequency (0.1 Hz apart
// from --min-frequency to --max-frequency). With --normalise cfar each fitted power is divided by
// the median (or --quantile Q) power of all tiles and speeds at that frequency (a
// constant-false-alarm normalisation:
// most of the frame is water). The best (tile, speed, frequency) is the probe's detection; it
// prints how often its centre lies in the truth diver box (and within half a tile of it) and in
// the truth fins box on visible, kicking frames.
// --pool P sums each frequency's normalised power over the tiles within P steps (same speed);
// --channel contrast analyses each pixel's distance from the frame's median colour instead of
// luma, --channel both adds the two signals' normalised powers (each over its own medians);
// --link K instead follows the best path through each analysis's K best (a path extends one
// of the previous analysis's whose position, moved at its speed, lands within a tile);
// --misses prints where each miss was. --diver-contrast instead renders the scene with and
// without the diver and prints the luma difference the diver makes, in and outside the fins box.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "scene/dive_scene.h"
#include "scene/pixel_output.h"
#include "scene/scene_config.h"

namespace {

using divertrack::Box;
using divertrack::DiveScene;
using divertrack::ImageOut;
using divertrack::PixelFormat;
using divertrack::Scenario;
using divertrack::SceneConfig;
using divertrack::SceneTruth;

constexpr int kWidth = 720, kHeight = 480, kFpsN = 30000, kFpsD = 1001;
constexpr int kBlock = 4;  // pixels per block side
constexpr double kProbeStep = 0.1;
constexpr double kPathMemory = 0.8;  // per analysis: a path's past counts less and less

struct Options {
  std::string scenario = "lateral";
  uint32_t seed = 1;
  int frames = 900;
  double window_seconds = 2.0;
  int tile_width = 32, tile_height = 24;
  double max_speed = 100.0;
  int speeds = 5;
  bool cfar = true;
  double min_frequency = 0.8, max_frequency = 2.8;
  int step = 3;
  bool misses = false;                 // print every miss
  bool diver_contrast = false;         // only measure the diver's luma contrast
  bool luma = true, contrast = false;  // the signals analysed (each normalised on its own)
  double quantile = 0.5;  // the cfar reference: this quantile of the powers per frequency
  int pool = 0;           // tiles each side whose power adds to a tile's score
  int link = 0;           // 0: one frame's best; K: the best path through each frame's K best
};

bool Inside(const Box &b, double x, double y) {
  return x >= b.x && x < b.x + b.width && y >= b.y && y < b.y + b.height;
}

// Integral images of the block means of the last `window` frames, oldest overwritten.
class BlockHistory {
 public:
  BlockHistory(int columns, int rows, int window)
      : columns_(columns),
        rows_(rows),
        window_(window),
        sums_(static_cast<size_t>(window) * (columns + 1) * (rows + 1), 0.0),
        means_(static_cast<size_t>(columns) * rows) {}

  void Push(const uint8_t *gray, int stride, int64_t frame) {
    std::fill(means_.begin(), means_.end(), 0.0);
    for (int y = 0; y < rows_ * kBlock; ++y) {
      const uint8_t *row = gray + static_cast<size_t>(y) * stride;
      double *out = &means_[static_cast<size_t>(y / kBlock) * columns_];
      for (int x = 0; x < columns_ * kBlock; ++x)
        out[x / kBlock] += row[x];
    }
    double *integral = Slot(frame);
    const int pitch = columns_ + 1;
    for (int x = 0; x <= columns_; ++x)
      integral[x] = 0.0;
    for (int y = 1; y <= rows_; ++y) {
      double run = 0.0;
      integral[y * pitch] = 0.0;
      for (int x = 1; x <= columns_; ++x) {
        run += means_[static_cast<size_t>(y - 1) * columns_ + x - 1] / (kBlock * kBlock);
        integral[y * pitch + x] = integral[(y - 1) * pitch + x] + run;
      }
    }
  }
  // Mean of blocks [x, x + w) x [y, y + h) of frame `frame` (still in the window).
  double Mean(int64_t frame, int x, int y, int w, int h) const {
    const double *s = Slot(frame);
    const int pitch = columns_ + 1;
    return (s[(y + h) * pitch + x + w] - s[y * pitch + x + w] - s[(y + h) * pitch + x] +
            s[y * pitch + x]) /
           (w * h);
  }

 private:
  double *Slot(int64_t frame) {
    return &sums_[static_cast<size_t>(frame % window_) * (columns_ + 1) * (rows_ + 1)];
  }
  const double *Slot(int64_t frame) const {
    return &sums_[static_cast<size_t>(frame % window_) * (columns_ + 1) * (rows_ + 1)];
  }
  int columns_, rows_, window_;
  std::vector<double> sums_, means_;
};

// A GRAY8 frame of the probe's size at `pixels`.
ImageOut GrayOut(uint8_t *pixels) {
  ImageOut out;
  out.format = PixelFormat::kGray8;
  out.width = kWidth;
  out.height = kHeight;
  out.data[0] = pixels;
  out.stride[0] = kWidth;
  return out;
}

// The diver's own luma contrast: the scene rendered with and without the diver (the same seed
// draws the same water, snow and fish), compared pixel by pixel every second.
int PrintDiverContrast(const Options &o, Scenario scenario) {
  SceneConfig with;
  with.seed = o.seed;
  divertrack::ApplyScenario(scenario, &with);
  if (!with.diver) {
    std::fprintf(stderr, "kick_probe: %s has no diver\n", o.scenario.c_str());
    return 2;
  }
  SceneConfig without = with;
  without.diver = false;
  DiveScene scene_with, scene_without;
  scene_with.Configure(with, kWidth, kHeight, kFpsN, kFpsD);
  scene_without.Configure(without, kWidth, kHeight, kFpsN, kFpsD);
  std::vector<uint8_t> luma_with(static_cast<size_t>(kWidth) * kHeight), luma_without(luma_with);
  ImageOut out = GrayOut(luma_with.data());
  std::vector<int> fins, body;  // luma with minus without, per changed pixel
  int64_t background_changed = 0;
  const int step = static_cast<int>(std::lround(static_cast<double>(kFpsN) / kFpsD));
  for (int64_t f = 0; f < o.frames; f += step) {
    out.data[0] = luma_with.data();
    const SceneTruth truth = scene_with.Render(f, out);
    out.data[0] = luma_without.data();
    scene_without.Render(f, out);
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const size_t i = static_cast<size_t>(y) * kWidth + x;
        const int d = int(luma_with[i]) - int(luma_without[i]);
        if (!truth.visible || !Inside(truth.diver, x, y)) {
          background_changed += d != 0;
          continue;
        }
        if (d != 0)
          (Inside(truth.fins, x, y) ? fins : body).push_back(d);
      }
  }
  auto quantile = [](std::vector<int> &v, double q) {
    if (v.empty())
      return 0;
    const size_t k = static_cast<size_t>(q * (v.size() - 1));
    std::nth_element(v.begin(), v.begin() + k, v.end());
    return v[k];
  };
  std::printf(
      "%s seed %u, one frame a second of %d: luma with minus without the diver, per changed "
      "pixel: in the fins box %zu px, p10 %+d p50 %+d p90 %+d; elsewhere on the diver %zu px, "
      "p10 %+d p50 %+d p90 %+d; changed pixels outside the diver box %lld\n",
      o.scenario.c_str(), o.seed, o.frames, fins.size(), quantile(fins, 0.1), quantile(fins, 0.5),
      quantile(fins, 0.9), body.size(), quantile(body, 0.1), quantile(body, 0.5),
      quantile(body, 0.9), static_cast<long long>(background_changed));
  return 0;
}

// Each pixel's distance from the water: |RGB - the frame's median RGB| (L1, halved), so the
// bright fins and the dark legs both stand out with one sign. `out` is kWidth x kHeight.
void WaterDistance(const cv::Mat &rgb, uint8_t *out) {
  int water[3];
  for (int ch = 0; ch < 3; ++ch) {
    int histogram[256] = {0}, seen = 0, total = 0;
    for (int y = 0; y < kHeight; y += 4)
      for (int x = 0; x < kWidth; x += 4, ++total)
        histogram[rgb.ptr<uint8_t>(y)[3 * x + ch]]++;
    water[ch] = 0;
    while (water[ch] < 255 && (seen += histogram[water[ch]]) < total / 2)
      water[ch]++;
  }
  for (int y = 0; y < kHeight; ++y) {
    const uint8_t *in = rgb.ptr<uint8_t>(y);
    for (int x = 0; x < kWidth; ++x) {
      const int d = std::abs(in[3 * x] - water[0]) + std::abs(in[3 * x + 1] - water[1]) +
                    std::abs(in[3 * x + 2] - water[2]);
      out[static_cast<size_t>(y) * kWidth + x] = static_cast<uint8_t>(std::min(255, d / 2));
    }
  }
}

int Run(const Options &o, Scenario scenario) {
  SceneConfig config;
  config.seed = o.seed;
  divertrack::ApplyScenario(scenario, &config);
  DiveScene scene;
  scene.Configure(config, kWidth, kHeight, kFpsN, kFpsD);
  const double fps = static_cast<double>(kFpsN) / kFpsD;
  const int window = std::max(8, static_cast<int>(std::lround(o.window_seconds * fps)));
  const int columns = kWidth / kBlock, rows = kHeight / kBlock;
  const int tw = std::max(2, o.tile_width / kBlock), th = std::max(2, o.tile_height / kBlock);
  const int sx = std::max(1, tw / 2), sy = std::max(1, th / 2);
  const int tile_columns = (columns - tw) / sx + 1, tile_rows = (rows - th) / sy + 1;

  std::vector<double> frequencies;
  for (double f = o.min_frequency; f <= o.max_frequency + 1e-9; f += kProbeStep)
    frequencies.push_back(f);
  const int nf = static_cast<int>(frequencies.size());
  // Per frequency, the window's cosine and sine and their squared norms.
  std::vector<double> cosines(static_cast<size_t>(nf) * window),
      sines(static_cast<size_t>(nf) * window), norms(2 * nf, 0.0);
  for (int k = 0; k < nf; ++k)
    for (int i = 0; i < window; ++i) {
      const double phase = 2.0 * M_PI * frequencies[k] * i / fps;
      cosines[k * window + i] = std::cos(phase);
      sines[k * window + i] = std::sin(phase);
      norms[2 * k] += std::cos(phase) * std::cos(phase);
      norms[2 * k + 1] += std::sin(phase) * std::sin(phase);
    }
  std::vector<double> speeds;
  for (int v = 0; v < o.speeds; ++v)
    speeds.push_back(o.speeds > 1 ? -o.max_speed + 2.0 * o.max_speed * v / (o.speeds - 1) : 0.0);

  // Channel 0 is luma, 1 the distance from the water colour; hypotheses of a channel that is
  // not analysed are never made.
  BlockHistory history[2] = {BlockHistory(columns, rows, window),
                             BlockHistory(columns, rows, window)};
  const bool analysed[2] = {o.luma, o.contrast};
  std::vector<uint8_t> gray(static_cast<size_t>(kWidth) * kHeight), distance(gray.size());
  const ImageOut out = GrayOut(gray.data());

  struct Hypothesis {
    int channel, speed, column, row;
  };
  std::vector<Hypothesis> hypotheses;
  struct Path {
    double x, y;
    int speed;
    double total;  // log cfar score plus the discounted total of the path it extends
  };
  std::vector<Path> paths, current;
  std::vector<size_t> order;
  std::vector<int> index;  // (channel, speed, row, column) -> hypothesis, -1 if not made
  int64_t last_analysis = 0;
  std::vector<double> power, median(2 * nf), scratch, signal(window), scores;
  int kicking = 0, hits = 0, near_hits = 0, fin_hits = 0, speed_hits = 0;
  double previous_cx = NAN;
  for (int64_t f = 0; f < o.frames; ++f) {
    SceneTruth truth;
    const cv::Mat &rgb = scene.RenderRgb(f, &truth);
    divertrack::WriteImage(rgb, out);
    if (o.luma)
      history[0].Push(gray.data(), kWidth, f);
    if (o.contrast) {
      WaterDistance(rgb, distance.data());
      history[1].Push(distance.data(), kWidth, f);
    }
    // The truth diver's horizontal speed, for the "right speed" rate: the box centre's change
    // over one frame, noisy because the box's extent changes with the kick.
    const double truth_cx = truth.diver.x + truth.diver.width / 2.0;
    const double truth_speed = (truth_cx - previous_cx) * fps;
    previous_cx = truth.visible ? truth_cx : NAN;
    if (f < window - 1 || f % o.step != 0 || !truth.visible || !truth.kicking)
      continue;

    hypotheses.clear();
    power.clear();
    for (int ch = 0; ch < 2; ++ch)
      for (int v = 0; v < o.speeds && analysed[ch]; ++v)
        for (int r = 0; r < tile_rows; ++r)
          for (int c = 0; c < tile_columns; ++c) {
            bool inside = true;
            for (int age = 0; age < window && inside; ++age) {
              const int x = c * sx - static_cast<int>(std::lround(speeds[v] * age / fps / kBlock));
              inside = x >= 0 && x + tw <= columns;
              if (inside)
                signal[window - 1 - age] = history[ch].Mean(f - age, x, r * sy, tw, th);
            }
            if (!inside)
              continue;
            // Remove the mean and the linear drift (a body edge or a slow light change).
            const double mid = (window - 1) / 2.0;
            double sum = 0.0, slope_num = 0.0, slope_den = 0.0;
            for (int i = 0; i < window; ++i) {
              sum += signal[i];
              slope_num += (i - mid) * signal[i];
              slope_den += (i - mid) * (i - mid);
            }
            const double mean = sum / window, slope = slope_num / slope_den;
            for (int i = 0; i < window; ++i)
              signal[i] -= mean + slope * (i - mid);
            hypotheses.push_back({ch, v, c, r});
            for (int k = 0; k < nf; ++k) {
              double a = 0.0, b = 0.0;
              for (int i = 0; i < window; ++i) {
                a += cosines[k * window + i] * signal[i];
                b += sines[k * window + i] * signal[i];
              }
              power.push_back((a * a / norms[2 * k] + b * b / norms[2 * k + 1]) / window);
            }
          }
    const size_t count = hypotheses.size();
    if (count == 0)
      continue;
    for (int ch = 0; ch < 2; ++ch)
      for (int k = 0; k < nf; ++k) {
        median[ch * nf + k] = 1.0;
        if (!o.cfar)
          continue;
        scratch.clear();
        for (size_t h = 0; h < count; ++h)
          if (hypotheses[h].channel == ch)
            scratch.push_back(power[h * nf + k]);
        if (scratch.empty())
          continue;
        const size_t q = std::min(scratch.size() - 1,
                                  static_cast<size_t>(o.quantile * (scratch.size() - 1) + 0.5));
        std::nth_element(scratch.begin(), scratch.begin() + q, scratch.end());
        median[ch * nf + k] = scratch[q] + 1e-6;
      }
    // A tile's score: its best frequency's normalised power, summed (at that frequency) over
    // the tiles within `pool` steps at the same speed, so an extended oscillator (a pair of
    // legs) outweighs a compact one (a fish's tail).
    // With both channels, a tile's pooled power adds the other channel's at the same place,
    // speed and frequency (each over its own median): evidence from either signal counts.
    auto slot = [&](int channel, int speed, int row, int column) {
      return ((static_cast<size_t>(channel) * o.speeds + speed) * tile_rows + row) * tile_columns +
             column;
    };
    index.assign(2 * static_cast<size_t>(o.speeds) * tile_rows * tile_columns, -1);
    for (size_t h = 0; h < count; ++h) {
      const Hypothesis &q = hypotheses[h];
      index[slot(q.channel, q.speed, q.row, q.column)] = static_cast<int>(h);
    }
    scores.assign(count, 0.0);
    for (size_t h = 0; h < count; ++h)
      for (int k = 0; k < nf; ++k) {
        double pooled = 0.0;
        for (int ch = 0; ch < 2; ++ch)
          for (int dr = -o.pool; dr <= o.pool; ++dr)
            for (int dc = -o.pool; dc <= o.pool; ++dc) {
              const int r = hypotheses[h].row + dr, c = hypotheses[h].column + dc;
              if (r < 0 || c < 0 || r >= tile_rows || c >= tile_columns)
                continue;
              const int n = index[slot(ch, hypotheses[h].speed, r, c)];
              if (n >= 0)
                pooled += power[static_cast<size_t>(n) * nf + k] / median[ch * nf + k];
            }
        scores[h] = std::max(scores[h], pooled);
      }
    size_t best = 0;
    for (size_t h = 1; h < count; ++h)
      if (scores[h] > scores[best])
        best = h;
    double cx = (hypotheses[best].column * sx + tw / 2.0) * kBlock;
    double cy = (hypotheses[best].row * sy + th / 2.0) * kBlock;
    int best_speed = hypotheses[best].speed;
    if (o.link > 0) {
      // Each of this frame's K best extends the best-scoring previous path whose position,
      // moved at its speed, lands within a tile of it at the same speed (+-1 step).
      order.resize(count);
      for (size_t h = 0; h < count; ++h)
        order[h] = h;
      const size_t k_best = std::min<size_t>(o.link, count);
      std::partial_sort(order.begin(), order.begin() + k_best, order.end(),
                        [&](size_t a, size_t b) { return scores[a] > scores[b]; });
      const double dt = (f - last_analysis) / fps;
      current.clear();
      for (size_t i = 0; i < k_best; ++i) {
        const Hypothesis &h = hypotheses[order[i]];
        Path p{(h.column * sx + tw / 2.0) * kBlock, (h.row * sy + th / 2.0) * kBlock, h.speed,
               std::log(scores[order[i]])};
        double carried = 0.0;
        for (const Path &q : paths)
          if (std::abs(q.speed - p.speed) <= 1 &&
              std::fabs(q.x + speeds[q.speed] * dt - p.x) <= tw * kBlock &&
              std::fabs(q.y - p.y) <= th * kBlock)
            carried = std::max(carried, q.total);
        p.total += kPathMemory * carried;
        current.push_back(p);
      }
      paths.swap(current);
      last_analysis = f;
      const Path &top =
          *std::max_element(paths.begin(), paths.end(),
                            [](const Path &a, const Path &b) { return a.total < b.total; });
      cx = top.x;
      cy = top.y;
      best_speed = top.speed;
    }
    kicking++;
    if (o.misses && !Inside(truth.diver, cx, cy))
      std::printf("miss: frame %lld at %.0f,%.0f, %.0f px/s\n", static_cast<long long>(f), cx, cy,
                  speeds[best_speed]);
    hits += Inside(truth.diver, cx, cy);
    // Within half a tile of the box: the tile overlaps the diver (a fin tip at the box's edge).
    const Box near{truth.diver.x - tw * kBlock / 2, truth.diver.y - th * kBlock / 2,
                   truth.diver.width + tw * kBlock, truth.diver.height + th * kBlock};
    near_hits += Inside(near, cx, cy);
    fin_hits += Inside(truth.fins, cx, cy);
    speed_hits += std::isfinite(truth_speed) && std::fabs(speeds[best_speed] - truth_speed) <=
                                                    o.max_speed / std::max(1, o.speeds - 1);
  }
  auto percent = [&](int n) { return kicking ? 100.0 * n / kicking : 0.0; };
  std::printf(
      "%s seed %u: %d analysed kicking frames; window %.2f s, tile %dx%d px, %d speeds up to "
      "%.0f px/s, %s, %s, %s; best detection in diver box %.1f%%, within half a tile of it %.1f%%, "
      "in fins box %.1f%%, at the diver's speed %.1f%%\n",
      o.scenario.c_str(), o.seed, kicking, window / fps, tw * kBlock, th * kBlock, o.speeds,
      o.max_speed,
      o.luma && o.contrast ? "luma and colour distance" : (o.luma ? "luma" : "colour distance"),
      o.cfar ? "cfar" : "raw power", o.link ? "linked paths" : "one frame", percent(hits),
      percent(near_hits), percent(fin_hits), percent(speed_hits));
  return 0;
}

}  // namespace

int main(int argc, char **argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--misses" || a == "--diver-contrast") {
      (a == "--misses" ? o.misses : o.diver_contrast) = true;
      continue;
    }
    const char *value = i + 1 < argc ? argv[i + 1] : nullptr;
    if (!value) {
      std::fprintf(stderr, "kick_probe: %s needs a value\n", a.c_str());
      return 2;
    }
    ++i;
    if (a == "--scenario")
      o.scenario = value;
    else if (a == "--seed")
      o.seed = static_cast<uint32_t>(std::strtoul(value, nullptr, 10));
    else if (a == "--frames")
      o.frames = std::atoi(value);
    else if (a == "--window-seconds")
      o.window_seconds = std::atof(value);
    else if (a == "--tile") {
      if (std::sscanf(value, "%dx%d", &o.tile_width, &o.tile_height) != 2) {
        std::fprintf(stderr, "kick_probe: --tile wants WxH, got %s\n", value);
        return 2;
      }
    } else if (a == "--max-speed")
      o.max_speed = std::atof(value);
    else if (a == "--speeds")
      o.speeds = std::max(1, std::atoi(value));
    else if (a == "--normalise") {
      if (std::strcmp(value, "cfar") != 0 && std::strcmp(value, "none") != 0) {
        std::fprintf(stderr, "kick_probe: --normalise wants cfar or none, got %s\n", value);
        return 2;
      }
      o.cfar = std::strcmp(value, "cfar") == 0;
    } else if (a == "--min-frequency")
      o.min_frequency = std::atof(value);
    else if (a == "--max-frequency")
      o.max_frequency = std::atof(value);
    else if (a == "--channel") {
      const std::string c = value;
      o.luma = c == "luma" || c == "both";
      o.contrast = c == "contrast" || c == "both";
      if (!o.luma && !o.contrast) {
        std::fprintf(stderr, "kick_probe: --channel wants luma, contrast or both\n");
        return 2;
      }
    } else if (a == "--quantile")
      o.quantile = std::atof(value);
    else if (a == "--pool")
      o.pool = std::max(0, std::atoi(value));
    else if (a == "--link")
      o.link = std::max(0, std::atoi(value));
    else if (a == "--step")
      o.step = std::max(1, std::atoi(value));
    else {
      std::fprintf(stderr, "kick_probe: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  Scenario scenario;
  if (!divertrack::ScenarioFromName(o.scenario.c_str(), &scenario)) {
    std::fprintf(stderr, "kick_probe: unknown scenario %s\n", o.scenario.c_str());
    return 2;
  }
  if (o.frames <= 0 || o.window_seconds <= 0.0 || o.min_frequency <= 0.0 ||
      o.max_frequency < o.min_frequency || !(o.quantile >= 0.0 && o.quantile <= 1.0)) {
    std::fprintf(stderr,
                 "kick_probe: frames, window and band must be positive (min <= max), the "
                 "quantile in 0..1\n");
    return 2;
  }
  return o.diver_contrast ? PrintDiverContrast(o, scenario) : Run(o, scenario);
}
