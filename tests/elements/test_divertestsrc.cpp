// divertestsrc through GstHarness: caps negotiation per format, default fixation,
// num-buffers, timestamps, truth meta on every buffer, determinism, properties and scenarios.
#include <arpa/inet.h>
#include <gst/check/gstcheck.h>
#include <gst/check/gstharness.h>
#include <gst/video/video.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "gstdivermeta.h"
#include "loopback_udp.h"
#include "run_pipeline.h"

namespace {

// A harness around "divertestsrc <properties>" whose sink pad accepts `caps`.
GstHarness *NewSource(const char *launch, const char *caps) {
  GstHarness *h = gst_harness_new_parse(launch);
  gst_harness_set_sink_caps_str(h, caps);
  gst_harness_play(h);
  return h;
}

std::vector<guint8> Bytes(GstBuffer *buf) {
  GstMapInfo map;
  fail_unless(gst_buffer_map(buf, &map, GST_MAP_READ));
  std::vector<guint8> v(map.data, map.data + map.size);
  gst_buffer_unmap(buf, &map);
  return v;
}

// A free UDP port on 127.0.0.1 (bound, read, released: another process could take it in
// between, which a test run on one machine does not see).
int FreeUdpPort() {
  int port = 0;
  const int fd = divertrack_test::BindLoopbackUdp(&port);
  fail_unless(fd >= 0);
  close(fd);
  return port;
}

// Another process that sends `first` once, then `datagram` every 5 ms, to 127.0.0.1:port.
pid_t StartSender(int port, const std::string &first, const std::string &datagram) {
  const pid_t child = fork();
  fail_unless(child >= 0);
  if (child == 0) {
    const int fd = socket(AF_INET, SOCK_DGRAM, 0);
    const sockaddr_in a = divertrack_test::LoopbackAddress(port);
    if (!first.empty())
      sendto(fd, first.data(), first.size(), 0, reinterpret_cast<const sockaddr *>(&a), sizeof(a));
    for (int i = 0; i < 2000; ++i) {  // at most 10 s; the test kills it sooner
      sendto(fd, datagram.data(), datagram.size(), 0, reinterpret_cast<const sockaddr *>(&a),
             sizeof(a));
      usleep(5000);
    }
    _exit(0);
  }
  return child;
}

GstPadProbeReturn CollectCentre(GstPad *, GstPadProbeInfo *info, gpointer user_data) {
  auto *centres = static_cast<std::vector<double> *>(user_data);
  const GstDiverMeta *m = gst_buffer_get_diver_meta(GST_PAD_PROBE_INFO_BUFFER(info));
  const GstDiverTruth *t = m ? gst_diver_meta_get_truth(m) : NULL;
  centres->push_back(t && t->visible ? t->diver.x + 0.5 * t->diver.w : -1.0);
  return GST_PAD_PROBE_OK;
}

}  // namespace

