// divercontrolsink through GstHarness: JSON lines, UDP (JSON and MAVLink), failsafe timing,
// lost track, bad configuration, a JSON-lines reader that goes away.
// The C++ streams come first: gstcheck.h defines a `fail` macro that breaks <ios>.
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <arpa/inet.h>
#include <gst/check/gstcheck.h>
#include <gst/check/gstharness.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include "gstdivercontrol.h"
#include "gstdivermeta.h"
#include "loopback_udp.h"

namespace {

constexpr int kWidth = 720, kHeight = 480;
constexpr GstClockTime kFrame = GST_SECOND / 30;

struct Receiver {
  int fd = -1;
  int port = 0;
  Receiver() {
    fd = divertrack_test::BindLoopbackUdp(&port);
    fail_unless(fd >= 0);
  }
  ~Receiver() { close(fd); }
  bool Receive(std::string *out, int timeout_ms = 2000) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, timeout_ms) != 1)
      return false;
    char buf[4096];
    const ssize_t n = recv(fd, buf, sizeof(buf), 0);
    if (n <= 0)
      return false;
    out->assign(buf, size_t(n));
    return true;
  }
};

GstBuffer *Buffer(int index) {
  GstBuffer *buf = gst_buffer_new_allocate(NULL, 16, NULL);
  GST_BUFFER_PTS(buf) = index * kFrame;
  GST_BUFFER_DURATION(buf) = kFrame;
  return buf;
}

void AddEvidence(GstBuffer *buf) {
  GstDiverMeta *meta = gst_buffer_add_diver_meta(buf);
  gst_diver_meta_begin_gait(meta);
  GstDiverGaitCandidate c = {};
  c.box = {270, 180, 180, 120};
  c.score = 0.81;
  c.frequency = 1.4;
  gst_diver_meta_add_gait_candidate(meta, &c);
  gst_diver_meta_begin_blobs(meta);
  GstDiverBlob b = {};
  b.box = {310, 230, 40, 25};
  b.cx = 330;
  b.cy = 242;
  b.area = 610;
  gst_diver_meta_add_blob(meta, &b);
}

void AddTrack(GstBuffer *buf, GstDiverTrackState state, double cx = 500, double cy = 150) {
  GstDiverMeta *meta = gst_buffer_get_or_add_diver_meta(buf);
  GstDiverTrack t = {};
  t.state = state;
  t.box = {int(cx) - 45, int(cy) - 35, 90, 70};
  t.cx = cx;
  t.cy = cy;
  t.confidence = 0.93;
  t.source = GST_DIVER_TRACK_SOURCE_FUSED;
  t.id = 1;
  gst_diver_meta_set_track(meta, &t);
}

GstHarness *Harness(GstElement *sink, GstBus *bus = NULL) {
  if (bus)
    gst_element_set_bus(sink, bus);
  // The harness takes a reference of its own: drop the test's (floating) one, or every
  // test leaks its element.
  GstHarness *h = gst_harness_new_with_element(sink, "sink", NULL);
  gst_object_unref(sink);
  gst_harness_set_src_caps_str(h, "video/x-raw,format=I420,width=720,height=480,framerate=30/1");
  return h;
}

GstElement *Sink() {
  GstElement *e = gst_element_factory_make("divercontrolsink", NULL);
  fail_unless(e != NULL);
  return e;
}

// The next element message called `name` within timeout_us, or NULL.
GstMessage *PopElement(GstBus *bus, const char *name, gint64 timeout_us) {
  const gint64 deadline = g_get_monotonic_time() + timeout_us;
  for (;;) {
    const gint64 left = deadline - g_get_monotonic_time();
    if (left <= 0)
      return NULL;
    GstMessage *m =
        gst_bus_timed_pop_filtered(bus, GstClockTime(left) * GST_USECOND, GST_MESSAGE_ELEMENT);
    if (!m)
      return NULL;
    if (gst_message_has_name(m, name))
      return m;
    gst_message_unref(m);
  }
}

std::vector<std::string> ReadLines(const std::string &path) {
  std::ifstream f(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(f, l);)
    lines.push_back(l);
  return lines;
}

std::string TempPath(const char *name) {
  gchar *dir = g_dir_make_tmp("divercontrolsink-XXXXXX", NULL);
  fail_unless(dir != NULL);
  gchar *path = g_build_filename(dir, name, NULL);
  std::string p(path);
  g_free(path);
  g_free(dir);
  return p;
}

void RemoveTemp(const std::string &path) {
  unlink(path.c_str());
  gchar *dir = g_path_get_dirname(path.c_str());
  rmdir(dir);
  g_free(dir);
}

bool Contains(const std::string &s, const char *needle) {
  return s.find(needle) != s.npos;
}

// The next diver-control event the sink sent upstream (skipping any other upstream event),
// parsed; false when there is none within the harness's queue.
struct UpstreamCommand {
  double yaw = 0, pitch = 0, surge = 0;
  gboolean valid = FALSE;
  GstClockTime pts = 0;
};

