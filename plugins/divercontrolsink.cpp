// divercontrolsink: reads the diver track from each buffer's GstDiverMeta, runs a PID per axis
// on its image-space errors and sends the commands: a JSON line per buffer to `location`, UDP
// datagrams (the JSON record, or MAVLink v2 MANUAL_CONTROL for ArduSub), a `diver-control`
// element message and a `diver-control` upstream event (gstdivercontrol.h), which a source that
// simulates the vehicle applies. A timer thread (not the streaming thread) sends neutral commands
// when no buffer has arrived for `timeout` ms, and the MAVLink HEARTBEAT once a second. The policy
// (stall timeout, lost latch, reopen backoff) is in src/control/failsafe.h and
// reopen_backoff.h; this file holds the threads, the I/O and the GStreamer glue.
//
// Locking: properties under GST_OBJECT_LOCK, copied once per buffer. The outputs (file,
// socket, MAVLink sequence) are shared by the streaming and timer threads under
// Outputs::mutex, which is never held while taking the object lock or posting a message. A
// udp-host name is resolved on a detached thread (control/udp_opener.h) that shares nothing
// with the element but its result, so stop() never waits on DNS.
#include "divercontrolsink.h"

#include <gst/video/video.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstring>
#include <limits>
#include <mutex>
#include <string>
#include <thread>

#include "control/failsafe.h"
#include "control/line_output.h"
#include "control/mavlink_encoder.h"
#include "control/reopen_backoff.h"
#include "control/servo_controller.h"
#include "control/track_record.h"
#include "control/udp_opener.h"
#include "control/udp_sender.h"
#include "diverframe.h"
#include "elementmessage.h"
#include "gstdivercontrol.h"
#include "gstdivermeta.h"

GST_DEBUG_CATEGORY_STATIC(gst_diver_control_sink_debug);
#define GST_CAT_DEFAULT gst_diver_control_sink_debug

namespace {

using Clock = std::chrono::steady_clock;

constexpr gint kDefaultUdpPort = 14660;
constexpr GstDiverControlProtocol kDefaultProtocol = GST_DIVER_CONTROL_PROTOCOL_JSON;
// A ground station's ids, as ArduSub expects its pilot (SYSID_MYGCS defaults to 255;
// 190 is MAV_COMP_ID_MISSIONPLANNER, what QGroundControl uses).
constexpr guint kDefaultSystemId = 255;
constexpr guint kDefaultComponentId = 190;
constexpr guint kDefaultTargetSystem = 1;  // ArduSub's SYSID_THISMAV default
constexpr guint kDefaultTimeout = 500;     // ms
constexpr gboolean kDefaultPostMessages = TRUE;
constexpr gboolean kDefaultUpstreamEvents = TRUE;
constexpr guint kDefaultTargetId = 0;  // the diver the tracker follows

using divertrack::MonotonicNs;
constexpr MonotonicNs kHeartbeatIntervalNs = divertrack::kNsPerSecond;
// The timer wakes at least this often to see property changes and finished lookups.
constexpr MonotonicNs kMaxTimerSleepNs = 100 * divertrack::kNsPerMs;

const divertrack::ServoConfig kDefaultServo;

// What the per-buffer properties set. Read and written under the object lock; copied once per
// buffer and once per timer wake. The strings (location, udp-host) live outside it: they are
// read only in start() and on a reconnect, so a copy never allocates.
struct Settings {
  divertrack::ServoConfig servo;
  GstDiverControlProtocol protocol = kDefaultProtocol;
  guint system_id = kDefaultSystemId;
  guint component_id = kDefaultComponentId;
  guint target_system = kDefaultTargetSystem;
  guint timeout_ms = kDefaultTimeout;
  gboolean post_messages = kDefaultPostMessages;
  gboolean upstream_events = kDefaultUpstreamEvents;
  guint target_id = kDefaultTargetId;
};

// What the caps and the stream create; touched by the streaming thread only.
struct State {
  int width = 0, height = 0;
  double frame_dt = 1.0 / 30.0;  // the caps' frame duration, for buffers without timestamps
  divertrack::ServoController controller;
  divertrack::TrackRecord record;
  divertrack::TrackRecordWriter writer;
  uint64_t frame = 0;  // buffers rendered since start
  divertrack::LostLatch lost_latch;
  unsigned followed_id = 0;  // the track the controller's history belongs to
  std::atomic<bool> reset_pending{false};

  State() {
    record.analysis.gait.reserve(GST_DIVER_META_MAX_GAIT_CANDIDATES);
    record.analysis.blobs.reserve(GST_DIVER_META_MAX_BLOBS);
    record.analysis.tracks.reserve(GST_DIVER_META_MAX_TRACKS);
  }
};

// Shared by the streaming and timer threads, under `mutex`.
struct Outputs {
  std::mutex mutex;
  std::condition_variable cv;
  std::thread timer;
  bool stop = false;

  divertrack::LineOutput file;

  divertrack::UdpSender udp;
  divertrack::ReopenBackoff reopen;
  // Resolves udp-host for the timer thread on a detached thread: stop() never waits on DNS.
  divertrack::UdpOpener opener;
  std::string udp_target;  // host:port, for the log

  divertrack::mavlink::Encoder encoder;
  uint8_t packet[divertrack::mavlink::kMaxPacketLength];
  divertrack::Periodic heartbeat{kHeartbeatIntervalNs};

