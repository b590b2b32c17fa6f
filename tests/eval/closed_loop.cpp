// closed_loop: the robot following its buddy, scored (issue 17, items 5, 6 and 8).
//
//   closed_loop --scenario NAME [--seed K] [--seconds S] [--size WxH] [--modes fused,truth,none]
//               [--buddy] [--out DIR] [--sink "PROPERTIES"] [--colorblob "PROPERTIES"]
//               [--check [--known-miss]]
//
// divertestsrc route=true vehicle=true renders the view from the vehicle while the diver swims
// the seed's route; divercontrolsink's commands go back upstream to it. Each mode is one run:
// - fused: the trackers (fouriergait, colorblob, diverfuse) find the diver, as on a robot;
// - truth: the truth diver box is the track (an upper bound: what the controller and the
//   vehicle can do with a perfect tracker);
// - none: the camera stays where it started (no control), to show how soon the diver is lost;
// - observe (a diagnostic, not run by default): the truth steers, as in truth, and the trackers'
//   own track is scored: how well they hold the diver from a vehicle that follows well.
// Every frame's truth and track, and the command sent for it, are scored (loop_score.h). The
// report goes to stdout and DIR/closed-loop-<scenario>-seed<K>.md, with a top-view plot of
// the paths (…-paths.png) and one of the centring error over time (…-centring.png), and every
// frame of each run as CSV (…-<mode>-frames.csv: truth, track, command, the cues' evidence). --sink
// adds divercontrolsink properties (gains, target-size) to every run, for tuning; the range
// error is scored against the sink's target-size. --colorblob adds colorblob properties. --check
// asserts the targets on the fused run: in view >= 95%, median centring <= 0.15, no
// identity switch, every loss re-acquired within 5 s of the diver's return to view, and no
// command acted on without a track; the exit status says whether they hold. With --known-miss
// a fused miss is reported and passes, and meeting the targets fails (the entry must go). The
// truth run is held to the same targets, known miss or not.
#include <gst/gst.h>

#include <gstdivercontrol.h>
#include <gstdivermeta.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "loop_score.h"
#include "run_pipeline.h"
#include "scene/diver_model.h"
#include "scene/scene_config.h"

