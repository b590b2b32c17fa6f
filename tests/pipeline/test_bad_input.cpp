// Bad input through whole pipelines: caps the elements cannot take, out-of-range property
// values, buffers without timestamps or with timestamps going backwards or jumping, a
// framerate of 0/1, resolution and format changes mid-stream, a flushing seek in the middle
// of a file, truncated and corrupt files, and properties changed from another thread while PLAYING.
// Each asserts the outcome: a clear error, a warning and the last valid value, or results that stay
// right.
#include <glib/gstdio.h>
#include <gst/check/gstcheck.h>
#include <gst/video/video.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "gstdivermeta.h"

namespace {

constexpr int kWidth = 320, kHeight = 240;
// The track is confirmed after fouriergait's 1 s window plus a few hits; judged after 2 s.
constexpr GstClockTime kWarmup = 2 * GST_SECOND;
// Measured on these scenes: tracked on 0.95-1.0 of the frames after warm-up.
constexpr double kMinTrackedShare = 0.8;

const char *const kElements[] = {"fouriergait",  "colorblob",        "diverfuse",
                                 "diveroverlay", "divercontrolsink", "divertestsrc"};

// What one buffer carried, read at a probe.
struct Record {
  GstClockTime pts = GST_CLOCK_TIME_NONE;
  int width = 0, height = 0;
  bool after_flush = false;
  bool has_track = false;
  GstDiverTrack track = {};
  bool has_truth = false;
  GstDiverTruth truth = {};
  guint n_gait = 0, n_blobs = 0;
  std::vector<GstVideoRectangle> boxes;  // every gait and blob box
};

struct Tap {
  std::vector<Record> records;
  bool flushed = false;
  std::atomic<int> buffers{0};
};

GstPadProbeReturn RecordBuffer(GstPad *pad, GstPadProbeInfo *info, gpointer data) {
  Tap *tap = static_cast<Tap *>(data);
  if (info->type & GST_PAD_PROBE_TYPE_EVENT_FLUSH) {
    if (GST_EVENT_TYPE(GST_PAD_PROBE_INFO_EVENT(info)) == GST_EVENT_FLUSH_STOP)
      tap->flushed = true;
    return GST_PAD_PROBE_OK;
  }
  GstBuffer *buf = GST_PAD_PROBE_INFO_BUFFER(info);
  Record r;
  r.pts = GST_BUFFER_PTS(buf);
  r.after_flush = tap->flushed;
  GstCaps *caps = gst_pad_get_current_caps(pad);
  GstVideoInfo vinfo;
  if (caps && gst_video_info_from_caps(&vinfo, caps)) {
    r.width = GST_VIDEO_INFO_WIDTH(&vinfo);
    r.height = GST_VIDEO_INFO_HEIGHT(&vinfo);
  }
  if (caps)
    gst_caps_unref(caps);
  if (const GstDiverMeta *meta = gst_buffer_get_diver_meta(buf)) {
    if (const GstDiverTrack *t = gst_diver_meta_get_track(meta)) {
      r.has_track = true;
      r.track = *t;
    }
    if (const GstDiverTruth *t = gst_diver_meta_get_truth(meta)) {
      r.has_truth = true;
      r.truth = *t;
    }
    r.n_gait = gst_diver_meta_get_n_gait_candidates(meta);
    r.n_blobs = gst_diver_meta_get_n_blobs(meta);
    for (guint i = 0; i < r.n_gait; ++i)
      r.boxes.push_back(gst_diver_meta_get_gait_candidate(meta, i)->box);
    for (guint i = 0; i < r.n_blobs; ++i)
      r.boxes.push_back(gst_diver_meta_get_blob(meta, i)->box);
  }
  tap->records.push_back(r);
  tap->buffers++;
  return GST_PAD_PROBE_OK;
}

GstElement *Launch(const std::string &description) {
  GError *error = nullptr;
  GstElement *pipeline = gst_parse_launch(description.c_str(), &error);
  fail_unless(pipeline != nullptr && error == nullptr, "%s: %s", description.c_str(),
              error ? error->message : "");
  return pipeline;
}

GstPad *StaticPad(GstElement *pipeline, const char *element, const char *pad) {
  GstElement *e = gst_bin_get_by_name(GST_BIN(pipeline), element);
  fail_unless(e != nullptr, "no element %s", element);
  GstPad *p = gst_element_get_static_pad(e, pad);
  gst_object_unref(e);
  return p;
}

// Waits (from the application thread) until `n` buffers went through the tap.
void WaitForBuffers(const Tap &tap, int n) {
  for (int waited_ms = 0; tap.buffers < n; waited_ms++) {
    fail_unless(waited_ms < 60000, "only %d buffers within 60 s", int(tap.buffers));
    g_usleep(1000);
  }
}

void AddTap(GstElement *pipeline, const char *element, Tap *tap) {
  GstPad *pad = StaticPad(pipeline, element, "src");
  gst_pad_add_probe(pad,
                    GstPadProbeType(GST_PAD_PROBE_TYPE_BUFFER | GST_PAD_PROBE_TYPE_EVENT_FLUSH),
                    RecordBuffer, tap, nullptr);
  gst_object_unref(pad);
}

// Plays to EOS or an error; returns the error message (nullptr at EOS), leaves the pipeline
// in NULL.
GstMessage *Play(GstElement *pipeline, std::function<void()> while_playing = {}) {
  fail_unless(gst_element_set_state(pipeline, GST_STATE_PLAYING) != GST_STATE_CHANGE_FAILURE);
  if (while_playing)
    while_playing();
  GstBus *bus = gst_element_get_bus(pipeline);
  GstMessage *msg = gst_bus_timed_pop_filtered(bus, 120 * GST_SECOND,
                                               GstMessageType(GST_MESSAGE_EOS | GST_MESSAGE_ERROR));
  gst_object_unref(bus);
  fail_unless(msg != nullptr, "neither EOS nor an error within 120 s");
  gst_element_set_state(pipeline, GST_STATE_NULL);
  if (GST_MESSAGE_TYPE(msg) == GST_MESSAGE_EOS) {
    gst_message_unref(msg);
    return nullptr;
  }
  return msg;
}

// "SOURCE: message (debug)" of an error message, which it unrefs.
std::string TakeErrorText(GstMessage *error) {
  GError *e = nullptr;
  gchar *debug = nullptr;
  gst_message_parse_error(error, &e, &debug);
  const std::string text = std::string(GST_OBJECT_NAME(error->src)) + ": " + e->message + " (" +
                           (debug ? debug : "") + ")";
  g_error_free(e);
  g_free(debug);
  gst_message_unref(error);
  return text;
}

void PlayToEos(GstElement *pipeline, std::function<void()> while_playing = {}) {
  if (GstMessage *error = Play(pipeline, while_playing))
    fail("error from %s", TakeErrorText(error).c_str());
}

bool Inside(const GstVideoRectangle &b, int width, int height) {
  return b.x >= 0 && b.y >= 0 && b.w >= 0 && b.h >= 0 && b.x + b.w <= width && b.y + b.h <= height;
}

bool Overlap(const GstVideoRectangle &a, const GstVideoRectangle &b) {
  return std::min(a.x + a.w, b.x + b.w) > std::max(a.x, b.x) &&
         std::min(a.y + a.h, b.y + b.h) > std::max(a.y, b.y);
}

bool Tracking(const Record &r) {
  return r.has_track && r.track.state == GST_DIVER_TRACK_STATE_TRACKING;
}

// Every box inside its frame; after `from` (a record index) the diver tracked on most frames
// past warm-up (`time_of` gives a record's time since `from`), on the true diver.
void AssertTrackedOnTheDiver(const std::vector<Record> &records, size_t from,
                             std::function<GstClockTime(size_t)> time_of, const char *what) {
  int late = 0, tracked = 0;
  for (size_t i = from; i < records.size(); ++i) {
    const Record &r = records[i];
    for (const GstVideoRectangle &b : r.boxes)
      fail_unless(Inside(b, r.width, r.height), "%s: record %zu: box %d,%d %dx%d outside %dx%d",
                  what, i, b.x, b.y, b.w, b.h, r.width, r.height);
    fail_unless(r.has_track, "%s: record %zu without a track section", what, i);
    if (r.track.state == GST_DIVER_TRACK_STATE_TRACKING ||
        r.track.state == GST_DIVER_TRACK_STATE_COASTING)
      fail_unless(Inside(r.track.box, r.width, r.height), "%s: record %zu: track outside", what, i);
    if (time_of(i) < kWarmup)
      continue;
    late++;
    if (Tracking(r)) {
      tracked++;
      fail_unless(r.has_truth && Overlap(r.track.box, r.truth.diver),
                  "%s: record %zu: the track is not on the diver", what, i);
    }
  }
  fail_unless(late > 0, "%s: no frame after warm-up", what);
  fail_unless(tracked >= kMinTrackedShare * late, "%s: tracked on %d of %d frames after warm-up",
              what, tracked, late);
}

std::string Scene(int frames, const char *rate = "30/1") {
  return "divertestsrc name=src num-buffers=" + std::to_string(frames) +
         " ! video/x-raw,format=I420,width=" + std::to_string(kWidth) +
         ",height=" + std::to_string(kHeight) + ",framerate=" + rate;
}

const char *kChain = "fouriergait ! colorblob ! diverfuse ! identity name=tap";

std::string TempPath(const char *name) {
  gchar *path = g_build_filename(g_get_tmp_dir(), name, nullptr);
  std::string p = std::string(path) + "-" + std::to_string(getpid());
  g_free(path);
  return p;
}

std::vector<std::string> ReadLines(const std::string &path) {
  std::vector<std::string> lines;
  gchar *contents = nullptr;
  fail_unless(g_file_get_contents(path.c_str(), &contents, nullptr, nullptr));
  gchar **split = g_strsplit(contents, "\n", -1);
  for (gchar **l = split; *l; ++l)
    if (**l)
      lines.push_back(*l);
  g_strfreev(split);
  g_free(contents);
  return lines;
}

bool IsFailsafeTimeoutLine(const std::string &line) {
  return line.find("\"failsafe\": \"timeout\"") != std::string::npos &&
         line.find("\"pts\": null") != std::string::npos;
}

// The JSON-lines file parses line by line with the record's fields (check_jsonl.py), and
// holds one line per buffer: `buffers`, besides the failsafe lines a stall longer than
// divercontrolsink's timeout adds (a loaded machine, a sanitizer build). Returns the buffer
// lines.
std::vector<std::string> AssertJsonLines(const std::string &path, size_t buffers) {
  std::vector<std::string> lines = ReadLines(path);
  const size_t n = lines.size();
  lines.erase(std::remove_if(lines.begin(), lines.end(), IsFailsafeTimeoutLine), lines.end());
  fail_unless_equals_int(lines.size(), buffers);
  const gchar *script = g_getenv("DIVERTRACK_CHECK_JSONL");
  fail_unless(script != nullptr, "DIVERTRACK_CHECK_JSONL not set");
  const gchar *python = g_getenv("PYTHON3") ? g_getenv("PYTHON3") : "python3";
  const std::string total = std::to_string(n);
  const gchar *argv[] = {python, script, path.c_str(), "--lines", total.c_str(), nullptr};
  gchar *out = nullptr, *err = nullptr;
  gint status = -1;
  fail_unless(g_spawn_sync(nullptr, (gchar **)argv, nullptr, G_SPAWN_SEARCH_PATH, nullptr, nullptr,
                           &out, &err, &status, nullptr));
  fail_unless(g_spawn_check_wait_status(status, nullptr), "check_jsonl: %s %s", out, err);
  g_free(out);
  g_free(err);
  return lines;
}

// The "pts" of a JSON line (ns), or -1 when it is null or missing.
gint64 LinePts(const std::string &line) {
  const std::string key = "\"pts\": ";
  const size_t at = line.find(key);
  if (at == std::string::npos || line.compare(at + key.size(), 4, "null") == 0)
    return -1;
  return g_ascii_strtoll(line.c_str() + at + key.size(), nullptr, 10);
}

}  // namespace