bool PullUpstreamCommand(GstHarness *h, UpstreamCommand *c, bool wait = false) {
  for (;;) {
    GstEvent *e =
        wait ? gst_harness_pull_upstream_event(h) : gst_harness_try_pull_upstream_event(h);
    if (!e)
      return false;
    const bool ok =
        gst_diver_control_event_parse(e, &c->yaw, &c->pitch, &c->surge, &c->valid, &c->pts);
    gst_event_unref(e);
    if (ok)
      return true;
  }
}

}  // namespace

GST_START_TEST(test_defaults) {
  GstElement *e = Sink();
  gboolean sync = TRUE;
  guint timeout = 0;
  gint protocol = -1, port = 0;
  g_object_get(e, "sync", &sync, "timeout", &timeout, "protocol", &protocol, "udp-port", &port,
               NULL);
  fail_unless(!sync, "a control sink must not wait on the clock by default");
  fail_unless_equals_int(timeout, 500);
  fail_unless_equals_int(protocol, 0);
  fail_unless_equals_int(port, 14660);
  gst_object_unref(e);
}
GST_END_TEST;

GST_START_TEST(test_json_lines_have_every_field) {
  const std::string path = TempPath("track.jsonl");
  GstElement *e = Sink();
  g_object_set(e, "location", path.c_str(), NULL);
  GstHarness *h = Harness(e);
  for (int i = 0; i < 10; ++i) {
    GstBuffer *buf = Buffer(i);
    if (i >= 2)
      AddEvidence(buf);
    if (i >= 4)
      AddTrack(buf, i == 4 ? GST_DIVER_TRACK_STATE_SEARCHING : GST_DIVER_TRACK_STATE_TRACKING);
    fail_unless_equals_int(gst_harness_push(h, buf), GST_FLOW_OK);
    // Flushed per line: the file already holds it.
    fail_unless_equals_int(int(ReadLines(path).size()), i + 1);
  }
  GstBuffer *no_pts = Buffer(10);
  GST_BUFFER_PTS(no_pts) = GST_CLOCK_TIME_NONE;
  fail_unless_equals_int(gst_harness_push(h, no_pts), GST_FLOW_OK);
  gst_harness_teardown(h);

  const std::vector<std::string> lines = ReadLines(path);
  fail_unless_equals_int(int(lines.size()), 11);
  fail_unless(Contains(lines[0],
                       "\"frame\": 0, \"pts\": 0, \"width\": 720, \"height\": 480, "
                       "\"diver\": null, \"gait\": [], \"blobs\": []"),
              "%s", lines[0].c_str());
  fail_unless(Contains(lines[2], "\"diver\": null, \"gait\": [{\"x\": 270"), "%s",
              lines[2].c_str());
  fail_unless(Contains(lines[4], "\"diver\": null") && Contains(lines[4], "\"valid\": false") &&
                  Contains(lines[4], "\"state\": \"searching\""),
              "%s", lines[4].c_str());
  fail_unless(Contains(lines[6],
                       "\"diver\": {\"state\": \"tracking\", \"x\": 455, \"y\": 115, "
                       "\"w\": 90, \"h\": 70, \"cx\": 500, \"cy\": 150, "
                       "\"confidence\": 0.93, \"source\": \"fused\", \"id\": 1}"),
              "%s", lines[6].c_str());
  fail_unless(Contains(lines[6], "\"valid\": true"), "%s", lines[6].c_str());
  fail_unless(Contains(lines[10], "\"pts\": null"), "%s", lines[10].c_str());

  // Parsed back by an independent JSON parser, every field checked.
  const gchar *script = g_getenv("DIVERTRACK_CHECK_JSONL");
  fail_unless(script != NULL, "DIVERTRACK_CHECK_JSONL not set");
  const gchar *python = g_getenv("PYTHON3") ? g_getenv("PYTHON3") : "python3";
  const gchar *argv[] = {python, script, path.c_str(), "--lines", "11", "--full", NULL};
  gchar *out = NULL, *err = NULL;
  gint status = -1;
  fail_unless(g_spawn_sync(NULL, (gchar **)argv, NULL, G_SPAWN_SEARCH_PATH, NULL, NULL, &out, &err,
                           &status, NULL));
  fail_unless(g_spawn_check_wait_status(status, NULL), "check_jsonl: %s %s", out, err);
  g_free(out);
  g_free(err);
  RemoveTemp(path);
}
GST_END_TEST;