GST_START_TEST(test_default_caps_are_720x480_i420_ntsc_rate) {
  GstHarness *h = gst_harness_new("divertestsrc");
  gst_harness_set_sink_caps_str(h, "video/x-raw");
  gst_harness_play(h);
  GstBuffer *buf = gst_harness_pull(h);
  fail_unless(buf != NULL);
  GstCaps *caps = gst_pad_get_current_caps(h->sinkpad);
  GstVideoInfo info;
  fail_unless(gst_video_info_from_caps(&info, caps));
  fail_unless_equals_int(GST_VIDEO_INFO_WIDTH(&info), 720);
  fail_unless_equals_int(GST_VIDEO_INFO_HEIGHT(&info), 480);
  fail_unless_equals_int(GST_VIDEO_INFO_FPS_N(&info), 30000);
  fail_unless_equals_int(GST_VIDEO_INFO_FPS_D(&info), 1001);
  fail_unless_equals_string(gst_video_format_to_string(GST_VIDEO_INFO_FORMAT(&info)), "I420");
  fail_unless(gst_buffer_get_size(buf) >= GST_VIDEO_INFO_SIZE(&info));
  gst_caps_unref(caps);
  gst_buffer_unref(buf);
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_every_format_negotiates_with_truth) {
  const char *formats[] = {"I420", "NV12", "YV12", "RGB",  "BGR",
                           "RGBx", "BGRx", "xRGB", "xBGR", "GRAY8"};
  for (const char *format : formats) {
    GstHarness *h = gst_harness_new("divertestsrc");
    const std::string caps =
        std::string("video/x-raw,format=") + format + ",width=161,height=97,framerate=25/1";
    gst_harness_set_sink_caps_str(h, caps.c_str());
    gst_harness_play(h);
    GstBuffer *buf = gst_harness_pull(h);
    fail_unless(buf != NULL, "%s", format);
    GstCaps *cur = gst_pad_get_current_caps(h->sinkpad);
    GstVideoInfo info;
    fail_unless(gst_video_info_from_caps(&info, cur));
    fail_unless_equals_string(gst_video_format_to_string(GST_VIDEO_INFO_FORMAT(&info)), format);
    fail_unless_equals_int(GST_VIDEO_INFO_WIDTH(&info), 161);
    GstDiverMeta *meta = gst_buffer_get_diver_meta(buf);
    fail_unless(meta != NULL, "%s", format);
    fail_unless(gst_diver_meta_has_section(meta, GST_DIVER_META_SECTION_TRUTH));
    // The picture is not blank: some variation in the first plane.
    GstVideoFrame frame;
    fail_unless(gst_video_frame_map(&frame, &info, buf, GST_MAP_READ));
    const guint8 *p = static_cast<const guint8 *>(GST_VIDEO_FRAME_PLANE_DATA(&frame, 0));
    const int stride = GST_VIDEO_FRAME_PLANE_STRIDE(&frame, 0);
    int lo = 255, hi = 0;
    for (int y = 0; y < 97; ++y)
      for (int x = 0; x < 161; ++x) {
        lo = MIN(lo, p[y * stride + x]);
        hi = MAX(hi, p[y * stride + x]);
      }
    fail_unless(hi - lo > 20, "%s: flat picture %d..%d", format, lo, hi);
    gst_video_frame_unmap(&frame);
    gst_caps_unref(cur);
    gst_buffer_unref(buf);
    gst_harness_teardown(h);
  }
}
GST_END_TEST;

GST_START_TEST(test_num_buffers_timestamps_and_truth) {
  GstHarness *h = NewSource("divertestsrc num-buffers=12",
                            "video/x-raw,width=320,height=240,framerate=30000/1001");
  const GstClockTime frame_ns = gst_util_uint64_scale(GST_SECOND, 1001, 30000);
  for (int i = 0; i < 12; ++i) {
    GstBuffer *buf = gst_harness_pull(h);
    fail_unless(buf != NULL);
    fail_unless_equals_uint64(GST_BUFFER_PTS(buf),
                              gst_util_uint64_scale(i, GST_SECOND * 1001, 30000));
    fail_unless(GST_BUFFER_DURATION(buf) == frame_ns || GST_BUFFER_DURATION(buf) == frame_ns + 1);
    fail_unless_equals_uint64(GST_BUFFER_OFFSET(buf), i);
    GstDiverMeta *meta = gst_buffer_get_diver_meta(buf);
    fail_unless(meta != NULL);
    const GstDiverTruth *t = gst_diver_meta_get_truth(meta);
    fail_unless(t != NULL);
    fail_unless(t->visible);
    fail_unless(t->diver.w > 0 && t->diver.h > 0);
    fail_unless(t->diver.x >= 0 && t->diver.x + t->diver.w <= 320);
    fail_unless(t->diver.y >= 0 && t->diver.y + t->diver.h <= 240);
    fail_unless(t->fins.x >= t->diver.x && t->fins.x + t->fins.w <= t->diver.x + t->diver.w);
    gst_buffer_unref(buf);
  }
  // Then EOS.
  GstEvent *ev;
  gboolean eos = FALSE;
  while (!eos && (ev = gst_harness_pull_event(h)) != NULL) {
    eos = GST_EVENT_TYPE(ev) == GST_EVENT_EOS;
    gst_event_unref(ev);
  }
  fail_unless(eos);
  fail_unless_equals_int(gst_harness_buffers_in_queue(h), 0);
  gst_harness_teardown(h);
}
GST_END_TEST;