// Caps outside an element's templates are refused: linked with a caps filter (gst-launch's
// `! caps !`) the link fails naming the element and the caps; arriving with the data the
// pipeline stops with a not-negotiated error from upstream. Nothing crashes, and the element
// never gets caps.
GST_START_TEST(test_unsupported_caps_are_refused) {
  struct Case {
    const char *element;
    const char *upstream;
    const char *caps;
    const char *downstream;
  } cases[] = {
      // Formats these analysers cannot read (16-bit grey, packed 4:2:2 for the colour ones).
      {"fouriergait", "videotestsrc num-buffers=3",
       "video/x-raw,format=GRAY16_LE,width=32,height=32,framerate=30/1", " ! fakesink"},
      {"colorblob", "videotestsrc num-buffers=3",
       "video/x-raw,format=YUY2,width=32,height=32,framerate=30/1", " ! fakesink"},
      {"diveroverlay", "videotestsrc num-buffers=3",
       "video/x-raw,format=GRAY8,width=32,height=32,framerate=30/1", " ! fakesink"},
      // diverfuse and divercontrolsink read no pixels and take every video format: not audio.
      {"diverfuse", "audiotestsrc num-buffers=3", "audio/x-raw,format=S16LE,rate=8000,channels=1",
       " ! fakesink"},
      {"divercontrolsink", "audiotestsrc num-buffers=3",
       "audio/x-raw,format=S16LE,rate=8000,channels=1", ""},
  };
  for (const Case &c : cases) {
    GError *error = nullptr;
    const std::string linked =
        std::string(c.upstream) + " ! " + c.caps + " ! " + c.element + " name=e" + c.downstream;
    GstElement *unlinked = gst_parse_launch(linked.c_str(), &error);
    fail_unless(g_error_matches(error, GST_PARSE_ERROR, GST_PARSE_ERROR_LINK), "%s: %s", c.element,
                error ? error->message : "linked");
    fail_unless(strstr(error->message, "e can't handle caps") != nullptr, "%s: unclear: %s",
                c.element, error->message);
    g_clear_error(&error);
    if (unlinked)
      gst_object_unref(unlinked);

    // Caps that only arrive with the data, as from a decoder or camera: appsrc's caps.
    GstElement *pipeline = Launch(std::string("appsrc name=src format=time ! ") + c.element +
                                  " name=e" + c.downstream);
    GstElement *src = gst_bin_get_by_name(GST_BIN(pipeline), "src");
    GstCaps *caps = gst_caps_from_string(c.caps);
    g_object_set(src, "caps", caps, nullptr);
    gst_caps_unref(caps);
    GstFlowReturn pushed = GST_FLOW_OK;
    g_signal_emit_by_name(src, "push-buffer", gst_buffer_new_allocate(nullptr, 4096, nullptr),
                          &pushed);
    g_signal_emit_by_name(src, "end-of-stream", &pushed);
    gst_object_unref(src);
    GstPad *sink = StaticPad(pipeline, "e", "sink");
    GstMessage *msg = Play(pipeline);
    fail_unless(msg != nullptr, "%s: the pipeline ran with caps it cannot take", c.element);
    const std::string text = TakeErrorText(msg);
    fail_unless(text.find("not-negotiated") != std::string::npos, "%s: unclear error: %s",
                c.element, text.c_str());
    fail_if(gst_pad_has_current_caps(sink), "%s took the caps", c.element);
    gst_object_unref(sink);
    gst_object_unref(pipeline);
  }

  // divertestsrc asked for what it cannot make (a format it does not render, a frame below
  // 16x16): refused at link time, and when downstream changes its mind while playing.
  for (const char *caps : {"video/x-raw,format=YUY2", "video/x-raw,width=8,height=8"}) {
    GError *error = nullptr;
    GstElement *unlinked =
        gst_parse_launch((std::string("divertestsrc ! ") + caps + " ! fakesink").c_str(), &error);
    fail_unless(g_error_matches(error, GST_PARSE_ERROR, GST_PARSE_ERROR_LINK), "divertestsrc: %s",
                error ? error->message : "linked");
    fail_unless(strstr(error->message, "divertestsrc") != nullptr, "unclear: %s", error->message);
    g_clear_error(&error);
    if (unlinked)
      gst_object_unref(unlinked);

    GstElement *pipeline = Launch("divertestsrc num-buffers=300 ! capsfilter name=f ! fakesink");
    GstElement *filter = gst_bin_get_by_name(GST_BIN(pipeline), "f");
    GstMessage *msg = Play(pipeline, [&]() {
      GstCaps *c = gst_caps_from_string(caps);
      g_object_set(filter, "caps", c, nullptr);
      gst_caps_unref(c);
    });
    gst_object_unref(filter);
    fail_unless(msg != nullptr, "divertestsrc made %s", caps);
    const std::string text = TakeErrorText(msg);
    fail_unless(text.find("not-negotiated") != std::string::npos, "divertestsrc %s: %s", caps,
                text.c_str());
    gst_object_unref(pipeline);
  }
}
GST_END_TEST;