GST_START_TEST(test_udp_json_datagrams) {
  Receiver rx;
  GstElement *e = Sink();
  g_object_set(e, "udp-host", "127.0.0.1", "udp-port", rx.port, NULL);
  GstHarness *h = Harness(e);
  for (int i = 0; i < 5; ++i) {
    GstBuffer *buf = Buffer(i);
    AddTrack(buf, GST_DIVER_TRACK_STATE_TRACKING);
    fail_unless_equals_int(gst_harness_push(h, buf), GST_FLOW_OK);
    std::string d;
    fail_unless(rx.Receive(&d), "no datagram for buffer %d", i);
    const std::string prefix = "{\"frame\": " + std::to_string(i) + ", ";
    fail_unless(d.rfind(prefix, 0) == 0, "%s", d.c_str());
    fail_unless(d.back() == '}', "a datagram is one record without the newline");
    fail_unless(Contains(d, "\"command\": {\"yaw\": "), "%s", d.c_str());
  }
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_udp_mavlink_packets) {
  Receiver rx;
  GstElement *e = Sink();
  g_object_set(e, "udp-host", "127.0.0.1", "udp-port", rx.port, "protocol", 1, "target-system", 7,
               NULL);
  GstHarness *h = Harness(e);
  int manual = 0, heartbeats = 0;
  for (int i = 0; i < 5; ++i) {
    GstBuffer *buf = Buffer(i);
    AddTrack(buf, GST_DIVER_TRACK_STATE_TRACKING);
    fail_unless_equals_int(gst_harness_push(h, buf), GST_FLOW_OK);
  }
  std::string d;
  const gint64 deadline = g_get_monotonic_time() + 3 * G_USEC_PER_SEC;
  while ((manual < 6 || heartbeats < 2) && g_get_monotonic_time() < deadline &&
         rx.Receive(&d, 1500)) {
    const auto *p = reinterpret_cast<const guint8 *>(d.data());
    fail_unless(d.size() >= 12 && p[0] == 0xFD, "not a MAVLink v2 packet");
    fail_unless_equals_int(int(d.size()), 12 + p[1]);
    fail_unless_equals_int(p[5], 255);
    fail_unless_equals_int(p[6], 190);
    const int msgid = p[7] | (p[8] << 8) | (p[9] << 16);
    if (msgid == 69) {
      fail_unless_equals_int(p[1], 11);
      fail_unless_equals_int(p[10 + 10], 7);  // target
      const gint16 x = gint16(p[10] | (p[11] << 8)), z = gint16(p[14] | (p[15] << 8));
      if (manual < 5)
        fail_unless(x > 0, "a small diver means forward, x=%d", x);
      else  // the failsafe after the default 500 ms: neutral
        fail_unless(x == 0 && z == 500, "failsafe x=%d z=%d", x, z);
      manual++;
    } else {
      fail_unless_equals_int(msgid, 0);
      heartbeats++;
    }
  }
  fail_unless(manual >= 6, "%d MANUAL_CONTROL", manual);
  fail_unless(heartbeats >= 2, "HEARTBEAT once a second: got %d", heartbeats);
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_failsafe_when_the_source_stalls) {
  const guint timeout_ms = 200;
  const std::string path = TempPath("stall.jsonl");
  Receiver rx;
  GstBus *bus = gst_bus_new();
  GstElement *e = Sink();
  g_object_set(e, "timeout", timeout_ms, "location", path.c_str(), "udp-host", "127.0.0.1",
               "udp-port", rx.port, NULL);
  GstHarness *h = Harness(e, bus);
  for (int i = 0; i < 5; ++i) {
    GstBuffer *buf = Buffer(i);
    AddTrack(buf, GST_DIVER_TRACK_STATE_TRACKING);
    fail_unless_equals_int(gst_harness_push(h, buf), GST_FLOW_OK);
  }
  const gint64 t0 = g_get_monotonic_time();
  GstMessage *m = PopElement(bus, "diver-failsafe", 2 * G_USEC_PER_SEC);
  const gint64 t1 = g_get_monotonic_time();
  fail_unless(m != NULL, "no failsafe");
  const gint64 elapsed_ms = (t1 - t0) / 1000;
  GST_INFO("failsafe after %" G_GINT64_FORMAT " ms", elapsed_ms);
  fail_unless(elapsed_ms <= timeout_ms + 50, "failsafe after %" G_GINT64_FORMAT " ms", elapsed_ms);
  fail_unless(elapsed_ms >= timeout_ms - 20, "failsafe early, %" G_GINT64_FORMAT " ms", elapsed_ms);
  const GstStructure *s = gst_message_get_structure(m);
  fail_unless_equals_string(gst_structure_get_string(s, "reason"), "timeout");
  gboolean active = FALSE;
  fail_unless(gst_structure_get_boolean(s, "active", &active) && active);
  gst_message_unref(m);
  m = PopElement(bus, "diver-control", G_USEC_PER_SEC);
  fail_unless(m != NULL);
  gboolean valid = TRUE;
  gst_structure_get_boolean(gst_message_get_structure(m), "valid", &valid);
  fail_unless(!valid);
  gst_message_unref(m);
  // Upstream too: the five frames' commands, then the failsafe's, neutral and without a pts.
  UpstreamCommand c;
  for (int i = 0; i < 5; ++i)
    fail_unless(PullUpstreamCommand(h, &c) && c.valid && c.pts == i * kFrame);
  fail_unless(PullUpstreamCommand(h, &c, true));
  fail_unless(!c.valid && c.yaw == 0 && c.surge == 0 && c.pts == GST_CLOCK_TIME_NONE);

  // Neutral commands on the network (repeated while stalled) and once in the file.
  std::string d;
  bool neutral = false;
  while (!neutral && rx.Receive(&d, 1000))
    neutral = Contains(d, "\"valid\": false") && Contains(d, "\"failsafe\": \"timeout\"");
  fail_unless(neutral, "no neutral datagram");
  fail_unless(rx.Receive(&d, 500) && Contains(d, "\"failsafe\": \"timeout\""),
              "neutral not repeated");
  std::vector<std::string> lines = ReadLines(path);
  fail_unless_equals_int(int(lines.size()), 6);
  fail_unless(Contains(lines[5], "\"frame\": 4, \"pts\": null") &&
                  Contains(lines[5], "\"valid\": false") &&
                  Contains(lines[5], "\"failsafe\": \"timeout\""),
              "%s", lines[5].c_str());

  // Buffers again: cleared, once.
  GstBuffer *buf = Buffer(5);
  AddTrack(buf, GST_DIVER_TRACK_STATE_TRACKING);
  fail_unless_equals_int(gst_harness_push(h, buf), GST_FLOW_OK);
  m = PopElement(bus, "diver-failsafe", G_USEC_PER_SEC);
  fail_unless(m != NULL);
  fail_unless(gst_structure_get_boolean(gst_message_get_structure(m), "active", &active));
  fail_unless(!active);
  gst_message_unref(m);
  gst_harness_teardown(h);
  lines = ReadLines(path);
  fail_unless_equals_int(int(lines.size()), 7);
  fail_unless(Contains(lines[6], "\"valid\": true"));
  gst_bus_set_flushing(bus, TRUE);
  gst_object_unref(bus);
  RemoveTemp(path);
}
GST_END_TEST;

