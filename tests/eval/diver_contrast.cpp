// diver_contrast: how much of the diver reaches the camera, and whether the gait's kick cells
// find it there. A research probe for the randomised dives (issue 16, docs/accuracy-notes.md
// "What still fails"): built, not run by the suite.
//
//   diver_contrast --random-seed S --random-dives N [--random-dive I]...
//   diver_contrast --scenario NAME [--seed K] [--frames F]
//
// Each dive runs three times through divertestsrc at its drawn size and rate, and RGB frames
// are compared on 8 frames spread over the dive where the fins kick in view:
// - with the diver and without sensor noise, against the same without the diver: the mean
//   |delta Y'| (BT.601 luma) over the truth fins box is the diver's contrast, in grey levels;
//   the pixels the diver changes there have the fins' mean colour as the camera sees it, and
//   those it leaves alone in the box grown by half its size, the water's (or floor's) beside
//   them (raw R'G'B', before any white balance);
// - with the sensor noise (as the eval runs it) against without: the RMS of its luma over the
//   fins box is the noise the contrast competes with.
// The run with noise also goes through fouriergait at its defaults: of the frames where the
// fins kick in view and the gait reports candidates, the share where the best candidate's
// centre lies in the truth diver box, and where any of its candidates' does.
#include <gst/gst.h>
#include <gst/video/video.h>

#include <gstdivermeta.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "random_dives.h"
#include "run_pipeline.h"