// The truth's poses: the fixed camera where it started, the diver on the route ahead of it
// (route=true holds station for 8 s, then swims off north), the depth from the scene's.
GST_START_TEST(test_truth_carries_the_world_poses) {
  GstHarness *h = NewSource("divertestsrc route=true depth=12 distance=3.5 num-buffers=400",
                            "video/x-raw,width=160,height=120,framerate=30/1");
  double first_north = 0.0, last_north = 0.0;
  for (int i = 0; i < 400; ++i) {
    GstBuffer *buf = gst_harness_pull(h);
    fail_unless(buf != NULL);
    const GstDiverTruth *t = gst_diver_meta_get_truth(gst_buffer_get_diver_meta(buf));
    fail_unless(t != NULL && t->has_poses);
    fail_if(t->vehicle);
    fail_unless(t->camera.x == 0.0 && t->camera.y == 0.0 && t->camera.heading == 0.0);
    fail_unless_equals_float(t->camera.depth, 12.0);
    fail_unless(std::fabs(t->diver_pose.x) < 0.5);
    fail_unless(t->diver_pose.depth > 12.3 && t->diver_pose.depth < 13.3);
    fail_unless(std::fabs(t->distance - t->diver_pose.y) < 1e-9);  // straight ahead, unturned
    if (i == 0)
      first_north = t->diver_pose.y;
    last_north = t->diver_pose.y;
    gst_buffer_unref(buf);
  }
  fail_unless(std::fabs(first_north - 3.5) < 0.05);
  fail_unless(last_north > first_north + 1.5, "%f -> %f", first_north, last_north);
  gst_harness_teardown(h);
}
GST_END_TEST;

// The loop's k (command-delay): in a file-based run exactly vehicle-latency, the source waiting
// for each frame's command; live, vehicle-latency and the frames the pipeline's own latency
// adds (at least one: the sink computes on a frame the source has already passed).
GST_START_TEST(test_vehicle_measures_the_command_delay) {
  auto delay = [](const std::string &source) {
    GstElement *pipeline = divertrack_test::Launch(
        "divertestsrc name=src vehicle=true num-buffers=30 " + source +
            " ! video/x-raw,width=160,height=120,framerate=30/1 ! queue ! divercontrolsink",
        "divertestsrc");
    fail_unless(pipeline != NULL);
    GstElement *src = gst_bin_get_by_name(GST_BIN(pipeline), "src");
    gint before = 0, k = -1;
    g_object_get(src, "command-delay", &before, NULL);
    fail_unless_equals_int(before, -1);
    fail_unless(gst_element_set_state(pipeline, GST_STATE_PLAYING) != GST_STATE_CHANGE_FAILURE);
    GstBus *bus = gst_element_get_bus(pipeline);
    GstMessage *msg = gst_bus_timed_pop_filtered(
        bus, 60 * GST_SECOND, GstMessageType(GST_MESSAGE_EOS | GST_MESSAGE_ERROR));
    fail_unless(msg != NULL && GST_MESSAGE_TYPE(msg) == GST_MESSAGE_EOS);
    gst_message_unref(msg);
    gst_object_unref(bus);
    g_object_get(src, "command-delay", &k, NULL);
    gst_element_set_state(pipeline, GST_STATE_NULL);
    gst_object_unref(src);
    gst_object_unref(pipeline);
    return k;
  };
  fail_unless_equals_int(delay(""), 3);
  fail_unless_equals_int(delay("vehicle-latency=6"), 6);
  const gint live = delay("is-live=true vehicle-latency=2");
  fail_unless(live >= 3 && live <= 2 + 30, "live k %d", live);
}
GST_END_TEST;