GST_START_TEST(test_lost_track_gives_neutral_commands) {
  GstBus *bus = gst_bus_new();
  GstElement *e = Sink();
  GstHarness *h = Harness(e, bus);
  GstBuffer *buf = Buffer(0);
  AddTrack(buf, GST_DIVER_TRACK_STATE_TRACKING, 600, 100);  // right and above
  fail_unless_equals_int(gst_harness_push(h, buf), GST_FLOW_OK);
  GstMessage *m = PopElement(bus, "diver-control", G_USEC_PER_SEC);
  fail_unless(m != NULL);
  const GstStructure *s = gst_message_get_structure(m);
  double yaw = 0, pitch = 0, surge = 0;
  gboolean valid = FALSE;
  gst_structure_get(s, "yaw", G_TYPE_DOUBLE, &yaw, "pitch", G_TYPE_DOUBLE, &pitch, "surge",
                    G_TYPE_DOUBLE, &surge, "valid", G_TYPE_BOOLEAN, &valid, NULL);
  fail_unless(valid && yaw > 0 && pitch > 0 && surge > 0, "yaw %f pitch %f surge %f", yaw, pitch,
              surge);
  fail_unless_equals_string(gst_structure_get_string(s, "state"), "tracking");
  GstClockTime ts = 0;
  fail_unless(gst_structure_get_uint64(s, "running-time", &ts) && ts == 0);
  gst_message_unref(m);

  int failsafes = 0;
  for (int i = 1; i <= 4; ++i) {
    buf = Buffer(i);
    AddTrack(buf, i < 4 ? GST_DIVER_TRACK_STATE_LOST : GST_DIVER_TRACK_STATE_SEARCHING);
    fail_unless_equals_int(gst_harness_push(h, buf), GST_FLOW_OK);
    // The failsafe message comes before the command of the same buffer.
    for (;;) {
      m = gst_bus_timed_pop_filtered(bus, GST_SECOND, GST_MESSAGE_ELEMENT);
      fail_unless(m != NULL);
      s = gst_message_get_structure(m);
      if (gst_structure_has_name(s, "diver-failsafe")) {
        failsafes++;
        fail_unless_equals_string(gst_structure_get_string(s, "reason"), "lost");
        gst_message_unref(m);
        continue;
      }
      break;
    }
    fail_unless(gst_structure_has_name(s, "diver-control"));
    gst_structure_get(s, "yaw", G_TYPE_DOUBLE, &yaw, "pitch", G_TYPE_DOUBLE, &pitch, "surge",
                      G_TYPE_DOUBLE, &surge, "valid", G_TYPE_BOOLEAN, &valid, NULL);
    fail_unless(!valid && yaw == 0 && pitch == 0 && surge == 0);
    fail_unless_equals_string(gst_structure_get_string(s, "failsafe"), "lost");
    gst_message_unref(m);
  }
  fail_unless_equals_int(failsafes, 1);  // said once

  buf = Buffer(5);
  AddTrack(buf, GST_DIVER_TRACK_STATE_TRACKING, 360, 240);
  fail_unless_equals_int(gst_harness_push(h, buf), GST_FLOW_OK);
  m = PopElement(bus, "diver-failsafe", G_USEC_PER_SEC);
  fail_unless(m != NULL);
  gboolean active = TRUE;
  gst_structure_get_boolean(gst_message_get_structure(m), "active", &active);
  fail_unless(!active);
  gst_message_unref(m);
  gst_harness_teardown(h);
  gst_bus_set_flushing(bus, TRUE);
  gst_object_unref(bus);
}
GST_END_TEST;