  divertrack::StallFailsafe stall;
  uint64_t last_frame = 0;
  int width = 0, height = 0;
  divertrack::TrackRecord failsafe_record;
  divertrack::TrackRecordWriter failsafe_writer;
};

}  // namespace

struct _GstDiverControlSink {
  GstBaseSink parent;
  Settings settings;
  gchar *location;
  gchar *udp_host;
  gint udp_port;
  State *state;
  Outputs *outputs;
};

enum {
  PROP_0,
  PROP_LOCATION,
  PROP_UDP_HOST,
  PROP_UDP_PORT,
  PROP_PROTOCOL,
  PROP_MAVLINK_SYSTEM_ID,
  PROP_MAVLINK_COMPONENT_ID,
  PROP_TARGET_SYSTEM,
  PROP_YAW_KP,
  PROP_YAW_KI,
  PROP_YAW_KD,
  PROP_PITCH_KP,
  PROP_PITCH_KI,
  PROP_PITCH_KD,
  PROP_SURGE_KP,
  PROP_SURGE_KI,
  PROP_SURGE_KD,
  PROP_MAX_YAW,
  PROP_MAX_PITCH,
  PROP_MAX_SURGE,
  PROP_DEAD_BAND,
  PROP_TARGET_SIZE,
  PROP_TIMEOUT,
  PROP_POST_MESSAGES,
  PROP_UPSTREAM_EVENTS,
  PROP_TARGET_ID,
};

GType gst_diver_control_protocol_get_type(void) {
  static gsize id = 0;
  static const GEnumValue values[] = {
      {GST_DIVER_CONTROL_PROTOCOL_JSON, "The JSON record of each buffer", "json"},
      {GST_DIVER_CONTROL_PROTOCOL_MAVLINK, "MAVLink v2 MANUAL_CONTROL and HEARTBEAT (ArduSub)",
       "mavlink"},
      {0, nullptr, nullptr}};
  if (g_once_init_enter(&id))
    g_once_init_leave(&id, g_enum_register_static("GstDiverControlProtocol", values));
  return GType(id);
}

#define gst_diver_control_sink_parent_class parent_class
G_DEFINE_TYPE(GstDiverControlSink, gst_diver_control_sink, GST_TYPE_BASE_SINK);
GST_ELEMENT_REGISTER_DEFINE(divercontrolsink, "divercontrolsink", GST_RANK_NONE,
                            GST_TYPE_DIVER_CONTROL_SINK);

// Any raw video, in any memory: the sink reads metadata and the frame size, never pixels.
static GstStaticPadTemplate sink_template = GST_STATIC_PAD_TEMPLATE(
    "sink", GST_PAD_SINK, GST_PAD_ALWAYS,
    GST_STATIC_CAPS("video/x-raw(ANY), width = (int) [ 1, max ], height = (int) [ 1, max ]"));

static double *gain_field(Settings &s, guint prop_id) {
  switch (prop_id) {
    case PROP_YAW_KP:
      return &s.servo.yaw.kp;
    case PROP_YAW_KI:
      return &s.servo.yaw.ki;
    case PROP_YAW_KD:
      return &s.servo.yaw.kd;
    case PROP_PITCH_KP:
      return &s.servo.pitch.kp;
    case PROP_PITCH_KI:
      return &s.servo.pitch.ki;
    case PROP_PITCH_KD:
      return &s.servo.pitch.kd;
    case PROP_SURGE_KP:
      return &s.servo.surge.kp;
    case PROP_SURGE_KI:
      return &s.servo.surge.ki;
    case PROP_SURGE_KD:
      return &s.servo.surge.kd;
    case PROP_MAX_YAW:
      return &s.servo.yaw.max_output;
    case PROP_MAX_PITCH:
      return &s.servo.pitch.max_output;
    case PROP_MAX_SURGE:
      return &s.servo.surge.max_output;
    case PROP_DEAD_BAND:
      return &s.servo.dead_band;
    case PROP_TARGET_SIZE:
      return &s.servo.target_size;
    default:
      return nullptr;
  }
}