// With a buddy the truth carries the second diver too: in view beside the first at the start,
// its pose 1.2 m to one side; without one, none.
GST_START_TEST(test_truth_carries_the_buddy) {
  for (int buddy = 0; buddy < 2; ++buddy) {
    GstHarness *h = NewSource(buddy ? "divertestsrc route=true buddy=true num-buffers=2"
                                    : "divertestsrc route=true num-buffers=2",
                              "video/x-raw,width=320,height=240,framerate=30/1");
    GstBuffer *buf = gst_harness_pull(h);
    fail_unless(buf != NULL);
    const GstDiverTruth *t = gst_diver_meta_get_truth(gst_buffer_get_diver_meta(buf));
    fail_unless(t != NULL);
    fail_unless_equals_int(t->has_buddy, buddy);
    if (buddy) {
      fail_unless(t->buddy_visible);
      fail_unless(t->buddy.w > 0 && t->buddy.h > 0);
      const double apart =
          std::hypot(t->buddy_pose.x - t->diver_pose.x, t->buddy_pose.y - t->diver_pose.y);
      fail_unless(apart > 1.0 && apart < 1.5, "%f m apart", apart);
      // Side by side in the image: their centres apart by more than half a diver's width.
      const double dx = (t->buddy.x + 0.5 * t->buddy.w) - (t->diver.x + 0.5 * t->diver.w);
      fail_unless(std::fabs(dx) > 0.5 * t->diver.w, "%f px", dx);
    } else {
      fail_if(t->buddy_visible);
    }
    gst_buffer_unref(buf);
    gst_harness_teardown(h);
  }
}
GST_END_TEST;

GST_START_TEST(test_same_seed_same_frames) {
  const char *launch = "divertestsrc seed=%u scenario=reef";
  std::vector<std::vector<guint8>> runs[3];
  const guint seeds[3] = {5, 5, 6};
  for (int r = 0; r < 3; ++r) {
    gchar *l = g_strdup_printf(launch, seeds[r]);
    GstHarness *h = NewSource(l, "video/x-raw,format=I420,width=160,height=120");
    g_free(l);
    for (int i = 0; i < 3; ++i) {
      GstBuffer *buf = gst_harness_pull(h);
      runs[r].push_back(Bytes(buf));
      gst_buffer_unref(buf);
    }
    gst_harness_teardown(h);
  }
  fail_unless(runs[0] == runs[1]);
  fail_unless(runs[0] != runs[2]);
  fail_unless(runs[0][0] != runs[0][1]);  // the scene moves
}
GST_END_TEST;

GST_START_TEST(test_empty_scenario_has_no_diver) {
  GstHarness *h =
      NewSource("divertestsrc scenario=empty num-buffers=5", "video/x-raw,width=160,height=120");
  for (int i = 0; i < 5; ++i) {
    GstBuffer *buf = gst_harness_pull(h);
    const GstDiverTruth *t = gst_diver_meta_get_truth(gst_buffer_get_diver_meta(buf));
    fail_unless(t != NULL);
    fail_if(t->visible);
    fail_if(t->kicking);
    fail_unless_equals_int(t->diver.w, 0);
    gst_buffer_unref(buf);
  }
  gst_harness_teardown(h);
}
GST_END_TEST;

