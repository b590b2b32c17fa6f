#include "frame_set.h"

#include <gst/app/gstappsink.h>

#include <cstdio>
#include <cstdlib>

#include "gstdivermeta.h"

namespace compare {

FrameSeries::~FrameSeries() {
  for (Stored &s : frames_) {
    gst_video_frame_unmap(&s.mapped);
    gst_buffer_unref(s.buffer);
  }
}

void FrameSeries::Append(GstBuffer *buffer) {
  Stored s{buffer, {}};
  if (!gst_video_frame_map(&s.mapped, &info_, buffer, GST_MAP_READ)) {
    std::fprintf(stderr, "bench_compare: cannot map a stored frame\n");
    std::exit(2);
  }
  frames_.push_back(s);
}

cv::Mat FrameSeries::Mat(int i) const {
  const GstVideoFrame *f = frame(i);
  return cv::Mat(GST_VIDEO_FRAME_HEIGHT(f), GST_VIDEO_FRAME_WIDTH(f), CV_8UC3,
                 GST_VIDEO_FRAME_PLANE_DATA(f, 0), size_t(GST_VIDEO_FRAME_PLANE_STRIDE(f, 0)));
}

std::string FrameSet::label() const {
  return source + " " + std::to_string(width) + "x" + std::to_string(height);
}

namespace {

// A copy of the frame's pixels into a fresh buffer converted to `info`'s format: no metas,
// nothing shared with the decoder's pool.
GstBuffer *ConvertedCopy(GstVideoConverter *converter, const GstVideoFrame *in,
                         const GstVideoInfo &info) {
  GstBuffer *out = gst_buffer_new_allocate(nullptr, GST_VIDEO_INFO_SIZE(&info), nullptr);
  GstVideoFrame dst;
  gst_video_frame_map(&dst, &info, out, GST_MAP_WRITE);
  if (converter)
    gst_video_converter_frame(converter, in, &dst);
  else
    gst_video_frame_copy(&dst, in);
  gst_video_frame_unmap(&dst);
  return out;
}

// Runs `launch` (ending in an appsink named sink, I420 at the set's size) and stores what it
// gives. Returns the truth meta of the first frame through *first_truth when there is one.
// `location`, when not empty, is set on the element named file.
bool Fill(const std::string &launch, const std::string &location, bool packed_copies, FrameSet *set,
          GstDiverTruth *first_truth) {
  GError *error = nullptr;
  GstElement *pipeline = gst_parse_launch(launch.c_str(), &error);
  // A missing element still gives a pipeline (the part that parsed) along with the error.
  if (!pipeline || error) {
    std::fprintf(stderr, "bench_compare: cannot build '%s': %s\n", launch.c_str(),
                 error ? error->message : "?");
    g_clear_error(&error);
    if (pipeline)
      gst_object_unref(pipeline);
    return false;
  }
  if (!location.empty()) {
    GstElement *file = gst_bin_get_by_name(GST_BIN(pipeline), "file");
    g_object_set(file, "location", location.c_str(), nullptr);
    gst_object_unref(file);
  }
  GstElement *sink = gst_bin_get_by_name(GST_BIN(pipeline), "sink");
  gst_element_set_state(pipeline, GST_STATE_PLAYING);
  GstVideoConverter *to_rgb = nullptr, *to_bgr = nullptr;
  bool have_truth = false;
  while (GstSample *sample = gst_app_sink_pull_sample(GST_APP_SINK(sink))) {
    GstVideoInfo info;
    gst_video_info_from_caps(&info, gst_sample_get_caps(sample));
    GstBuffer *buffer = gst_sample_get_buffer(sample);
    if (set->i420.empty()) {
      set->i420.SetInfo(info);
      set->fps = info.fps_n > 0 ? double(info.fps_n) / info.fps_d : 30.0;
      if (packed_copies) {
        GstVideoInfo rgb, bgr;
        gst_video_info_set_format(&rgb, GST_VIDEO_FORMAT_RGB, info.width, info.height);
        gst_video_info_set_format(&bgr, GST_VIDEO_FORMAT_BGR, info.width, info.height);
        rgb.fps_n = bgr.fps_n = info.fps_n;
        rgb.fps_d = bgr.fps_d = info.fps_d;
        set->rgb.SetInfo(rgb);
        set->bgr.SetInfo(bgr);
        to_rgb = gst_video_converter_new(&info, &rgb, nullptr);
        to_bgr = gst_video_converter_new(&info, &bgr, nullptr);
      }
    }
    if (!have_truth) {
      GstDiverMeta *meta = gst_buffer_get_diver_meta(buffer);
      if (meta && gst_diver_meta_has_section(meta, GST_DIVER_META_SECTION_TRUTH)) {
        *first_truth = *gst_diver_meta_get_truth(meta);
        have_truth = true;
      }
    }
    GstVideoFrame in;
    gst_video_frame_map(&in, &info, buffer, GST_MAP_READ);
    set->i420.Append(ConvertedCopy(nullptr, &in, set->i420.info()));
    if (packed_copies) {
      set->rgb.Append(ConvertedCopy(to_rgb, &in, set->rgb.info()));
      set->bgr.Append(ConvertedCopy(to_bgr, &in, set->bgr.info()));
    }
    gst_video_frame_unmap(&in);
    gst_sample_unref(sample);
  }
  if (to_rgb)
    gst_video_converter_free(to_rgb);
  if (to_bgr)
    gst_video_converter_free(to_bgr);
  GstBus *bus = gst_element_get_bus(pipeline);
  GstMessage *err = gst_bus_pop_filtered(bus, GST_MESSAGE_ERROR);
  if (err) {
    GError *e = nullptr;
    gst_message_parse_error(err, &e, nullptr);
    std::fprintf(stderr, "bench_compare: '%s': %s\n", launch.c_str(), e->message);
    g_clear_error(&e);
    gst_message_unref(err);
  }
  gst_object_unref(bus);
  gst_element_set_state(pipeline, GST_STATE_NULL);
  gst_object_unref(sink);
  gst_object_unref(pipeline);
  return err == nullptr && !set->i420.empty();
}

std::string SinkCaps(int width, int height) {
  return "video/x-raw,format=I420,width=" + std::to_string(width) +
         ",height=" + std::to_string(height) + ",pixel-aspect-ratio=1/1";
}

}  // namespace

std::unique_ptr<FrameSet> LoadTestSource(int width, int height, int frames, bool packed_copies) {
  auto set = std::make_unique<FrameSet>();
  set->source = "divertestsrc";
  set->width = width;
  set->height = height;
  const std::string launch = "divertestsrc num-buffers=" + std::to_string(frames) + " ! " +
                             SinkCaps(width, height) + ",framerate=30/1 ! appsink name=sink " +
                             "sync=false";
  GstDiverTruth truth = {};
  if (!Fill(launch, "", packed_copies, set.get(), &truth))
    return nullptr;
  set->init_box = cv::Rect(truth.diver.x, truth.diver.y, truth.diver.w, truth.diver.h) &
                  cv::Rect(0, 0, width, height);
  return set;
}

std::unique_ptr<FrameSet> LoadVideoFile(const std::string &path, int width, int height, int frames,
                                        const cv::Rect2d &init_box, bool packed_copies) {
  auto set = std::make_unique<FrameSet>();
  set->source = path.substr(path.find_last_of('/') + 1);
  set->width = width;
  set->height = height;
  const std::string launch =
      "filesrc name=file ! decodebin ! videoconvert ! videoscale ! " + SinkCaps(width, height) +
      " ! identity eos-after=" + std::to_string(frames) + " ! appsink name=sink sync=false";
  GstDiverTruth unused;
  if (!Fill(launch, path, packed_copies, set.get(), &unused))
    return nullptr;
  set->init_box = cv::Rect(int(init_box.x * width), int(init_box.y * height),
                           int(init_box.width * width), int(init_box.height * height));
  return set;
}

}  // namespace compare