static void gst_diver_control_sink_set_property(GObject *object, guint prop_id, const GValue *value,
                                                GParamSpec *pspec) {
  GstDiverControlSink *self = GST_DIVER_CONTROL_SINK(object);
  Settings &s = self->settings;
  GST_OBJECT_LOCK(self);
  if (double *field = gain_field(s, prop_id)) {
    *field = g_value_get_double(value);
    GST_OBJECT_UNLOCK(self);
    return;
  }
  switch (prop_id) {
    case PROP_LOCATION:
      g_free(self->location);
      self->location = g_value_dup_string(value);
      break;
    case PROP_UDP_HOST:
      g_free(self->udp_host);
      self->udp_host = g_value_dup_string(value);
      break;
    case PROP_UDP_PORT:
      self->udp_port = g_value_get_int(value);
      break;
    case PROP_PROTOCOL:
      s.protocol = GstDiverControlProtocol(g_value_get_enum(value));
      break;
    case PROP_MAVLINK_SYSTEM_ID:
      s.system_id = g_value_get_uint(value);
      break;
    case PROP_MAVLINK_COMPONENT_ID:
      s.component_id = g_value_get_uint(value);
      break;
    case PROP_TARGET_SYSTEM:
      s.target_system = g_value_get_uint(value);
      break;
    case PROP_TIMEOUT:
      s.timeout_ms = g_value_get_uint(value);
      break;
    case PROP_POST_MESSAGES:
      s.post_messages = g_value_get_boolean(value);
      break;
    case PROP_UPSTREAM_EVENTS:
      s.upstream_events = g_value_get_boolean(value);
      break;
    case PROP_TARGET_ID:
      s.target_id = g_value_get_uint(value);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK(self);
}

static void gst_diver_control_sink_get_property(GObject *object, guint prop_id, GValue *value,
                                                GParamSpec *pspec) {
  GstDiverControlSink *self = GST_DIVER_CONTROL_SINK(object);
  Settings &s = self->settings;
  GST_OBJECT_LOCK(self);
  if (const double *field = gain_field(s, prop_id)) {
    g_value_set_double(value, *field);
    GST_OBJECT_UNLOCK(self);
    return;
  }
  switch (prop_id) {
    case PROP_LOCATION:
      g_value_set_string(value, self->location);
      break;
    case PROP_UDP_HOST:
      g_value_set_string(value, self->udp_host);
      break;
    case PROP_UDP_PORT:
      g_value_set_int(value, self->udp_port);
      break;
    case PROP_PROTOCOL:
      g_value_set_enum(value, s.protocol);
      break;
    case PROP_MAVLINK_SYSTEM_ID:
      g_value_set_uint(value, s.system_id);
      break;
    case PROP_MAVLINK_COMPONENT_ID:
      g_value_set_uint(value, s.component_id);
      break;
    case PROP_TARGET_SYSTEM:
      g_value_set_uint(value, s.target_system);
      break;
    case PROP_TIMEOUT:
      g_value_set_uint(value, s.timeout_ms);
      break;
    case PROP_POST_MESSAGES:
      g_value_set_boolean(value, s.post_messages);
      break;
    case PROP_UPSTREAM_EVENTS:
      g_value_set_boolean(value, s.upstream_events);
      break;
    case PROP_TARGET_ID:
      g_value_set_uint(value, s.target_id);
      break;
    default:
      G_OBJECT_WARN_INVALID_PROPERTY_ID(object, prop_id, pspec);
      break;
  }
  GST_OBJECT_UNLOCK(self);
}

static Settings copy_settings(GstDiverControlSink *self) {
  GST_OBJECT_LOCK(self);
  const Settings s = self->settings;
  GST_OBJECT_UNLOCK(self);
  return s;
}

static MonotonicNs monotonic_now() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
      .count();
}

/* ---- outputs (called with Outputs::mutex held) ---- */

static void send_datagram(GstDiverControlSink *self, Outputs *o, const void *data, size_t size) {
  if (!o->udp.is_open())
    return;
  const int err = o->udp.Send(data, size);
  if (err == 0) {
    if (const unsigned errors = o->reopen.OnSendSucceeded())
      GST_INFO_OBJECT(self, "UDP sends work again after %u errors", errors);
    return;
  }
  // After enough of them the timer thread re-resolves and reopens.
  if (o->reopen.OnSendFailed(monotonic_now()))
    GST_WARNING_OBJECT(self, "UDP send failed: %s (%" G_GUINT64_FORMAT " failed sends so far)",
                       g_strerror(err), o->reopen.total_errors());
}

// The command of one record on the network: the record itself (json) or MANUAL_CONTROL.
static void send_command(GstDiverControlSink *self, Outputs *o, const Settings &s,
                         const std::string &line, const divertrack::RecordCommand &cmd) {
  if (!o->udp.is_open())
    return;
  if (s.protocol == GST_DIVER_CONTROL_PROTOCOL_MAVLINK) {
    o->encoder.SetIds(uint8_t(s.system_id), uint8_t(s.component_id));
    const divertrack::mavlink::ManualControl mc =
        cmd.valid ? divertrack::mavlink::ArduSubManualControl(cmd.yaw, cmd.pitch, cmd.surge,
                                                              uint8_t(s.target_system))
                  : divertrack::mavlink::ArduSubManualControl(0, 0, 0, uint8_t(s.target_system));
    const size_t n = o->encoder.EncodeManualControl(mc, o->packet);
    send_datagram(self, o, o->packet, n);
  } else {
    send_datagram(self, o, line.data(), line.size() - 1);  // without the newline
  }
}

static void send_heartbeat(GstDiverControlSink *self, Outputs *o, const Settings &s) {
  o->encoder.SetIds(uint8_t(s.system_id), uint8_t(s.component_id));
  const size_t n = o->encoder.EncodeHeartbeat(divertrack::mavlink::Heartbeat(), o->packet);
  send_datagram(self, o, o->packet, n);
}

// A neutral record with no buffer behind it (failsafe timeout, end of stream).
static const std::string &neutral_line(Outputs *o, const char *failsafe) {
  divertrack::TrackRecord &r = o->failsafe_record;
  r.frame = o->last_frame;
  r.has_pts = false;
  r.width = o->width;
  r.height = o->height;
  r.analysis.Clear();
  r.command = divertrack::RecordCommand();
  r.failsafe = failsafe;
  return o->failsafe_writer.Write(r);
}

/* ---- messages (posted with no lock held) ---- */

