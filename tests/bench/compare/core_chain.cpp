#include "core_chain.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "gstdivermeta.h"

namespace compare {

CoreChain::CoreChain(int width, int height, const ChainSettings &settings)
    : width_(width), height_(height), settings_(settings) {
  if (!gait_.Configure(width, height, settings.layout, settings.gait, settings.crossing)) {
    std::fprintf(stderr, "bench_compare: no gait cell fits %dx%d\n", width, height);
    std::exit(2);
  }
  segmenter_.Configure(width, height);
  // The meta holds at most this many of each, so the elements never pass on more.
  settings_.selection.max_candidates =
      std::min(settings_.selection.max_candidates, int(GST_DIVER_META_MAX_GAIT_CANDIDATES));
  settings_.blobs.max_blobs = std::min(settings_.blobs.max_blobs, int(GST_DIVER_META_MAX_BLOBS));
  blobs_.reserve(size_t(settings_.blobs.max_blobs));
}

bool CoreChain::Gait(const divertrack::LumaSource &luma, double time) {
  findings_.gait_analysed = gait_.Process(luma, time, settings_.selection);
  findings_.gait.clear();
  if (findings_.gait_analysed)
    for (const divertrack::GaitCandidate &c : gait_.candidates())
      findings_.gait.push_back(
          {c.box, c.score, c.kind == divertrack::GaitKind::kCrossing, c.frequency});
  return findings_.gait_analysed;
}

void CoreChain::Color(const divertrack::ColorSource &color) {
  segmenter_.UpdateWhiteBalance(color, settings_.white_balance, settings_.white_balance_strength);
  segmenter_.Classify(color, settings_.color_box);
  extractor_.Extract(segmenter_.mask(), color, settings_.blobs, &blobs_);
  findings_.blobs.clear();
  for (const divertrack::Blob &b : blobs_)
    findings_.blobs.push_back({b.box, b.cx, b.cy, double(b.area)});
}

const divertrack::TrackOutput &CoreChain::Fuse(const FrameFindings &f, double time) {
  divertrack::FrameEvidence e;
  e.time = time;
  e.width = width_;
  e.height = height_;
  e.gait_analysed = f.gait_analysed;
  e.gait = f.gait.data();
  e.gait_count = int(f.gait.size());
  e.blobs_analysed = true;
  e.blobs = f.blobs.data();
  e.blob_count = int(f.blobs.size());
  return tracker_.Update(e, settings_.fuse);
}

const divertrack::TrackOutput &CoreChain::Frame(const divertrack::LumaSource &luma,
                                                const divertrack::ColorSource &color, double time) {
  Gait(luma, time);
  Color(color);
  return Fuse(findings_, time);
}

}  // namespace compare