GST_START_TEST(test_scenario_loads_bundle_and_later_properties_override) {
  GstElement *e = gst_element_factory_make("divertestsrc", NULL);
  fail_unless(e != NULL);
  gboolean coral, plant, fish, diver, surge;
  gint scenario;
  g_object_get(e, "coral", &coral, "diver", &diver, "scenario", &scenario, NULL);
  fail_if(coral);
  fail_unless(diver);
  fail_unless_equals_int(scenario, 0);

  gst_util_set_object_arg(G_OBJECT(e), "scenario", "reef");
  g_object_get(e, "coral", &coral, "plant", &plant, NULL);
  fail_unless(coral && plant);
  g_object_set(e, "plant", FALSE, NULL);
  g_object_get(e, "plant", &plant, "coral", &coral, NULL);
  fail_unless(!plant && coral);

  gst_util_set_object_arg(G_OBJECT(e), "scenario", "empty");
  g_object_get(e, "diver", &diver, "surge", &surge, "fish", &fish, NULL);
  fail_unless(!diver && surge && fish);

  // Every scenario nick is registered.
  GEnumClass *klass = G_ENUM_CLASS(g_type_class_ref(
      G_PARAM_SPEC_VALUE_TYPE(g_object_class_find_property(G_OBJECT_GET_CLASS(e), "scenario"))));
  const char *nicks[] = {"open-water", "pool",         "reef",     "surge",      "glide", "lateral",
                         "exit",       "caustic-pool", "near-hue", "reef-empty", "empty"};
  for (const char *n : nicks)
    fail_unless(g_enum_get_value_by_nick(klass, n) != NULL, "%s", n);
  fail_unless_equals_int(klass->n_values, 11);
  g_type_class_unref(klass);
  gst_object_unref(e);
}
GST_END_TEST;

// The scenarios of the new conditions load them; the fin colour is loaded only by those whose
// condition it is, and a later property still overrides.
GST_START_TEST(test_condition_scenarios_load_their_conditions) {
  GstElement *e = gst_element_factory_make("divertestsrc", NULL);
  gint fin, style, plant_color, fish_color;
  gboolean shimmer, kelp, diver, coral;
  gst_util_set_object_arg(G_OBJECT(e), "fin-color", "orange");
  gst_util_set_object_arg(G_OBJECT(e), "scenario", "caustic-pool");
  g_object_get(e, "fin-color", &fin, "caustic-style", &style, "shimmer", &shimmer, NULL);
  fail_unless_equals_int(fin, 5);    // navy
  fail_unless_equals_int(style, 1);  // sharp
  fail_unless(shimmer);
  gst_util_set_object_arg(G_OBJECT(e), "fin-color", "yellow");
  gst_util_set_object_arg(G_OBJECT(e), "scenario", "reef-empty");
  g_object_get(e, "fin-color", &fin, "kelp", &kelp, "diver", &diver, "coral", &coral, "plant-color",
               &plant_color, "fish-color", &fish_color, "shimmer", &shimmer, NULL);
  fail_unless_equals_int(fin, 0);  // reef-empty leaves the fin colour
  fail_unless(kelp && !diver && coral && !shimmer);
  fail_unless_equals_int(plant_color, 1);  // fin
  fail_unless_equals_int(fish_color, 1);   // yellow
  gst_util_set_object_arg(G_OBJECT(e), "scenario", "open-water");
  g_object_get(e, "kelp", &kelp, "caustic-style", &style, "plant-color", &plant_color, "fish-color",
               &fish_color, NULL);
  fail_unless(!kelp);
  fail_unless_equals_int(style, 0);
  fail_unless_equals_int(plant_color, 0);
  fail_unless_equals_int(fish_color, 0);
  gst_object_unref(e);
}
GST_END_TEST;