static GstClockTime current_running_time(GstDiverControlSink *self) {
  GstClockTime running_time = GST_CLOCK_TIME_NONE;
  if (GstClock *clock = gst_element_get_clock(GST_ELEMENT(self))) {
    const GstClockTime now = gst_clock_get_time(clock);
    const GstClockTime base = gst_element_get_base_time(GST_ELEMENT(self));
    if (GST_CLOCK_TIME_IS_VALID(now) && now >= base)
      running_time = now - base;
    gst_object_unref(clock);
  }
  return running_time;
}

// With a buffer: its times on the sink's segment; without (timer thread): the running time
// now, when there is a clock.
static GstStructure *message_structure(GstDiverControlSink *self, const char *name,
                                       GstBuffer *buf) {
  if (buf)
    return DivertrackMessageStructure(name, &GST_BASE_SINK(self)->segment, buf);
  return gst_structure_new(name, "timestamp", G_TYPE_UINT64, GST_CLOCK_TIME_NONE, "stream-time",
                           G_TYPE_UINT64, GST_CLOCK_TIME_NONE, "running-time", G_TYPE_UINT64,
                           current_running_time(self), "duration", G_TYPE_UINT64,
                           GST_CLOCK_TIME_NONE, nullptr);
}

static void post_control(GstDiverControlSink *self, GstBuffer *buf, uint64_t frame,
                         const divertrack::RecordCommand &cmd, const char *state,
                         const char *failsafe) {
  GstStructure *st = message_structure(self, "diver-control", buf);
  gst_structure_set(st, "frame", G_TYPE_UINT64, guint64(frame), "yaw", G_TYPE_DOUBLE, cmd.yaw,
                    "pitch", G_TYPE_DOUBLE, cmd.pitch, "surge", G_TYPE_DOUBLE, cmd.surge, "valid",
                    G_TYPE_BOOLEAN, gboolean(cmd.valid), "state", G_TYPE_STRING,
                    state ? state : "none", "failsafe", G_TYPE_STRING, failsafe ? failsafe : "none",
                    nullptr);
  gst_element_post_message(GST_ELEMENT(self), gst_message_new_element(GST_OBJECT(self), st));
}

static void post_failsafe(GstDiverControlSink *self, GstBuffer *buf, uint64_t frame,
                          const char *reason, bool active) {
  GstStructure *st = message_structure(self, "diver-failsafe", buf);
  gst_structure_set(st, "frame", G_TYPE_UINT64, guint64(frame), "reason", G_TYPE_STRING, reason,
                    "active", G_TYPE_BOOLEAN, gboolean(active), nullptr);
  gst_element_post_message(GST_ELEMENT(self), gst_message_new_element(GST_OBJECT(self), st));
}

// The command upstream, to a source that simulates the vehicle (elements in between forward
// custom upstream events; a source that does not know it ignores it). Never under a lock of
// ours: upstream elements handle it in this thread.
static void send_upstream(GstDiverControlSink *self, const divertrack::RecordCommand &cmd,
                          GstClockTime pts) {
  gst_pad_push_event(GST_BASE_SINK_PAD(self),
                     gst_diver_control_event_new(cmd.yaw, cmd.pitch, cmd.surge, cmd.valid, pts));
}

static void report_write_failure(GstDiverControlSink *self, int err) {
  // Copied under the lock: set_property may replace the string from another thread.
  GST_OBJECT_LOCK(self);
  gchar *location = g_strdup(self->location);
  GST_OBJECT_UNLOCK(self);
  GST_ELEMENT_WARNING(self, RESOURCE, WRITE, ("Could not write the JSON-lines track"),
                      ("%s: %s; nothing more is written there, commands are still sent", location,
                       g_strerror(err)));
  g_free(location);
}

/* ---- timer thread ---- */

