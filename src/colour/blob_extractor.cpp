#include "colour/blob_extractor.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace divertrack {

double MaxFinExtent() {
  return kFinLength / (2.0 * kMinFinDistance * std::tan(kMinFieldOfViewDeg * M_PI / 360.0));
}

const cv::Mat &BlobExtractor::Kernel(int size, cv::Mat *kernel, int *kernel_size) {
  if (*kernel_size != size) {
    *kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(size, size));
    *kernel_size = size;
  }
  return *kernel;
}

void BlobExtractor::Extract(const cv::Mat &mask, const ColorSource &src, const BlobParams &params,
                            std::vector<Blob> *blobs) {
  blobs->clear();
  // Frame-sized buffers, allocated when the frame size changes; each frame works in views of
  // their top-left corner, so a box that changes size from frame to frame allocates nothing.
  for (cv::Mat *m : {&cleaned_, &region_, &scratch_})
    m->create(mask.size(), CV_8UC1);
  labels_.create(mask.size(), CV_32S);
  cleaned_.setTo(0);
  // Only the box around the set pixels, widened by what the filters can reach, is cleaned up:
  // beyond it the mask is empty and stays so (opening and closing neither create pixels far
  // from set ones nor see past that margin), so the result equals a whole-frame pass.
  const cv::Rect set = cv::boundingRect(mask);
  if (set.empty())
    return;
  const int open = params.open_size > 1 ? params.open_size : 0;
  const int close = params.close_size > 1 ? params.close_size : 0;
  const int margin = 2 * (open + close) + 1;
  const cv::Rect work =
      cv::Rect(set.x - margin, set.y - margin, set.width + 2 * margin, set.height + 2 * margin) &
      cv::Rect(0, 0, mask.cols, mask.rows);
  const cv::Rect corner(0, 0, work.width, work.height);
  cv::Mat region = region_(corner), scratch = scratch_(corner);
  mask(work).copyTo(region);
  // Opening removes specks, closing fills pinholes; rectangles keep OpenCV on its fast
  // separable path. BORDER_ISOLATED: the filters treat the view's edge as the frame's edge
  // and never read the buffer around it.
  const int border = cv::BORDER_CONSTANT | cv::BORDER_ISOLATED;
  if (open) {
    cv::morphologyEx(region, scratch, cv::MORPH_OPEN,
                     Kernel(open, &open_kernel_, &open_kernel_size_), cv::Point(-1, -1), 1, border,
                     cv::morphologyDefaultBorderValue());
    std::swap(region, scratch);
  }
  if (close) {
    cv::morphologyEx(region, scratch, cv::MORPH_CLOSE,
                     Kernel(close, &close_kernel_, &close_kernel_size_), cv::Point(-1, -1), 1,
                     border, cv::morphologyDefaultBorderValue());
    std::swap(region, scratch);
  }
  region.copyTo(cleaned_(work));

  // OpenCV 4.6's labelling with stats costs ~7 ns per pixel whatever the content: label
  // only the box around the set pixels, usually a small part.
  cv::Rect roi = cv::boundingRect(region);
  if (roi.empty())
    return;
  roi.x += work.x;
  roi.y += work.y;
  cv::Mat labels = labels_(cv::Rect(0, 0, roi.width, roi.height));
  const int n =
      cv::connectedComponentsWithStats(cleaned_(roi), labels, stats_, centroids_, 8, CV_32S);
  const double blocks = double(cleaned_.rows) * cleaned_.cols;
  order_.clear();
  for (int i = 1; i < n; ++i) {
    const int *st = stats_.ptr<int>(i);
    const double area = st[cv::CC_STAT_AREA];
    const double fill = area / (double(st[cv::CC_STAT_WIDTH]) * st[cv::CC_STAT_HEIGHT]);
    if (area < params.min_area * blocks || area > params.max_area * blocks)
      continue;
    if (fill < params.min_fill)
      continue;
    // Blocks are 2 pixels: the box spans 2 x its blocks of the frame.
    const int extent = 2 * std::max(st[cv::CC_STAT_WIDTH], st[cv::CC_STAT_HEIGHT]);
    if (params.max_extent > 0.0 && extent > params.max_extent * src.width)
      continue;
    order_.push_back(i);
  }
  std::sort(order_.begin(), order_.end(), [this](int a, int b) {
    const int aa = stats_.ptr<int>(a)[cv::CC_STAT_AREA], ab = stats_.ptr<int>(b)[cv::CC_STAT_AREA];
    return aa != ab ? aa > ab : a < b;
  });
  if (int(order_.size()) > params.max_blobs)
    order_.resize(std::max(params.max_blobs, 0));

  for (const int i : order_) {
    const int *st = stats_.ptr<int>(i);
    const int bx = roi.x + st[cv::CC_STAT_LEFT], by = roi.y + st[cv::CC_STAT_TOP];
    const int bw = st[cv::CC_STAT_WIDTH], bh = st[cv::CC_STAT_HEIGHT];
    Blob blob;
    blob.box.x = 2 * bx;
    blob.box.y = 2 * by;
    blob.box.width = std::min(2 * (bx + bw), src.width) - blob.box.x;
    blob.box.height = std::min(2 * (by + bh), src.height) - blob.box.y;
    // Block (bx, by) covers pixels 2bx and 2bx + 1: its centre is at 2bx + 0.5.
    blob.cx = 2.0 * (roi.x + centroids_.ptr<double>(i)[0]) + 0.5;
    blob.cy = 2.0 * (roi.y + centroids_.ptr<double>(i)[1]) + 0.5;
    blob.area = 4 * st[cv::CC_STAT_AREA];
    blob.fill = double(st[cv::CC_STAT_AREA]) / (double(bw) * bh);

    // Mean colour: sum the blocks' own values and convert the mean once (YUV to RGB is
    // affine), visiting only the blob's box.
    int64_t sum[3] = {0, 0, 0};
    for (int y = by; y < by + bh; ++y) {
      const int *lab = labels.ptr<int>(y - roi.y);  // labels are relative to the roi
      for (int x = bx; x < bx + bw; ++x) {
        if (lab[x - roi.x] != i)
          continue;
        int m[3];
        BlockMean(src, x, y, m);
        sum[0] += m[0];
        sum[1] += m[1];
        sum[2] += m[2];
      }
    }
    const double count = st[cv::CC_STAT_AREA];
    double rgb[3] = {sum[0] / count, sum[1] / count, sum[2] / count};
    if (src.layout == ColorLayout::kYuv420)
      YuvToRgb(src.encoding, rgb[0], rgb[1], rgb[2], rgb);
    blob.r = uint8_t(std::clamp(rgb[0] + 0.5, 0.0, 255.0));
    blob.g = uint8_t(std::clamp(rgb[1] + 0.5, 0.0, 255.0));
    blob.b = uint8_t(std::clamp(rgb[2] + 0.5, 0.0, 255.0));
    blobs->push_back(blob);
  }
}

}  // namespace divertrack