GST_START_TEST(test_searching_without_track_is_neutral_not_failsafe) {
  GstBus *bus = gst_bus_new();
  GstElement *e = Sink();
  GstHarness *h = Harness(e, bus);
  for (int i = 0; i < 2; ++i) {
    GstBuffer *buf = Buffer(i);
    if (i == 1)
      AddTrack(buf, GST_DIVER_TRACK_STATE_SEARCHING);
    fail_unless_equals_int(gst_harness_push(h, buf), GST_FLOW_OK);
    GstMessage *m = gst_bus_timed_pop_filtered(bus, GST_SECOND, GST_MESSAGE_ELEMENT);
    fail_unless(m != NULL);
    const GstStructure *s = gst_message_get_structure(m);
    fail_unless(gst_structure_has_name(s, "diver-control"), "%" GST_PTR_FORMAT, s);
    gboolean valid = TRUE;
    gst_structure_get_boolean(s, "valid", &valid);
    fail_unless(!valid);
    fail_unless_equals_string(gst_structure_get_string(s, "failsafe"), "none");
    fail_unless_equals_string(gst_structure_get_string(s, "state"), i ? "searching" : "none");
    gst_message_unref(m);
  }
  gst_harness_teardown(h);
  gst_bus_set_flushing(bus, TRUE);
  gst_object_unref(bus);
}
GST_END_TEST;

GST_START_TEST(test_bad_location_is_a_clear_error) {
  GstElement *pipeline = gst_pipeline_new(NULL);
  GstElement *src = gst_element_factory_make("fakesrc", NULL);
  GstElement *sink = Sink();
  g_object_set(sink, "location", "/nonexistent-divertrack-dir/track.jsonl", NULL);
  gst_bin_add_many(GST_BIN(pipeline), src, sink, NULL);
  gst_element_link(src, sink);
  fail_unless_equals_int(gst_element_set_state(pipeline, GST_STATE_PAUSED),
                         GST_STATE_CHANGE_FAILURE);
  GstBus *bus = gst_element_get_bus(pipeline);
  GstMessage *m = gst_bus_timed_pop_filtered(bus, GST_SECOND, GST_MESSAGE_ERROR);
  fail_unless(m != NULL);
  GError *err = NULL;
  gst_message_parse_error(m, &err, NULL);
  fail_unless(g_error_matches(err, GST_RESOURCE_ERROR, GST_RESOURCE_ERROR_OPEN_WRITE));
  fail_unless(strstr(err->message, "/nonexistent-divertrack-dir/track.jsonl") != NULL);
  g_error_free(err);
  gst_message_unref(m);
  gst_object_unref(bus);
  gst_element_set_state(pipeline, GST_STATE_NULL);
  gst_object_unref(pipeline);
}
GST_END_TEST;

GST_START_TEST(test_unreachable_host_never_blocks) {
  // A documentation-range address nobody answers, and a name that does not resolve.
  for (const char *host : {"192.0.2.1", "no-such-host.invalid"}) {
    GstElement *e = Sink();
    g_object_set(e, "udp-host", host, "udp-port", 9, "protocol", 1, NULL);
    GstHarness *h = Harness(e);
    const gint64 t0 = g_get_monotonic_time();
    for (int i = 0; i < 200; ++i) {
      GstBuffer *buf = Buffer(i);
      AddTrack(buf, GST_DIVER_TRACK_STATE_TRACKING);
      fail_unless_equals_int(gst_harness_push(h, buf), GST_FLOW_OK);
    }
    fail_unless(g_get_monotonic_time() - t0 < G_USEC_PER_SEC, "%s: pushes blocked", host);
    gst_harness_teardown(h);
  }
}
GST_END_TEST;

