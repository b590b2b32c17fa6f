// vtest_gait: fouriergait on real footage (issue 5, part 4; docs/realdata.md).
//
//   vtest_gait (--video FILE | --fetch SCRIPT --data-dir DIR) [--out DIR] [--sweep]
//              [--no-assert] [--hog] [--figure-frame N] [--png FILE] [--markdown FILE]
//
// OpenCV's sample vtest.avi (768x576, 10 fps, 795 frames: pedestrians seen from above) is
// decoded twice:
//   gait       filesrc ! decodebin ! videoconvert ! fouriergait cell-width=32 cell-height=72
//              window=2 ... ! fakesink; every frame's gait candidates are read from the
//              buffer's GstDiverMeta;
//   reference  cv::VideoCapture (no GStreamer, no libgstdivertrack, none of our elements):
//              MOG2 background subtraction, morphology and connected components give the
//              boxes of the people who move in each frame. With --hog, OpenCV's HOG people
//              detector cross-checks those boxes on every 20th frame.
// Scores (frames 50.., after MOG2's warm-up): precision (a candidate's centre lies in a
// reference box grown by kMargin), against two naive baselines (a random cell of the same
// lattice, the centre of the frame), and recall (reference boxes with a candidate).
// Exits 77 when the video cannot be had, 1 when the chosen setting misses a floor.
#include <gst/gst.h>
#include <gst/video/video.h>

#include <gstdivermeta.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>
#include <opencv2/video/background_segm.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "fetch_vtest.h"
#include "run_pipeline.h"