GST_START_TEST(test_properties_round_trip) {
  GstElement *e = gst_element_factory_make("divertestsrc", NULL);
  g_object_set(e, "seed", 1234u, "kick-frequency", 1.7, "kick-jitter", 0.2, "distance", 6.0,
               "distance-swing", 2.0, "depth", 20.0, "turbidity", 0.8, "plant-frequency", 1.1,
               "surge-frequency", 0.5, "lateral", TRUE, "turning", TRUE, "glide", TRUE, "exit",
               TRUE, "coral", TRUE, "plant", TRUE, "fish", FALSE, "surge", TRUE, "flicker", TRUE,
               "snow", FALSE, "caustics", FALSE, "noise", FALSE, "blocking", TRUE, "is-live", TRUE,
               NULL);
  gst_util_set_object_arg(G_OBJECT(e), "fin-color", "orange");
  gst_util_set_object_arg(G_OBJECT(e), "backdrop", "pool");
  g_object_set(e, "shimmer", TRUE, "kelp", TRUE, NULL);
  gst_util_set_object_arg(G_OBJECT(e), "caustic-style", "sharp");
  gst_util_set_object_arg(G_OBJECT(e), "plant-color", "fin");
  gst_util_set_object_arg(G_OBJECT(e), "fish-color", "yellow");
  gboolean shimmer, kelp;
  gint style, plant_color, fish_color;
  g_object_get(e, "shimmer", &shimmer, "kelp", &kelp, "caustic-style", &style, "plant-color",
               &plant_color, "fish-color", &fish_color, NULL);
  fail_unless(shimmer && kelp);
  fail_unless_equals_int(style, 1);
  fail_unless_equals_int(plant_color, 1);
  fail_unless_equals_int(fish_color, 1);
  guint seed;
  gdouble kf, kj, dist, swing, depth, tur, pf, sf;
  gboolean lat, turn, glide, exit_, coral, plant, fish, surge, flicker, snow, caus, noise, blk,
      live;
  gint fin, backdrop;
  g_object_get(e, "seed", &seed, "kick-frequency", &kf, "kick-jitter", &kj, "distance", &dist,
               "distance-swing", &swing, "depth", &depth, "turbidity", &tur, "plant-frequency", &pf,
               "surge-frequency", &sf, "lateral", &lat, "turning", &turn, "glide", &glide, "exit",
               &exit_, "coral", &coral, "plant", &plant, "fish", &fish, "surge", &surge, "flicker",
               &flicker, "snow", &snow, "caustics", &caus, "noise", &noise, "blocking", &blk,
               "is-live", &live, "fin-color", &fin, "backdrop", &backdrop, NULL);
  fail_unless_equals_int(seed, 1234);
  fail_unless_equals_float(kf, 1.7);
  fail_unless_equals_float(kj, 0.2);
  fail_unless_equals_float(dist, 6.0);
  fail_unless_equals_float(swing, 2.0);
  fail_unless_equals_float(depth, 20.0);
  fail_unless_equals_float(tur, 0.8);
  fail_unless_equals_float(pf, 1.1);
  fail_unless_equals_float(sf, 0.5);
  fail_unless(lat && turn && glide && exit_ && coral && plant && !fish && surge && flicker);
  fail_unless(!snow && !caus && !noise && blk && live);
  fail_unless_equals_int(fin, 1);       // orange
  fail_unless_equals_int(backdrop, 1);  // pool
  // Defaults: kick frequency inside the paper's 1-2 Hz band.
  GstElement *d = gst_element_factory_make("divertestsrc", NULL);
  g_object_get(d, "kick-frequency", &kf, "is-live", &live, NULL);
  fail_unless(kf >= 1.0 && kf <= 2.0);
  fail_if(live);
  gst_object_unref(d);
  gst_object_unref(e);
}
GST_END_TEST;

GST_START_TEST(test_properties_change_the_picture) {
  GstHarness *h = NewSource("divertestsrc name=src", "video/x-raw,format=RGB,width=160,height=120");
  GstBuffer *a = gst_harness_pull(h);
  GstElement *src = gst_bin_get_by_name(GST_BIN(h->element), "src");
  if (!src)
    src = GST_ELEMENT(gst_object_ref(h->element));
  gst_util_set_object_arg(G_OBJECT(src), "fin-color", "blue");
  g_object_set(src, "noise", FALSE, NULL);
  GstBuffer *b = gst_harness_pull(h);
  fail_unless(Bytes(a) != Bytes(b));
  gst_object_unref(src);
  gst_buffer_unref(a);
  gst_buffer_unref(b);
  gst_harness_teardown(h);
}
GST_END_TEST;