GST_START_TEST(test_dead_pipe_reader_is_a_warning_and_udp_goes_on) {
  // `divercontrolsink location=- | head -c 100`: the reader of the JSON lines goes away. With
  // SIGPIPE's default disposition a write raising it would kill this process.
  signal(SIGPIPE, SIG_DFL);
  int fds[2];
  fail_unless(pipe(fds) == 0);
  const std::string location = "/dev/fd/" + std::to_string(fds[1]);
  Receiver rx;
  GstBus *bus = gst_bus_new();
  GstElement *e = Sink();
  g_object_set(e, "location", location.c_str(), "udp-host", "127.0.0.1", "udp-port", rx.port,
               "post-messages", FALSE, NULL);
  GstHarness *h = Harness(e, bus);  // opens the pipe while it has a reader
  close(fds[0]);
  close(fds[1]);
  const int kBuffers = 5;
  for (int i = 0; i < kBuffers; ++i) {
    GstBuffer *buf = Buffer(i);
    AddTrack(buf, GST_DIVER_TRACK_STATE_TRACKING);
    fail_unless_equals_int(gst_harness_push(h, buf), GST_FLOW_OK);
    std::string d;
    fail_unless(rx.Receive(&d), "no datagram for buffer %d after the reader left", i);
    fail_unless(d.rfind("{\"frame\": " + std::to_string(i) + ", ", 0) == 0, "%s", d.c_str());
  }
  gst_harness_teardown(h);
  int warnings = 0;
  while (GstMessage *m =
             gst_bus_pop_filtered(bus, GstMessageType(GST_MESSAGE_WARNING | GST_MESSAGE_ERROR))) {
    fail_unless(GST_MESSAGE_TYPE(m) == GST_MESSAGE_WARNING, "an error, not a warning");
    GError *err = NULL;
    gst_message_parse_warning(m, &err, NULL);
    fail_unless(g_error_matches(err, GST_RESOURCE_ERROR, GST_RESOURCE_ERROR_WRITE), "%s",
                err->message);
    g_error_free(err);
    gst_message_unref(m);
    warnings++;
  }
  fail_unless_equals_int(warnings, 1);
  fail_unless(signal(SIGPIPE, SIG_DFL) == SIG_DFL, "the element changed SIGPIPE's disposition");
  gst_bus_set_flushing(bus, TRUE);
  gst_object_unref(bus);
}
GST_END_TEST;

// Each command goes upstream as the DESIGN.md event, the same command the record carries,
// with its buffer's pts; with upstream-events off, none does.
GST_START_TEST(test_commands_go_upstream) {
  const std::string path = TempPath("upstream.jsonl");
  GstElement *e = Sink();
  g_object_set(e, "location", path.c_str(), NULL);
  GstHarness *h = Harness(e);
  for (int i = 0; i < 6; ++i) {
    GstBuffer *buf = Buffer(i);
    if (i >= 2)
      AddTrack(buf, GST_DIVER_TRACK_STATE_TRACKING, 600, 120);
    fail_unless_equals_int(gst_harness_push(h, buf), GST_FLOW_OK);
  }
  for (int i = 0; i < 6; ++i) {
    UpstreamCommand c;
    fail_unless(PullUpstreamCommand(h, &c), "no diver-control event for buffer %d", i);
    fail_unless_equals_uint64(c.pts, i * kFrame);
    fail_unless_equals_int(c.valid, i >= 2);
    if (i < 2) {
      fail_unless(c.yaw == 0 && c.pitch == 0 && c.surge == 0, "no diver: neutral");
    } else {
      // The diver is right of and above the centre: turn right, go up.
      fail_unless(c.yaw > 0 && c.pitch > 0, "yaw %f pitch %f", c.yaw, c.pitch);
      const std::vector<std::string> lines = ReadLines(path);
      char yaw[64];
      snprintf(yaw, sizeof yaw, "\"yaw\": %.4g", c.yaw);
      fail_unless(Contains(lines[i], yaw), "record %d %s lacks %s", i, lines[i].c_str(), yaw);
    }
  }
  UpstreamCommand extra;
  fail_if(PullUpstreamCommand(h, &extra), "one event per buffer");

  g_object_set(e, "upstream-events", FALSE, NULL);
  GstBuffer *buf = Buffer(6);
  AddTrack(buf, GST_DIVER_TRACK_STATE_TRACKING);
  fail_unless_equals_int(gst_harness_push(h, buf), GST_FLOW_OK);
  fail_if(PullUpstreamCommand(h, &extra), "upstream-events=false still sends");
  gst_harness_teardown(h);
  RemoveTemp(path);
}
GST_END_TEST;