// Every element's own numeric properties refuse values outside their range with a warning
// and keep the value they had.
GST_START_TEST(test_out_of_range_values_warn_and_keep_the_last_valid) {
  int checked = 0;
  for (const char *name : kElements) {
    GstElement *e = gst_element_factory_make(name, nullptr);
    fail_unless(e != nullptr, "no %s", name);
    guint n = 0;
    GParamSpec **specs = g_object_class_list_properties(G_OBJECT_GET_CLASS(e), &n);
    int element_checked = 0;
    for (guint i = 0; i < n; ++i) {
      GParamSpec *p = specs[i];
      if (p->owner_type != G_OBJECT_TYPE(e) || !(p->flags & G_PARAM_WRITABLE) ||
          !(p->flags & G_PARAM_READABLE))
        continue;
      GValue before = G_VALUE_INIT, bad = G_VALUE_INIT, after = G_VALUE_INIT;
      g_value_init(&before, p->value_type);
      g_object_get_property(G_OBJECT(e), p->name, &before);
      g_value_init(&bad, p->value_type);
      if (G_IS_PARAM_SPEC_DOUBLE(p)) {
        GParamSpecDouble *d = G_PARAM_SPEC_DOUBLE(p);
        if (d->maximum < G_MAXDOUBLE)
          g_value_set_double(&bad, d->maximum + 1.0 + std::fabs(d->maximum));
        else if (d->minimum > -G_MAXDOUBLE)
          g_value_set_double(&bad, d->minimum - 1.0 - std::fabs(d->minimum));
        else
          goto next;
      } else if (G_IS_PARAM_SPEC_UINT(p)) {
        GParamSpecUInt *u = G_PARAM_SPEC_UINT(p);
        if (u->maximum == G_MAXUINT)
          goto next;
        g_value_set_uint(&bad, u->maximum + 1);
      } else if (G_IS_PARAM_SPEC_INT(p)) {
        GParamSpecInt *s = G_PARAM_SPEC_INT(p);
        if (s->minimum > G_MININT)
          g_value_set_int(&bad, s->minimum - 1);
        else if (s->maximum < G_MAXINT)
          g_value_set_int(&bad, s->maximum + 1);
        else
          goto next;
      } else {
        goto next;
      }
      ASSERT_WARNING(g_object_set_property(G_OBJECT(e), p->name, &bad));
      g_value_init(&after, p->value_type);
      g_object_get_property(G_OBJECT(e), p->name, &after);
      fail_unless(gst_value_compare(&before, &after) == GST_VALUE_EQUAL,
                  "%s: %s changed to an out-of-range value", name, p->name);
      element_checked++;
    next:
      g_value_unset(&before);
      g_value_unset(&bad);
      if (G_IS_VALUE(&after))
        g_value_unset(&after);
    }
    g_free(specs);
    gst_object_unref(e);
    fail_unless(element_checked > 0, "%s: no bounded numeric property", name);
    checked += element_checked;
  }
  GST_INFO("%d properties refused out-of-range values", checked);
}
GST_END_TEST;