namespace {

constexpr int kSkip = 77;
constexpr int kWarmup = 50;              // MOG2 (history 200) needs ~5 s before its mask is clean
constexpr int kMargin = 15;              // px a reference box is grown by before "landing"
constexpr int kTopK = 3;                 // the top-k precision
constexpr int kHogStride = 20;           // --hog: every Nth scored frame
constexpr int kDefaultFigure = 300;      // a frame with six walkers, the lamp post and the lawn
constexpr double kFloorPrecision = 0.6;  // the best candidate, chosen setting
constexpr double kFloorOverBaseline = 0.3;
constexpr double kFloorTop3 = 0.5;
constexpr double kFloorRecall = 0.4;
constexpr double kFloorHogOnReference = 0.8;  // --hog: the reference's own sanity

// ---------------------------------------------------------------------------------------------
// Gait side

struct Candidate {
  GstVideoRectangle box;
  double cx, cy, score, frequency;
};

struct GaitFrame {
  bool has_gait = false;
  bool has_grid = false;
  GstDiverGaitGrid grid{};
  std::vector<Candidate> candidates;  // best first
};

struct Setting {
  std::string name;
  std::string why;
  int cell_w = 32, cell_h = 72;
  double overlap = 0.5, window = 2.0, fmin = 0.5, fmax = 3.0;
};

void OnHandoff(GstElement *, GstBuffer *buf, GstPad *, gpointer user) {
  auto *frames = static_cast<std::vector<GaitFrame> *>(user);
  GaitFrame f;
  GstDiverMeta *meta = gst_buffer_get_diver_meta(buf);
  if (meta && gst_diver_meta_has_section(meta, GST_DIVER_META_SECTION_GAIT)) {
    f.has_gait = true;
    for (guint i = 0; i < gst_diver_meta_get_n_gait_candidates(meta); i++) {
      const GstDiverGaitCandidate *c = gst_diver_meta_get_gait_candidate(meta, i);
      f.candidates.push_back(
          {c->box, c->box.x + c->box.w / 2.0, c->box.y + c->box.h / 2.0, c->score, c->frequency});
    }
    if (const GstDiverGaitGrid *g = gst_diver_meta_get_gait_grid(meta)) {
      if (g->columns > 0 && g->rows > 0) {
        f.has_grid = true;
        f.grid = *g;
      }
    }
  }
  frames->push_back(std::move(f));
}

std::string GaitPipeline(const std::string &video, const Setting &s) {
  std::ostringstream d;
  d << "filesrc location=\"" << video << "\" ! decodebin ! videoconvert ! fouriergait"
    << " cell-width=" << s.cell_w << " cell-height=" << s.cell_h << " overlap=" << s.overlap
    << " window=" << s.window << " min-frequency=" << s.fmin << " max-frequency=" << s.fmax
    << " export-grid=true post-messages=false"
    << " ! fakesink name=sink sync=false signal-handoffs=true";
  return d.str();
}

bool RunGait(const std::string &video, const Setting &s, std::vector<GaitFrame> *frames) {
  std::string desc = GaitPipeline(video, s);
  GstElement *pipeline = divertrack_test::Launch(desc, "vtest_gait");
  if (!pipeline)
    return false;
  GstElement *sink = gst_bin_get_by_name(GST_BIN(pipeline), "sink");
  g_signal_connect(sink, "handoff", G_CALLBACK(OnHandoff), frames);
  gst_object_unref(sink);
  const bool ok = divertrack_test::PlayToEos(pipeline, "vtest_gait");
  gst_object_unref(pipeline);
  return ok;
}

// ---------------------------------------------------------------------------------------------
// Reference side: OpenCV only.

struct RefFrame {
  std::vector<cv::Rect> people;  // moving foreground boxes
  std::vector<cv::Rect> hog;     // --hog, on every kHogStride-th scored frame
  bool hog_run = false;
};

struct Reference {
  std::vector<RefFrame> frames;
  cv::Mat figure;  // the figure frame, BGR
  int width = 0, height = 0;
  double fps = 0;
  std::string backend;
};

// MOG2 foreground (shadows marked 127 and dropped), opened to remove speckle, closed with a
// tall kernel so that a walker's head, torso and legs make one component; components that
// are big enough and upright enough are people (the campus has nothing else that moves
// except, rarely, a car, which is wide).
std::vector<cv::Rect> PeopleBoxes(const cv::Mat &fg_raw) {
  cv::Mat fg;
  cv::threshold(fg_raw, fg, 200, 255, cv::THRESH_BINARY);
  static const cv::Mat open_k = cv::getStructuringElement(cv::MORPH_ELLIPSE, {3, 3});
  static const cv::Mat close_k = cv::getStructuringElement(cv::MORPH_ELLIPSE, {9, 21});
  cv::morphologyEx(fg, fg, cv::MORPH_OPEN, open_k);
  cv::morphologyEx(fg, fg, cv::MORPH_CLOSE, close_k);
  cv::Mat labels, stats, centroids;
  int n = cv::connectedComponentsWithStats(fg, labels, stats, centroids, 8, CV_32S);
  std::vector<cv::Rect> out;
  for (int i = 1; i < n; i++) {
    const int x = stats.at<int>(i, cv::CC_STAT_LEFT), y = stats.at<int>(i, cv::CC_STAT_TOP);
    const int w = stats.at<int>(i, cv::CC_STAT_WIDTH), h = stats.at<int>(i, cv::CC_STAT_HEIGHT);
    const int area = stats.at<int>(i, cv::CC_STAT_AREA);
    if (area < 300 || h < 30 || w < 8)
      continue;
    if (h < 0.7 * w)  // wider than tall: not a walker (nor a pair of walkers)
      continue;
    if (h > 250 || w > 200)  // a lighting change, not a person
      continue;
    out.push_back({x, y, w, h});
  }
  return out;
}

bool BuildReference(const std::string &video, bool hog, int figure_frame, Reference *ref) {
  cv::VideoCapture cap(video, cv::CAP_FFMPEG);
  if (!cap.isOpened())
    cap.open(video, cv::CAP_ANY);
  if (!cap.isOpened()) {
    fprintf(stderr, "vtest_gait: cv::VideoCapture cannot open %s\n", video.c_str());
    return false;
  }
  ref->backend = cap.getBackendName();
  ref->fps = cap.get(cv::CAP_PROP_FPS);
  cv::Ptr<cv::BackgroundSubtractorMOG2> mog = cv::createBackgroundSubtractorMOG2(200, 16, true);
  cv::HOGDescriptor hog_d;
  if (hog)
    hog_d.setSVMDetector(cv::HOGDescriptor::getDefaultPeopleDetector());
  cv::Mat frame, fg;
  int i = 0;
  while (cap.read(frame)) {
    if (i == 0) {
      ref->width = frame.cols;
      ref->height = frame.rows;
    }
    mog->apply(frame, fg);
    RefFrame r;
    if (i >= kWarmup)
      r.people = PeopleBoxes(fg);
    if (hog && i >= kWarmup && (i - kWarmup) % kHogStride == 0) {
      // People are ~70 px tall, HOG's window is 64x128 (a ~96 px person): upscale 2x.
      cv::Mat big;
      cv::resize(frame, big, {}, 2.0, 2.0, cv::INTER_LINEAR);
      std::vector<cv::Rect> found;
      std::vector<double> weights;
      hog_d.detectMultiScale(big, found, weights, 0.3, {8, 8}, {}, 1.1, 2.0);
      for (size_t k = 0; k < found.size(); k++) {
        const cv::Rect &b = found[k];
        // The detector's window has a margin around the person: keep its middle.
        r.hog.push_back(
            {b.x / 2 + b.width / 8, b.y / 2 + b.height / 16, b.width * 3 / 8, b.height * 7 / 16});
      }
      r.hog_run = true;
    }
    if (i == figure_frame)
      ref->figure = frame.clone();
    ref->frames.push_back(std::move(r));
    i++;
  }
  return i > 0;
}

// ---------------------------------------------------------------------------------------------
// Scores

bool InGrown(const cv::Rect &r, double x, double y, int margin = kMargin) {
  return x >= r.x - margin && x < r.x + r.width + margin && y >= r.y - margin &&
         y < r.y + r.height + margin;
}
bool OnPerson(const std::vector<cv::Rect> &people, double x, double y, int margin = kMargin) {
  for (const cv::Rect &r : people)
    if (InGrown(r, x, y, margin))
      return true;
  return false;
}

double Ratio(long num, long den) {
  return den > 0 ? double(num) / double(den) : NAN;
}

struct Scores {
  long frames = 0;              // scored frames (gait section present, past the warm-up)
  long frames_with_people = 0;  // ... with at least one reference box
  long frames_with_cand = 0;    // ... with at least one candidate
  long best_hits = 0;
  long topk = 0, topk_hits = 0;
  long any_topk_hits = 0;  // frames where one of the top-k lands
  long all = 0, all_hits = 0;
  double random_cell_sum = 0;  // expected hit rate of a random lattice cell, per frame
  long centre_hits = 0;
  long ref_boxes = 0, ref_recalled = 0, ref_recalled_best = 0;
  std::vector<int> lag_hits;  // best candidate vs the reference k frames earlier
  std::vector<double> miss_freq, hit_freq;
  std::vector<cv::Point2d> misses, hits;
  long misses_trailing = 0;  // misses on a spot a walker left at most kTrailFrames ago
  long best_hits_m0 = 0, best_hits_m30 = 0;  // the best candidate with margins 0 and 30 px
  long best_hits_m0_lag5 = 0;                // margin 0, against the reference 5 frames earlier
  double random_cell_m0_sum = 0;             // the random-cell baseline with margin 0
  double seconds = 0;

