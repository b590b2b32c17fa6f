// The side-on swimmer: a diver crossing the view leaves fixed cells before a kick shows in
// their means, and the two legs scissoring in antiphase keep a cell's mean nearly constant
// (docs/lateral.md). What does show is the outline: a silhouette that travels steadily while
// its height beats in the kick band (twice per kick for a scissor seen side-on, since both
// legs reach out twice per cycle). This finds such silhouettes; what stays in place (a swaying
// plant, caustics, the diver seen from behind) is left to the cells.
#pragma once

#include <cstdint>
#include <vector>

#include "gait/crossing/silhouette_extractor.h"
#include "gait/crossing/silhouette_tracks.h"
#include "gait/gait_detector.h"
#include "gait/sinusoid_fit.h"

namespace divertrack {

struct CrossingParams {
  bool enabled = true;
  double window_seconds = 3.0;  // several kicks: one beat of a fish's tail is not a rhythm
  double min_speed = 0.03;      // frame widths per second the silhouette must travel
  double min_width = 0.1;       // frame widths: narrower silhouettes are fish, or too far
  double max_wobble = 0.25;     // RMS departure of the leading edge from a straight path, in
                                // outline heights
  double min_share = 0.35;      // fraction of the outline's variance one in-band sinusoid explains

  bool operator==(const CrossingParams &o) const {
    return enabled == o.enabled && window_seconds == o.window_seconds && min_speed == o.min_speed &&
           min_width == o.min_width && max_wobble == o.max_wobble && min_share == o.min_share;
  }
  bool operator!=(const CrossingParams &o) const { return !(*this == o); }
};

class CrossingDetector {
 public:
  CrossingDetector() = default;
  // Frames of frame_width x frame_height at sample_rate per second; the kick band in Hz.
  CrossingDetector(int frame_width, int frame_height, double sample_rate, double min_frequency,
                   double max_frequency, const CrossingParams &params);

  bool empty() const { return window_ == 0; }
  void Reset();
  // Follows one frame's silhouettes (every frame while the rate is low, every Nth so that
  // the outline is sampled at 24 Hz or more otherwise). Allocates nothing once the first
  // frames have been seen.
  void Push(const LumaSource &frame);
  // Judges the followed silhouettes: those that travel steadily and beat in the band become
  // (and those that keep beating coherently stay) swimmers, and are kept for Detect. Called
  // on the frames whose candidates are wanted. Allocates nothing.
  void Update();
  // Appends a candidate for every swimmer of the last Update, box = the silhouette's,
  // energy = the beat's power in pixels squared of outline height, column/row = the cell of
  // `grid` holding its centre.
  void Detect(const CellGrid &grid, std::vector<GaitCandidate> *candidates) const;

 private:
  struct Line {
    double slope = 0.0;  // pixels per second
    double rms = 0.0;    // pixels off the line
  };
  struct Edges {
    Line left, right;
    double height = 1.0;  // the latest outline's, pixels
  };
  // Least-squares line through one window of samples.
  Line FitLine(const double *x) const;
  Edges FitEdges(const SilhouetteTrack &t) const;
  // Whether each edge kept within the outline's height of a straight path over the window.
  static bool Coherent(const Edges &e);
  // Whether the track travelled steadily over the window.
  bool Travels(const Edges &e) const;

  int frame_width_ = 0;
  double sample_rate_ = 0.0;  // outline samples per second
  int stride_ = 1;            // frames per outline sample
  int64_t frames_ = 0;        // frames pushed since the last reset
  int window_ = 0;            // outline samples
  CrossingParams params_;
  FrequencySearch search_;
  SilhouetteExtractor extractor_;
  SilhouetteTracks tracks_;
  SinusoidFit fit_;
  std::vector<double> weights_;          // flat
  std::vector<double> basis_;            // constant and linear trend, orthonormal, row each
  std::vector<double> residual_;         // the outline height without its trend
  std::vector<GaitCandidate> swimmers_;  // the last Update's, column and row not yet set
};

}  // namespace divertrack