// Each new switch changes what is rendered where it applies (frame for frame: same index).
GST_START_TEST(test_condition_properties_change_the_picture) {
  struct Case {
    const char *base, *change;
  } cases[] = {
      {"scenario=pool noise=false", "caustic-style=sharp"},
      {"scenario=caustic-pool noise=false", "shimmer=false"},
      {"scenario=reef noise=false", "kelp=true"},
      {"scenario=reef noise=false", "plant-color=fin"},
  };
  for (const Case &c : cases) {
    std::vector<guint8> frames[2];
    for (int i = 0; i < 2; ++i) {
      const std::string launch = std::string("divertestsrc num-buffers=1 ") + c.base +
                                 (i ? std::string(" ") + c.change : std::string());
      GstHarness *h = NewSource(launch.c_str(), "video/x-raw,format=RGB,width=320,height=240");
      GstBuffer *b = gst_harness_pull(h);
      frames[i] = Bytes(b);
      gst_buffer_unref(b);
      gst_harness_teardown(h);
    }
    fail_unless(frames[0] != frames[1], "%s: %s changes nothing", c.base, c.change);
  }
}
GST_END_TEST;

GST_START_TEST(test_live_source_reports_latency) {
  GstHarness *h = gst_harness_new_parse("divertestsrc is-live=true");
  gst_harness_set_sink_caps_str(h, "video/x-raw,width=160,height=120,framerate=25/1");
  gst_harness_play(h);
  // The harness runs on a test clock: a live source waits for it to reach each frame.
  fail_unless(gst_harness_crank_single_clock_wait(h));
  GstBuffer *buf = gst_harness_pull(h);
  fail_unless(buf != NULL);
  gst_buffer_unref(buf);
  GstQuery *q = gst_query_new_latency();
  fail_unless(gst_pad_peer_query(h->sinkpad, q));
  gboolean live;
  GstClockTime min, max;
  gst_query_parse_latency(q, &live, &min, &max);
  fail_unless(live);
  fail_unless_equals_uint64(min, GST_SECOND / 25);
  gst_query_unref(q);
  gst_harness_teardown(h);
}
GST_END_TEST;

// vehicle=true without a control sink: every frame is still rendered (from the vehicle, which
// stays where it started), and the source warns once that no command comes. The closed loop
// itself is tests/pipeline/test_closed_loop.cpp (too slow for valgrind's element run).
GST_START_TEST(test_vehicle_without_commands_warns_once) {
  GstElement *pipeline = gst_parse_launch(
      "divertestsrc vehicle=true vehicle-yaw=10 command-timeout=20 num-buffers=12 "
      "! video/x-raw,width=160,height=120,framerate=30/1 ! fakesink",
      NULL);
  fail_unless(pipeline != NULL);
  std::vector<std::string> warnings;
  fail_unless(divertrack_test::PlayToEosKeepingWarnings(pipeline, "divertestsrc", 600 * GST_SECOND,
                                                        &warnings));
  gst_object_unref(pipeline);
  fail_unless_equals_int(int(warnings.size()), 1);
  fail_unless(warnings[0].find("No vehicle commands") != std::string::npos, "%s",
              warnings[0].c_str());
}
GST_END_TEST;

