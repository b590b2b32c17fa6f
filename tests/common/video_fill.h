// Writes a grey-level test image into a mapped GstVideoFrame of any 8-bit format: luma (or
// R = G = B) from the image, neutral chroma, opaque alpha. Strides come from the frame.
#pragma once

#include <gst/video/video.h>

#include <cstdint>

namespace divertrack_test {

inline void FillFrameFromGray(GstVideoFrame *frame, const uint8_t *gray, long gray_stride) {
  const GstVideoFormatInfo *finfo = frame->info.finfo;
  const bool rgb = GST_VIDEO_FORMAT_INFO_IS_RGB(finfo);
  const int width = GST_VIDEO_FRAME_WIDTH(frame), height = GST_VIDEO_FRAME_HEIGHT(frame);
  for (guint c = 0; c < GST_VIDEO_FRAME_N_COMPONENTS(frame); ++c) {
    uint8_t *data = static_cast<uint8_t *>(GST_VIDEO_FRAME_COMP_DATA(frame, c));
    const int stride = GST_VIDEO_FRAME_COMP_STRIDE(frame, c);
    const int pstride = GST_VIDEO_FRAME_COMP_PSTRIDE(frame, c);
    const int cw = GST_VIDEO_FRAME_COMP_WIDTH(frame, c), ch = GST_VIDEO_FRAME_COMP_HEIGHT(frame, c);
    const bool alpha = GST_VIDEO_FORMAT_INFO_HAS_ALPHA(finfo) && c == 3;
    const bool carries_gray = !alpha && (rgb || c == 0);
    for (int y = 0; y < ch; ++y)
      for (int x = 0; x < cw; ++x) {
        uint8_t v = alpha ? 255 : 128;
        if (carries_gray)
          v = gray[(y * height / ch) * gray_stride + x * width / cw];
        data[y * stride + x * pstride] = v;
      }
  }
}

}  // namespace divertrack_test
