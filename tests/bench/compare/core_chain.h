// The three analysers' work without GStreamer: the src/ classes called the way fouriergait,
// colorblob and diverfuse call them, with the elements' default settings, on one thread.
#pragma once

#include <vector>

#include "colour/blob_extractor.h"
#include "colour/color_segmenter.h"
#include "colour/hsv_box.h"
#include "fusion/diver_tracker.h"
#include "fusion/evidence.h"
#include "gait/fourier_tracker.h"

namespace compare {

// The elements' defaults (fouriergait, colorblob, diverfuse properties).
struct ChainSettings {
  divertrack::CellLayout layout;
  divertrack::GaitParams gait;
  divertrack::GaitSelection selection;
  divertrack::CrossingParams crossing;  // on, as fouriergait's crossing property is by default
  divertrack::HsvBox color_box = divertrack::PresetBox(divertrack::ColorPreset::kYellow);
  divertrack::WhiteBalance white_balance = divertrack::WhiteBalance::kGrayWorld;
  double white_balance_strength = divertrack::kDefaultGrayWorldStrength;
  divertrack::BlobParams blobs;
  divertrack::DiverTrackerParams fuse;
};

// What one frame's analysers said, in diverfuse's terms (what it reads back from the meta).
struct FrameFindings {
  bool gait_analysed = false;
  std::vector<divertrack::GaitEvidence> gait;
  std::vector<divertrack::BlobEvidence> blobs;
};

class CoreChain {
 public:
  CoreChain(int width, int height, const ChainSettings &settings);

  // fouriergait: samples the cells and, once the window is full, scores them. True when
  // this frame was analysed (every frame at the default interval).
  bool Gait(const divertrack::LumaSource &luma, double time);
  // colorblob: white balance, classification, morphology, blobs.
  void Color(const divertrack::ColorSource &color);
  // diverfuse on the findings of this frame (as the two calls above left them, or replayed).
  const divertrack::TrackOutput &Fuse(const FrameFindings &findings, double time);
  // All three, as the fused pipeline runs them.
  const divertrack::TrackOutput &Frame(const divertrack::LumaSource &luma,
                                       const divertrack::ColorSource &color, double time);

  const FrameFindings &findings() const { return findings_; }
  const divertrack::FourierTracker &gait_tracker() const { return gait_; }

 private:
  int width_, height_;
  ChainSettings settings_;
  divertrack::FourierTracker gait_;
  divertrack::ColorSegmenter segmenter_;
  divertrack::BlobExtractor extractor_;
  std::vector<divertrack::Blob> blobs_;
  divertrack::DiverTracker tracker_;
  FrameFindings findings_;
};

}  // namespace compare
