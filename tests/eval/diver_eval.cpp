// diver_eval: the accuracy evaluation of issue 5 (Sattar & Dudek, Sec. IV, Tables I and II).
//
//   diver_eval --scenario S [--seed K] [--frames N] [--out DIR] [--no-assert] [--csv FILE]
//       runs  divertestsrc scenario=S seed=K num-buffers=N ! videoconvert ! fouriergait
//             ! colorblob ! tee  into three diverfuse branches (gait-only, color-only, fused),
//       scores each branch against the truth section of GstDiverMeta, prints the tables,
//       writes DIR/S-seedK.json (and per-frame records to FILE: --csv), and (unless
//       --no-assert) exits 1 when a target is missed.
//   diver_eval --tee-check --scenario S [--seed K] [--frames N]
//       checks that the tee'd branches give frame for frame the same tracks as three
//       separate single-mode pipelines (each branch owns its meta copy).
//   diver_eval --report DIR [--seed K] [--check-seed K2] [--markdown F] [--json F] [--png F]
//              [--random-seed S --random-dives N]
//       combines DIR/*.json into a Markdown report, a JSON report and a PNG plot (the random
//       dives' section too: N of seed S, or as many as DIR/random-00.json says).
//   diver_eval --random-dive I --random-seed S --random-dives N [--out DIR]
//       runs dive I of the N drawn from master seed S (random_dives.h) through the same
//       pipeline, at its drawn size and rate, and writes DIR/random-II.json.
//   diver_eval --random-summary DIR --random-seed S --random-dives N [--known-miss fused]
//       the distribution over the N dives; exits 1 when its p90 fused error (with coasting)
//       exceeds 5%.
//   diver_eval --random-list --random-seed S --random-dives N [--random-expect FILE]
//       prints the draws (and fails unless they are FILE's).
//
// Definitions are in kDefinitions below (also written into the report).
#include <gst/gst.h>
#include <gst/video/video.h>

#include <gstdivermeta.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "random_dives.h"
#include "run_pipeline.h"

namespace {

const char *const kScenarios[] = {"open-water",   "pool",     "reef",      "surge",
                                  "glide",        "lateral",  "exit",      "empty",
                                  "caustic-pool", "near-hue", "reef-empty"};
// Scenarios without a diver: scored on false outputs.
const char *const kDiverFreeScenarios[] = {"empty", "reef-empty"};
// The colorblob preset a user would pick for the scenario's fins (navy fins: blue); the
// others have the default (yellow) fins and preset.
const char *const kBlueFinScenarios[] = {"caustic-pool", "near-hue"};
const char *const kModes[] = {"gait-only", "color-only", "fused"};
constexpr int kNumModes = 3;
constexpr int kPaperInterval = 15;           // the paper: one output every N = 15 frames
constexpr double kFusedMaxError = 0.022;     // Table II
constexpr double kGaitMaxError = 0.20;       // Table I
constexpr double kEmptyMaxFalseRate = 0.02;  // issue 5
const char *const kGaitTargetScenarios[] = {"open-water", "pool", "lateral"};

bool DiverFree(const std::string &scenario) {
  for (const char *s : kDiverFreeScenarios)
    if (scenario == s)
      return true;
  return false;
}

std::string ColorblobPreset(const std::string &scenario) {
  for (const char *s : kBlueFinScenarios)
    if (scenario == s)
      return " preset=blue";
  return "";
}

const char *const kDefinitions =
    "- **Tracker output**: a frame whose `diverfuse` track state is `tracking`. Coasting "
    "frames are predictions, not detections; the *with coasting* columns count `tracking` and "
    "`coasting` frames as outputs (a robot acts on both).\n"
    "- **Successful track**: an output whose centre (cx, cy) lies inside the truth diver box "
    "(fins included) of that frame. An output on a frame where the diver is not visible is a "
    "failure.\n"
    "- **Error rate** = 1 - successful / outputs. **Fins-strict error**: the same against the "
    "truth fins box.\n"
    "- **Recall** = frames with the diver visible and kicking that have an output / such "
    "frames.\n"
    "- **False output**: an output on a frame without a visible diver (every output of "
    "`empty`, and those during `exit` absences). **False-output rate** = false outputs / "
    "frames without a visible diver.\n"
    "- **Every frame**: every buffer is scored. **Paper protocol**: only every 15th frame "
    "(frames 15, 30, ...; the paper reports one Fourier output per 15-frame window: 5400 "
    "frames, 360 outputs).\n"
    "- A rate with a zero denominator is undefined (`n/a`); a target on an undefined rate (a "
    "mode that never outputs) is missed.\n";

// ---------------------------------------------------------------------------------------------
// Per-frame records and scores

struct FrameRecord {
  bool has_truth = false, has_track = false;
  bool visible = false, kicking = false;
  GstVideoRectangle diver{}, fins{};
  int state = GST_DIVER_TRACK_STATE_SEARCHING;
  int source = GST_DIVER_TRACK_SOURCE_FUSED;
  double cx = 0, cy = 0;
  guint id = 0;
  GstClockTime pts = GST_CLOCK_TIME_NONE;
};

bool Inside(const GstVideoRectangle &r, double x, double y) {
  return r.w > 0 && r.h > 0 && x >= r.x && x < r.x + r.w && y >= r.y && y < r.y + r.h;
}

// Counts for one mode and one protocol. Every rate is computed from these.
struct Counts {
  long frames = 0;
  long visible = 0;          // frames with the diver visible
  long kicking = 0;          // visible && kicking
  long absent = 0;           // frames without a visible diver
  long outputs = 0;          // tracking
  long successful = 0;       // tracking, centre in the diver box
  long successful_fins = 0;  // tracking, centre in the fins box
  long false_outputs = 0;    // tracking, diver not visible
  long recalled = 0;         // kicking frames with an output
  long valid = 0;            // tracking or coasting
  long valid_successful = 0;
  long valid_false = 0;
  long valid_recalled = 0;

