// Writes an RGB image into a destination video frame of another layout, honouring each
// plane's stride (the destination is never assumed to be packed).
#pragma once

#include <opencv2/core.hpp>

#include <cstdint>

namespace divertrack {

enum class PixelFormat { kRGB, kBGR, kRGBx, kBGRx, kxRGB, kxBGR, kGray8, kI420, kYV12, kNV12 };

// Y'CbCr matrix for the YUV formats (limited range). GRAY8 is full-range luma.
enum class YuvMatrix { kBt601, kBt709 };

struct ImageOut {
  PixelFormat format = PixelFormat::kI420;
  int width = 0, height = 0;
  uint8_t *data[3] = {nullptr, nullptr, nullptr};
  int stride[3] = {0, 0, 0};
  YuvMatrix matrix = YuvMatrix::kBt601;
};

// `rgb` is CV_8UC3, R first, at least out.width x out.height.
void WriteImage(const cv::Mat &rgb, const ImageOut &out);

}  // namespace divertrack