// Two divers in the meta: by default the sink follows the first (the one diverfuse follows);
// with target-id the chosen one; while the chosen one is not tracked, it holds (neutral),
// never steering on the other. The record lists both in `divers`.
GST_START_TEST(test_target_id_follows_the_chosen_diver) {
  const std::string path = TempPath("buddy.jsonl");
  GstElement *e = Sink();
  g_object_set(e, "location", path.c_str(), NULL);
  GstHarness *h = Harness(e);
  auto push = [&](int i, bool both) {
    GstBuffer *buf = Buffer(i);
    GstDiverMeta *meta = gst_buffer_add_diver_meta(buf);
    GstDiverTrack t = {};
    t.state = GST_DIVER_TRACK_STATE_TRACKING;
    t.source = GST_DIVER_TRACK_SOURCE_FUSED;
    t.confidence = 0.9;
    t.id = 1;  // left of the centre
    t.box = {100, 200, 90, 70};
    t.cx = 145;
    t.cy = 235;
    gst_diver_meta_add_track(meta, &t);
    if (both) {
      t.id = 2;  // right of the centre
      t.box = {560, 200, 90, 70};
      t.cx = 605;
      gst_diver_meta_add_track(meta, &t);
    }
    fail_unless_equals_int(gst_harness_push(h, buf), GST_FLOW_OK);
    UpstreamCommand c;
    fail_unless(PullUpstreamCommand(h, &c));
    return c;
  };
  UpstreamCommand c = push(0, true);
  fail_unless(c.valid && c.yaw < 0, "default: the first diver, on the left (yaw %f)", c.yaw);
  g_object_set(e, "target-id", 2u, NULL);
  c = push(1, true);
  fail_unless(c.valid && c.yaw > 0, "target-id 2: the diver on the right (yaw %f)", c.yaw);
  c = push(2, false);
  fail_unless(!c.valid && c.yaw == 0, "diver 2 not tracked: hold, not the other diver");
  gst_harness_teardown(h);

  const std::vector<std::string> lines = ReadLines(path);
  fail_unless_equals_int(int(lines.size()), 3);
  fail_unless(Contains(lines[0], "\"diver\": {\"state\": \"tracking\", \"x\": 100") &&
                  Contains(lines[0], "\"divers\": [{\"state\": \"tracking\", \"x\": 100") &&
                  Contains(lines[0], "\"id\": 1}, {\"state\": \"tracking\", \"x\": 560"),
              "%s", lines[0].c_str());
  fail_unless(Contains(lines[1], "\"diver\": {\"state\": \"tracking\", \"x\": 560"), "%s",
              lines[1].c_str());
  fail_unless(Contains(lines[2], "\"diver\": null") && !Contains(lines[2], "\"divers\"") &&
                  Contains(lines[2], "\"state\": \"searching\""),
              "%s", lines[2].c_str());
  RemoveTemp(path);
}
GST_END_TEST;

// When the followed track changes (a new id: target-id changed, a handover), the PID starts
// afresh: its integral and derivative were another track's.
GST_START_TEST(test_a_new_followed_track_restarts_the_controller) {
  auto first_yaw = [](int frames_of_other) {
    GstElement *e = Sink();
    GstHarness *h = Harness(e);
    UpstreamCommand c;
    for (int i = 0; i <= frames_of_other; ++i) {
      GstBuffer *buf = Buffer(i);
      AddTrack(buf, GST_DIVER_TRACK_STATE_TRACKING, 620, 240);
      GstDiverMeta *meta = gst_buffer_get_diver_meta(buf);
      GstDiverTrack t = *gst_diver_meta_get_track(meta);
      t.id = i < frames_of_other ? 1 : 2;
      gst_diver_meta_set_track(meta, &t);
      fail_unless_equals_int(gst_harness_push(h, buf), GST_FLOW_OK);
      fail_unless(PullUpstreamCommand(h, &c));
    }
    gst_harness_teardown(h);
    return c.yaw;
  };
  const double fresh = first_yaw(0), after_other = first_yaw(20);
  fail_unless(fresh > 0, "yaw %f", fresh);
  fail_unless(std::fabs(after_other - fresh) < 1e-9, "%f after 20 frames of track 1, %f fresh",
              after_other, fresh);
}
GST_END_TEST;

// The parser takes only well-formed diver-control events.
GST_START_TEST(test_control_event_parse_rejects_other_events) {
  double yaw = 7;
  GstEvent *e = gst_diver_control_event_new(0.25, -0.5, 1.0, TRUE, 3 * GST_SECOND);
  gboolean valid = FALSE;
  GstClockTime pts = 0;
  fail_unless(gst_diver_control_event_parse(e, &yaw, NULL, NULL, &valid, &pts));
  fail_unless(yaw == 0.25 && valid && pts == 3 * GST_SECOND);
  gst_event_unref(e);

  yaw = 7;
  e = gst_event_new_custom(GST_EVENT_CUSTOM_UPSTREAM,
                           gst_structure_new("diver-control", "yaw", G_TYPE_DOUBLE, 0.1, NULL));
  fail_if(gst_diver_control_event_parse(e, &yaw, NULL, NULL, NULL, NULL), "fields missing");
  fail_unless(yaw == 7, "nothing written on failure");
  gst_event_unref(e);
  e = gst_diver_control_event_new(NAN, 0, 0, TRUE, 0);
  fail_if(gst_diver_control_event_parse(e, NULL, NULL, NULL, NULL, NULL), "NaN command");
  gst_event_unref(e);
  GstEvent *upstream = gst_diver_control_event_new(0, 0, 0, TRUE, 0);
  e = gst_event_new_custom(GST_EVENT_CUSTOM_DOWNSTREAM,
                           gst_structure_copy(gst_event_get_structure(upstream)));
  gst_event_unref(upstream);
  fail_if(gst_diver_control_event_parse(e, NULL, NULL, NULL, NULL, NULL), "not upstream");
  gst_event_unref(e);
}
GST_END_TEST;