namespace {

constexpr int kSampledFrames = 8;

struct Options {
  uint64_t random_seed = 0;
  int random_configs = 0;
  std::vector<int> dives;  // empty: every dive with a diver
  std::string scenario;
  unsigned seed = 1;
  int frames = 600;
};

struct Dive {
  std::string name, source_properties, caps;
  int frames = 0;
};

// What one run collects: the truth of every frame, the luma of the sampled frames, and the
// gait's hits.
struct Run {
  std::vector<int> sampled;               // frame indexes, ascending
  std::vector<std::vector<uint8_t>> rgb;  // packed R'G'B'
  std::vector<GstVideoRectangle> fins;    // per sampled frame
  int width = 0, height = 0;
  int64_t frame = 0;
  long analysed = 0, best_on_diver = 0, any_on_diver = 0;
};

bool Inside(const GstVideoRectangle &r, double x, double y) {
  return r.w > 0 && r.h > 0 && x >= r.x && x < r.x + r.w && y >= r.y && y < r.y + r.h;
}

GstPadProbeReturn OnBuffer(GstPad *pad, GstPadProbeInfo *info, gpointer user_data) {
  auto *run = static_cast<Run *>(user_data);
  GstBuffer *buf = GST_PAD_PROBE_INFO_BUFFER(info);
  const int64_t index = run->frame++;
  const GstDiverMeta *m = gst_buffer_get_diver_meta(buf);
  if (!m || !gst_diver_meta_has_section(m, GST_DIVER_META_SECTION_TRUTH))
    return GST_PAD_PROBE_OK;
  const GstDiverTruth *t = gst_diver_meta_get_truth(m);
  const bool kicking = t->visible && t->kicking && t->fins.w > 0 && t->fins.h > 0;
  const guint n = gst_diver_meta_get_n_gait_candidates(m);
  if (kicking && n > 0) {
    ++run->analysed;
    for (guint i = 0; i < n; ++i) {
      const GstDiverGaitCandidate *c = gst_diver_meta_get_gait_candidate(m, i);
      if (Inside(t->diver, c->box.x + 0.5 * c->box.w, c->box.y + 0.5 * c->box.h)) {
        run->best_on_diver += i == 0;
        ++run->any_on_diver;
        break;
      }
    }
  }
  for (size_t s = 0; s < run->sampled.size(); ++s) {
    if (run->sampled[s] != index)
      continue;
    GstCaps *caps = gst_pad_get_current_caps(pad);
    GstVideoInfo vinfo;
    const bool ok = caps && gst_video_info_from_caps(&vinfo, caps);
    if (caps)
      gst_caps_unref(caps);
    GstVideoFrame frame;
    if (!ok || !gst_video_frame_map(&frame, &vinfo, buf, GST_MAP_READ))
      break;
    run->width = GST_VIDEO_FRAME_WIDTH(&frame);
    run->height = GST_VIDEO_FRAME_HEIGHT(&frame);
    const int stride = GST_VIDEO_FRAME_PLANE_STRIDE(&frame, 0);
    const auto *data = static_cast<const uint8_t *>(GST_VIDEO_FRAME_PLANE_DATA(&frame, 0));
    const size_t row = static_cast<size_t>(run->width) * 3;
    std::vector<uint8_t> &rgb = run->rgb[s];
    rgb.resize(row * run->height);
    for (int y = 0; y < run->height; ++y)
      std::copy(data + static_cast<size_t>(y) * stride,
                data + static_cast<size_t>(y) * stride + row, rgb.begin() + y * row);
    run->fins[s] = kicking ? t->fins : GstVideoRectangle{0, 0, 0, 0};
    gst_video_frame_unmap(&frame);
  }
  return GST_PAD_PROBE_OK;
}

bool Play(const Dive &dive, const std::string &extra, bool gait, Run *run) {
  const std::string desc = "divertestsrc " + dive.source_properties + extra +
                           " num-buffers=" + std::to_string(dive.frames) + " ! " + dive.caps +
                           " ! videoconvert ! video/x-raw,format=RGB" +
                           (gait ? " ! fouriergait post-messages=false" : "") +
                           " ! fakesink name=sink sync=false";
  GstElement *pipeline = divertrack_test::Launch(desc, "diver_contrast");
  if (!pipeline)
    return false;
  GstElement *sink = gst_bin_get_by_name(GST_BIN(pipeline), "sink");
  GstPad *pad = gst_element_get_static_pad(sink, "sink");
  gst_pad_add_probe(pad, GST_PAD_PROBE_TYPE_BUFFER, OnBuffer, run, nullptr);
  gst_object_unref(pad);
  gst_object_unref(sink);
  const bool ok = divertrack_test::PlayToEos(pipeline, "diver_contrast");
  gst_object_unref(pipeline);
  return ok;
}

// Frames spread over the dive's second half and first (the trackers' windows have filled by
// then); frames where the fins do not kick in view are skipped when measured.
std::vector<int> SampledFrames(int frames) {
  std::vector<int> s;
  for (int i = 0; i < kSampledFrames; ++i)
    s.push_back(frames / 4 + i * (frames * 3 / 4) / kSampledFrames);
  return s;
}

void Measure(const Dive &dive) {
  Run clean, empty, noisy;
  for (Run *r : {&clean, &empty, &noisy}) {
    r->sampled = SampledFrames(dive.frames);
    r->rgb.resize(r->sampled.size());
    r->fins.resize(r->sampled.size());
  }
  if (!Play(dive, " noise=false", false, &clean) ||
      !Play(dive, " noise=false diver=false", false, &empty) || !Play(dive, "", true, &noisy))
    return;
  double contrast = 0.0, noise = 0.0, fin[3] = {0, 0, 0}, beside[3] = {0, 0, 0};
  long fin_pixels = 0, beside_pixels = 0;
  int measured = 0;
  auto luma = [](const uint8_t *p) { return 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2]; };
  for (size_t s = 0; s < clean.sampled.size(); ++s) {
    const GstVideoRectangle &f = clean.fins[s];
    if (f.w <= 0 || clean.rgb[s].empty() || empty.rgb[s].empty() || noisy.rgb[s].empty())
      continue;
    double diff = 0.0, square = 0.0;
    long n = 0;
    const GstVideoRectangle grown{f.x - f.w / 2, f.y - f.h / 2, 2 * f.w, 2 * f.h};
    for (int y = std::max(0, grown.y); y < std::min(clean.height, grown.y + grown.h); ++y)
      for (int x = std::max(0, grown.x); x < std::min(clean.width, grown.x + grown.w); ++x) {
        const size_t i = (static_cast<size_t>(y) * clean.width + x) * 3;
        const uint8_t *c = &clean.rgb[s][i], *e = &empty.rgb[s][i], *z = &noisy.rgb[s][i];
        const int changed = std::abs(c[0] - e[0]) + std::abs(c[1] - e[1]) + std::abs(c[2] - e[2]);
        if (Inside(f, x, y)) {
          diff += std::fabs(luma(c) - luma(e));
          const double d = luma(z) - luma(c);
          square += d * d;
          ++n;
          if (changed > 6) {  // a pixel the diver shows through the water
            for (int k = 0; k < 3; ++k)
              fin[k] += c[k];
            ++fin_pixels;
          }
        } else if (changed == 0) {
          for (int k = 0; k < 3; ++k)
            beside[k] += c[k];
          ++beside_pixels;
        }
      }
    if (n == 0)
      continue;
    contrast += diff / n;
    noise += std::sqrt(square / n);
    ++measured;
  }
  auto pct = [](long a, long b) { return b > 0 ? 100.0 * a / b : 0.0; };
  if (measured == 0) {
    printf("%s: the fins never kick in view on the sampled frames\n", dive.name.c_str());
    return;
  }
  auto mean = [](const double *sum, long n, int k) { return n > 0 ? sum[k] / n : 0.0; };
  printf(
      "%s: diver contrast %.1f grey levels, sensor noise %.1f (%d frames); fins seen "
      "(%.0f, %.0f, %.0f) beside (%.0f, %.0f, %.0f); gait: best candidate on the diver "
      "%.0f%%, any %.0f%% of %ld frames\n",
      dive.name.c_str(), contrast / measured, noise / measured, measured, mean(fin, fin_pixels, 0),
      mean(fin, fin_pixels, 1), mean(fin, fin_pixels, 2), mean(beside, beside_pixels, 0),
      mean(beside, beside_pixels, 1), mean(beside, beside_pixels, 2),
      pct(noisy.best_on_diver, noisy.analysed), pct(noisy.any_on_diver, noisy.analysed),
      noisy.analysed);
  fflush(stdout);
}

