#include "overlay/overlay_painter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace divertrack {

namespace {

constexpr Rgb kTrackColor{255, 40, 40};  // the paper's red marker
constexpr Rgb kCoastColor{255, 170, 0};
constexpr Rgb kOtherDiverColor{120, 255, 120};  // divers tracked but not followed
constexpr Rgb kGaitColor{0, 230, 255};
constexpr Rgb kBlobColor{255, 255, 0};
constexpr Rgb kMaskColor{255, 0, 255};
constexpr Rgb kTruthColor{255, 255, 255};
constexpr Rgb kPanelColor{0, 0, 0};
constexpr Rgb kPanelGrid{90, 90, 90};

// A dark-blue to red colour ramp for scores 0..1.
Rgb Heat(double s) {
  s = std::clamp(s, 0.0, 1.0);
  const double r = std::clamp(1.5 - std::fabs(4 * s - 3), 0.0, 1.0);
  const double g = std::clamp(1.5 - std::fabs(4 * s - 2), 0.0, 1.0);
  const double b = std::clamp(1.5 - std::fabs(4 * s - 1), 0.0, 1.0);
  return {uint8_t(255 * r), uint8_t(255 * g), uint8_t(255 * b)};
}

struct Style {
  int line;
  double text_scale;
  int text_line;
};

Style StyleFor(const Canvas &c, int line_width) {
  const double k = std::max(c.width(), c.height()) / 720.0;
  Style s;
  s.line = line_width > 0 ? line_width : std::max(1, int(std::lround(2 * k)));
  s.text_scale = std::max(0.3, 0.5 * k);
  s.text_line = std::max(1, int(std::lround(k)));
  return s;
}

// A label with a dark backing so it reads on any water.
void Label(Canvas &c, const Style &st, double x, double y, const char *text, Rgb color) {
  const Box extent = Canvas::TextExtent(text, st.text_scale, st.text_line);
  const int top = int(std::max(0.0, y - extent.height));
  c.Fill({int(x) - 2, top - 2, extent.width + 4, extent.height + 4}, kPanelColor, 0.5);
  c.Text(x, top + extent.height - extent.height / 5, text, color, st.text_scale, st.text_line);
}

void PaintHeatmap(Canvas &c, const DiverFrame &s) {
  const GaitGrid &g = s.grid;
  if (!s.grid_scores || g.columns <= 0)
    return;
  // Each cell blended with its score's colour; overlapping cells add up visually.
  for (int r = 0; r < g.rows; ++r)
    for (int col = 0; col < g.columns; ++col) {
      const double score = s.grid_scores[r * g.columns + col];
      if (score < 0.02)
        continue;
      // Paint the cell's central step-sized tile so the heat map tiles the lattice.
      const double cx = g.origin_x + col * g.step_x + 0.5 * g.cell_width;
      const double cy = g.origin_y + r * g.step_y + 0.5 * g.cell_height;
      const Box tile{int(std::lround(cx - 0.5 * g.step_x)), int(std::lround(cy - 0.5 * g.step_y)),
                     int(std::lround(g.step_x)), int(std::lround(g.step_y))};
      c.Fill(tile, Heat(score), 0.15 + 0.35 * std::min(1.0, score));
    }
}

void PaintSpectrum(Canvas &c, const DiverFrame &s, const Style &st) {
  if (!s.spectrum || s.spectrum_bins < 3 || s.spectrum_bin_hz <= 0)
    return;
  // Bottom-right panel, a quarter of the frame wide.
  const int pw = std::max(120, c.width() / 4), ph = std::max(70, c.height() / 5);
  const int px = c.width() - pw - 8, py = c.height() - ph - 8;
  c.Fill({px, py, pw, ph}, kPanelColor, 0.6);
  // Up to 6 Hz: the kick band and what lies just above it.
  const double max_hz = std::min((s.spectrum_bins - 1) * s.spectrum_bin_hz, 6.0);
  float peak = 1e-6f;
  for (int k = 1; k < s.spectrum_bins; ++k)
    peak = std::max(peak, s.spectrum[k]);
  const int left = px + 6, right = px + pw - 6, bottom = py + ph - int(20 * st.text_scale) - 4,
            top = py + 6;
  auto x_of = [&](double hz) { return left + (right - left) * hz / max_hz; };
  for (double hz = 1.0; hz < max_hz; hz += 1.0)
    c.Line(x_of(hz), top, x_of(hz), bottom, kPanelGrid, 1);
  double last_x = x_of(0), last_y = bottom;
  for (int k = 1; k < s.spectrum_bins && k * s.spectrum_bin_hz <= max_hz; ++k) {
    const double x = x_of(k * s.spectrum_bin_hz);
    const double y = bottom - (bottom - top) * s.spectrum[k] / peak;
    c.Line(last_x, last_y, x, y, kBlobColor, std::max(1, st.line / 2));
    last_x = x;
    last_y = y;
  }
  c.Line(left, bottom, right, bottom, kTruthColor, 1);
  char text[64];
  std::snprintf(text, sizeof text, "best cell, 0-%.0f Hz (1 Hz grid)", max_hz);
  c.Text(left, py + ph - 4, text, kTruthColor, 0.75 * st.text_scale, st.text_line);
}

}  // namespace