// Commands from another process on 127.0.0.1 (command-port): a controller turning right at
// full rate turns the vehicle, and the diver leaves the middle of the view to the left; a
// datagram that is no command is one warning and is dropped.
GST_START_TEST(test_vehicle_takes_commands_from_another_process) {
  auto run = [](bool send) {
    const int port = FreeUdpPort();
    gchar *desc = g_strdup_printf(
        "divertestsrc vehicle=true command-port=%d num-buffers=45 "
        "! video/x-raw,width=160,height=120,framerate=30/1 ! fakesink name=sink",
        port);
    GstElement *pipeline = gst_parse_launch(desc, NULL);
    g_free(desc);
    fail_unless(pipeline != NULL);
    std::vector<double> centres;
    GstElement *sink = gst_bin_get_by_name(GST_BIN(pipeline), "sink");
    GstPad *pad = gst_element_get_static_pad(sink, "sink");
    gst_pad_add_probe(pad, GST_PAD_PROBE_TYPE_BUFFER, CollectCentre, &centres, NULL);
    gst_object_unref(pad);
    gst_object_unref(sink);
    // Listening from READY to PAUSED: the controller starts once the port is open.
    fail_unless(gst_element_set_state(pipeline, GST_STATE_PAUSED) != GST_STATE_CHANGE_FAILURE);
    const pid_t sender =
        send ? StartSender(port, "not a command", "{\"yaw\": 1, \"pitch\": 0, \"surge\": 0}") : -1;
    g_usleep(100000);
    std::vector<std::string> warnings;
    const bool ok = divertrack_test::PlayToEosKeepingWarnings(pipeline, "divertestsrc",
                                                              600 * GST_SECOND, &warnings);
    gst_object_unref(pipeline);
    if (sender > 0) {
      kill(sender, SIGKILL);
      waitpid(sender, NULL, 0);
    }
    fail_unless(ok);
    fail_unless_equals_int(int(centres.size()), 45);
    return std::make_pair(centres, warnings);
  };
  const auto [turned, warnings] = run(true);
  fail_unless(turned.front() > 60 && turned.front() < 100, "starts near the middle (%.0f)",
              turned.front());
  // 1.5 s at up to 45 deg/s: the diver is far left, or out of view.
  fail_unless(turned.back() < turned.front() - 30, "the vehicle did not turn (%.0f -> %.0f)",
              turned.front(), turned.back());
  fail_unless_equals_int(int(warnings.size()), 1);
  fail_unless(warnings[0].find("no command") != std::string::npos, "%s", warnings[0].c_str());

  const auto [still, none] = run(false);
  fail_unless(std::fabs(still.back() - still.front()) < 5, "moved without commands");
  fail_unless(none.empty());

  // A port that cannot be had is a clear error when the stream starts.
  GstElement *busy = gst_parse_launch(
      "divertestsrc vehicle=true command-address=localhost command-port=1 ! fakesink", NULL);
  fail_unless(gst_element_set_state(busy, GST_STATE_PAUSED) == GST_STATE_CHANGE_FAILURE);
  gst_element_set_state(busy, GST_STATE_NULL);
  gst_object_unref(busy);
}
GST_END_TEST;

static Suite *divertestsrc_suite(void) {
  Suite *s = suite_create("divertestsrc");
  TCase *tc = tcase_create("general");
  tcase_set_timeout(tc, 300);
  suite_add_tcase(s, tc);
  tcase_add_test(tc, test_default_caps_are_720x480_i420_ntsc_rate);
  tcase_add_test(tc, test_every_format_negotiates_with_truth);
  tcase_add_test(tc, test_num_buffers_timestamps_and_truth);
  tcase_add_test(tc, test_same_seed_same_frames);
  tcase_add_test(tc, test_empty_scenario_has_no_diver);
  tcase_add_test(tc, test_scenario_loads_bundle_and_later_properties_override);
  tcase_add_test(tc, test_condition_scenarios_load_their_conditions);
  tcase_add_test(tc, test_properties_round_trip);
  tcase_add_test(tc, test_condition_properties_change_the_picture);
  tcase_add_test(tc, test_properties_change_the_picture);
  tcase_add_test(tc, test_live_source_reports_latency);
  tcase_add_test(tc, test_vehicle_without_commands_warns_once);
  tcase_add_test(tc, test_vehicle_takes_commands_from_another_process);
  tcase_add_test(tc, test_truth_carries_the_world_poses);
  tcase_add_test(tc, test_truth_carries_the_buddy);
  tcase_add_test(tc, test_vehicle_measures_the_command_delay);
  return s;
}

GST_CHECK_MAIN(divertestsrc);