static void timer_loop(GstDiverControlSink *self) {
  Outputs *o = self->outputs;
  std::unique_lock<std::mutex> lk(o->mutex);
  while (!o->stop) {
    const bool start_open = !o->opener.busy() && o->reopen.Due(monotonic_now());
    lk.unlock();

    Settings s;
    std::string host;
    int port = 0;
    GST_OBJECT_LOCK(self);
    s = self->settings;
    if (start_open) {
      host = self->udp_host ? self->udp_host : "";
      port = self->udp_port;
    }
    GST_OBJECT_UNLOCK(self);

    lk.lock();
    if (o->stop)
      break;
    const MonotonicNs now = monotonic_now();
    bool warn_resolve = false, timeout_entered = false;
    int write_error = 0;
    uint64_t frame = o->last_frame;
    std::string resolve_error;
    // The lookup may block on DNS: it runs detached, and its result is picked up here.
    if (start_open && !o->opener.Start(host, port) && o->reopen.OnAttempt(now, false)) {
      warn_resolve = true;
      resolve_error = "no thread to resolve " + host;
    }
    divertrack::UdpSender opened;
    if (o->opener.Take(&opened)) {
      if (opened.is_open()) {
        o->udp = std::move(opened);
        o->reopen.OnAttempt(now, true);
        GST_INFO_OBJECT(self, "UDP output to %s open", o->udp_target.c_str());
      } else {
        GST_WARNING_OBJECT(self, "UDP output: %s; retrying", opened.error().c_str());
        if (o->reopen.OnAttempt(now, false)) {
          warn_resolve = true;
          resolve_error = opened.error();
        }
      }
    }

    switch (o->stall.Poll(now, s.timeout_ms)) {
      case divertrack::StallFailsafe::Action::kEnter: {
        timeout_entered = true;
        const std::string &line = neutral_line(o, "timeout");
        write_error = o->file.Write(line.data(), line.size());
        send_command(self, o, s, line, o->failsafe_record.command);
        break;
      }
      case divertrack::StallFailsafe::Action::kRepeat: {
        const std::string &line = neutral_line(o, "timeout");
        send_command(self, o, s, line, o->failsafe_record.command);
        break;
      }
      case divertrack::StallFailsafe::Action::kNone:
        break;
    }

    const bool mavlink = s.protocol == GST_DIVER_CONTROL_PROTOCOL_MAVLINK;
    if (mavlink && o->udp.is_open() && o->heartbeat.Fire(now))
      send_heartbeat(self, o, s);

    if (warn_resolve || timeout_entered || write_error) {
      lk.unlock();
      if (warn_resolve)
        GST_ELEMENT_WARNING(
            self, RESOURCE, NOT_FOUND, ("Cannot send to udp-host"),
            ("%s; retrying, at most %d s apart", resolve_error.c_str(),
             int(divertrack::ReopenBackoff::kMaxDelayNs / divertrack::kNsPerSecond)));
      if (write_error)
        report_write_failure(self, write_error);
      if (timeout_entered) {
        GST_WARNING_OBJECT(self, "no buffer for %u ms: failsafe, sending neutral commands",
                           s.timeout_ms);
        post_failsafe(self, nullptr, frame, "timeout", true);
        if (s.post_messages)
          post_control(self, nullptr, frame, divertrack::RecordCommand(), nullptr, "timeout");
        if (s.upstream_events)
          send_upstream(self, divertrack::RecordCommand(), GST_CLOCK_TIME_NONE);
      }
      lk.lock();
      continue;
    }

    MonotonicNs wake = o->stall.NextDeadline(now + kMaxTimerSleepNs, s.timeout_ms);
    if (mavlink && o->udp.is_open())
      wake = std::min(wake, o->heartbeat.next());
    if (!o->opener.busy())  // while a lookup runs, its result is polled every kMaxTimerSleepNs
      wake = o->reopen.NextDeadline(wake);
    const Clock::time_point wake_time{
        std::chrono::duration_cast<Clock::duration>(std::chrono::nanoseconds(wake))};
    o->cv.wait_until(lk, wake_time, [o] { return o->stop; });
  }
}

/* ---- GstBaseSink ---- */

static gboolean gst_diver_control_sink_start(GstBaseSink *bsink) {
  GstDiverControlSink *self = GST_DIVER_CONTROL_SINK(bsink);
  Outputs *o = self->outputs;
  State *st = self->state;

  GST_OBJECT_LOCK(self);
  const std::string location = self->location ? self->location : "";
  const std::string host = self->udp_host ? self->udp_host : "";
  const int port = self->udp_port;
  const Settings s = self->settings;
  GST_OBJECT_UNLOCK(self);

  FILE *file = nullptr;
  bool owned = false;
  if (location == "-") {
    file = stdout;
  } else if (!location.empty()) {
    file = std::fopen(location.c_str(), "w");
    if (!file) {
      GST_ELEMENT_ERROR(self, RESOURCE, OPEN_WRITE,
                        ("Could not open file \"%s\" for writing.", location.c_str()),
                        GST_ERROR_SYSTEM);
      return FALSE;
    }
    owned = true;
  }

  // Numeric addresses open now; names are resolved by the timer thread, which may block.
  divertrack::UdpSender udp;
  bool resolve_later = false;
  if (!host.empty() && !udp.Open(host, port, true))
    resolve_later = true;
  if (host.empty() && s.protocol == GST_DIVER_CONTROL_PROTOCOL_MAVLINK)
    GST_ELEMENT_WARNING(self, RESOURCE, SETTINGS, ("No MAVLink output"),
                        ("protocol=mavlink needs udp-host (and udp-port) to send anything"));

  st->width = st->height = 0;
  st->frame = 0;
  st->lost_latch.Forget();
  st->controller.Reset();
  st->reset_pending = false;

  {
    std::lock_guard<std::mutex> lock(o->mutex);
    const MonotonicNs now = monotonic_now();
    o->stop = false;
    o->file.Attach(file, owned);
    o->udp = std::move(udp);
    o->reopen.Reset(now, resolve_later);
    o->udp_target = host + ":" + std::to_string(port);
    o->encoder = divertrack::mavlink::Encoder(uint8_t(s.system_id), uint8_t(s.component_id));
    o->heartbeat.Start(now);
    o->stall.Reset();
    o->last_frame = 0;
    o->width = o->height = 0;
  }
  o->timer = std::thread(timer_loop, self);
  GST_DEBUG_OBJECT(self, "started: location '%s', udp %s:%d", location.c_str(), host.c_str(), port);
  return TRUE;
}

