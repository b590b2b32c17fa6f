#include "pipeline_run.h"

#include <gst/app/gstappsrc.h>
#include <gst/video/video.h>

#include <cstdio>
#include <cstdlib>

#include "gstdivermeta.h"

namespace compare {

PipelineRun::PipelineRun(const FrameSeries &frames, double fps, const std::string &elements,
                         unsigned expected_sections)
    : frames_(frames), fps_(fps), expected_sections_(expected_sections) {
  GstCaps *caps = gst_video_info_to_caps(&frames.info());
  gchar *caps_str = gst_caps_to_string(caps);
  gst_caps_unref(caps);
  launch_ = std::string("appsrc name=src is-live=false format=time block=true max-bytes=0 ") +
            "max-buffers=8 caps=\"" + caps_str + "\" ! " +
            (elements.empty() ? "" : elements + " ! ") +
            "fakesink name=sink sync=false enable-last-sample=false";
  g_free(caps_str);
  GError *error = nullptr;
  pipeline_ = gst_parse_launch(launch_.c_str(), &error);
  if (!pipeline_) {
    std::fprintf(stderr, "bench_compare: cannot build '%s': %s\n", launch_.c_str(),
                 error ? error->message : "?");
    std::exit(2);
  }
  src_ = gst_bin_get_by_name(GST_BIN(pipeline_), "src");
  GstElement *sink = gst_bin_get_by_name(GST_BIN(pipeline_), "sink");
  GstPad *pad = gst_element_get_static_pad(sink, "sink");
  gst_pad_add_probe(pad, GST_PAD_PROBE_TYPE_BUFFER, OnSinkBuffer, this, nullptr);
  gst_object_unref(pad);
  gst_object_unref(sink);
  GstBus *bus = gst_element_get_bus(pipeline_);
  gst_bus_set_sync_handler(bus, OnBusMessage, this, nullptr);
  gst_object_unref(bus);
  if (gst_element_set_state(pipeline_, GST_STATE_PLAYING) == GST_STATE_CHANGE_FAILURE) {
    std::fprintf(stderr, "bench_compare: '%s' does not start\n", launch_.c_str());
    std::exit(2);
  }
}

PipelineRun::~PipelineRun() {
  gst_element_set_state(pipeline_, GST_STATE_NULL);
  GstBus *bus = gst_element_get_bus(pipeline_);
  gst_bus_set_sync_handler(bus, nullptr, nullptr, nullptr);
  gst_object_unref(bus);
  gst_object_unref(src_);
  gst_object_unref(pipeline_);
}

// The application's side of the bus, at no cost: element messages (one per analyser per
// frame) are dropped as they are posted, so none pile up; errors end the run; EOS is queued.
GstBusSyncReply PipelineRun::OnBusMessage(GstBus *, GstMessage *message, gpointer data) {
  auto *self = static_cast<PipelineRun *>(data);
  const GstMessageType type = GST_MESSAGE_TYPE(message);
  if (type == GST_MESSAGE_EOS)
    return GST_BUS_PASS;  // for Finish
  if (type == GST_MESSAGE_ERROR || type == GST_MESSAGE_WARNING) {
    GError *e = nullptr;
    gchar *debug = nullptr;
    if (type == GST_MESSAGE_ERROR)
      gst_message_parse_error(message, &e, &debug);
    else
      gst_message_parse_warning(message, &e, &debug);
    std::fprintf(stderr, "bench_compare: '%s': %s (%s)\n", self->launch_.c_str(), e->message,
                 debug ? debug : "");
    g_clear_error(&e);
    g_free(debug);
    // The pusher may be blocked in appsrc's full queue for good and no measurement is left
    // to save: stop here.
    if (type == GST_MESSAGE_ERROR) {
      std::fflush(nullptr);
      std::_Exit(2);
    }
  }
  gst_message_unref(message);
  return GST_BUS_DROP;
}

GstPadProbeReturn PipelineRun::OnSinkBuffer(GstPad *, GstPadProbeInfo *info, gpointer data) {
  auto *self = static_cast<PipelineRun *>(data);
  GstBuffer *buffer = GST_PAD_PROBE_INFO_BUFFER(info);
  const long index = self->arrived_.load(std::memory_order_relaxed);
  if (self->kept_ && index >= self->keep_from_)
    self->kept_->Append(gst_buffer_ref(buffer));
  if (self->arrivals_ && size_t(index) < self->arrivals_->size())
    (*self->arrivals_)[size_t(index)] = std::chrono::steady_clock::now();
  if (self->expected_sections_ && index >= self->expect_from_.load(std::memory_order_relaxed)) {
    GstDiverMeta *meta = gst_buffer_get_diver_meta(buffer);
    if (!meta || (meta->sections & self->expected_sections_) != self->expected_sections_)
      self->incomplete_.fetch_add(1, std::memory_order_relaxed);
  }
  // Sequentially consistent with Drain's store of wake_at_ and load of arrived_: one of the
  // two sides always sees the other, so no wake-up is lost.
  self->arrived_.store(index + 1);
  if (index + 1 == self->wake_at_.load()) {
    std::lock_guard<std::mutex> lock(self->mutex_);
    self->arrived_cv_.notify_all();
  }
  return GST_PAD_PROBE_OK;
}

void PipelineRun::Push(long count) {
  const int n = frames_.size();
  for (long i = 0; i < count; ++i, ++pushed_) {
    GstBuffer *buffer = gst_buffer_copy(frames_.buffer(int(pushed_ % n)));
    GST_BUFFER_PTS(buffer) = GstClockTime(double(pushed_) * GST_SECOND / fps_);
    GST_BUFFER_DURATION(buffer) = GstClockTime(GST_SECOND / fps_);
    if (gst_app_src_push_buffer(GST_APP_SRC(src_), buffer) != GST_FLOW_OK) {
      std::fprintf(stderr, "bench_compare: '%s' refused frame %ld\n", launch_.c_str(), pushed_);
      std::exit(2);
    }
  }
}

void PipelineRun::Drain() {
  std::unique_lock<std::mutex> lock(mutex_);
  wake_at_.store(pushed_);
  arrived_cv_.wait(lock, [&] { return arrived_.load() >= pushed_; });
}

Cost PipelineRun::Timed(long count) {
  const Stopwatch watch;
  Push(count);
  Drain();
  return watch.PerFrame(count);
}

void PipelineRun::Finish() {
  gst_app_src_end_of_stream(GST_APP_SRC(src_));
  GstBus *bus = gst_element_get_bus(pipeline_);
  GstMessage *msg = gst_bus_timed_pop_filtered(bus, 60 * GST_SECOND, GST_MESSAGE_EOS);
  gst_object_unref(bus);
  const bool eos = msg != nullptr;
  if (msg)
    gst_message_unref(msg);
  if (!eos || arrived_ != pushed_ || incomplete_ > 0) {
    std::fprintf(stderr,
                 "bench_compare: '%s': %ld frames pushed, %ld arrived, %ld without the expected "
                 "meta%s\n",
                 launch_.c_str(), pushed_, arrived_.load(), incomplete_.load(),
                 eos ? "" : ", no EOS");
    std::exit(2);
  }
}

bool ElementAvailable(const char *factory) {
  GstElementFactory *f = gst_element_factory_find(factory);
  if (!f)
    return false;
  gst_object_unref(f);
  return true;
}

}  // namespace compare