  void Add(const FrameRecord &f) {
    frames++;
    const bool vis = f.has_truth && f.visible;
    const bool kick = vis && f.kicking;
    visible += vis;
    kicking += kick;
    absent += !vis;
    const bool out = f.has_track && f.state == GST_DIVER_TRACK_STATE_TRACKING;
    const bool val = f.has_track && (out || f.state == GST_DIVER_TRACK_STATE_COASTING);
    const bool hit = vis && Inside(f.diver, f.cx, f.cy);
    const bool hit_fins = vis && Inside(f.fins, f.cx, f.cy);
    if (out) {
      outputs++;
      successful += hit;
      successful_fins += hit_fins;
      false_outputs += !vis;
      recalled += kick;
    }
    if (val) {
      valid++;
      valid_successful += hit;
      valid_false += !vis;
      valid_recalled += kick;
    }
  }
};

// Counts' fields by name, for JSON in and out.
struct CountField {
  const char *name;
  long Counts::*member;
};
const CountField kCountFields[] = {
    {"frames", &Counts::frames},
    {"visible_frames", &Counts::visible},
    {"kicking_frames", &Counts::kicking},
    {"absent_frames", &Counts::absent},
    {"outputs", &Counts::outputs},
    {"successful", &Counts::successful},
    {"successful_fins", &Counts::successful_fins},
    {"false_outputs", &Counts::false_outputs},
    {"recalled", &Counts::recalled},
    {"outputs_with_coasting", &Counts::valid},
    {"successful_with_coasting", &Counts::valid_successful},
    {"false_outputs_with_coasting", &Counts::valid_false},
    {"recalled_with_coasting", &Counts::valid_recalled},
};

double Ratio(long num, long den) {
  return den > 0 ? double(num) / double(den) : NAN;
}

struct Rates {
  double error, error_fins, error_coast, recall, recall_coast, false_rate, false_rate_coast;
};

Rates RatesOf(const Counts &c) {
  Rates r;
  r.error = c.outputs > 0 ? 1.0 - Ratio(c.successful, c.outputs) : NAN;
  r.error_fins = c.outputs > 0 ? 1.0 - Ratio(c.successful_fins, c.outputs) : NAN;
  r.error_coast = c.valid > 0 ? 1.0 - Ratio(c.valid_successful, c.valid) : NAN;
  r.recall = Ratio(c.recalled, c.kicking);
  r.recall_coast = Ratio(c.valid_recalled, c.kicking);
  r.false_rate = Ratio(c.false_outputs, c.absent);
  r.false_rate_coast = Ratio(c.valid_false, c.absent);
  return r;
}

const char *const kRateNames[] = {
    "error_rate",           "error_rate_fins",   "error_rate_with_coasting",       "recall",
    "recall_with_coasting", "false_output_rate", "false_output_rate_with_coasting"};
double RateByIndex(const Rates &r, int i) {
  const double v[] = {r.error,        r.error_fins, r.error_coast,     r.recall,
                      r.recall_coast, r.false_rate, r.false_rate_coast};
  return v[i];
}

std::string Pct(double v, int decimals = 1) {
  if (std::isnan(v))
    return "n/a";
  char buf[32];
  snprintf(buf, sizeof buf, "%.*f%%", decimals, 100.0 * v);
  return buf;
}

// ---------------------------------------------------------------------------------------------
// A minimal JSON value: writer helpers and a parser for our own files.

struct Json {
  enum Type { kNull, kBool, kNumber, kString, kArray, kObject } type = kNull;
  bool b = false;
  double n = 0;
  std::string s;
  std::vector<Json> a;
  std::vector<std::pair<std::string, Json>> o;

  const Json &operator[](const std::string &key) const {
    static const Json null;
    for (const auto &kv : o)
      if (kv.first == key)
        return kv.second;
    return null;
  }
  double Num(double fallback = NAN) const { return type == kNumber ? n : fallback; }
};

class JsonParser {
 public:
  explicit JsonParser(const std::string &text) : t_(text) {}
  bool Parse(Json *out) {
    bool ok = Value(out);
    Ws();
    return ok && i_ == t_.size();
  }

 private:
  void Ws() {
    while (i_ < t_.size() && isspace((unsigned char)t_[i_]))
      i_++;
  }
  bool Lit(const char *w) {
    size_t n = strlen(w);
    if (t_.compare(i_, n, w) != 0)
      return false;
    i_ += n;
    return true;
  }
  bool Str(std::string *s) {
    if (t_[i_] != '"')
      return false;
    i_++;
    while (i_ < t_.size() && t_[i_] != '"') {
      char c = t_[i_++];
      if (c == '\\' && i_ < t_.size()) {
        char e = t_[i_++];
        switch (e) {
          case 'n':
            c = '\n';
            break;
          case 't':
            c = '\t';
            break;
          case 'u':
            c = '?';
            i_ += 4;
            break;
          default:
            c = e;
        }
      }
      s->push_back(c);
    }
    if (i_ >= t_.size())
      return false;
    i_++;
    return true;
  }
  bool Value(Json *v) {
    Ws();
    if (i_ >= t_.size())
      return false;
    char c = t_[i_];
    if (c == '{') {
      v->type = Json::kObject;
      i_++;
      Ws();
      if (t_[i_] == '}') {
        i_++;
        return true;
      }
      for (;;) {
        Ws();
        std::string key;
        if (!Str(&key))
          return false;
        Ws();
        if (t_[i_++] != ':')
          return false;
        Json child;
        if (!Value(&child))
          return false;
        v->o.emplace_back(key, std::move(child));
        Ws();
        if (t_[i_] == ',') {
          i_++;
          continue;
        }
        if (t_[i_] == '}') {
          i_++;
          return true;
        }
        return false;
      }
    }
    if (c == '[') {
      v->type = Json::kArray;
      i_++;
      Ws();
      if (t_[i_] == ']') {
        i_++;
        return true;
      }
      for (;;) {
        Json child;
        if (!Value(&child))
          return false;
        v->a.push_back(std::move(child));
        Ws();
        if (t_[i_] == ',') {
          i_++;
          continue;
        }
        if (t_[i_] == ']') {
          i_++;
          return true;
        }
        return false;
      }
    }
    if (c == '"') {
      v->type = Json::kString;
      return Str(&v->s);
    }
    if (Lit("null")) {
      v->type = Json::kNull;
      return true;
    }
    if (Lit("true") || Lit("false")) {
      v->type = Json::kBool;
      v->b = t_[i_ - 1] == 'e' && t_[i_ - 2] == 'u';
      return true;
    }
    char *end = nullptr;
    v->n = strtod(t_.c_str() + i_, &end);
    if (end == t_.c_str() + i_)
      return false;
    v->type = Json::kNumber;
    i_ = end - t_.c_str();
    return true;
  }
  const std::string &t_;
  size_t i_ = 0;
};

std::string JStr(const std::string &s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\')
      r += '\\';
    if (c == '\n') {
      r += "\\n";
      continue;
    }
    r += c;
  }
  return r + "\"";
}