void PaintOverlay(Canvas &c, const DiverFrame &s, const OverlayLayers &layers, int line_width) {
  const Style st = StyleFor(c, line_width);
  char text[96];
  if (layers.heatmap)
    PaintHeatmap(c, s);
  if (layers.mask && s.mask)
    c.FillMask(s.mask, s.mask_width, s.mask_height, s.mask_stride, kMaskColor, 0.45);
  const FrameTruth &truth = s.truth;
  if (layers.truth && s.has_truth && truth.visible) {
    c.Rectangle(truth.diver, kTruthColor, std::max(1, st.line / 2));
    c.Rectangle(truth.fins, kTruthColor, std::max(1, st.line / 2));
    if (layers.labels)
      Label(c, st, truth.diver.x, truth.diver.y + truth.diver.height + 22 * st.text_scale,
            truth.kicking ? "truth: kicking" : "truth: gliding", kTruthColor);
  }
  if (layers.blobs) {
    for (const FrameBlob &b : s.blobs) {
      c.Rectangle(b.box, kBlobColor, std::max(1, st.line / 2));
      c.Circle(b.cx, b.cy, st.line + 1, kBlobColor, -1);
    }
  }
  if (layers.gait) {
    for (size_t i = 0; i < s.gait.size(); ++i) {
      const auto &g = s.gait[i];
      c.Rectangle(g.box, kGaitColor, i == 0 ? st.line : std::max(1, st.line / 2));
      if (layers.labels) {
        std::snprintf(text, sizeof text, "%.2f %.1fHz", g.score, g.frequency);
        Label(c, st, g.box.x + 3, g.box.y + 22 * st.text_scale + 2, text, kGaitColor);
      }
    }
  }
  const TrackOutput &track = s.track;
  if (layers.track) {
    // The other divers first, thinner, so that the followed one is drawn over them.
    for (const TrackOutput &other : s.tracks) {
      if (other.id == track.id || !other.valid())
        continue;
      c.Rectangle(other.box, kOtherDiverColor, std::max(1, st.line / 2));
      c.Circle(other.cx, other.cy, st.line + 2, kOtherDiverColor, -1);
      if (layers.labels) {
        std::snprintf(text, sizeof text, "#%u", other.id);
        Label(c, st, other.box.x, other.box.y - 4, text, kOtherDiverColor);
      }
    }
  }
  if (layers.track && s.has_track && track.valid()) {
    const Rgb color = track.state == TrackState::kCoasting ? kCoastColor : kTrackColor;
    c.Rectangle(track.box, color, st.line);
    const double radius = std::max(6.0, 0.02 * std::max(c.width(), c.height()));
    c.Circle(track.cx, track.cy, radius, color, -1);
    c.Circle(track.cx, track.cy, radius + st.line, kTruthColor, std::max(1, st.line / 2));
    if (layers.labels) {
      std::snprintf(text, sizeof text, "#%u %s %.2f (%s)", track.id, TrackStateName(track.state),
                    track.confidence, TrackSourceName(track.source));
      Label(c, st, track.box.x, track.box.y - 4, text, color);
    }
  } else if (layers.track && layers.labels && s.has_track) {
    Label(c, st, 8, 8 + 22 * st.text_scale, TrackStateName(track.state), kCoastColor);
  }
  if (layers.spectrum)
    PaintSpectrum(c, s, st);
}

}  // namespace divertrack
