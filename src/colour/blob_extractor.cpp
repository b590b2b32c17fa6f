#include "colour/blob_extractor.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace divertrack {

double MaxFinExtent() {
  return kFinLength / (2.0 * kMinFinDistance * std::tan(kMinFieldOfViewDeg * M_PI / 360.0));
}

void BlobExtractor::Extract(const cv::Mat &mask, const ColorSource &src, const BlobParams &params,
                            std::vector<Blob> *blobs) {
  blobs->clear();
  // Frame-sized buffers, allocated when the frame size changes; each frame works in views of
  // their top-left corner, so a box that changes size from frame to frame allocates nothing.
  for (cv::Mat *m : {&cleaned_, &region_, &scratch_})
    m->create(mask.size(), CV_8UC1);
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
  // Opening removes specks, closing fills pinholes. The filter treats the view's edge as the
  // frame's edge and never reads the buffer around it.
  if (open) {
    morphology_.Apply(RectMorphology::kOpen, open, region.data, region.step, scratch.data,
                      scratch.step, region.rows, region.cols);
    std::swap(region, scratch);
  }
  if (close) {
    morphology_.Apply(RectMorphology::kClose, close, region.data, region.step, scratch.data,
                      scratch.step, region.rows, region.cols);
    std::swap(region, scratch);
  }
  region.copyTo(cleaned_(work));

  // Label only the box around the set pixels, usually a small part.
  cv::Rect roi = cv::boundingRect(region);
  if (roi.empty())
    return;
  roi.x += work.x;
  roi.y += work.y;
  const cv::Mat labelled = cleaned_(roi);
  components_.Label(labelled.data, labelled.rows, labelled.cols, labelled.step);
  const std::vector<RunComponent> &components = components_.components();
  const double blocks = double(cleaned_.rows) * cleaned_.cols;
  order_.clear();
  for (int i = 0; i < int(components.size()); ++i) {
    const RunComponent &c = components[size_t(i)];
    const double area = c.area;
    const double fill = area / (double(c.width) * c.height);
    if (area < params.min_area * blocks || area > params.max_area * blocks)
      continue;
    if (fill < params.min_fill)
      continue;
    // Blocks are 2 pixels: the box spans 2 x its blocks of the frame.
    const int extent = 2 * std::max(c.width, c.height);
    if (params.max_extent > 0.0 && extent > params.max_extent * src.width)
      continue;
    order_.push_back(i);
  }
  std::sort(order_.begin(), order_.end(), [&components](int a, int b) {
    const int aa = components[size_t(a)].area, ab = components[size_t(b)].area;
    return aa != ab ? aa > ab : a < b;
  });
  if (int(order_.size()) > params.max_blobs)
    order_.resize(std::max(params.max_blobs, 0));

  for (const int i : order_) {
    const RunComponent &c = components[size_t(i)];
    const int bx = roi.x + c.left, by = roi.y + c.top;
    const int bw = c.width, bh = c.height;
    Blob blob;
    blob.box.x = 2 * bx;
    blob.box.y = 2 * by;
    blob.box.width = std::min(2 * (bx + bw), src.width) - blob.box.x;
    blob.box.height = std::min(2 * (by + bh), src.height) - blob.box.y;
    // Block (bx, by) covers pixels 2bx and 2bx + 1: its centre is at 2bx + 0.5.
    blob.cx = 2.0 * (roi.x + c.column_sum / c.area) + 0.5;
    blob.cy = 2.0 * (roi.y + c.row_sum / c.area) + 0.5;
    blob.area = 4 * c.area;
    blob.fill = double(c.area) / (double(bw) * bh);

    // Mean colour: sum the blocks' own values and convert the mean once (YUV to RGB is
    // affine), visiting only the blob's runs.
    int64_t sum[3] = {0, 0, 0};
    for (const PixelRun &run : components_.runs()) {
      if (run.component != i)
        continue;
      for (int x = run.begin; x < run.end; ++x) {
        int m[3];
        BlockMean(src, roi.x + x, roi.y + run.row, m);
        sum[0] += m[0];
        sum[1] += m[1];
        sum[2] += m[2];
      }
    }
    const double count = c.area;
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