std::string JNum(double v) {
  if (std::isnan(v))
    return "null";
  char buf[40];
  snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// ---------------------------------------------------------------------------------------------
// Running a scenario

struct Options {
  std::string scenario = "open-water";
  guint seed = 1;
  int frames = 1800;
  int fps_n = 30000, fps_d = 1001;  // divertestsrc's default rate
  std::string out_dir = ".";
  bool assert_targets = true;
  // Modes ("fused", "gait-only") whose targets on this scenario are known to be missed: still
  // measured and reported; a miss does not fail the test, a pass does (so the list cannot
  // outlive the shortfall it records).
  std::vector<std::string> known_misses;
  bool tee_check = false;
  std::string report_dir;
  guint check_seed = 2;
  std::string markdown, json, png;
  std::string csv;
  // Randomised dives (random_dives.h): the master seed, how many, and which one to run.
  uint64_t random_seed = 0;
  int random_configs = 0;
  int random_index = -1;
  random_dives::Dive dive;  // the drawn dive, when random_index >= 0
  bool random_list = false;
  std::string random_expect;
  std::string random_summary_dir;
};

std::string RandomName(int index) {
  char buf[32];
  snprintf(buf, sizeof buf, "random-%02d", index);
  return buf;
}

void OnHandoff(GstElement *, GstBuffer *buf, GstPad *, gpointer user_data) {
  auto *records = static_cast<std::vector<FrameRecord> *>(user_data);
  FrameRecord r;
  r.pts = GST_BUFFER_PTS(buf);
  if (const GstDiverMeta *m = gst_buffer_get_diver_meta(buf)) {
    if (gst_diver_meta_has_section(m, GST_DIVER_META_SECTION_TRUTH)) {
      const GstDiverTruth *t = gst_diver_meta_get_truth(m);
      r.has_truth = true;
      r.visible = t->visible;
      r.kicking = t->kicking;
      r.diver = t->diver;
      r.fins = t->fins;
    }
    if (gst_diver_meta_has_section(m, GST_DIVER_META_SECTION_TRACK)) {
      const GstDiverTrack *k = gst_diver_meta_get_track(m);
      r.has_track = true;
      r.state = k->state;
      r.source = k->source;
      r.cx = k->cx;
      r.cy = k->cy;
      r.id = k->id;
    }
  }
  records->push_back(r);
}

std::string SourceDesc(const Options &o) {
  if (o.random_index >= 0)
    return "divertestsrc " + o.dive.Properties() + " num-buffers=" + std::to_string(o.frames) +
           " ! " + o.dive.Caps() + " ! videoconvert";
  char buf[256];
  snprintf(buf, sizeof buf, "divertestsrc scenario=%s seed=%u num-buffers=%d ! videoconvert",
           o.scenario.c_str(), o.seed, o.frames);
  return buf;
}

// Runs dive `index` of `master_seed`'s draw: its frames, rate and seed.
void SetRandomDive(uint64_t master_seed, int index, Options *o) {
  o->random_seed = master_seed;
  o->random_index = index;
  o->dive = random_dives::Draw(master_seed, index);
  o->frames = o->dive.frames;
  o->fps_n = o->dive.fps_n;
  o->fps_d = o->dive.fps_d;
  o->seed = guint(std::stoul(o->dive.Get("seed")));
}

// The analysers once, then one diverfuse per mode (modes: indexes into kModes).
std::string PipelineDesc(const Options &o, const std::vector<int> &modes) {
  std::string d = SourceDesc(o) +
                  " ! queue max-size-buffers=8 ! fouriergait post-messages=false"
                  " ! colorblob post-messages=false";
  // The operator sets colorblob to the diver's fins: the scenarios' yellow fins are its
  // default preset, the navy-finned ones take blue, and a random dive's fin colour (one of
  // those divertestsrc paints that has a preset of its name) is its preset.
  if (o.random_index >= 0)
    d += " preset=" + o.dive.Get("fin-color");
  else
    d += ColorblobPreset(o.scenario);
  auto branch = [](int m) {
    return std::string("diverfuse mode=") + kModes[m] +
           " post-messages=false ! fakesink name=sink" + std::to_string(m) +
           " sync=false signal-handoffs=true";
  };
  if (modes.size() == 1)
    return d + " ! " + branch(modes[0]);
  d += " ! tee name=t";
  for (int m : modes)
    d += " t. ! queue max-size-buffers=8 ! " + branch(m);
  return d;
}

bool RunPipeline(const std::string &desc, const std::vector<int> &modes,
                 std::vector<FrameRecord> records[kNumModes]) {
  GstElement *pipeline = divertrack_test::Launch(desc, "diver_eval");
  if (!pipeline)
    return false;
  for (int m : modes) {
    std::string name = "sink" + std::to_string(m);
    GstElement *sink = gst_bin_get_by_name(GST_BIN(pipeline), name.c_str());
    g_signal_connect(sink, "handoff", G_CALLBACK(OnHandoff), &records[m]);
    gst_object_unref(sink);
  }
  const bool ok = divertrack_test::PlayToEos(pipeline, "diver_eval");
  gst_object_unref(pipeline);
  return ok;
}

// Sanity of the tee'd records: every branch saw every frame, with the same truth, and each
// branch's track comes from its own mode (a shared meta would mix the sources).
bool CheckRecords(const Options &o, std::vector<FrameRecord> records[kNumModes],
                  const std::vector<int> &modes) {
  bool ok = true;
  for (int m : modes) {
    if (int(records[m].size()) != o.frames) {
      fprintf(stderr, "diver_eval: %s branch got %zu buffers, expected %d\n", kModes[m],
              records[m].size(), o.frames);
      ok = false;
    }
  }
  if (!ok)
    return false;
  long mixed = 0, no_meta = 0, truth_differs = 0;
  for (int i = 0; i < o.frames; i++) {
    const FrameRecord &ref = records[modes[0]][i];
    for (int m : modes) {
      const FrameRecord &f = records[m][i];
      no_meta += !f.has_truth || !f.has_track;
      truth_differs += f.visible != ref.visible || f.kicking != ref.kicking ||
                       memcmp(&f.diver, &ref.diver, sizeof f.diver) != 0 || f.pts != ref.pts;
      const bool valid =
          f.state == GST_DIVER_TRACK_STATE_TRACKING || f.state == GST_DIVER_TRACK_STATE_COASTING;
      if (valid && m == 0 && f.source != GST_DIVER_TRACK_SOURCE_GAIT)
        mixed++;
      if (valid && m == 1 && f.source != GST_DIVER_TRACK_SOURCE_COLOR)
        mixed++;
    }
  }
  if (no_meta || truth_differs || mixed) {
    fprintf(stderr,
            "diver_eval: harness error: %ld records without truth/track, %ld with differing "
            "truth, %ld with a track source of another mode\n",
            no_meta, truth_differs, mixed);
    return false;
  }
  return true;
}

struct Target {
  std::string description;
  double value, limit;
  bool pass;
};

std::vector<Target> TargetsFor(const std::string &scenario, const Counts every[kNumModes]) {
  std::vector<Target> t;
  auto add = [&](const std::string &d, double v, double limit) {
    t.push_back({d, v, limit, !std::isnan(v) && v <= limit});
  };
  if (DiverFree(scenario)) {
    add("fused false-output rate <= 2%", RatesOf(every[2]).false_rate, kEmptyMaxFalseRate);
    return t;
  }
  add("fused error rate <= 2.2% (Table II)", RatesOf(every[2]).error, kFusedMaxError);
  for (const char *s : kGaitTargetScenarios)
    if (scenario == s)
      add("gait-only error rate <= 20% (Table I)", RatesOf(every[0]).error, kGaitMaxError);
  return t;
}

void PrintTable(FILE *f, const Counts c[kNumModes], bool markdown) {
  if (markdown) {
    fprintf(f,
            "| mode | Total Frames | Tracker outputs | Successful Tracks | Error Rate | "
            "fins-strict error | outputs w/ coasting | error w/ coasting | recall | recall w/ "
            "coasting | false outputs | false-output rate |\n"
            "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: "
            "|\n");
  } else {
    fprintf(f, "  %-10s %12s %15s %17s %10s | %11s %9s %10s %7s %8s %6s %8s\n", "mode",
            "Total Frames", "Tracker outputs", "Successful Tracks", "Error Rate", "fins-strict",
            "w/coast", "err/coast", "recall", "rec/coast", "false", "false%");
  }
  for (int m = 0; m < kNumModes; m++) {
    const Rates r = RatesOf(c[m]);
    if (markdown) {
      fprintf(f, "| %s | %ld | %ld | %ld | %s | %s | %ld | %s | %s | %s | %ld | %s |\n", kModes[m],
              c[m].frames, c[m].outputs, c[m].successful, Pct(r.error).c_str(),
              Pct(r.error_fins).c_str(), c[m].valid, Pct(r.error_coast).c_str(),
              Pct(r.recall).c_str(), Pct(r.recall_coast).c_str(), c[m].false_outputs,
              Pct(r.false_rate).c_str());
    } else {
      fprintf(f, "  %-10s %12ld %15ld %17ld %10s | %11s %9ld %10s %7s %8s %6ld %8s\n", kModes[m],
              c[m].frames, c[m].outputs, c[m].successful, Pct(r.error).c_str(),
              Pct(r.error_fins).c_str(), c[m].valid, Pct(r.error_coast).c_str(),
              Pct(r.recall).c_str(), Pct(r.recall_coast).c_str(), c[m].false_outputs,
              Pct(r.false_rate).c_str());
    }
  }
}

std::string CountsJson(const Counts &c, const std::string &indent) {
  std::ostringstream s;
  s << "{";
  const char *sep = "\n";
  for (const CountField &f : kCountFields) {
    s << sep << indent << "  " << JStr(f.name) << ": " << c.*f.member;
    sep = ",\n";
  }
  const Rates r = RatesOf(c);
  for (int i = 0; i < int(sizeof kRateNames / sizeof *kRateNames); i++)
    s << ",\n" << indent << "  " << JStr(kRateNames[i]) << ": " << JNum(RateByIndex(r, i));
  s << "\n" << indent << "}";
  return s.str();
}

// One line per frame: the truth, then per mode the state, centre and whether it is a hit.
void WriteCsv(const std::string &path, const std::vector<FrameRecord> records[kNumModes],
              int frames) {
  FILE *f = fopen(path.c_str(), "w");
  if (!f) {
    fprintf(stderr, "diver_eval: cannot write %s\n", path.c_str());
    return;
  }
  fprintf(f, "frame,visible,kicking,diver_x,diver_y,diver_w,diver_h,fins_x,fins_y,fins_w,fins_h");
  for (const char *m : kModes)
    fprintf(f, ",%s_state,%s_source,%s_id,%s_cx,%s_cy,%s_hit,%s_hit_fins", m, m, m, m, m, m, m);
  fprintf(f, "\n");
  for (int i = 0; i < frames; i++) {
    const FrameRecord &t = records[0][i];
    fprintf(f, "%d,%d,%d,%d,%d,%d,%d,%d,%d,%d,%d", i, t.visible, t.kicking, t.diver.x, t.diver.y,
            t.diver.w, t.diver.h, t.fins.x, t.fins.y, t.fins.w, t.fins.h);
    for (int m = 0; m < kNumModes; m++) {
      const FrameRecord &r = records[m][i];
      fprintf(f, ",%s,%s,%u,%.1f,%.1f,%d,%d",
              gst_diver_track_state_get_nick(GstDiverTrackState(r.state)),
              gst_diver_track_source_get_nick(GstDiverTrackSource(r.source)), r.id, r.cx, r.cy,
              r.visible && Inside(r.diver, r.cx, r.cy), r.visible && Inside(r.fins, r.cx, r.cy));
    }
    fprintf(f, "\n");
  }
  fclose(f);
}

int RunScenario(const Options &o) {
  std::vector<int> modes = {0, 1, 2};
  std::vector<FrameRecord> records[kNumModes];
  const std::string desc = PipelineDesc(o, modes);
  const auto t0 = std::chrono::steady_clock::now();
  if (!RunPipeline(desc, modes, records) || !CheckRecords(o, records, modes))
    return 2;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  if (!o.csv.empty())
    WriteCsv(o.csv, records, o.frames);
  Counts every[kNumModes], paper[kNumModes];
  for (int m = 0; m < kNumModes; m++) {
    for (int i = 0; i < o.frames; i++) {
      every[m].Add(records[m][i]);
      if ((i + 1) % kPaperInterval == 0)
        paper[m].Add(records[m][i]);
    }
  }
  const double frame_seconds = double(o.fps_d) / o.fps_n;
  const double seconds = records[0].back().pts != GST_CLOCK_TIME_NONE
                             ? double(records[0].back().pts) / GST_SECOND + frame_seconds
                             : o.frames * frame_seconds;
  // A random dive has no targets of its own: the random-p90 test judges their distribution.
  const bool random = o.random_index >= 0;
  const std::vector<Target> targets =
      random ? std::vector<Target>() : TargetsFor(o.scenario, every);
  bool pass = true, unexpected_pass = false;
  auto known_miss = [&](const Target &t) {
    for (const std::string &m : o.known_misses)
      if (t.description.rfind(m + " ", 0) == 0)
        return true;
    return false;
  };
  for (const Target &t : targets) {
    if (known_miss(t))
      unexpected_pass = unexpected_pass || t.pass;
    else
      pass = pass && t.pass;
  }

  const std::string name =
      random ? RandomName(o.random_index) : o.scenario + "-seed" + std::to_string(o.seed);
  printf("%s: %d frames (%.1f s of video), %.1f s wall (%.1f ms/frame)\n", name.c_str(), o.frames,
         seconds, wall, 1000.0 * wall / o.frames);
  printf("%s\n", desc.c_str());
  printf(" every frame:\n");
  PrintTable(stdout, every, false);
  printf(" paper protocol (every %dth frame):\n", kPaperInterval);
  PrintTable(stdout, paper, false);
  for (const Target &t : targets)
    printf(" target %-40s %s: %s%s\n", t.description.c_str(), Pct(t.value, 2).c_str(),
           t.pass ? "pass" : "MISSED", known_miss(t) ? " (known miss)" : "");

  g_mkdir_with_parents(o.out_dir.c_str(), 0755);
  const std::string path = o.out_dir + "/" + name + ".json";
  std::ofstream js(path);
  js << "{\n  \"scenario\": " << JStr(random ? name : o.scenario) << ",\n  \"seed\": " << o.seed;
  if (random)
    js << ",\n  \"random\": {\"master_seed\": " << o.random_seed
       << ", \"index\": " << o.random_index << ", \"configs\": " << o.random_configs
       << ", \"properties\": " << JStr(o.dive.Properties()) << ", \"caps\": " << JStr(o.dive.Caps())
       << "}";
  js << ",\n  \"frames\": " << o.frames << ",\n  \"video_seconds\": " << JNum(seconds)
     << ",\n  \"wall_seconds\": " << JNum(wall) << ",\n  \"pipeline\": " << JStr(desc)
     << ",\n  \"paper_interval\": " << kPaperInterval << ",\n  \"modes\": {";
  for (int m = 0; m < kNumModes; m++) {
    js << (m ? ",\n" : "\n") << "    " << JStr(kModes[m])
       << ": {\n      \"every_frame\": " << CountsJson(every[m], "      ")
       << ",\n      \"paper_protocol\": " << CountsJson(paper[m], "      ") << "\n    }";
  }
  js << "\n  },\n  \"targets\": [";
  for (size_t i = 0; i < targets.size(); i++) {
    const Target &t = targets[i];
    js << (i ? ",\n" : "\n") << "    {\"target\": " << JStr(t.description)
       << ", \"value\": " << JNum(t.value) << ", \"limit\": " << JNum(t.limit)
       << ", \"pass\": " << (t.pass ? "true" : "false")
       << ", \"known_miss\": " << (known_miss(t) ? "true" : "false") << "}";
  }
  js << "\n  ],\n  \"pass\": " << (pass ? "true" : "false") << "\n}\n";
  js.close();
  if (!js) {
    fprintf(stderr, "diver_eval: cannot write %s\n", path.c_str());
    return 2;
  }
  printf(" wrote %s\n", path.c_str());
  if (!pass && o.assert_targets) {
    printf("FAIL: %s misses its targets\n", name.c_str());
    return 1;
  }
  if (unexpected_pass && o.assert_targets) {
    printf(
        "FAIL: %s: a known miss now meets its target; take it off the known-miss list in "
        "tests/eval/meson.build\n",
        name.c_str());
    return 1;
  }
  return 0;
}

int RunTeeCheck(const Options &o) {
  std::vector<FrameRecord> tee[kNumModes], single[kNumModes];
  std::vector<int> all = {0, 1, 2};
  if (!RunPipeline(PipelineDesc(o, all), all, tee) || !CheckRecords(o, tee, all))
    return 2;
  int bad = 0;
  for (int m = 0; m < kNumModes; m++) {
    std::vector<int> one = {m};
    if (!RunPipeline(PipelineDesc(o, one), one, single) || !CheckRecords(o, single, one))
      return 2;
    long differ = 0, valid = 0;
    for (int i = 0; i < o.frames; i++) {
      const FrameRecord &a = tee[m][i], &b = single[m][i];
      valid += a.state == GST_DIVER_TRACK_STATE_TRACKING;
      if (a.state != b.state || a.source != b.source || a.id != b.id || a.cx != b.cx ||
          a.cy != b.cy) {
        if (differ < 3)
          fprintf(stderr, "  %s frame %d: tee %d (%.1f,%.1f) id %u, alone %d (%.1f,%.1f) id %u\n",
                  kModes[m], i, a.state, a.cx, a.cy, a.id, b.state, b.cx, b.cy, b.id);
        differ++;
      }
    }
    printf(
        "%-10s: %ld of %d frames differ between the tee'd branch and a pipeline of its own "
        "(%ld tracking frames)\n",
        kModes[m], differ, o.frames, valid);
    bad += differ > 0;
  }
  // The branches must also differ from each other, or the check proves nothing.
  long gait_vs_color = 0;
  for (int i = 0; i < o.frames; i++)
    gait_vs_color += tee[0][i].state != tee[1][i].state || tee[0][i].cx != tee[1][i].cx;
  printf("gait-only vs color-only branches differ on %ld frames\n", gait_vs_color);
  if (bad || gait_vs_color == 0) {
    printf("FAIL: the tee'd branches do not behave as independent pipelines\n");
    return 1;
  }
  printf("OK: each tee'd diverfuse works on its own meta copy\n");
  return 0;
}

// ---------------------------------------------------------------------------------------------
// The report

struct ScenarioResult {
  std::string scenario;
  guint seed = 0;
  Json json;
  Counts every[kNumModes], paper[kNumModes];
  bool pass = false;
};

bool LoadResult(const std::string &path, ScenarioResult *r) {
  std::ifstream in(path);
  if (!in)
    return false;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  JsonParser p(text);
  if (!p.Parse(&r->json)) {
    fprintf(stderr, "diver_eval: %s is not valid JSON\n", path.c_str());
    return false;
  }
  r->scenario = r->json["scenario"].s;
  r->seed = guint(r->json["seed"].Num(0));
  r->pass = r->json["pass"].b;
  for (int m = 0; m < kNumModes; m++) {
    const Json &mode = r->json["modes"][kModes[m]];
    for (const CountField &f : kCountFields) {
      r->every[m].*f.member = long(mode["every_frame"][f.name].Num(0));
      r->paper[m].*f.member = long(mode["paper_protocol"][f.name].Num(0));
    }
  }
  return true;
}

// A grouped bar chart of the every-frame error rate (fused: false-output rate on empty).
void DrawPlot(const std::string &path, const std::vector<ScenarioResult> &main_results,
              const std::vector<ScenarioResult> &check_results, guint check_seed) {
  const int W = 1200, H = 670, left = 90, right = 30, top = 70, bottom = 140;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  const cv::Scalar colors[kNumModes] = {cv::Scalar(200, 120, 40), cv::Scalar(40, 160, 240),
                                        cv::Scalar(60, 160, 60)};  // BGR
  const int n = int(main_results.size());
  auto value_of = [](const ScenarioResult &r, int m) {
    const Rates rt = RatesOf(r.every[m]);
    return DiverFree(r.scenario) ? rt.false_rate : rt.error;
  };
  double vmax = 0.25;
  for (const auto *set : {&main_results, &check_results})
    for (const ScenarioResult &r : *set)
      for (int m = 0; m < kNumModes; m++)
        if (!std::isnan(value_of(r, m)))
          vmax = std::max(vmax, value_of(r, m));
  vmax = std::min(1.0, std::ceil(vmax * 10.0 + 1e-9) / 10.0);
  const int plot_w = W - left - right, plot_h = H - top - bottom;
  auto ypix = [&](double v) { return top + plot_h - int(std::lround(v / vmax * plot_h)); };
  const int font = cv::FONT_HERSHEY_SIMPLEX;

  // grid and y axis
  for (int k = 0; k <= 10; k++) {
    const double v = vmax * k / 10.0;
    const int y = ypix(v);
    cv::line(img, {left, y}, {left + plot_w, y}, cv::Scalar(225, 225, 225), 1);
    char lab[16];
    snprintf(lab, sizeof lab, "%.0f%%", 100 * v);
    cv::putText(img, lab, {left - 55, y + 5}, font, 0.45, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  cv::line(img, {left, top}, {left, top + plot_h}, cv::Scalar(0, 0, 0), 1);
  cv::line(img, {left, top + plot_h}, {left + plot_w, top + plot_h}, cv::Scalar(0, 0, 0), 1);

  // bars
  const double group = double(plot_w) / std::max(n, 1);
  const double bar = group * 0.8 / kNumModes;
  for (int i = 0; i < n; i++) {
    const ScenarioResult &r = main_results[i];
    for (int m = 0; m < kNumModes; m++) {
      const int x0 = int(left + group * i + group * 0.1 + bar * m);
      const int x1 = int(x0 + bar) - 2;
      const double v = value_of(r, m);
      if (std::isnan(v)) {
        cv::putText(img, "none", {x0, top + plot_h - 24}, font, 0.33, cv::Scalar(60, 60, 60), 1,
                    cv::LINE_AA);
      } else {
        cv::rectangle(img, {x0, ypix(v)}, {x1, top + plot_h}, colors[m], cv::FILLED);
        char lab[16];
        snprintf(lab, sizeof lab, v < 0.1 ? "%.1f" : "%.0f", 100 * v);
        cv::putText(img, lab, {x0, ypix(v) - 4}, font, 0.33, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
      }
      for (const ScenarioResult &c : check_results) {
        const double cv_ = c.scenario == r.scenario ? value_of(c, m) : NAN;
        if (!std::isnan(cv_)) {
          const int cx = (x0 + x1) / 2, cy = ypix(cv_);
          cv::drawMarker(img, {cx, cy}, cv::Scalar(0, 0, 0), cv::MARKER_DIAMOND, 9, 2);
        }
      }
    }
    const std::string label = DiverFree(r.scenario) ? r.scenario + "*" : r.scenario;
    int base = 0;
    const cv::Size ts = cv::getTextSize(label, font, 0.5, 1, &base);
    cv::putText(img, label, {int(left + group * (i + 0.5)) - ts.width / 2, top + plot_h + 22}, font,
                0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }

  // the paper's figures
  const struct {
    double v;
    const char *label;
    cv::Scalar color;
  } lines[] = {
      {kGaitMaxError, "paper, Table I: 20% (standalone Fourier tracker)", cv::Scalar(120, 0, 120)},
      {kFusedMaxError, "paper, Table II: 2.2% (Fourier with colour cues)", cv::Scalar(0, 0, 200)}};
  for (const auto &l : lines) {
    const int y = ypix(l.v);
    for (int x = left; x < left + plot_w; x += 12)
      cv::line(img, {x, y}, {std::min(x + 7, left + plot_w), y}, l.color, 2);
  }

  // title, axis labels, legend
  cv::putText(img, "Error rate per scenario (every frame, tracking outputs, 60 s each)", {left, 30},
              font, 0.65, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(img, "error rate", {8, top - 14}, font, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(
      img, "scenario   (* empty: false-output rate = outputs / frames;  none: no tracker output)",
      {left, top + plot_h + 50}, font, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  int lx = left;
  const int ly = H - 50;
  for (int m = 0; m < kNumModes; m++) {
    cv::rectangle(img, {lx, ly - 12}, {lx + 18, ly + 2}, colors[m], cv::FILLED);
    cv::putText(img, kModes[m], {lx + 24, ly}, font, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    lx += 150;
  }
  if (!check_results.empty()) {
    cv::drawMarker(img, {lx + 8, ly - 5}, cv::Scalar(0, 0, 0), cv::MARKER_DIAMOND, 9, 2);
    const std::string l = "seed " + std::to_string(check_seed) + " (overfitting check)";
    cv::putText(img, l, {lx + 24, ly}, font, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
    lx += 300;
  }
  if (!main_results.empty()) {
    const std::string l = "bars: seed " + std::to_string(main_results[0].seed);
    cv::putText(img, l, {lx, ly}, font, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  lx = left;
  for (const auto &l : lines) {
    for (int x = lx; x < lx + 24; x += 12)
      cv::line(img, {x, ly + 22}, {x + 7, ly + 22}, l.color, 2);
    cv::putText(img, l.label, {lx + 32, ly + 27}, font, 0.5, l.color, 1, cv::LINE_AA);
    lx += 470;
  }
  if (!cv::imwrite(path, img))
    fprintf(stderr, "diver_eval: cannot write %s\n", path.c_str());
}

// ---------------------------------------------------------------------------------------------
// Randomised dives (random_dives.h): the distribution of their scores

constexpr double kRandomP90MaxError = 0.05;  // issue 16: p90 of the fused error (with coasting)

struct RandomRun {
  random_dives::Dive dive;
  ScenarioResult result;
};

// DIR/random-NN.json for every index. A file run with another pipeline (another master seed,
// generator or harness) counts as missing: its scores are not those of this draw.
std::vector<RandomRun> LoadRandomRuns(const std::string &dir, uint64_t master_seed, int configs,
                                      std::vector<std::string> *missing) {
  std::vector<RandomRun> runs;
  for (int i = 0; i < configs; i++) {
    Options dive;
    SetRandomDive(master_seed, i, &dive);
    RandomRun run;
    run.dive = dive.dive;
    const std::string path = dir + "/" + RandomName(i) + ".json";
    if (LoadResult(path, &run.result) &&
        run.result.json["pipeline"].s == PipelineDesc(dive, {0, 1, 2}))
      runs.push_back(std::move(run));
    else
      missing->push_back(path);
  }
  return runs;
}

// Which dives a rate is taken over, and which end of it is bad.
enum class RateKind {
  kError,  // dives with a diver; an undefined error (no output at all) ranks worst
  kFalse,  // dives with frames without a visible diver
  kRecall  // dives with kicking frames; low is bad
};

struct RandomRate {
  const char *label;
  double Rates::*rate;
  RateKind kind;
};
const RandomRate kRandomRates[] = {
    {"error", &Rates::error, RateKind::kError},
    {"error w/ coasting", &Rates::error_coast, RateKind::kError},
    {"false-output rate", &Rates::false_rate, RateKind::kFalse},
    {"false-output rate w/ coasting", &Rates::false_rate_coast, RateKind::kFalse},
    {"recall", &Rates::recall, RateKind::kRecall},
    {"recall w/ coasting", &Rates::recall_coast, RateKind::kRecall},
};

// Nearest-rank percentiles, "p90" and "worst" taken at the bad end (for recall: the value 90%
// of the dives reach, and the lowest).
struct Spread {
  int n = 0, undefined = 0;
  double median = NAN, p90 = NAN, worst = NAN;
};

Spread SpreadOf(const std::vector<RandomRun> &runs, int mode, const RandomRate &r) {
  std::vector<double> badness;  // ascending = better to worse; NaN = undefined, worst
  Spread s;
  for (const RandomRun &run : runs) {
    const Counts &c = run.result.every[mode];
    const bool applies = r.kind == RateKind::kError   ? run.dive.HasDiver()
                         : r.kind == RateKind::kFalse ? c.absent > 0
                                                      : c.kicking > 0;
    if (!applies)
      continue;
    const double v = RatesOf(c).*r.rate;
    s.undefined += std::isnan(v);
    badness.push_back(r.kind == RateKind::kRecall ? -v : v);
  }
  s.n = int(badness.size());
  if (badness.empty())
    return s;
  std::sort(badness.begin(), badness.end(), [](double a, double b) {
    return std::isnan(b) ? !std::isnan(a) : (!std::isnan(a) && a < b);
  });
  auto rank = [&](double p) {
    const int k = std::clamp(int(std::ceil(p * s.n - 1e-9)), 1, s.n);
    const double v = badness[k - 1];
    return r.kind == RateKind::kRecall ? -v : v;
  };
  s.median = rank(0.5);
  s.p90 = rank(0.9);
  s.worst = rank(1.0);
  return s;
}

bool RandomTargetMet(const std::vector<RandomRun> &runs) {
  const double p90 = SpreadOf(runs, 2, kRandomRates[1]).p90;
  return !std::isnan(p90) && p90 <= kRandomP90MaxError;
}

void PrintSpreads(FILE *f, const std::vector<RandomRun> &runs) {
  fprintf(f,
          "| mode | rate | dives | median | 90th percentile | worst | undefined |\n"
          "| --- | --- | ---: | ---: | ---: | ---: | ---: |\n");
  for (int m = kNumModes - 1; m >= 0; m--) {
    for (const RandomRate &r : kRandomRates) {
      const Spread s = SpreadOf(runs, m, r);
      fprintf(f, "| %s | %s | %d | %s | %s | %s | %d |\n", kModes[m], r.label, s.n,
              Pct(s.median).c_str(), Pct(s.p90).c_str(), Pct(s.worst).c_str(), s.undefined);
    }
  }
}

void PrintRandomRuns(FILE *f, const std::vector<RandomRun> &runs) {
  fprintf(f,
          "| dive | size, fps | divertestsrc properties | fused error | fused error w/ coasting "
          "| gait-only error | color-only error | fused recall | fused recall w/ coasting | fused "
          "false-output rate | w/ coasting |\n"
          "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (const RandomRun &run : runs) {
    const random_dives::Dive &d = run.dive;
    const Rates g = RatesOf(run.result.every[0]), c = RatesOf(run.result.every[1]),
                f_ = RatesOf(run.result.every[2]);
    fprintf(f, "| %02d | %dx%d, %.2f fps | `%s` | %s | %s | %s | %s | %s | %s | %s | %s |\n",
            d.index, d.width, d.height, double(d.fps_n) / d.fps_d, d.Properties().c_str(),
            Pct(f_.error).c_str(), Pct(f_.error_coast).c_str(), Pct(g.error).c_str(),
            Pct(c.error).c_str(), Pct(f_.recall).c_str(), Pct(f_.recall_coast).c_str(),
            Pct(f_.false_rate).c_str(), Pct(f_.false_rate_coast).c_str());
  }
}

void PrintRandomSection(FILE *md, const std::vector<RandomRun> &runs,
                        const std::vector<std::string> &missing, uint64_t master_seed,
                        int configs) {
  const Spread target = SpreadOf(runs, 2, kRandomRates[1]);
  fprintf(md,
          "\n## Randomised dives\n\n"
          "%d `divertestsrc` configurations drawn by `tests/eval/random_dives.cpp` from master "
          "seed %llu (fixed, with the generator, before any result was run; the draws are "
          "`tests/eval/random_dives.txt`, checked by the `random-draws` test), each %.0f s of "
          "video at its drawn size and rate through the pipeline above, with a capsfilter after "
          "the source and `colorblob preset=` the drawn fin colour (an operator sets it to the "
          "diver's fins; the scenarios' yellow fins are its default):\n\n"
          "```\ndivertestsrc <drawn properties> num-buffers=<%.0f s> ! "
          "video/x-raw,width=W,height=H,framerate=F ! videoconvert ! queue ! fouriergait "
          "! colorblob preset=<fin-color> ! tee ...\n```\n\n"
          "Each dimension is drawn from its own stream (master seed, dive, dimension name), "
          "from ranges a real dive has; no draw is excluded because a tracker fails on it:\n\n"
          "| dimension | drawn from |\n| --- | --- |\n",
          configs, (unsigned long long)master_seed, random_dives::kSeconds, random_dives::kSeconds);
  for (const random_dives::Dimension &dim : random_dives::Dimensions())
    fprintf(md, "| %s | %s |\n", dim.name, dim.range);
  fprintf(md,
          "\nRates are taken over the dives they apply to: errors over dives with a diver (a "
          "mode that never outputs on one has an undefined error, which ranks worst), "
          "false-output rates over dives with frames without a visible diver, recall over "
          "dives with kicking frames. Percentiles are nearest-rank (the p-quantile of n values "
          "is the ceil(p n)-th from the good end); for recall the 90th percentile is the value "
          "90%% of the dives reach.\n\n"
          "**Target** (the `random-p90` test): 90th percentile of the fused error with "
          "coasting <= %.0f%% (a robot steers on coasting too). Measured: %s: %s.\n\n",
          100 * kRandomP90MaxError, Pct(target.p90).c_str(),
          RandomTargetMet(runs) ? "pass" : "**MISSED**");
  PrintSpreads(md, runs);
  fprintf(md, "\nEvery dive (every frame scored):\n\n");
  PrintRandomRuns(md, runs);
  for (const std::string &p : missing)
    fprintf(md, "\nMissing: `%s` (that dive's test did not run, or ran another draw).\n",
            p.c_str());
}

// The random-p90 test: the distribution over every dive, and the target on it.
int RunRandomSummary(const Options &o) {
  std::vector<std::string> missing;
  const std::vector<RandomRun> runs =
      LoadRandomRuns(o.random_summary_dir, o.random_seed, o.random_configs, &missing);
  PrintRandomRuns(stdout, runs);
  printf("\n");
  PrintSpreads(stdout, runs);
  for (const std::string &p : missing)
    fprintf(stderr, "diver_eval: missing %s\n", p.c_str());
  if (!missing.empty())
    return 2;
  const bool met = RandomTargetMet(runs);
  const bool known =
      std::find(o.known_misses.begin(), o.known_misses.end(), "fused") != o.known_misses.end();
  printf("\ntarget: p90 of the fused error with coasting over %d dives <= %.0f%%: %s: %s%s\n",
         SpreadOf(runs, 2, kRandomRates[1]).n, 100 * kRandomP90MaxError,
         Pct(SpreadOf(runs, 2, kRandomRates[1]).p90, 2).c_str(), met ? "pass" : "MISSED",
         known ? " (known miss)" : "");
  if (!met && !known)
    return 1;
  if (met && known) {
    printf(
        "FAIL: a known miss now meets its target; take it off the known-miss list in "
        "tests/eval/meson.build\n");
    return 1;
  }
  return 0;
}

// --random-list: the draws, without running anything; with --random-expect FILE, fails
// unless they are FILE's (the draws committed before any result, tests/eval/random_dives.txt).
int ListRandomDives(const Options &o) {
  std::string list;
  for (int i = 0; i < o.random_configs; i++) {
    const random_dives::Dive d = random_dives::Draw(o.random_seed, i);
    list += RandomName(i) + " " + d.Caps() + " frames=" + std::to_string(d.frames) + " " +
            d.Properties() + "\n";
  }
  fputs(list.c_str(), stdout);
  if (o.random_expect.empty())
    return 0;
  std::ifstream in(o.random_expect);
  std::stringstream expected;
  expected << in.rdbuf();
  if (!in || expected.str() != list) {
    printf(
        "FAIL: the draws differ from %s: a change to the generator, its ranges or the "
        "master seed redraws the dives; regenerate the file with --random-list and say so\n",
        o.random_expect.c_str());
    return 1;
  }
  printf("OK: the draws are those of %s\n", o.random_expect.c_str());
  return 0;
}

// A file's text without its trailing white space ("" when it cannot be read).
std::string TrimmedFile(const std::string &path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  while (!text.empty() && isspace((unsigned char)text.back()))
    text.pop_back();
  return text;
}

int RunReport(const Options &o) {
  std::vector<ScenarioResult> main_results, check_results;
  std::vector<std::string> missing;
  for (const char *s : kScenarios) {
    ScenarioResult r;
    const std::string p = o.report_dir + "/" + s + "-seed" + std::to_string(o.seed) + ".json";
    if (LoadResult(p, &r))
      main_results.push_back(std::move(r));
    else
      missing.push_back(p);
    ScenarioResult c;
    if (o.check_seed != o.seed &&
        LoadResult(o.report_dir + "/" + s + "-seed" + std::to_string(o.check_seed) + ".json", &c))
      check_results.push_back(std::move(c));
  }
  const std::string md_path = o.markdown.empty() ? o.report_dir + "/report.md" : o.markdown;
  const std::string json_path = o.json.empty() ? o.report_dir + "/report.json" : o.json;
  const std::string png_path = o.png.empty() ? o.report_dir + "/accuracy.png" : o.png;

  FILE *md = fopen(md_path.c_str(), "w");
  if (!md) {
    fprintf(stderr, "diver_eval: cannot write %s\n", md_path.c_str());
    return 2;
  }
  const std::string png_name = o.png.empty() ? "accuracy.png" : "figures/accuracy.png";
  fprintf(md,
          "# Accuracy\n\n"
          "Generated by `scripts/eval.sh` (`meson test --suite eval`, `tests/eval/diver_eval.cpp`)."
          " Each scenario is %ld frames of `divertestsrc` (720x480, 30000/1001 fps, about 60 s), "
          "seed %u, through one pipeline:\n\n"
          "```\ndivertestsrc scenario=S seed=%u num-buffers=1800 ! videoconvert ! queue "
          "! fouriergait ! colorblob ! tee name=t\n"
          "  t. ! queue ! diverfuse mode=gait-only  ! fakesink\n"
          "  t. ! queue ! diverfuse mode=color-only ! fakesink\n"
          "  t. ! queue ! diverfuse mode=fused      ! fakesink\n```\n\n"
          "All elements at their defaults, but for the fins a user knows: colorblob `preset=blue` "
          "on caustic-pool and near-hue (navy fins). The analysers run once; each `diverfuse` gets "
          "its own "
          "copy of the buffer's `GstDiverMeta` (the `tee-check` test verifies that the tee'd "
          "branches give frame for frame the tracks of three separate pipelines).\n\n"
          "![error rate per scenario](%s)\n\n"
          "## Definitions\n\n%s\n"
          "## Targets (asserted on seeds %u and %u, every frame)\n\n"
          "Fused error rate <= 2.2%% (the paper's Table II) on every scenario with a diver; "
          "gait-only error rate <= 20%% (Table I) on open-water, pool and lateral; fused "
          "false-output rate <= 2%% on `empty` and `reef-empty`. A missed target fails that "
          "scenario's "
          "`meson test`. Seed %u, the check against tuning to seed %u, is held to the same "
          "targets, not looser ones: they are the paper's claim for any dive of the scenario, "
          "and a margin would let a regression that shows only on an unseen layout pass.\n\n",
          main_results.empty() ? 1800L : main_results[0].every[0].frames, o.seed, o.seed,
          png_name.c_str(), kDefinitions, o.seed, o.check_seed, o.check_seed, o.seed);

  // summary
  fprintf(md,
          "## Summary (every frame)\n\n"
          "| scenario | gait-only error | color-only error | fused error | fused error, seed %u "
          "| fused recall | fused false-output rate | targets |\n"
          "| --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |\n",
          o.check_seed);
  for (const ScenarioResult &r : main_results) {
    const Rates g = RatesOf(r.every[0]), c = RatesOf(r.every[1]), f = RatesOf(r.every[2]);
    std::string check = "–";
    for (const ScenarioResult &k : check_results)
      if (k.scenario == r.scenario)
        check = DiverFree(r.scenario) ? Pct(RatesOf(k.every[2]).false_rate) + " (false)"
                                      : Pct(RatesOf(k.every[2]).error);
    std::string targets;
    for (const Json &t : r.json["targets"].a)
      targets += std::string(targets.empty() ? "" : "; ") + t["target"].s + ": " +
                 (t["pass"].b ? "pass" : "**MISSED**") + (t["known_miss"].b ? " (known)" : "");
    fprintf(md, "| %s | %s | %s | %s | %s | %s | %s | %s |\n", r.scenario.c_str(),
            Pct(g.error).c_str(), Pct(c.error).c_str(), Pct(f.error).c_str(), check.c_str(),
            Pct(f.recall).c_str(), Pct(f.false_rate).c_str(), targets.c_str());
  }
  for (const std::string &p : missing)
    fprintf(md, "\nMissing: `%s` (that scenario's test did not run).\n", p.c_str());

  auto scenario_section = [&](const ScenarioResult &r) {
    fprintf(md, "\n### %s, seed %u\n\n%ld frames, %.1f s of video; %.1f s wall.\n\n",
            r.scenario.c_str(), r.seed, r.every[0].frames, r.json["video_seconds"].Num(0),
            r.json["wall_seconds"].Num(0));
    fprintf(md, "Every frame:\n\n");
    PrintTable(md, r.every, true);
    fprintf(md, "\nPaper protocol (every %dth frame):\n\n", kPaperInterval);
    PrintTable(md, r.paper, true);
  };
  fprintf(md, "\n## Per scenario, seed %u\n", o.seed);
  for (const ScenarioResult &r : main_results)
    scenario_section(r);
  if (!check_results.empty()) {
    fprintf(md, "\n## Per scenario, seed %u (check)\n", o.check_seed);
    for (const ScenarioResult &r : check_results)
      scenario_section(r);
  }
  // The randomised dives: as many as asked for, or (scripts/eval.sh) as the first one says.
  uint64_t random_seed = o.random_seed;
  int random_configs = o.random_configs;
  ScenarioResult first_random;
  if (random_configs == 0 &&
      LoadResult(o.report_dir + "/" + RandomName(0) + ".json", &first_random)) {
    random_seed = uint64_t(first_random.json["random"]["master_seed"].Num(0));
    random_configs = int(first_random.json["random"]["configs"].Num(0));
  }
  std::vector<RandomRun> random_runs;
  if (random_configs > 0) {
    const size_t before = missing.size();
    random_runs = LoadRandomRuns(o.report_dir, random_seed, random_configs, &missing);
    PrintRandomSection(md, random_runs,
                       std::vector<std::string>(missing.begin() + before, missing.end()),
                       random_seed, random_configs);
  }
  fclose(md);

  // report.json: the scenario files, in order
  std::ofstream js(json_path);
  js << "{\n  \"seed\": " << o.seed << ",\n  \"check_seed\": " << o.check_seed
     << ",\n  \"paper_interval\": " << kPaperInterval << ",\n  \"scenarios\": [";
  bool first = true;
  for (const auto *set : {&main_results, &check_results}) {
    for (const ScenarioResult &r : *set) {
      js << (first ? "\n" : ",\n")
         << TrimmedFile(o.report_dir + "/" + r.scenario + "-seed" + std::to_string(r.seed) +
                        ".json");
      first = false;
    }
  }
  js << "\n  ],\n  \"random_dives\": [";
  for (size_t i = 0; i < random_runs.size(); i++)
    js << (i ? ",\n" : "\n")
       << TrimmedFile(o.report_dir + "/" + RandomName(random_runs[i].dive.index) + ".json");
  js << "\n  ]\n}\n";
  js.close();

  DrawPlot(png_path, main_results, check_results, o.check_seed);
  printf("wrote %s, %s, %s (%zu scenarios, %zu check runs, %zu random dives)\n", md_path.c_str(),
         json_path.c_str(), png_path.c_str(), main_results.size(), check_results.size(),
         random_runs.size());
  if (!missing.empty()) {
    for (const std::string &p : missing)
      fprintf(stderr, "diver_eval: missing %s\n", p.c_str());
    return 1;
  }
  return 0;
}

void Usage() {
  fprintf(stderr,
          "usage: diver_eval --scenario S [--seed K] [--frames N] [--out DIR] [--no-assert]\n"
          "                  [--known-miss MODE]... [--csv F]\n"
          "       diver_eval --tee-check [--scenario S] [--seed K] [--frames N]\n"
          "       diver_eval --report DIR [--seed K] [--check-seed K2] [--markdown F] [--json F]"
          " [--png F]\n"
          "                  [--random-seed S --random-dives N]\n"
          "       diver_eval --random-dive I --random-seed S --random-dives N [--out DIR]\n"
          "       diver_eval --random-summary DIR --random-seed S --random-dives N"
          " [--known-miss fused]\n"
          "       diver_eval --random-list --random-seed S --random-dives N [--random-expect F]\n");
}

}  // namespace

int main(int argc, char **argv) {
  gst_init(&argc, &argv);
  Options o;
  for (int i = 1; i < argc; i++) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        Usage();
        exit(2);
      }
      return argv[++i];
    };
    if (a == "--scenario")
      o.scenario = next();
    else if (a == "--seed")
      o.seed = guint(std::stoul(next()));
    else if (a == "--frames")
      o.frames = std::stoi(next());
    else if (a == "--out")
      o.out_dir = next();
    else if (a == "--no-assert")
      o.assert_targets = false;
    else if (a == "--known-miss")
      o.known_misses.push_back(next());
    else if (a == "--tee-check")
      o.tee_check = true;
    else if (a == "--report")
      o.report_dir = next();
    else if (a == "--check-seed")
      o.check_seed = guint(std::stoul(next()));
    else if (a == "--markdown")
      o.markdown = next();
    else if (a == "--json")
      o.json = next();
    else if (a == "--png")
      o.png = next();
    else if (a == "--csv")
      o.csv = next();
    else if (a == "--random-seed")
      o.random_seed = std::stoull(next());
    else if (a == "--random-dives")
      o.random_configs = std::stoi(next());
    else if (a == "--random-dive")
      o.random_index = std::stoi(next());
    else if (a == "--random-list")
      o.random_list = true;
    else if (a == "--random-expect")
      o.random_expect = next();
    else if (a == "--random-summary")
      o.random_summary_dir = next();
    else {
      Usage();
      return 2;
    }
  }
  if (!o.report_dir.empty())
    return RunReport(o);
  const bool random_mode = o.random_list || !o.random_summary_dir.empty() || o.random_index >= 0;
  if (random_mode && (o.random_configs < 1 || o.random_index >= o.random_configs)) {
    Usage();
    return 2;
  }
  if (o.random_list)
    return ListRandomDives(o);
  if (!o.random_summary_dir.empty())
    return RunRandomSummary(o);
  if (o.random_index >= 0)
    SetRandomDive(o.random_seed, o.random_index, &o);
  if (o.frames < 1) {
    Usage();
    return 2;
  }
  GstElementFactory *factory = gst_element_factory_find("divertestsrc");
  if (!factory) {
    fprintf(stderr, "diver_eval: the divertrack plugin is not found (GST_PLUGIN_PATH)\n");
    return 2;
  }
  gst_object_unref(factory);
  return o.tee_check ? RunTeeCheck(o) : RunScenario(o);
}