static gboolean gst_diver_control_sink_stop(GstBaseSink *bsink) {
  GstDiverControlSink *self = GST_DIVER_CONTROL_SINK(bsink);
  Outputs *o = self->outputs;
  {
    std::lock_guard<std::mutex> lock(o->mutex);
    o->stop = true;
  }
  o->cv.notify_all();
  if (o->timer.joinable())
    o->timer.join();
  o->opener.Abandon();  // a lookup still running finishes on its own, into nothing

  const Settings s = copy_settings(self);
  std::lock_guard<std::mutex> lock(o->mutex);
  // Leave the vehicle with a neutral command rather than the last one.
  if (o->udp.is_open() && o->stall.armed() && s.protocol == GST_DIVER_CONTROL_PROTOCOL_MAVLINK) {
    const std::string &line = neutral_line(o, "stopped");
    send_command(self, o, s, line, o->failsafe_record.command);
  }
  o->udp.Close();
  o->file.Close();
  o->stall.Disarm();
  return TRUE;
}

static gboolean gst_diver_control_sink_set_caps(GstBaseSink *bsink, GstCaps *caps) {
  GstDiverControlSink *self = GST_DIVER_CONTROL_SINK(bsink);
  const GstStructure *s = gst_caps_get_structure(caps, 0);
  gint width = 0, height = 0, fps_n = 0, fps_d = 1;
  if (!gst_structure_get_int(s, "width", &width) || !gst_structure_get_int(s, "height", &height)) {
    GST_ERROR_OBJECT(self, "caps without width/height: %" GST_PTR_FORMAT, caps);
    return FALSE;
  }
  State *st = self->state;
  st->width = width;
  st->height = height;
  double dt = 1.0 / 30.0;
  if (gst_structure_get_fraction(s, "framerate", &fps_n, &fps_d) && fps_n > 0 && fps_d > 0)
    dt = double(fps_d) / fps_n;
  st->frame_dt = dt;
  GST_DEBUG_OBJECT(self, "caps %" GST_PTR_FORMAT, caps);
  return TRUE;
}

static gboolean gst_diver_control_sink_event(GstBaseSink *bsink, GstEvent *event) {
  GstDiverControlSink *self = GST_DIVER_CONTROL_SINK(bsink);
  switch (GST_EVENT_TYPE(event)) {
    case GST_EVENT_FLUSH_STOP:
    case GST_EVENT_STREAM_START:
      self->state->reset_pending = true;
      break;
    case GST_EVENT_EOS: {
      // The stream ended on purpose: one neutral command, then no timeout failsafe.
      const Settings s = copy_settings(self);
      Outputs *o = self->outputs;
      std::lock_guard<std::mutex> lock(o->mutex);
      o->stall.Disarm();
      const std::string &line = neutral_line(o, "eos");
      send_command(self, o, s, line, o->failsafe_record.command);
      break;
    }
    default:
      break;
  }
  return GST_BASE_SINK_CLASS(parent_class)->event(bsink, event);
}

// Fills the record's buffer-dependent fields from the meta; returns the track, if any.
static GstFlowReturn gst_diver_control_sink_render(GstBaseSink *bsink, GstBuffer *buf) {
  GstDiverControlSink *self = GST_DIVER_CONTROL_SINK(bsink);
  State *st = self->state;
  Outputs *o = self->outputs;
  Settings s = copy_settings(self);
  s.servo.fallback_dt = st->frame_dt;
  const MonotonicNs now = monotonic_now();

  bool resumed;
  {
    std::lock_guard<std::mutex> lock(o->mutex);
    resumed = o->stall.OnBuffer(now);
  }
  const GstClockTime pts = GST_BUFFER_PTS(buf);
  if (st->reset_pending.exchange(false) || resumed || GST_BUFFER_IS_DISCONT(buf)) {
    st->controller.Reset();
    if (!resumed)
      st->lost_latch.Forget();
  }

  divertrack::TrackRecord &r = st->record;
  divertrack::FillRecord(buf, st->frame, st->width, st->height, &r);
  divertrack::FollowDiver(s.target_id, &r.analysis);
  const divertrack::DiverFrame &found = r.analysis;
  const bool following = r.has_diver() && st->width > 0 && st->height > 0;
  const divertrack::LostLatch::Change lost_change = st->lost_latch.Update(
      following, found.has_track && found.track.state == divertrack::TrackState::kLost);
  divertrack::ServoCommand cmd;
  if (following && found.track.id != st->followed_id) {
    // Another diver (target-id changed) or a new track: the PID's history is not this one's.
    st->controller.Reset();
    st->followed_id = found.track.id;
  }
  if (following) {
    divertrack::ServoTarget target;
    target.cx = found.track.cx;
    target.cy = found.track.cy;
    target.box_width = found.track.box.width;
    target.box_height = found.track.box.height;
    target.width = st->width;
    target.height = st->height;
    const double t = GST_CLOCK_TIME_IS_VALID(pts) ? double(pts) / GST_SECOND
                                                  : std::numeric_limits<double>::quiet_NaN();
    cmd = st->controller.Update(target, t, s.servo);
  } else {
    // No diver (no track section, searching, lost): neutral, and forget the loop's history.
    cmd = st->controller.Neutral();
    if (st->lost_latch.latched())
      r.failsafe = "lost";
  }
  r.command.yaw = cmd.yaw;
  r.command.pitch = cmd.pitch;
  r.command.surge = cmd.surge;
  r.command.valid = cmd.valid;
  const std::string &line = st->writer.Write(r);

  int write_error;
  {
    std::lock_guard<std::mutex> lock(o->mutex);
    o->last_frame = r.frame;
    o->width = st->width;
    o->height = st->height;
    write_error = o->file.Write(line.data(), line.size());
    send_command(self, o, s, line, r.command);
  }
  st->frame++;

  if (write_error)
    report_write_failure(self, write_error);
  if (resumed) {
    GST_INFO_OBJECT(self, "buffers again: failsafe cleared");
    post_failsafe(self, buf, r.frame, "timeout", false);
  }
  if (lost_change == divertrack::LostLatch::Change::kEntered) {
    GST_WARNING_OBJECT(self, "diver track lost: sending neutral commands");
    post_failsafe(self, buf, r.frame, "lost", true);
  } else if (lost_change == divertrack::LostLatch::Change::kCleared) {
    GST_INFO_OBJECT(self, "diver re-acquired: commands valid again");
    post_failsafe(self, buf, r.frame, "lost", false);
  }
  if (s.post_messages)
    post_control(self, buf, r.frame, r.command, r.state(), r.failsafe);
  if (s.upstream_events)
    send_upstream(self, r.command, pts);
  return GST_FLOW_OK;
}