// Through the elements a user puts between the camera and the sink (tee, queue, videoconvert,
// videoscale and the analysers), every command reaches the source: one event per frame,
// in frame order, with that frame's pts.
GstPadProbeReturn CountControlEvents(GstPad *, GstPadProbeInfo *info, gpointer user_data) {
  auto *seen = static_cast<std::vector<GstClockTime> *>(user_data);
  GstClockTime pts;
  // The stall failsafe's command (no pts) may come too on a slow machine: not a frame's.
  if (gst_diver_control_event_parse(GST_PAD_PROBE_INFO_EVENT(info), NULL, NULL, NULL, NULL, &pts) &&
      GST_CLOCK_TIME_IS_VALID(pts))
    seen->push_back(pts);
  return GST_PAD_PROBE_OK;
}

GST_START_TEST(test_commands_reach_the_source_through_the_pipeline) {
  const int frames = 40;
  gchar *desc = g_strdup_printf(
      "divertestsrc name=src num-buffers=%d ! video/x-raw,width=320,height=240,framerate=30/1 "
      "! tee name=t ! queue ! videoconvert ! videoscale ! video/x-raw,width=480,height=360 "
      "! fouriergait ! colorblob ! diverfuse ! diveroverlay ! divercontrolsink "
      "t. ! queue ! fakesink",
      frames);
  GError *err = NULL;
  GstElement *pipeline = gst_parse_launch(desc, &err);
  g_free(desc);
  fail_unless(pipeline != NULL && err == NULL, "%s", err ? err->message : "");
  GstElement *src = gst_bin_get_by_name(GST_BIN(pipeline), "src");
  GstPad *pad = gst_element_get_static_pad(src, "src");
  std::vector<GstClockTime> seen;
  gst_pad_add_probe(pad, GST_PAD_PROBE_TYPE_EVENT_UPSTREAM, CountControlEvents, &seen, NULL);
  gst_object_unref(pad);
  gst_object_unref(src);
  fail_unless(gst_element_set_state(pipeline, GST_STATE_PLAYING) != GST_STATE_CHANGE_FAILURE);
  GstBus *bus = gst_element_get_bus(pipeline);
  GstMessage *m = gst_bus_timed_pop_filtered(bus, 30 * GST_SECOND,
                                             GstMessageType(GST_MESSAGE_EOS | GST_MESSAGE_ERROR));
  fail_unless(m != NULL && GST_MESSAGE_TYPE(m) == GST_MESSAGE_EOS);
  gst_message_unref(m);
  gst_object_unref(bus);
  gst_element_set_state(pipeline, GST_STATE_NULL);
  gst_object_unref(pipeline);
  fail_unless_equals_int(int(seen.size()), frames);
  for (int i = 0; i < frames; ++i)
    fail_unless_equals_uint64(seen[i], gst_util_uint64_scale(i, GST_SECOND, 30));
}
GST_END_TEST;

static Suite *divercontrolsink_suite(void) {
  Suite *s = suite_create("divercontrolsink");
  TCase *tc = tcase_create("general");
  suite_add_tcase(s, tc);
  tcase_add_test(tc, test_defaults);
  tcase_add_test(tc, test_json_lines_have_every_field);
  tcase_add_test(tc, test_udp_json_datagrams);
  tcase_add_test(tc, test_udp_mavlink_packets);
  tcase_add_test(tc, test_failsafe_when_the_source_stalls);
  tcase_add_test(tc, test_lost_track_gives_neutral_commands);
  tcase_add_test(tc, test_searching_without_track_is_neutral_not_failsafe);
  tcase_add_test(tc, test_bad_location_is_a_clear_error);
  tcase_add_test(tc, test_unreachable_host_never_blocks);
  tcase_add_test(tc, test_dead_pipe_reader_is_a_warning_and_udp_goes_on);
  tcase_add_test(tc, test_commands_go_upstream);
  tcase_add_test(tc, test_target_id_follows_the_chosen_diver);
  tcase_add_test(tc, test_a_new_followed_track_restarts_the_controller);
  tcase_add_test(tc, test_control_event_parse_rejects_other_events);
  tcase_add_test(tc, test_commands_reach_the_source_through_the_pipeline);
  return s;
}

GST_CHECK_MAIN(divercontrolsink);