// Buffers without timestamps, with timestamps going backwards, with jumps forward: every
// buffer gives a JSON line that parses, and the diver is still tracked on the diver.
GST_START_TEST(test_timestamps_missing_backwards_and_gaps) {
  enum Mode { kNone, kBackwards, kGaps };
  const char *names[] = {"none", "backwards", "gaps"};
  for (Mode mode : {kNone, kBackwards, kGaps}) {
    const int frames = 150;
    const std::string track = TempPath("bad-input-timestamps.jsonl");
    GstElement *pipeline =
        Launch(Scene(frames) + " ! " + kChain + " ! divercontrolsink sync=false location=" + track);
    GstPad *src = StaticPad(pipeline, "src", "src");
    // The source's timestamps, rewritten per mode (the original kept for judging warm-up).
    static std::vector<GstClockTime> original;
    original.clear();
    gst_pad_add_probe(
        src, GST_PAD_PROBE_TYPE_BUFFER,
        [](GstPad *, GstPadProbeInfo *info, gpointer data) -> GstPadProbeReturn {
          const Mode m = Mode(GPOINTER_TO_INT(data));
          GstBuffer *buf = gst_buffer_make_writable(GST_PAD_PROBE_INFO_BUFFER(info));
          info->data = buf;
          const size_t i = original.size();
          original.push_back(GST_BUFFER_PTS(buf));
          if (m == kNone) {
            GST_BUFFER_PTS(buf) = GST_BUFFER_DTS(buf) = GST_CLOCK_TIME_NONE;
            GST_BUFFER_DURATION(buf) = GST_CLOCK_TIME_NONE;
          } else if (m == kBackwards && i % 20 == 19) {
            GST_BUFFER_PTS(buf) -= std::min<GstClockTime>(GST_BUFFER_PTS(buf), GST_SECOND / 2);
          } else if (m == kGaps) {
            GST_BUFFER_PTS(buf) += (i / 50) * 2 * GST_SECOND;  // 2 s jumps, no DISCONT flag
          }
          return GST_PAD_PROBE_OK;
        },
        GINT_TO_POINTER(mode), nullptr);
    gst_object_unref(src);
    Tap tap;
    AddTap(pipeline, "tap", &tap);
    PlayToEos(pipeline);
    fail_unless_equals_int(tap.records.size(), frames);
    AssertTrackedOnTheDiver(
        tap.records, 0, [](size_t i) { return original[i]; }, names[mode]);
    const std::vector<std::string> lines = AssertJsonLines(track, frames);
    for (size_t i = 0; i < lines.size(); ++i) {
      const bool null_pts = lines[i].find("\"pts\": null") != std::string::npos;
      fail_unless(null_pts == (mode == kNone), "%s: line %zu: %s", names[mode], i,
                  lines[i].c_str());
    }
    g_unlink(track.c_str());
    gst_object_unref(pipeline);
  }
}
GST_END_TEST;