  double precision() const { return Ratio(best_hits, frames_with_cand); }
  double precision_topk() const { return Ratio(topk_hits, topk); }
  double random_cell() const {
    return frames_with_cand > 0 ? random_cell_sum / frames_with_cand : NAN;
  }
  double centre() const { return Ratio(centre_hits, frames_with_cand); }
  double baseline() const { return std::max(random_cell(), centre()); }
  double recall() const { return Ratio(ref_recalled, ref_boxes); }
  double recall_best() const { return Ratio(ref_recalled_best, ref_boxes); }
  double candidates_per_frame() const { return Ratio(all, frames_with_cand); }
};

constexpr int kMaxLag = 10;
constexpr int kTrailFrames = 10;  // 1 s

Scores Score(const Reference &ref, const std::vector<GaitFrame> &gait) {
  Scores s;
  s.lag_hits.assign(kMaxLag + 1, 0);
  const size_t n = std::min(ref.frames.size(), gait.size());
  const double cx = ref.width / 2.0, cy = ref.height / 2.0;
  for (size_t i = kWarmup; i < n; i++) {
    const GaitFrame &g = gait[i];
    const std::vector<cv::Rect> &people = ref.frames[i].people;
    if (!g.has_gait)
      continue;
    s.frames++;
    s.frames_with_people += !people.empty();
    for (const cv::Rect &r : people) {
      s.ref_boxes++;
      bool any = false;
      for (const Candidate &c : g.candidates)
        any = any || InGrown(r, c.cx, c.cy);
      s.ref_recalled += any;
      s.ref_recalled_best +=
          !g.candidates.empty() && InGrown(r, g.candidates[0].cx, g.candidates[0].cy);
    }
    if (g.candidates.empty())
      continue;
    s.frames_with_cand++;
    const Candidate &b = g.candidates[0];
    const bool hit = OnPerson(people, b.cx, b.cy);
    s.best_hits += hit;
    s.best_hits_m0 += OnPerson(people, b.cx, b.cy, 0);
    s.best_hits_m30 += OnPerson(people, b.cx, b.cy, 30);
    if (i >= size_t(kWarmup + 5))
      s.best_hits_m0_lag5 += OnPerson(ref.frames[i - 5].people, b.cx, b.cy, 0);
    (hit ? s.hit_freq : s.miss_freq).push_back(b.frequency);
    (hit ? s.hits : s.misses).push_back({b.cx, b.cy});
    if (!hit) {
      bool trailing = false;
      for (int lag = 1; lag <= kTrailFrames && i >= size_t(kWarmup + lag) && !trailing; lag++)
        trailing = OnPerson(ref.frames[i - lag].people, b.cx, b.cy);
      s.misses_trailing += trailing;
      if (g_getenv("VTEST_GAIT_DEBUG"))
        printf("miss frame %zu at (%.0f, %.0f) %.2f Hz score %.2f%s\n", i, b.cx, b.cy, b.frequency,
               b.score, trailing ? " (trailing a walker)" : "");
    }
    for (int lag = 0; lag <= kMaxLag; lag++)
      if (i >= size_t(kWarmup + lag))
        s.lag_hits[lag] += OnPerson(ref.frames[i - lag].people, b.cx, b.cy);
    bool any_topk = false;
    for (size_t k = 0; k < g.candidates.size(); k++) {
      const bool h = OnPerson(people, g.candidates[k].cx, g.candidates[k].cy);
      s.all++;
      s.all_hits += h;
      if (int(k) < kTopK) {
        s.topk++;
        s.topk_hits += h;
        any_topk = any_topk || h;
      }
    }
    s.any_topk_hits += any_topk;
    s.centre_hits += OnPerson(people, cx, cy);
    // A random cell of the same lattice: the share of cell centres that land.
    if (g.has_grid) {
      long in = 0, in0 = 0;
      for (guint r = 0; r < g.grid.rows; r++) {
        for (guint c = 0; c < g.grid.columns; c++) {
          const double x = g.grid.origin_x + c * g.grid.step_x + g.grid.cell_width / 2;
          const double y = g.grid.origin_y + r * g.grid.step_y + g.grid.cell_height / 2;
          in += OnPerson(people, x, y);
          in0 += OnPerson(people, x, y, 0);
        }
      }
      s.random_cell_sum += double(in) / double(g.grid.rows * g.grid.columns);
      s.random_cell_m0_sum += double(in0) / double(g.grid.rows * g.grid.columns);
    }
  }
  return s;
}

double Median(std::vector<double> v) {
  if (v.empty())
    return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::string Pct(double v) {
  if (std::isnan(v))
    return "n/a";
  char buf[32];
  snprintf(buf, sizeof buf, "%.1f%%", 100.0 * v);
  return buf;
}

std::string Num(double v, int decimals = 3) {
  if (std::isnan(v))
    return "null";
  char buf[32];
  snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// Share of frequencies per 0.5 Hz bin of the band.
std::string FrequencyHistogram(const std::vector<double> &f, double lo, double hi) {
  std::ostringstream o;
  for (double a = lo; a < hi - 1e-9; a += 0.5) {
    long n = 0;
    for (double v : f)
      n += v >= a && (v < a + 0.5 || (a + 0.5 >= hi - 1e-9 && v <= hi));
    char buf[64];
    snprintf(buf, sizeof buf, "%s%.1f-%.1f Hz %s", a > lo ? ", " : "", a, std::min(a + 0.5, hi),
             Pct(Ratio(n, long(f.size()))).c_str());
    o << buf;
  }
  return o.str();
}

// Where the misses are: a 4x4 split of the frame, the busiest cells first.
std::string MissMap(const Scores &s, int width, int height) {
  int counts[4][4] = {};
  for (const cv::Point2d &p : s.misses) {
    int c = std::clamp(int(p.x * 4 / width), 0, 3), r = std::clamp(int(p.y * 4 / height), 0, 3);
    counts[r][c]++;
  }
  std::ostringstream o;
  for (int r = 0; r < 4; r++) {
    o << "    ";
    for (int c = 0; c < 4; c++)
      o << (c ? " " : "") << counts[r][c];
    o << "\n";
  }
  return o.str();
}

// ---------------------------------------------------------------------------------------------
// Settings: the chosen one first (derived from the people's size and the gait frequency),
// then the sensitivity runs.

std::vector<Setting> AllSettings(bool sweep) {
  std::vector<Setting> v;
  Setting chosen;
  chosen.name = "chosen";
  chosen.why =
      "32x72 cells (a ~25x70 px walker, rounded up), 50% overlap, 2 s window (2-4 walking "
      "cycles at 1-2 Hz), 0.5-3 Hz band";
  v.push_back(chosen);
  if (!sweep)
    return v;
  auto add = [&](const char *name, const char *why, int w, int h, double win, double fmin,
                 double fmax) {
    Setting s = chosen;
    s.name = name;
    s.why = why;
    s.cell_w = w;
    s.cell_h = h;
    s.window = win;
    s.fmin = fmin;
    s.fmax = fmax;
    v.push_back(s);
  };
  add("cell-16x40", "half-size cells", 16, 40, 2.0, 0.5, 3.0);
  add("cell-24x48", "smaller cells", 24, 48, 2.0, 0.5, 3.0);
  add("cell-48x96", "1.5x cells", 48, 96, 2.0, 0.5, 3.0);
  add("cell-64x144", "2x cells", 64, 144, 2.0, 0.5, 3.0);
  add("cell-192x144", "the element's default (a quarter of the frame)", 192, 144, 2.0, 0.5, 3.0);
  add("window-1.0", "1 s window (the element's default)", 32, 72, 1.0, 0.5, 3.0);
  add("window-1.5", "1.5 s window", 32, 72, 1.5, 0.5, 3.0);
  add("window-3.0", "3 s window", 32, 72, 3.0, 0.5, 3.0);
  add("band-1.0-3.0", "band 1-3 Hz", 32, 72, 2.0, 1.0, 3.0);
  add("band-0.5-2.0", "band 0.5-2 Hz", 32, 72, 2.0, 0.5, 2.0);
  add("band-0.5-4.5", "band 0.5-4.5 Hz (near Nyquist)", 32, 72, 2.0, 0.5, 4.5);
  return v;
}

struct Options {
  std::string video, fetch, data_dir, out, png, misses_png, markdown;
  bool sweep = false, no_assert = false, hog = false;
  int figure_frame = kDefaultFigure;
};

void DrawFigure(const Reference &ref, const GaitFrame &g, const Setting &s, int frame_index,
                const std::string &path) {
  cv::Mat img = ref.figure.clone();
  const cv::Scalar green(0, 220, 0), cyan(255, 255, 0), white(255, 255, 255);
  for (const cv::Rect &r : ref.frames[frame_index].people) {
    cv::rectangle(img, r, green, 2);
    cv::Rect grown(r.x - kMargin, r.y - kMargin, r.width + 2 * kMargin, r.height + 2 * kMargin);
    cv::rectangle(img, grown, green, 1, cv::LINE_4);
  }
  for (size_t k = 0; k < g.candidates.size(); k++) {
    const Candidate &c = g.candidates[k];
    cv::Rect b(c.box.x, c.box.y, c.box.w, c.box.h);
    cv::rectangle(img, b, cyan, k == 0 ? 2 : 1);
    cv::drawMarker(img, {int(std::lround(c.cx)), int(std::lround(c.cy))}, cyan, cv::MARKER_CROSS,
                   12, 2);
    cv::putText(img, std::to_string(k + 1), {b.x + 2, b.y + 14}, cv::FONT_HERSHEY_SIMPLEX, 0.5,
                cyan, 1, cv::LINE_AA);
  }
  char caption[200];
  snprintf(caption, sizeof caption,
           "vtest.avi frame %d: green = MOG2 people (+%d px margin), cyan = gait (1 = best), "
           "cells %dx%d, %.1f s",
           frame_index, kMargin, s.cell_w, s.cell_h, s.window);
  cv::rectangle(img, {0, img.rows - 22, img.cols, 22}, cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(img, caption, {6, img.rows - 7}, cv::FONT_HERSHEY_SIMPLEX, 0.42, white, 1,
              cv::LINE_AA);
  if (!cv::imwrite(path, img, {cv::IMWRITE_PNG_COMPRESSION, 9}))
    fprintf(stderr, "vtest_gait: cannot write %s\n", path.c_str());
}

// Every scored frame's best candidate over the figure frame (dimmed): hits green, misses red.
void DrawMisses(const Reference &ref, const Scores &sc, const std::string &path) {
  cv::Mat img = ref.figure * 0.55;
  for (const cv::Point2d &p : sc.hits)
    cv::circle(img, p, 2, cv::Scalar(0, 230, 0), cv::FILLED);
  for (const cv::Point2d &p : sc.misses)
    cv::circle(img, p, 3, cv::Scalar(0, 0, 255), cv::FILLED);
  cv::rectangle(img, {0, img.rows - 22, img.cols, 22}, cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(img, "best gait candidate of every scored frame: green = on a MOG2 walker, red = not",
              {6, img.rows - 7}, cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(255, 255, 255), 1,
              cv::LINE_AA);
  if (!cv::imwrite(path, img, {cv::IMWRITE_PNG_COMPRESSION, 9}))
    fprintf(stderr, "vtest_gait: cannot write %s\n", path.c_str());
}

bool WriteFile(const std::string &path, const std::string &text) {
  std::ofstream f(path);
  f << text;
  if (!f) {
    fprintf(stderr, "vtest_gait: cannot write %s\n", path.c_str());
    return false;
  }
  return true;
}

std::string Usage() {
  return "usage: vtest_gait (--video FILE | --fetch SCRIPT --data-dir DIR) [--out DIR] [--sweep] "
         "[--no-assert] [--hog] [--figure-frame N] [--png FILE] [--misses-png FILE] [--markdown "
         "FILE]\n";
}

// Fetches the video with scripts/fetch-vtest.sh; returns kSkip when it cannot be had.
int Fetch(const Options &o, std::string *video) {
  return divertrack_test::FetchVtest(o.fetch, o.data_dir, "vtest_gait", video) ? 0 : kSkip;
}

}  // namespace

int main(int argc, char **argv) {
  gst_init(&argc, &argv);
  Options o;
  for (int i = 1; i < argc; i++) {
    std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        fprintf(stderr, "vtest_gait: %s needs a value\n%s", a.c_str(), Usage().c_str());
        exit(2);
      }
      return argv[++i];
    };
    if (a == "--video")
      o.video = next();
    else if (a == "--fetch")
      o.fetch = next();
    else if (a == "--data-dir")
      o.data_dir = next();
    else if (a == "--out")
      o.out = next();
    else if (a == "--png")
      o.png = next();
    else if (a == "--misses-png")
      o.misses_png = next();
    else if (a == "--markdown")
      o.markdown = next();
    else if (a == "--figure-frame")
      o.figure_frame = atoi(next().c_str());
    else if (a == "--sweep")
      o.sweep = true;
    else if (a == "--no-assert")
      o.no_assert = true;
    else if (a == "--hog")
      o.hog = true;
    else {
      fprintf(stderr, "vtest_gait: unknown argument %s\n%s", a.c_str(), Usage().c_str());
      return 2;
    }
  }
  if (o.video.empty()) {
    if (o.fetch.empty() || o.data_dir.empty()) {
      fprintf(stderr, "%s", Usage().c_str());
      return 2;
    }
    if (int r = Fetch(o, &o.video))
      return r;
  }
  if (!g_file_test(o.video.c_str(), G_FILE_TEST_IS_REGULAR)) {
    fprintf(stderr, "vtest_gait: %s does not exist; skipping\n", o.video.c_str());
    return kSkip;
  }
  if (!o.out.empty())
    g_mkdir_with_parents(o.out.c_str(), 0755);
  if (o.png.empty() && !o.out.empty())
    o.png = o.out + "/vtest.png";
  if (o.misses_png.empty() && !o.out.empty())
    o.misses_png = o.out + "/vtest-misses.png";
  if (o.markdown.empty() && !o.out.empty())
    o.markdown = o.out + "/vtest.md";

  using Clock = std::chrono::steady_clock;
  auto t0 = Clock::now();
  Reference ref;
  if (!BuildReference(o.video, o.hog, o.figure_frame, &ref))
    return 1;
  const double ref_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  printf("reference: %zu frames %dx%d at %.2f fps (cv::VideoCapture, %s), MOG2%s in %.1f s\n",
         ref.frames.size(), ref.width, ref.height, ref.fps, ref.backend.c_str(),
         o.hog ? " and HOG" : "", ref_seconds);
  if (o.figure_frame < kWarmup || o.figure_frame >= int(ref.frames.size())) {
    fprintf(stderr, "vtest_gait: --figure-frame must be in %d..%zu\n", kWarmup,
            ref.frames.size() - 1);
    return 2;
  }
  // How fast the walkers move: each box's nearest box in the next frame (within 20 px).
  std::vector<double> speeds;
  for (size_t i = kWarmup; i + 1 < ref.frames.size(); i++) {
    for (const cv::Rect &a : ref.frames[i].people) {
      double best = 1e9;
      for (const cv::Rect &b : ref.frames[i + 1].people)
        best = std::min(best, std::hypot((b.x + b.width / 2.0) - (a.x + a.width / 2.0),
                                         (b.y + b.height) - double(a.y + a.height)));
      if (best < 20)
        speeds.push_back(best);
    }
  }
  const double speed = Median(speeds) * ref.fps;  // px/s, of the boxes' bottom centres
  long ref_boxes = 0, ref_frames_scored = 0;
  for (size_t i = kWarmup; i < ref.frames.size(); i++) {
    ref_boxes += ref.frames[i].people.size();
    ref_frames_scored++;
  }

  // HOG cross-check: how many HOG people have a MOG2 box, and how many MOG2 boxes a HOG one.
  long hog_frames = 0, hog_found = 0, hog_in_mog = 0, mog_on_hog_frames = 0, mog_with_hog = 0;
  for (const RefFrame &r : ref.frames) {
    if (!r.hog_run)
      continue;
    hog_frames++;
    for (const cv::Rect &h : r.hog) {
      hog_found++;
      hog_in_mog += OnPerson(r.people, h.x + h.width / 2.0, h.y + h.height / 2.0);
    }
    for (const cv::Rect &m : r.people) {
      mog_on_hog_frames++;
      bool any = false;
      for (const cv::Rect &h : r.hog)
        any = any || InGrown(m, h.x + h.width / 2.0, h.y + h.height / 2.0);
      mog_with_hog += any;
    }
  }

  std::vector<Setting> settings = AllSettings(o.sweep);
  std::vector<Scores> scores;
  std::vector<GaitFrame> chosen_frames;
  for (const Setting &s : settings) {
    std::vector<GaitFrame> frames;
    auto t1 = Clock::now();
    if (!RunGait(o.video, s, &frames))
      return 1;
    Scores sc = Score(ref, frames);
    sc.seconds = std::chrono::duration<double>(Clock::now() - t1).count();
    if (frames.size() != ref.frames.size()) {
      fprintf(stderr,
              "vtest_gait: the gait pipeline decoded %zu frames, cv::VideoCapture %zu: the two "
              "decodes do not line up\n",
              frames.size(), ref.frames.size());
      return 1;
    }
    printf(
        "%-14s precision %s (top-%d %s), random cell %s, centre %s, recall %s (best %s), "
        "%.2f cand/frame, %ld/%ld frames with candidates, %.1f s\n",
        s.name.c_str(), Pct(sc.precision()).c_str(), kTopK, Pct(sc.precision_topk()).c_str(),
        Pct(sc.random_cell()).c_str(), Pct(sc.centre()).c_str(), Pct(sc.recall()).c_str(),
        Pct(sc.recall_best()).c_str(), sc.candidates_per_frame(), sc.frames_with_cand, sc.frames,
        sc.seconds);
    if (scores.empty())
      chosen_frames = std::move(frames);
    scores.push_back(std::move(sc));
  }
  const Setting &cs = settings[0];
  const Scores &c = scores[0];
  printf("chosen: lag (best candidate vs reference k frames earlier):");
  for (int lag = 0; lag <= kMaxLag; lag += 2)
    printf(" %d:%s", lag, Pct(Ratio(c.lag_hits[lag], c.frames_with_cand)).c_str());
  printf("\nchosen: %ld of %zu misses trail a walker (on one at most %d frames earlier)",
         c.misses_trailing, c.misses.size(), kTrailFrames);
  printf("\nchosen: median frequency of hits %.2f Hz, of misses %.2f Hz; misses by quarter:\n%s",
         Median(c.hit_freq), Median(c.miss_freq), MissMap(c, ref.width, ref.height).c_str());
  std::vector<double> all_freq = c.hit_freq;
  all_freq.insert(all_freq.end(), c.miss_freq.begin(), c.miss_freq.end());
  const std::string freq_hist = FrequencyHistogram(all_freq, cs.fmin, cs.fmax);
  printf("chosen: best candidates' frequencies: %s; walkers move %.0f px/s (median)\n",
         freq_hist.c_str(), speed);
  if (o.hog)
    printf(
        "HOG (every %dth frame, %ld frames): %ld people, %s on a MOG2 box; %s of MOG2 boxes "
        "have a HOG person\n",
        kHogStride, hog_frames, hog_found, Pct(Ratio(hog_in_mog, hog_found)).c_str(),
        Pct(Ratio(mog_with_hog, mog_on_hog_frames)).c_str());

  // The floors: the best candidate lands on a walker at least kFloorPrecision of the time and
  // kFloorOverBaseline more often than the better naive baseline; its top 3 and its recall
  // clear lower floors. Derived in docs/realdata.md from the measurements, with margin.
  const double floor_precision = std::max(kFloorPrecision, c.baseline() + kFloorOverBaseline);
  std::vector<std::string> failures;
  if (!(c.precision() >= floor_precision))
    failures.push_back("precision " + Pct(c.precision()) + " < " + Pct(floor_precision));
  if (!(c.precision_topk() >= kFloorTop3))
    failures.push_back("top-3 precision " + Pct(c.precision_topk()) + " < " + Pct(kFloorTop3));
  if (!(c.recall() >= kFloorRecall))
    failures.push_back("recall " + Pct(c.recall()) + " < " + Pct(kFloorRecall));
  if (o.hog && !(Ratio(hog_in_mog, hog_found) >= kFloorHogOnReference))
    failures.push_back("the REFERENCE is off (not the tracker): only " +
                       Pct(Ratio(hog_in_mog, hog_found)) + " of HOG people lie on a MOG2 box");
  if (c.frames_with_cand < c.frames / 2)
    failures.push_back("candidates on only " + std::to_string(c.frames_with_cand) + " of " +
                       std::to_string(c.frames) + " frames");

  if (!o.png.empty())
    DrawFigure(ref, chosen_frames[o.figure_frame], cs, o.figure_frame, o.png);
  if (!o.misses_png.empty())
    DrawMisses(ref, c, o.misses_png);

  // Markdown and JSON results.
  std::ostringstream md;
  md << "| setting | cells | window | band | precision (best) | precision (top-3) | random cell "
        "| frame centre | recall (all candidates) | recall (best) | candidates/frame | run |\n"
     << "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (size_t k = 0; k < settings.size(); k++) {
    const Setting &s = settings[k];
    const Scores &sc = scores[k];
    char row[512];
    snprintf(row, sizeof row,
             "| %s%s%s | %dx%d | %.1f s | %.1f-%.1f Hz | %s | %s | %s | %s | %s | %s | %.2f | "
             "%.1f s |\n",
             k == 0 ? "**" : "", s.name.c_str(), k == 0 ? "**" : "", s.cell_w, s.cell_h, s.window,
             s.fmin, s.fmax, Pct(sc.precision()).c_str(), Pct(sc.precision_topk()).c_str(),
             Pct(sc.random_cell()).c_str(), Pct(sc.centre()).c_str(), Pct(sc.recall()).c_str(),
             Pct(sc.recall_best()).c_str(), sc.candidates_per_frame(), sc.seconds);
    md << row;
  }
  md << "\nScored frames " << kWarmup << ".." << ref.frames.size() - 1 << " (" << c.frames << "), "
     << ref_boxes << " reference boxes (" << Num(double(ref_boxes) / ref_frames_scored, 2)
     << " per frame), margin " << kMargin
     << " px. Floors (chosen setting): precision >= " << Pct(floor_precision)
     << ", top-3 >= " << Pct(kFloorTop3) << ", recall >= " << Pct(kFloorRecall) << ": "
     << (failures.empty() ? "met" : "MISSED") << ".\n";
  md << "\nChosen setting, what the best candidate lands on: " << Pct(c.precision())
     << " on a walker of the same frame (margin 0 px: "
     << Pct(Ratio(c.best_hits_m0, c.frames_with_cand)) << " against a random cell's "
     << Pct(c.random_cell_m0_sum / c.frames_with_cand) << ", and "
     << Pct(Ratio(c.best_hits_m0_lag5, c.frames_with_cand))
     << " against the walkers of 5 frames earlier; 30 px: "
     << Pct(Ratio(c.best_hits_m30, c.frames_with_cand)) << "); on where a walker was "
     << kMaxLag / 2
     << " frames earlier: " << Pct(Ratio(c.lag_hits[kMaxLag / 2], c.frames_with_cand)) << "; "
     << c.misses_trailing << " of its " << c.misses.size()
     << " misses lie on a spot a walker occupied at most " << kTrailFrames
     << " frames (1 s) earlier. Its frequencies: " << freq_hist << " (median "
     << Num(Median(all_freq), 2) << " Hz); the walkers move " << Num(speed, 0)
     << " px/s (median).\n";
  if (o.hog)
    md << "\nHOG cross-check (every " << kHogStride << "th frame, " << hog_frames
       << " frames): " << hog_found << " HOG people, " << Pct(Ratio(hog_in_mog, hog_found))
       << " of them on a MOG2 box; " << Pct(Ratio(mog_with_hog, mog_on_hog_frames))
       << " of MOG2 boxes have a HOG person.\n";
  printf("\n%s", md.str().c_str());
  if (!o.markdown.empty())
    WriteFile(o.markdown, md.str());

  if (!o.out.empty()) {
    std::ostringstream js;
    js << "{\n  \"video\": \"vtest.avi\",\n  \"frames\": " << ref.frames.size()
       << ",\n  \"warmup_frames\": " << kWarmup << ",\n  \"margin_px\": " << kMargin
       << ",\n  \"reference_boxes\": " << ref_boxes << ",\n";
    if (o.hog)
      js << "  \"hog\": {\"frames\": " << hog_frames << ", \"people\": " << hog_found
         << ", \"on_mog2\": " << Num(Ratio(hog_in_mog, hog_found))
         << ", \"mog2_with_hog\": " << Num(Ratio(mog_with_hog, mog_on_hog_frames)) << "},\n";
    js << "  \"floors\": {\"precision\": " << Num(floor_precision)
       << ", \"precision_top3\": " << Num(kFloorTop3) << ", \"recall\": " << Num(kFloorRecall)
       << "},\n  \"walker_speed_px_per_s\": " << Num(speed, 1)
       << ",\n  \"chosen\": {\"misses\": " << c.misses.size()
       << ", \"misses_trailing_1s\": " << c.misses_trailing
       << ", \"precision_margin_0\": " << Num(Ratio(c.best_hits_m0, c.frames_with_cand))
       << ", \"precision_margin_0_lag5\": " << Num(Ratio(c.best_hits_m0_lag5, c.frames_with_cand))
       << ", \"baseline_random_cell_margin_0\": " << Num(c.random_cell_m0_sum / c.frames_with_cand)
       << ", \"precision_margin_30\": " << Num(Ratio(c.best_hits_m30, c.frames_with_cand))
       << ", \"precision_by_lag\": [";
    for (int lag = 0; lag <= kMaxLag; lag++)
      js << (lag ? ", " : "") << Num(Ratio(c.lag_hits[lag], c.frames_with_cand));
    js << "], \"median_frequency_hits\": " << Num(Median(c.hit_freq), 2)
       << ", \"median_frequency_misses\": " << Num(Median(c.miss_freq), 2)
       << ", \"frequency_histogram\": \"" << freq_hist << "\"}"
       << ",\n  \"passed\": " << (failures.empty() ? "true" : "false") << ",\n  \"settings\": [\n";
    for (size_t k = 0; k < settings.size(); k++) {
      const Setting &s = settings[k];
      const Scores &sc = scores[k];
      js << "    {\"name\": \"" << s.name << "\", \"cell_width\": " << s.cell_w
         << ", \"cell_height\": " << s.cell_h << ", \"overlap\": " << s.overlap
         << ", \"window\": " << s.window << ", \"min_frequency\": " << s.fmin
         << ", \"max_frequency\": " << s.fmax << ", \"frames\": " << sc.frames
         << ", \"frames_with_candidates\": " << sc.frames_with_cand
         << ", \"precision\": " << Num(sc.precision())
         << ", \"precision_top3\": " << Num(sc.precision_topk())
         << ", \"any_top3\": " << Num(Ratio(sc.any_topk_hits, sc.frames_with_cand))
         << ", \"precision_all\": " << Num(Ratio(sc.all_hits, sc.all))
         << ", \"baseline_random_cell\": " << Num(sc.random_cell())
         << ", \"baseline_centre\": " << Num(sc.centre()) << ", \"recall\": " << Num(sc.recall())
         << ", \"recall_best\": " << Num(sc.recall_best())
         << ", \"candidates_per_frame\": " << Num(sc.candidates_per_frame(), 2)
         << ", \"seconds\": " << Num(sc.seconds, 2) << "}" << (k + 1 < settings.size() ? "," : "")
         << "\n";
    }
    js << "  ]\n}\n";
    WriteFile(o.out + "/vtest.json", js.str());
  }

  for (const std::string &f : failures)
    fprintf(stderr, "vtest_gait: FLOOR MISSED: %s\n", f.c_str());
  if (!failures.empty() && !o.no_assert)
    return 1;
  return 0;
}