namespace {

using divertrack_eval::LoopFrame;
using divertrack_eval::LoopScore;

constexpr double kMinInView = 0.95, kMaxMedianCentring = 0.15, kMaxReacquire = 5.0;

struct Options {
  std::string scenario = "open-water";
  unsigned seed = 1;
  double seconds = 300.0;
  int width = 320, height = 240;
  std::vector<std::string> modes{"fused", "truth", "none"};
  std::string out = ".";
  std::string sink;    // extra divercontrolsink properties (gains, target-size) for tuning
  std::string colour;  // extra colorblob properties, for experiments
  bool check = false;
  bool known_miss = false;  // the fused run is known to miss: report it, fail if it now passes
  bool buddy = false;       // a second diver beside the followed one
};

struct Run {
  std::string mode;
  std::vector<LoopFrame> frames;
  std::map<guint64, size_t> by_pts;
  int width = 0, height = 0;
  bool truth_track = false;
  double target_size = 0.0;  // the sink's range setpoint, read from it
};

// The truth diver box as the followed track (mode truth): id 1 while visible, none otherwise.
void WriteTruthTrack(GstDiverMeta *meta) {
  const GstDiverTruth *t = gst_diver_meta_get_truth(meta);
  GstDiverTrack track = {};
  track.id = 1;
  track.source = GST_DIVER_TRACK_SOURCE_FUSED;
  if (t && t->visible) {
    track.state = GST_DIVER_TRACK_STATE_TRACKING;
    track.box = t->diver;
    track.cx = t->diver.x + 0.5 * t->diver.w;
    track.cy = t->diver.y + 0.5 * t->diver.h;
    track.confidence = 1.0;
  } else {
    track.state = GST_DIVER_TRACK_STATE_SEARCHING;
  }
  gst_diver_meta_set_track(meta, &track);
}

// Whether (x, y) lies in b grown by `grow` of its size on each side.
bool InGrownBox(const GstVideoRectangle &b, double grow, double x, double y) {
  const double gx = grow * b.w, gy = grow * b.h;
  return x >= b.x - gx && x <= b.x + b.w + gx && y >= b.y - gy && y <= b.y + b.h + gy;
}

GstPadProbeReturn OnBuffer(GstPad *, GstPadProbeInfo *info, gpointer data) {
  Run *run = static_cast<Run *>(data);
  GstBuffer *buffer = GST_PAD_PROBE_INFO_BUFFER(info);
  GstDiverMeta *meta = gst_buffer_get_diver_meta(buffer);
  if (!meta)
    return GST_PAD_PROBE_OK;
  LoopFrame f;
  f.t = double(GST_BUFFER_PTS(buffer)) / GST_SECOND;
  const double w = run->width, h = run->height;
  if (const GstDiverTruth *t = gst_diver_meta_get_truth(meta)) {
    f.in_view = t->visible;
    if (t->visible) {
      f.ex = (t->diver.x + 0.5 * t->diver.w - 0.5 * w) / (0.5 * w);
      f.ey = (t->diver.y + 0.5 * t->diver.h - 0.5 * h) / (0.5 * h);
      f.size = std::sqrt(double(t->diver.w) * t->diver.h / (w * h));
      f.distance = t->distance;
      f.fins_size = std::sqrt(double(t->fins.w) * t->fins.h / (w * h));
      for (guint i = 0; i < gst_diver_meta_get_n_blobs(meta); ++i) {
        const GstDiverBlob *b = gst_diver_meta_get_blob(meta, i);
        f.blob_on_fins = f.blob_on_fins || InGrownBox(t->fins, 0.5, b->cx, b->cy);
      }
      for (guint i = 0; i < gst_diver_meta_get_n_gait_candidates(meta); ++i) {
        const GstDiverGaitCandidate *g = gst_diver_meta_get_gait_candidate(meta, i);
        const bool on =
            InGrownBox(t->diver, 0.25, g->box.x + 0.5 * g->box.w, g->box.y + 0.5 * g->box.h);
        f.gait_on_diver = f.gait_on_diver || on;
        double &best = on ? f.gait_on_score : f.gait_off_score;
        best = std::max(best, g->score);
      }
    }
    f.blobs = int(gst_diver_meta_get_n_blobs(meta));  // in view or not: what the cues report
    f.gaits = int(gst_diver_meta_get_n_gait_candidates(meta));
    f.camera_x = t->camera.x;
    f.camera_y = t->camera.y;
    f.diver_x = t->diver_pose.x;
    f.diver_y = t->diver_pose.y;
    f.has_buddy = t->has_buddy;
    f.buddy_x = t->buddy_pose.x;
    f.buddy_y = t->buddy_pose.y;
    if (gst_diver_meta_get_n_tracks(meta) > 0) {
      const GstDiverTrack *k = gst_diver_meta_get_nth_track(meta, 0);
      f.followed =
          k->state == GST_DIVER_TRACK_STATE_TRACKING || k->state == GST_DIVER_TRACK_STATE_COASTING;
      f.id = k->id;
      f.state = k->state;
      f.source = k->source;
      f.track_size = std::sqrt(double(k->box.w) * k->box.h / (w * h));
      auto on = [&](const GstVideoRectangle &b) { return InGrownBox(b, 0.25, k->cx, k->cy); };
      f.on_diver = t->visible && on(t->diver);
      f.on_buddy = t->has_buddy && t->buddy_visible && on(t->buddy);
    }
  }
  // The truth steers (truth, observe): observe scores the trackers' track read above.
  if (run->truth_track) {
    buffer = gst_buffer_make_writable(buffer);
    GST_PAD_PROBE_INFO_DATA(info) = buffer;
    WriteTruthTrack(gst_buffer_get_diver_meta(buffer));
    if (run->mode == "truth") {  // the track is the truth's (WriteTruthTrack)
      f.followed = f.on_diver = f.in_view;
      f.id = 1;
      f.state = f.in_view ? GST_DIVER_TRACK_STATE_TRACKING : GST_DIVER_TRACK_STATE_SEARCHING;
      f.source = GST_DIVER_TRACK_SOURCE_FUSED;
      f.track_size = f.size;
    }
  }
  run->by_pts[GST_BUFFER_PTS(buffer)] = run->frames.size();
  run->frames.push_back(f);
  return GST_PAD_PROBE_OK;
}

// The commands divercontrolsink sends upstream, matched to their frames by pts.
GstPadProbeReturn OnUpstreamEvent(GstPad *, GstPadProbeInfo *info, gpointer data) {
  Run *run = static_cast<Run *>(data);
  gdouble yaw, pitch, surge;
  gboolean valid;
  GstClockTime pts;
  if (gst_diver_control_event_parse(GST_PAD_PROBE_INFO_EVENT(info), &yaw, &pitch, &surge, &valid,
                                    &pts) &&
      GST_CLOCK_TIME_IS_VALID(pts)) {
    auto it = run->by_pts.find(pts);
    if (it != run->by_pts.end()) {
      LoopFrame &f = run->frames[it->second];
      f.command_valid = valid;
      f.yaw = yaw;
      f.pitch = pitch;
      f.surge = surge;
    }
  }
  return GST_PAD_PROBE_OK;
}

bool RunMode(const Options &o, const std::string &mode, Run *run) {
  run->mode = mode;
  run->width = o.width;
  run->height = o.height;
  run->truth_track = mode == "truth" || mode == "observe";
  const int frames = int(std::lround(o.seconds * 30.0));
  const bool vehicle = mode != "none";
  // With a buddy, diverfuse keeps a track for each diver (the followed one first).
  const std::string chain = mode == "truth"
                                ? ""
                                : "queue ! fouriergait ! colorblob " + o.colour + " ! diverfuse" +
                                      (o.buddy ? " max-divers=2" : "") + " ! ";
  char desc[2048];
  std::snprintf(desc, sizeof desc,
                "divertestsrc route=true buddy=%s vehicle=%s scenario=%s seed=%u num-buffers=%d "
                "! video/x-raw,width=%d,height=%d,framerate=30/1 ! %sdivercontrolsink name=sink "
                "upstream-events=%s %s",
                o.buddy ? "true" : "false", vehicle ? "true" : "false", o.scenario.c_str(), o.seed,
                frames, o.width, o.height, chain.c_str(), vehicle ? "true" : "false",
                o.sink.c_str());
  GstElement *pipeline = divertrack_test::Launch(desc, "closed_loop");
  if (!pipeline)
    return false;
  GstElement *sink = gst_bin_get_by_name(GST_BIN(pipeline), "sink");
  g_object_get(sink, "target-size", &run->target_size, nullptr);
  GstPad *pad = gst_element_get_static_pad(sink, "sink");
  gst_pad_add_probe(pad, GST_PAD_PROBE_TYPE_BUFFER, OnBuffer, run, nullptr);
  gst_pad_add_probe(pad, GST_PAD_PROBE_TYPE_EVENT_UPSTREAM, OnUpstreamEvent, run, nullptr);
  gst_object_unref(pad);
  gst_object_unref(sink);
  std::vector<std::string> warnings;
  const bool ok = divertrack_test::PlayToEosKeepingWarnings(pipeline, "closed_loop",
                                                            1800 * GST_SECOND, &warnings);
  gst_object_unref(pipeline);
  for (const std::string &w : warnings)
    std::fprintf(stderr, "closed_loop: %s: warning: %s\n", mode.c_str(), w.c_str());
  return ok && !run->frames.empty();
}

// Every frame of a run, one CSV line each, for looking into a score: when the track dropped,
// how far the diver was, which cue held it.
void WriteFrames(const Run &run, const std::string &file) {
  std::ofstream out(file);
  out << "t,in_view,ex,ey,size,fins_size,distance,followed,id,state,source,track_size,"
         "on_diver,on_buddy,command_valid,yaw,pitch,surge,"
         "blobs,blob_on_fins,gaits,gait_on_diver,gait_on_score,gait_off_score\n";
  char line[384];
  for (const LoopFrame &f : run.frames) {
    std::snprintf(line, sizeof line,
                  "%.3f,%d,%.3f,%.3f,%.3f,%.3f,%.2f,%d,%u,%d,%d,%.3f,%d,%d,%d,%.3f,%.3f,%.3f,%d,%d,"
                  "%d,%d,%.3f,%.3f\n",
                  f.t, f.in_view, f.ex, f.ey, f.size, f.fins_size, f.distance, f.followed, f.id,
                  f.state, f.source, f.track_size, f.on_diver, f.on_buddy, f.command_valid, f.yaw,
                  f.pitch, f.surge, f.blobs, f.blob_on_fins, f.gaits, f.gait_on_diver,
                  f.gait_on_score, f.gait_off_score);
    out << line;
  }
}

const cv::Scalar kModeColour[] = {cv::Scalar(30, 110, 240), cv::Scalar(60, 170, 60),
                                  cv::Scalar(150, 150, 150)};  // BGR: fused, truth, none

const cv::Scalar kBuddyColour(160, 100, 40);  // BGR: a dark blue

cv::Scalar ModeColour(const std::string &mode) {
  return mode == "fused" ? kModeColour[0] : mode == "truth" ? kModeColour[1] : kModeColour[2];
}

// Top view: the diver's route (black), each run's vehicle path, the boulders (grey discs).
void PlotPaths(const std::vector<Run> &runs, const std::vector<divertrack::RouteBoulder> &rocks,
               const std::string &file) {
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (const Run &r : runs)
    for (const LoopFrame &f : r.frames) {
      x0 = std::min({x0, f.camera_x, f.diver_x}), x1 = std::max({x1, f.camera_x, f.diver_x});
      y0 = std::min({y0, f.camera_y, f.diver_y}), y1 = std::max({y1, f.camera_y, f.diver_y});
      if (f.has_buddy) {
        x0 = std::min(x0, f.buddy_x), x1 = std::max(x1, f.buddy_x);
        y0 = std::min(y0, f.buddy_y), y1 = std::max(y1, f.buddy_y);
      }
    }
  const int size = 800, pad = 50;
  const double span = std::max({x1 - x0, y1 - y0, 1.0});
  const double scale = (size - 2 * pad) / span;
  auto at = [&](double x, double y) {
    return cv::Point(int(pad + (x - x0) * scale), int(size - pad - (y - y0) * scale));
  };
  cv::Mat img(size, size, CV_8UC3, cv::Scalar(255, 255, 255));
  for (const divertrack::RouteBoulder &b : rocks)  // the scene's z is north
    cv::circle(img, at(b.centre.x, b.centre.z), std::max(2, int(b.radius * scale)),
               cv::Scalar(190, 190, 190), cv::FILLED, cv::LINE_AA);
  for (size_t k = 0; k < runs.size(); ++k) {
    const Run &r = runs[k];
    for (size_t i = 1; i < r.frames.size(); ++i) {
      if (k == 0 && r.frames[i].has_buddy)
        cv::line(img, at(r.frames[i - 1].buddy_x, r.frames[i - 1].buddy_y),
                 at(r.frames[i].buddy_x, r.frames[i].buddy_y), kBuddyColour, 1, cv::LINE_AA);
      if (k == 0)
        cv::line(img, at(r.frames[i - 1].diver_x, r.frames[i - 1].diver_y),
                 at(r.frames[i].diver_x, r.frames[i].diver_y), cv::Scalar(0, 0, 0), 2, cv::LINE_AA);
      cv::line(img, at(r.frames[i - 1].camera_x, r.frames[i - 1].camera_y),
               at(r.frames[i].camera_x, r.frames[i].camera_y), ModeColour(r.mode), 2, cv::LINE_AA);
    }
    cv::putText(img, "vehicle, " + r.mode, cv::Point(pad, 24 + 20 * int(k)),
                cv::FONT_HERSHEY_SIMPLEX, 0.55, ModeColour(r.mode), 1, cv::LINE_AA);
  }
  cv::putText(img, "diver", cv::Point(size - 160, 24), cv::FONT_HERSHEY_SIMPLEX, 0.55,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, "rocks", cv::Point(size - 160, 44), cv::FONT_HERSHEY_SIMPLEX, 0.55,
              cv::Scalar(150, 150, 150), 1, cv::LINE_AA);
  if (!runs.empty() && !runs[0].frames.empty() && runs[0].frames[0].has_buddy)
    cv::putText(img, "buddy", cv::Point(size - 160, 64), cv::FONT_HERSHEY_SIMPLEX, 0.55,
                kBuddyColour, 1, cv::LINE_AA);
  const int bar = int(10.0 * scale);  // a 10 m scale bar
  cv::line(img, cv::Point(size - pad - bar, size - 20), cv::Point(size - pad, size - 20),
           cv::Scalar(0, 0, 0), 2);
  cv::putText(img, "10 m", cv::Point(size - pad - bar, size - 26), cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::imwrite(file, img);
}

// The centring error of every run over time; out of view drawn at the top (2).
void PlotCentring(const std::vector<Run> &runs, const std::string &file) {
  const int w = 1000, h = 360, left = 50, bottom = 30, top = 20;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  double seconds = 1.0;
  for (const Run &r : runs)
    if (!r.frames.empty())
      seconds = std::max(seconds, r.frames.back().t);
  auto at = [&](double t, double e) {
    return cv::Point(int(left + t / seconds * (w - left - 10)),
                     int(h - bottom - std::min(e, 2.0) / 2.0 * (h - bottom - top)));
  };
  for (double e : {0.15, 0.5, 1.0, 2.0}) {
    cv::line(img, at(0, e), at(seconds, e), cv::Scalar(220, 220, 220), 1);
    char label[16];
    std::snprintf(label, sizeof label, e == 2.0 ? "out" : "%.2f", e);
    cv::putText(img, label, at(0, e) + cv::Point(-45, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                cv::Scalar(80, 80, 80), 1, cv::LINE_AA);
  }
  for (double t = 0; t <= seconds; t += 60.0) {
    cv::line(img, at(t, 0), at(t, 0) + cv::Point(0, 5), cv::Scalar(0, 0, 0), 1);
    cv::putText(img, std::to_string(int(t)) + " s", at(t, 0) + cv::Point(-10, 20),
                cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  for (size_t k = runs.size(); k-- > 0;) {
    const Run &r = runs[k];
    for (size_t i = 1; i < r.frames.size(); ++i) {
      auto e = [](const LoopFrame &f) { return f.in_view ? std::hypot(f.ex, f.ey) : 2.0; };
      cv::line(img, at(r.frames[i - 1].t, e(r.frames[i - 1])), at(r.frames[i].t, e(r.frames[i])),
               ModeColour(r.mode), 1, cv::LINE_AA);
    }
    cv::putText(img, r.mode, cv::Point(w - 120, top + 16 + 18 * int(k)), cv::FONT_HERSHEY_SIMPLEX,
                0.5, ModeColour(r.mode), 1, cv::LINE_AA);
  }
  cv::imwrite(file, img);
}

void Usage() {
  std::fprintf(stderr,
               "usage: closed_loop --scenario NAME [--seed K] [--seconds S] [--size WxH] "
               "[--modes fused,truth,none] [--buddy] [--out DIR] [--sink \"PROPERTIES\"] "
               "[--colorblob \"PROPERTIES\"] [--check "
               "[--known-miss]]\n");
}

}  // namespace

int main(int argc, char **argv) {
  gst_init(&argc, &argv);
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool more = i + 1 < argc;
    if (a == "--scenario" && more) {
      o.scenario = argv[++i];
    } else if (a == "--seed" && more) {
      o.seed = unsigned(std::strtoul(argv[++i], nullptr, 10));
    } else if (a == "--seconds" && more) {
      o.seconds = std::strtod(argv[++i], nullptr);
    } else if (a == "--size" && more) {
      if (std::sscanf(argv[++i], "%dx%d", &o.width, &o.height) != 2) {
        Usage();
        return 2;
      }
    } else if (a == "--modes" && more) {
      o.modes.clear();
      std::string list = argv[++i];
      for (size_t p = 0; p <= list.size();) {
        const size_t q = std::min(list.find(',', p), list.size());
        o.modes.push_back(list.substr(p, q - p));
        p = q + 1;
      }
    } else if (a == "--out" && more) {
      o.out = argv[++i];
    } else if (a == "--colorblob" && more) {
      o.colour = argv[++i];
    } else if (a == "--sink" && more) {
      o.sink = argv[++i];
    } else if (a == "--check") {
      o.check = true;
    } else if (a == "--buddy") {
      o.buddy = true;
    } else if (a == "--known-miss") {
      o.known_miss = true;
    } else {
      Usage();
      return 2;
    }
  }
  divertrack::Scenario scenario;
  if (!divertrack::ScenarioFromName(o.scenario.c_str(), &scenario) || o.seconds <= 0.0 ||
      o.width < 16 || o.height < 16) {
    Usage();
    return 2;
  }
  for (const std::string &m : o.modes)
    if (m != "fused" && m != "truth" && m != "none" && m != "observe") {
      Usage();
      return 2;
    }

  g_mkdir_with_parents(o.out.c_str(), 0755);
  std::vector<Run> runs(o.modes.size());
  for (size_t i = 0; i < o.modes.size(); ++i)
    if (!RunMode(o, o.modes[i], &runs[i]))
      return 1;

  const std::string name =
      "closed-loop-" + o.scenario + (o.buddy ? "-buddy" : "") + "-seed" + std::to_string(o.seed);
  std::string report = "### " + o.scenario + (o.buddy ? " with a buddy" : "") + ", seed " +
                       std::to_string(o.seed) + ", " + std::to_string(o.width) + "x" +
                       std::to_string(o.height) + "\n\n" + divertrack_eval::LoopScoreHeader();
  std::vector<LoopScore> scores;
  for (const Run &r : runs) {
    scores.push_back(divertrack_eval::ScoreLoop(r.frames, r.target_size));
    report += divertrack_eval::LoopScoreRow(r.mode, scores.back());
  }
  std::fputs(report.c_str(), stdout);
  std::ofstream(o.out + "/" + name + ".md") << report;

  // The boulders, from the same scene the source rendered.
  divertrack::SceneConfig config = divertrack::ScenarioConfig(scenario);
  config.seed = o.seed;
  config.route = true;
  divertrack::DiverModel diver;
  diver.Configure(config, 0.7);
  PlotPaths(runs, diver.route().boulders(), o.out + "/" + name + "-paths.png");
  PlotCentring(runs, o.out + "/" + name + "-centring.png");
  for (const Run &r : runs)
    WriteFrames(r, o.out + "/" + name + "-" + r.mode + "-frames.csv");

  if (!o.check)
    return 0;
  // The targets, per run: the fused run's are the (--known-miss reports a miss there
  // without failing); the truth run's, the same targets, always hold: they are what the
  // controller and the vehicle can do, and a miss there is a regression of the loop itself.
  auto meets = [&](size_t i) {
    const LoopScore &s = scores[i];
    bool ok = true;
    auto expect = [&](bool met, const char *what, double value) {
      if (!met) {
        std::fprintf(stderr, "closed_loop: %s: %s: target missed: %s (%.3f)\n", name.c_str(),
                     runs[i].mode.c_str(), what, value);
        ok = false;
      }
    };
    expect(s.in_view >= kMinInView, "in view >= 95%", s.in_view);
    expect(s.centring_median <= kMaxMedianCentring, "median centring <= 0.15", s.centring_median);
    expect(s.id_switches == 0, "no identity switch", s.id_switches);
    expect(s.not_reacquired == 0 && s.reacquire_max <= kMaxReacquire,
           "every loss re-acquired within 5 s", s.reacquire_max);
    expect(s.unsafe_commands == 0, "no command acted on without a track", s.unsafe_commands);
    return ok;
  };
  bool fused_pass = true, truth_pass = true;
  for (size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].mode == "fused")
      fused_pass = meets(i) && fused_pass;
    else if (runs[i].mode == "truth")
      truth_pass = meets(i) && truth_pass;
  }
  if (!truth_pass)
    return 1;
  if (o.known_miss) {
    if (fused_pass) {
      std::fprintf(stderr,
                   "FAIL: %s: a known miss now meets its targets; take it off the "
                   "known-miss list in tests/eval/meson.build\n",
                   name.c_str());
      return 1;
    }
    std::fprintf(stderr, "%s: fused: known miss (reported, not failed)\n", name.c_str());
    return 0;
  }
  return fused_pass ? 0 : 1;
}