// framerate=0/1 (variable rate) through the whole chain: timestamps carry the time.
GST_START_TEST(test_framerate_zero_through_the_chain) {
  const int frames = 150;
  const std::string track = TempPath("bad-input-rate0.jsonl");
  GstElement *pipeline =
      Launch(Scene(frames) + " ! capssetter caps=video/x-raw,framerate=0/1 ! " + kChain +
             " ! tee name=t t. ! queue ! diveroverlay ! fakesink sync=false t. ! queue ! "
             "divercontrolsink sync=false location=" +
             track);
  Tap tap;
  AddTap(pipeline, "tap", &tap);
  PlayToEos(pipeline);
  fail_unless_equals_int(tap.records.size(), frames);
  const std::vector<Record> &r = tap.records;
  AssertTrackedOnTheDiver(
      r, 0, [&r](size_t i) { return r[i].pts; }, "framerate 0/1");
  AssertJsonLines(track, frames);
  g_unlink(track.c_str());
  gst_object_unref(pipeline);
}
GST_END_TEST;

// The source switches from I420 320x240 to RGB 480x360 after 3 s: every analyser takes the
// new caps, the track restarts (no box carried over from the old frame size) and the diver
// is tracked again in the new frame.
GST_START_TEST(test_resolution_and_format_change_mid_stream) {
  const int frames = 240, change_at = 90;
  GstElement *pipeline =
      Launch(std::string("divertestsrc name=src num-buffers=") + std::to_string(frames) +
             " ! capsfilter name=f caps=video/x-raw,format=I420,width=320,"
             "height=240,framerate=30/1 ! " +
             kChain + " ! fakesink");
  GstElement *filter = gst_bin_get_by_name(GST_BIN(pipeline), "f");
  Tap tap;
  AddTap(pipeline, "tap", &tap);
  PlayToEos(pipeline, [&]() {
    WaitForBuffers(tap, change_at);
    GstCaps *caps = gst_caps_from_string(
        "video/x-raw,format=RGB,width=480,height=360,"
        "framerate=30/1");
    g_object_set(filter, "caps", caps, nullptr);
    gst_caps_unref(caps);
  });
  gst_object_unref(filter);
  const std::vector<Record> &r = tap.records;
  fail_unless_equals_int(r.size(), frames);
  size_t first = 0;
  while (first < r.size() && r[first].width != 480)
    first++;
  fail_unless(first < r.size(), "the caps never changed");
  fail_unless(first >= size_t(change_at), "changed at record %zu", first);
  for (size_t i = first; i < r.size(); ++i)
    fail_unless(r[i].width == 480 && r[i].height == 360, "record %zu: %dx%d", i, r[i].width,
                r[i].height);
  // Before the change the diver was tracked; at the new size the track starts over.
  fail_unless(Tracking(r[first - 1]), "not tracking before the change");
  fail_if(Tracking(r[first]) && r[first].track.id == r[first - 1].track.id,
          "the old track went on at the new size");
  const GstClockTime change_pts = r[first].pts;
  AssertTrackedOnTheDiver(
      r, first, [&r, change_pts](size_t i) { return r[i].pts - change_pts; }, "after the change");
  gst_object_unref(pipeline);
}
GST_END_TEST;

