// Decoded frames held in memory, so every tracker measured reads the same bytes: I420 (what
// decoders hand the elements), and packed RGB / BGR copies made once from those for
// motioncells and OpenCV's trackers.
#pragma once

#include <gst/gst.h>
#include <gst/video/video.h>
#include <opencv2/core.hpp>

#include <memory>
#include <string>
#include <vector>

namespace compare {

// One video format's copy of every frame, each mapped READ for the series' lifetime.
class FrameSeries {
 public:
  FrameSeries() = default;
  FrameSeries(const FrameSeries &) = delete;
  FrameSeries &operator=(const FrameSeries &) = delete;
  ~FrameSeries();

  void SetInfo(const GstVideoInfo &info) { info_ = info; }
  // Takes the buffer (pixels only, no metas) and maps it.
  void Append(GstBuffer *buffer);

  const GstVideoInfo &info() const { return info_; }
  int size() const { return int(frames_.size()); }
  bool empty() const { return frames_.empty(); }
  GstBuffer *buffer(int i) const { return frames_[size_t(i)].buffer; }
  const GstVideoFrame *frame(int i) const { return &frames_[size_t(i)].mapped; }
  // A cv::Mat header on a packed frame's pixels (its own stride), no copy.
  cv::Mat Mat(int i) const;

 private:
  struct Stored {
    GstBuffer *buffer;
    GstVideoFrame mapped;
  };
  GstVideoInfo info_;
  std::vector<Stored> frames_;
};

struct FrameSet {
  std::string source;  // "divertestsrc" or the file's name
  int width = 0, height = 0;
  double fps = 30.0;  // the source's rate; timestamps are i / fps
  // Where OpenCV's trackers start: the truth diver box of the first frame (divertestsrc) or
  // a box drawn by hand on the first frame's walker (files), scaled to this size.
  cv::Rect init_box;
  FrameSeries i420, rgb, bgr;  // rgb and bgr are empty when not asked for

  int size() const { return i420.size(); }
  std::string label() const;
};

// `frames` frames of divertestsrc's default dive scene at 30 fps.
std::unique_ptr<FrameSet> LoadTestSource(int width, int height, int frames, bool packed_copies);
// The first `frames` frames of a video file, scaled to width x height; init_box is given as
// fractions of the frame, so it scales with it.
std::unique_ptr<FrameSet> LoadVideoFile(const std::string &path, int width, int height, int frames,
                                        const cv::Rect2d &init_box, bool packed_copies);

}  // namespace compare
