#include "gait/kick_localizer.h"

#include <algorithm>
#include <cmath>

#include "common/pixel_loops.h"

namespace divertrack {

namespace {

// Tiles along one side of the frame: whole tiles, at least one, a tile at most the frame.
int TilesAlong(int frame, int tile) {
  return std::max(1, frame / std::clamp(tile, 1, std::max(1, frame)));
}

}  // namespace

size_t KickLocalizer::BytesNeeded(int frame_width, int frame_height, int tile_width,
                                  int tile_height, int window) {
  if (frame_width <= 0 || frame_height <= 0 || window < 4)
    return 0;
  const size_t tiles = static_cast<size_t>(TilesAlong(frame_width, tile_width)) *
                       TilesAlong(frame_height, tile_height);
  // The mirrored ring, the power, the selection's index and the median's scratch.
  return tiles *
         (2 * static_cast<size_t>(window) * sizeof(float) + 2 * sizeof(double) + sizeof(int));
}

KickLocalizer::KickLocalizer(int frame_width, int frame_height, int tile_width, int tile_height,
                             int window, double decay_seconds)
    : frame_width_(frame_width),
      frame_height_(frame_height),
      tile_width_(std::clamp(tile_width, 1, std::max(1, frame_width))),
      tile_height_(std::clamp(tile_height, 1, std::max(1, frame_height))),
      window_(window),
      decay_seconds_(decay_seconds) {
  if (frame_width <= 0 || frame_height <= 0 || window < 4)
    return;
  columns_ = TilesAlong(frame_width, tile_width_);
  rows_ = TilesAlong(frame_height, tile_height_);
  rings_.assign(static_cast<size_t>(columns_) * rows_ * 2 * window_, 0.0f);
  column_sums_.resize(static_cast<size_t>(columns_) * tile_width_);
  luma_row_.resize(frame_width);
  power_.resize(static_cast<size_t>(columns_) * rows_);
  tiles_.reserve(power_.size());
  region_power_.reserve(power_.size());
  cosine_.resize(window_);
  sine_.resize(window_);
  weights_.resize(window_);
}

void KickLocalizer::Reset() {
  count_ = 0;
  write_ = 0;
}

DIVERTRACK_PIXEL_LOOP void KickLocalizer::Push(const LumaSource &frame) {
  if (empty() || frame.width != frame_width_ || frame.height != frame_height_)
    return;
  // The tiles cover columns_ * tile_width_ pixels, centred; the rest of the frame is a margin.
  const int x0 = (frame_width_ - columns_ * tile_width_) / 2;
  const int y0 = (frame_height_ - rows_ * tile_height_) / 2;
  const int tw = tile_width_, th = tile_height_;
  const int slot = write_;
  const int span = columns_ * tw;
  for (int r = 0; r < rows_; ++r) {
    // Down each pixel column first (one add per byte read, vectorised), then along the tiles.
    std::fill(column_sums_.begin(), column_sums_.end(), 0u);
    int lines = 0;
    for (int y = y0 + r * th; y < y0 + (r + 1) * th; y += 2, ++lines) {
      const uint8_t *line;
      if (frame.contiguous()) {
        line = frame.row(y) + x0;
      } else {
        ExtractLumaRow(frame, y, luma_row_.data());
        line = luma_row_.data() + x0;
      }
      uint32_t *acc = column_sums_.data();
      for (int i = 0; i < span; ++i)
        acc[i] += line[i];
    }
    const float scale = 1.0f / (static_cast<float>(lines) * tw);
    for (int c = 0; c < columns_; ++c) {
      const uint32_t *acc = &column_sums_[static_cast<size_t>(c) * tw];
      uint32_t sum = 0;
      for (int i = 0; i < tw; ++i)
        sum += acc[i];
      float *ring = &rings_[(static_cast<size_t>(r) * columns_ + c) * 2 * window_];
      ring[slot] = ring[slot + window_] = sum * scale;
    }
  }
  write_ = (write_ + 1) % window_;
  ++count_;
}

double KickLocalizer::TilePower(int tile) const {
  const float *x = &rings_[static_cast<size_t>(tile) * 2 * window_ + write_];
  // Four partial sums each: the additions do not wait on one another.
  double re[4] = {0, 0, 0, 0}, im[4] = {0, 0, 0, 0};
  int k = 0;
  for (; k + 4 <= window_; k += 4)
    for (int j = 0; j < 4; ++j) {
      re[j] += x[k + j] * cosine_[k + j];
      im[j] += x[k + j] * sine_[k + j];
    }
  for (; k < window_; ++k) {
    re[0] += x[k] * cosine_[k];
    im[0] += x[k] * sine_[k];
  }
  const double r = (re[0] + re[1]) + (re[2] + re[3]), i = (im[0] + im[1]) + (im[2] + im[3]);
  return r * r + i * i;
}

bool KickLocalizer::Locate(const Box &region, double frequency, double sample_rate, double *x,
                           double *y, double *concentration) {
  if (empty() || count_ < window_ || !(frequency > 0.0) || !(sample_rate > 0.0))
    return false;
  const int x0 = (frame_width_ - columns_ * tile_width_) / 2;
  const int y0 = (frame_height_ - rows_ * tile_height_) / 2;
  // Probes weighted like the detector's window (causal exponential: where the kick is now, not
  // where a walker was a second ago) with their weighted least-squares line removed: projecting
  // a tile's window on them is the weighted transform of its detrended window (a diver gliding
  // across a tile is a ramp, not a kick), two dot products a tile.
  const double w = 2.0 * M_PI * frequency / sample_rate;
  const double tau = decay_seconds_ * sample_rate;
  double s0 = 0.0, s1 = 0.0, s2 = 0.0;
  for (int k = 0; k < window_; ++k) {
    weights_[k] = tau > 0.0 ? std::exp(-(window_ - 1 - k) / tau) : 1.0;
    s0 += weights_[k];
    s1 += weights_[k] * k;
    s2 += weights_[k] * k * k;
  }
  const double det = s0 * s2 - s1 * s1;
  for (std::vector<double> *probe : {&cosine_, &sine_}) {
    double m0 = 0.0, m1 = 0.0;
    for (int k = 0; k < window_; ++k) {
      const double v = probe == &cosine_ ? std::cos(w * k) : std::sin(w * k);
      (*probe)[k] = v;
      m0 += weights_[k] * v;
      m1 += weights_[k] * k * v;
    }
    const double a = det != 0.0 ? (s2 * m0 - s1 * m1) / det : m0 / s0;
    const double b = det != 0.0 ? (s0 * m1 - s1 * m0) / det : 0.0;
    for (int k = 0; k < window_; ++k)
      (*probe)[k] = weights_[k] * ((*probe)[k] - a - b * k);
  }
  tiles_.clear();
  double strongest = 0.0;
  for (int r = 0; r < rows_; ++r) {
    const double cy = y0 + (r + 0.5) * tile_height_;
    if (cy < region.y || cy >= region.y + region.height)
      continue;
    for (int c = 0; c < columns_; ++c) {
      const double cx = x0 + (c + 0.5) * tile_width_;
      if (cx < region.x || cx >= region.x + region.width)
        continue;
      const int t = r * columns_ + c;
      power_[t] = TilePower(t);
      strongest = std::max(strongest, power_[t]);
      tiles_.push_back(t);
    }
  }
  if (!(strongest > 0.0))
    return false;
  double wsum = 0.0, xsum = 0.0, ysum = 0.0;
  for (int t : tiles_) {
    const double wt = power_[t] - 0.5 * strongest;
    if (wt <= 0.0)
      continue;
    wsum += wt;
    xsum += wt * (x0 + (t % columns_ + 0.5) * tile_width_);
    ysum += wt * (y0 + (t / columns_ + 0.5) * tile_height_);
  }
  *x = xsum / wsum;
  *y = ysum / wsum;
  if (concentration) {
    region_power_.clear();
    for (int t : tiles_)
      region_power_.push_back(power_[t]);
    const auto mid = region_power_.begin() + region_power_.size() / 2;
    std::nth_element(region_power_.begin(), mid, region_power_.end());
    // The floor keeps a noiseless synthetic surround from dividing by zero.
    *concentration = strongest / std::max(*mid, 1e-9 * strongest);
  }
  return true;
}

}  // namespace divertrack