// A WebM file cut short or with a stretch of garbage in the middle, through decodebin and the
// whole chain into divercontrolsink: the pipeline ends by itself (at EOS or with an error
// message, never a crash or a hang) and the JSON lines written up to then are whole: each
// parses, and they are the buffers that reached the sink, in order.
GST_START_TEST(test_truncated_and_corrupt_files_end_cleanly) {
  const int frames = 150;
  const std::string file = TempPath("bad-input-damaged.webm");
  GstElement *writer = Launch(Scene(frames) +
                              " ! vp8enc deadline=1 keyframe-max-dist=30 ! webmmux ! filesink "
                              "location=" +
                              file);
  PlayToEos(writer);
  gst_object_unref(writer);
  gchar *contents = nullptr;
  gsize size = 0;
  fail_unless(g_file_get_contents(file.c_str(), &contents, &size, nullptr));
  fail_unless(size > 20000, "the encoded file is only %" G_GSIZE_FORMAT " bytes", size);

  struct Damage {
    const char *name;
    std::string bytes;
    const char *before_chain;  // elements between the decoder and the chain
    bool must_error;
  };
  std::string corrupt(contents, size);
  // Deterministic garbage over a tenth of the file, from 40 % in: frame data and cluster
  // headers alike.
  guint32 x = 12345;
  for (gsize i = size * 4 / 10; i < size / 2; ++i) {
    x = x * 1664525u + 1013904223u;
    corrupt[i] = char(x >> 24);
  }
  // GStreamer's demuxers end damaged files at EOS; an element failing upstream of the chain
  // (identity error-after) is the error path.
  const Damage damages[] = {
      {"truncated", std::string(contents, size / 2), "", false},
      {"corrupt", corrupt, "", false},
      {"failing", std::string(contents, size), "identity error-after=50 ! ", true}};
  g_free(contents);

  for (const Damage &d : damages) {
    const std::string damaged = TempPath((std::string("bad-input-") + d.name + ".webm").c_str());
    const std::string track = TempPath((std::string("bad-input-") + d.name + ".jsonl").c_str());
    fail_unless(g_file_set_contents(damaged.c_str(), d.bytes.data(), d.bytes.size(), nullptr));
    GstElement *pipeline = Launch(
        "filesrc location=" + damaged + " ! decodebin ! videoconvert ! video/x-raw,format=I420 ! " +
        d.before_chain + kChain + " ! divercontrolsink sync=false location=" + track);
    Tap tap;
    AddTap(pipeline, "tap", &tap);
    // Play() fails the test when neither EOS nor an error came within 120 s.
    GstMessage *error = Play(pipeline);
    fail_unless(!d.must_error || error != nullptr, "%s: no error message", d.name);
    if (error)
      g_printerr("%s file: %s\n", d.name, TakeErrorText(error).c_str());
    gst_object_unref(pipeline);

    // Frames before the damage were analysed.
    fail_unless(tap.records.size() >= 30, "%s: only %zu buffers", d.name, tap.records.size());
    fail_unless(tap.records.size() <= size_t(frames), "%s: %zu buffers", d.name,
                tap.records.size());
    std::vector<std::string> lines = ReadLines(track);
    lines.erase(std::remove_if(lines.begin(), lines.end(), IsFailsafeTimeoutLine), lines.end());
    // Every tapped buffer has its line, but the last one may have been on its way into the
    // sink when the error stopped the pipeline (the tap and the sink are not one step).
    fail_unless(lines.size() == tap.records.size() || lines.size() + 1 == tap.records.size(),
                "%s: %zu lines for %zu buffers", d.name, lines.size(), tap.records.size());
    for (size_t i = 0; i < lines.size(); ++i)
      fail_unless(LinePts(lines[i]) == gint64(tap.records[i].pts),
                  "%s: line %zu has pts %" G_GINT64_FORMAT ", buffer %zu had %" GST_TIME_FORMAT,
                  d.name, i, LinePts(lines[i]), i, GST_TIME_ARGS(tap.records[i].pts));
    AssertJsonLines(track, lines.size());
    g_printerr("%s: %zu buffers, %zu lines\n", d.name, tap.records.size(), lines.size());
    g_unlink(damaged.c_str());
    g_unlink(track.c_str());
  }
  g_unlink(file.c_str());
}
GST_END_TEST;