static void gst_diver_control_sink_finalize(GObject *object) {
  GstDiverControlSink *self = GST_DIVER_CONTROL_SINK(object);
  g_free(self->location);
  g_free(self->udp_host);
  delete self->state;
  delete self->outputs;
  self->settings.~Settings();
  G_OBJECT_CLASS(parent_class)->finalize(object);
}

static void install_double(GObjectClass *klass, guint id, const char *name, const char *nick,
                           const char *blurb, double min, double max, double def) {
  const auto flags =
      GParamFlags(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING);
  g_object_class_install_property(klass, id,
                                  g_param_spec_double(name, nick, blurb, min, max, def, flags));
}

static void gst_diver_control_sink_class_init(GstDiverControlSinkClass *klass) {
  GObjectClass *gobject_class = G_OBJECT_CLASS(klass);
  GstElementClass *element_class = GST_ELEMENT_CLASS(klass);
  GstBaseSinkClass *sink_class = GST_BASE_SINK_CLASS(klass);

  gobject_class->set_property = gst_diver_control_sink_set_property;
  gobject_class->get_property = gst_diver_control_sink_get_property;
  gobject_class->finalize = gst_diver_control_sink_finalize;

  const auto ready =
      GParamFlags(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_READY);
  const auto playing =
      GParamFlags(G_PARAM_READWRITE | G_PARAM_STATIC_STRINGS | GST_PARAM_MUTABLE_PLAYING);
  g_object_class_install_property(
      gobject_class, PROP_LOCATION,
      g_param_spec_string("location", "Location",
                          "File to write one JSON line per buffer to ('-' for stdout; unset: "
                          "none). Each line is flushed.",
                          nullptr, ready));
  g_object_class_install_property(
      gobject_class, PROP_UDP_HOST,
      g_param_spec_string("udp-host", "UDP host",
                          "Host (name or address) to send a datagram per buffer to (unset: "
                          "no UDP)",
                          nullptr, ready));
  g_object_class_install_property(gobject_class, PROP_UDP_PORT,
                                  g_param_spec_int("udp-port", "UDP port", "UDP port on udp-host",
                                                   1, 65535, kDefaultUdpPort, ready));
  g_object_class_install_property(
      gobject_class, PROP_PROTOCOL,
      g_param_spec_enum("protocol", "Protocol", "What the UDP datagrams carry",
                        GST_TYPE_DIVER_CONTROL_PROTOCOL, kDefaultProtocol, playing));
  g_object_class_install_property(
      gobject_class, PROP_MAVLINK_SYSTEM_ID,
      g_param_spec_uint("mavlink-system-id", "MAVLink system id",
                        "Our own MAVLink system id (ArduSub accepts its pilot as SYSID_MYGCS, "
                        "255 by default)",
                        1, 255, kDefaultSystemId, playing));
  g_object_class_install_property(
      gobject_class, PROP_MAVLINK_COMPONENT_ID,
      g_param_spec_uint("mavlink-component-id", "MAVLink component id",
                        "Our own MAVLink component id (190: MAV_COMP_ID_MISSIONPLANNER)", 1, 255,
                        kDefaultComponentId, playing));
  g_object_class_install_property(
      gobject_class, PROP_TARGET_SYSTEM,
      g_param_spec_uint("target-system", "Target system",
                        "System id of the vehicle that MANUAL_CONTROL targets (SYSID_THISMAV)", 0,
                        255, kDefaultTargetSystem, playing));

  const divertrack::ServoConfig &d = kDefaultServo;
  install_double(gobject_class, PROP_YAW_KP, "yaw-kp", "Yaw Kp", "Yaw proportional gain", 0.0,
                 100.0, d.yaw.kp);
  install_double(gobject_class, PROP_YAW_KI, "yaw-ki", "Yaw Ki", "Yaw integral gain, per second",
                 0.0, 100.0, d.yaw.ki);
  install_double(gobject_class, PROP_YAW_KD, "yaw-kd", "Yaw Kd", "Yaw derivative gain, seconds",
                 0.0, 100.0, d.yaw.kd);
  install_double(gobject_class, PROP_PITCH_KP, "pitch-kp", "Pitch Kp",
                 "Pitch (vertical) proportional gain", 0.0, 100.0, d.pitch.kp);
  install_double(gobject_class, PROP_PITCH_KI, "pitch-ki", "Pitch Ki",
                 "Pitch (vertical) integral gain, per second", 0.0, 100.0, d.pitch.ki);
  install_double(gobject_class, PROP_PITCH_KD, "pitch-kd", "Pitch Kd",
                 "Pitch (vertical) derivative gain, seconds", 0.0, 100.0, d.pitch.kd);
  install_double(gobject_class, PROP_SURGE_KP, "surge-kp", "Surge Kp",
                 "Surge (range) proportional gain", 0.0, 100.0, d.surge.kp);
  install_double(gobject_class, PROP_SURGE_KI, "surge-ki", "Surge Ki",
                 "Surge (range) integral gain, per second", 0.0, 100.0, d.surge.ki);
  install_double(gobject_class, PROP_SURGE_KD, "surge-kd", "Surge Kd",
                 "Surge (range) derivative gain, seconds", 0.0, 100.0, d.surge.kd);
  install_double(gobject_class, PROP_MAX_YAW, "max-yaw", "Maximum yaw",
                 "Limit of the yaw command (0..1)", 0.0, 1.0, d.yaw.max_output);
  install_double(gobject_class, PROP_MAX_PITCH, "max-pitch", "Maximum pitch",
                 "Limit of the pitch command (0..1)", 0.0, 1.0, d.pitch.max_output);
  install_double(gobject_class, PROP_MAX_SURGE, "max-surge", "Maximum surge",
                 "Limit of the surge command, forward and back (0..1)", 0.0, 1.0,
                 d.surge.max_output);
  install_double(gobject_class, PROP_DEAD_BAND, "dead-band", "Dead band",
                 "Normalised errors below this are treated as zero", 0.0, 0.5, d.dead_band);
  install_double(gobject_class, PROP_TARGET_SIZE, "target-size", "Target size",
                 "Range setpoint: the diver's apparent size sqrt(box area / frame area)", 0.01, 1.0,
                 d.target_size);
  g_object_class_install_property(
      gobject_class, PROP_TIMEOUT,
      g_param_spec_uint("timeout", "Timeout",
                        "Failsafe: send neutral commands when no buffer has arrived for this "
                        "many ms (0: never)",
                        0, 600000, kDefaultTimeout, playing));
  g_object_class_install_property(
      gobject_class, PROP_POST_MESSAGES,
      g_param_spec_boolean("post-messages", "Post messages",
                           "Post a 'diver-control' element message per command",
                           kDefaultPostMessages, playing));
  g_object_class_install_property(
      gobject_class, PROP_UPSTREAM_EVENTS,
      g_param_spec_boolean(
          "upstream-events", "Upstream events",
          "Send each command upstream as a custom 'diver-control' event (yaw, pitch, surge, "
          "valid, pts) for a source that simulates the vehicle (divertestsrc); other sources "
          "ignore it",
          kDefaultUpstreamEvents, playing));
  g_object_class_install_property(
      gobject_class, PROP_TARGET_ID,
      g_param_spec_uint("target-id", "Target id",
                        "The track id of the diver to follow, among the divers diverfuse tracks "
                        "(the record's 'divers'); while that diver is not tracked, neutral "
                        "commands, never another diver's. 0: the diver diverfuse follows",
                        0, G_MAXUINT, kDefaultTargetId, playing));

  gst_element_class_set_static_metadata(
      element_class, "Diver control sink", "Sink/Analyzer",
      "Turns the diver track into visual-servo commands: JSON lines, UDP, MAVLink "
      "MANUAL_CONTROL for ArduSub, with a failsafe",
      "gst-divertrack developers");
  gst_element_class_add_static_pad_template(element_class, &sink_template);

  sink_class->start = GST_DEBUG_FUNCPTR(gst_diver_control_sink_start);
  sink_class->stop = GST_DEBUG_FUNCPTR(gst_diver_control_sink_stop);
  sink_class->set_caps = GST_DEBUG_FUNCPTR(gst_diver_control_sink_set_caps);
  sink_class->event = GST_DEBUG_FUNCPTR(gst_diver_control_sink_event);
  sink_class->render = GST_DEBUG_FUNCPTR(gst_diver_control_sink_render);

  gst_type_mark_as_plugin_api(GST_TYPE_DIVER_CONTROL_PROTOCOL, GstPluginAPIFlags(0));
  GST_DEBUG_CATEGORY_INIT(gst_diver_control_sink_debug, "divercontrolsink", 0,
                          "Diver control sink");
}

static void gst_diver_control_sink_init(GstDiverControlSink *self) {
  new (&self->settings) Settings();
  self->location = nullptr;
  self->udp_host = nullptr;
  self->udp_port = kDefaultUdpPort;
  self->state = new State();
  self->outputs = new Outputs();
  GstBaseSink *bsink = GST_BASE_SINK(self);
  // A control loop wants the newest command now, not at the buffer's presentation time.
  gst_base_sink_set_sync(bsink, FALSE);
  // Holding the last frame would keep a video buffer out of its pool for nothing.
  gst_base_sink_set_last_sample_enabled(bsink, FALSE);
}