void Usage() {
  fprintf(stderr,
          "usage: diver_contrast --random-seed S --random-dives N [--random-dive I]...\n"
          "       diver_contrast --scenario NAME [--seed K] [--frames F]\n");
}

}  // namespace

int main(int argc, char **argv) {
  gst_init(&argc, &argv);
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) {
      Usage();
      return 2;
    }
    const std::string v = argv[++i];
    if (a == "--random-seed")
      o.random_seed = std::strtoull(v.c_str(), nullptr, 10);
    else if (a == "--random-dives")
      o.random_configs = std::atoi(v.c_str());
    else if (a == "--random-dive")
      o.dives.push_back(std::atoi(v.c_str()));
    else if (a == "--scenario")
      o.scenario = v;
    else if (a == "--seed")
      o.seed = static_cast<unsigned>(std::strtoul(v.c_str(), nullptr, 10));
    else if (a == "--frames")
      o.frames = std::atoi(v.c_str());
    else {
      Usage();
      return 2;
    }
  }
  if (!o.scenario.empty()) {
    Dive d{o.scenario + "-seed" + std::to_string(o.seed),
           "scenario=" + o.scenario + " seed=" + std::to_string(o.seed), "video/x-raw", o.frames};
    Measure(d);
    return 0;
  }
  if (o.random_configs <= 0) {
    Usage();
    return 2;
  }
  if (o.dives.empty())
    for (int i = 0; i < o.random_configs; ++i)
      o.dives.push_back(i);
  for (int i : o.dives) {
    if (i < 0 || i >= o.random_configs) {
      fprintf(stderr, "diver_contrast: no dive %d of %d\n", i, o.random_configs);
      return 2;
    }
    const random_dives::Dive drawn = random_dives::Draw(o.random_seed, i);
    if (!drawn.HasDiver())
      continue;
    char name[32];
    snprintf(name, sizeof name, "random-%02d", i);
    Measure(Dive{name, drawn.Properties(), drawn.Caps(), drawn.frames});
  }
  return 0;
}