// A flushing seek in the middle of a file: the chain restarts from the new position as a
// fresh one does (the same results as a run that seeks before any frame), and keeps
// tracking the diver.
GST_START_TEST(test_flushing_seek_in_the_middle_of_a_file) {
  const std::string file = TempPath("bad-input-seek.mkv");
  GstElement *writer = Launch(Scene(240) + " ! matroskamux ! filesink location=" + file);
  PlayToEos(writer);
  gst_object_unref(writer);

  const GstClockTime target = 4 * GST_SECOND;
  const std::string reader =
      "filesrc location=" + file + " ! matroskademux ! " + kChain + " ! fakesink sync=false";
  const auto seek = [](GstElement *pipeline, GstClockTime to) {
    fail_unless(gst_element_seek_simple(
        pipeline, GST_FORMAT_TIME, GstSeekFlags(GST_SEEK_FLAG_FLUSH | GST_SEEK_FLAG_ACCURATE), to));
  };

  // Mid-stream: seek once 60 frames (2 s) went through.
  GstElement *mid = Launch(reader);
  Tap mid_tap;
  AddTap(mid, "tap", &mid_tap);
  PlayToEos(mid, [&]() {
    WaitForBuffers(mid_tap, 60);
    seek(mid, target);
  });
  gst_object_unref(mid);

  // Reference: the same seek before playing.
  GstElement *fresh = Launch(reader);
  Tap fresh_tap;
  AddTap(fresh, "tap", &fresh_tap);
  fail_unless(gst_element_set_state(fresh, GST_STATE_PAUSED) != GST_STATE_CHANGE_FAILURE);
  fail_unless(gst_element_get_state(fresh, nullptr, nullptr, 30 * GST_SECOND) ==
              GST_STATE_CHANGE_SUCCESS);
  seek(fresh, target);
  fail_unless(gst_element_get_state(fresh, nullptr, nullptr, 30 * GST_SECOND) ==
              GST_STATE_CHANGE_SUCCESS);
  PlayToEos(fresh);
  gst_object_unref(fresh);
  g_unlink(file.c_str());

  std::vector<Record> after_mid, after_fresh;
  for (const Record &r : mid_tap.records)
    if (r.after_flush)
      after_mid.push_back(r);
  for (const Record &r : fresh_tap.records)
    if (r.after_flush)
      after_fresh.push_back(r);
  fail_unless_equals_int(after_mid.size(), (240 - 120));
  fail_unless_equals_int(after_fresh.size(), after_mid.size());
  // The track restarts as it does in a fresh run, except that it says "lost" rather than
  // "searching" until re-acquired (the stream had a track before) and the new track's id
  // follows the old ones (ids stay unique within a stream).
  guint id_offset = 0;
  for (size_t i = 0; i < after_mid.size(); ++i) {
    const Record &a = after_mid[i], &b = after_fresh[i];
    fail_unless(a.pts == b.pts && a.pts >= target, "record %zu: pts %" GST_TIME_FORMAT, i,
                GST_TIME_ARGS(a.pts));
    fail_unless(a.n_gait == b.n_gait && a.n_blobs == b.n_blobs, "record %zu: sections differ", i);
    const bool same_state =
        a.track.state == b.track.state || (a.track.state == GST_DIVER_TRACK_STATE_LOST &&
                                           b.track.state == GST_DIVER_TRACK_STATE_SEARCHING);
    fail_unless(same_state && a.track.box.x == b.track.box.x && a.track.box.y == b.track.box.y &&
                    a.track.box.w == b.track.box.w && a.track.box.h == b.track.box.h &&
                    a.track.confidence == b.track.confidence,
                "record %zu: state %d box %d,%d %dx%d after the mid-stream seek, %d %d,%d %dx%d "
                "in a fresh run",
                i, a.track.state, a.track.box.x, a.track.box.y, a.track.box.w, a.track.box.h,
                b.track.state, b.track.box.x, b.track.box.y, b.track.box.w, b.track.box.h);
    if (b.track.id > 0) {
      if (id_offset == 0)
        id_offset = a.track.id - b.track.id;
      fail_unless(id_offset > 0 && a.track.id == b.track.id + id_offset,
                  "record %zu: track id %u, fresh %u", i, a.track.id, b.track.id);
    }
  }
  // The file keeps no truth: the fresh reference above is what "right" means here, and the
  // diver is tracked again within the warm-up.
  int tracked = 0;
  for (const Record &r : after_mid)
    tracked += Tracking(r) && r.pts >= target + kWarmup;
  fail_unless(tracked >= kMinTrackedShare * (after_mid.size() - 60), "tracked on %d frames",
              tracked);
}
GST_END_TEST;

namespace {

// Sets the element's own properties that are mutable in PLAYING to changing values in range:
// booleans toggle, enums cycle, numbers step around their defaults.
void ChangeProperties(GstElement *e, int round) {
  guint n = 0;
  GParamSpec **specs = g_object_class_list_properties(G_OBJECT_GET_CLASS(e), &n);
  for (guint i = 0; i < n; ++i) {
    GParamSpec *p = specs[i];
    if (p->owner_type != G_OBJECT_TYPE(e) || !(p->flags & GST_PARAM_MUTABLE_PLAYING) ||
        !(p->flags & G_PARAM_WRITABLE))
      continue;
    GValue v = G_VALUE_INIT;
    g_value_init(&v, p->value_type);
    g_param_value_set_default(p, &v);
    const int step = round % 3 - 1;  // -1, 0, +1
    if (G_IS_PARAM_SPEC_BOOLEAN(p)) {
      g_value_set_boolean(&v, round % 2);
    } else if (G_IS_PARAM_SPEC_ENUM(p)) {
      GEnumClass *klass = G_PARAM_SPEC_ENUM(p)->enum_class;
      g_value_set_enum(&v, klass->values[round % klass->n_values].value);
    } else if (G_IS_PARAM_SPEC_DOUBLE(p)) {
      GParamSpecDouble *d = G_PARAM_SPEC_DOUBLE(p);
      g_value_set_double(&v, d->default_value + step * 0.1 * (d->maximum - d->minimum));
    } else if (G_IS_PARAM_SPEC_UINT(p)) {
      GParamSpecUInt *u = G_PARAM_SPEC_UINT(p);
      g_value_set_uint(&v, guint(std::max<gint64>(0, gint64(u->default_value) + step * 2)));
    } else if (G_IS_PARAM_SPEC_INT(p)) {
      g_value_set_int(&v, G_PARAM_SPEC_INT(p)->default_value + step * 2);
    } else if (!G_IS_PARAM_SPEC_STRING(p)) {
      g_value_unset(&v);
      continue;
    }
    if (G_IS_PARAM_SPEC_STRING(p)) {
      // Strings name files and hosts (location, udp-host): read them, do not move them.
      g_object_get_property(G_OBJECT(e), p->name, &v);
    } else {
      g_param_value_validate(p, &v);
      g_object_set_property(G_OBJECT(e), p->name, &v);
    }
    g_value_unset(&v);
  }
  g_free(specs);
}

}  // namespace

// Properties of every element changed from another thread while the pipeline plays: no
// crash, no error, every buffer through. Run under ThreadSanitizer (meson setup -Db_sanitize=
// thread) it also checks that settings cross threads under the object lock.
GST_START_TEST(test_property_changes_from_another_thread_while_playing) {
  const int frames = 200;
  const std::string track = TempPath("bad-input-threads.jsonl");
  GstElement *pipeline = Launch(
      std::string("divertestsrc name=src num-buffers=") + std::to_string(frames) +
      " ! video/x-raw,width=160,height=120,framerate=30/1 ! fouriergait name=gait ! colorblob "
      "name=blob ! diverfuse name=fuse ! tee name=t t. ! queue ! diveroverlay name=overlay ! "
      "fakesink sync=false t. ! queue ! divercontrolsink name=control sync=false location=" +
      track);
  std::vector<GstElement *> elements;
  for (const char *name : {"src", "gait", "blob", "fuse", "overlay", "control"})
    elements.push_back(gst_bin_get_by_name(GST_BIN(pipeline), name));
  std::atomic<bool> stop{false};
  std::atomic<int> rounds{0};
  std::thread changer([&]() {
    while (!stop) {
      for (GstElement *e : elements)
        ChangeProperties(e, rounds);
      rounds++;
      g_usleep(500);
    }
  });
  GstMessage *error = Play(pipeline);
  stop = true;
  changer.join();
  if (error)
    fail("error from %s", TakeErrorText(error).c_str());
  fail_unless(rounds > 10, "only %d rounds of changes", int(rounds));
  AssertJsonLines(track, frames);
  g_unlink(track.c_str());
  for (GstElement *e : elements)
    gst_object_unref(e);
  gst_object_unref(pipeline);
}
GST_END_TEST;

static Suite *bad_input_suite(void) {
  Suite *s = suite_create("bad_input");
  TCase *tc = tcase_create("general");
  tcase_set_timeout(tc, 600);
  suite_add_tcase(s, tc);
  tcase_add_test(tc, test_unsupported_caps_are_refused);
  tcase_add_test(tc, test_out_of_range_values_warn_and_keep_the_last_valid);
  tcase_add_test(tc, test_timestamps_missing_backwards_and_gaps);
  tcase_add_test(tc, test_framerate_zero_through_the_chain);
  tcase_add_test(tc, test_resolution_and_format_change_mid_stream);
  tcase_add_test(tc, test_flushing_seek_in_the_middle_of_a_file);
  tcase_add_test(tc, test_truncated_and_corrupt_files_end_cleanly);
  tcase_add_test(tc, test_property_changes_from_another_thread_while_playing);
  return s;
}

GST_CHECK_MAIN(bad_input);
