#include <gtest/gtest.h>

#include <random>

#include <opencv2/imgproc.hpp>

#include "common/rect_morphology.h"

using divertrack::RectMorphology;
using divertrack::RectMorphologyFilter;

namespace {

cv::Mat ByOpenCv(const cv::Mat &src, int op, int size) {
  cv::Mat out;
  const cv::Mat kernel = cv::getStructuringElement(cv::MORPH_RECT, cv::Size(size, size));
  cv::morphologyEx(src, out, op, kernel, cv::Point(-1, -1), 1,
                   cv::BORDER_CONSTANT | cv::BORDER_ISOLATED, cv::morphologyDefaultBorderValue());
  return out;
}

}  // namespace

TEST(RectMorphology, MatchesOpenCvOnViewsOfRandomMasks) {
  std::mt19937 rng(5);
  RectMorphologyFilter filter;
  for (int trial = 0; trial < 300; ++trial) {
    const int rows = 1 + int(rng() % 50), cols = 1 + int(rng() % 70);
    const int size = 2 + int(rng() % 8);
    // A view inside a larger image: the filter must not read around it (BORDER_ISOLATED).
    cv::Mat big(rows + 10, cols + 10, CV_8U);
    const bool grey = trial % 5 == 0;
    const int density = int(rng() % 100);
    for (int y = 0; y < big.rows; ++y)
      for (int x = 0; x < big.cols; ++x)
        big.at<uint8_t>(y, x) = grey ? uint8_t(rng()) : (int(rng() % 100) < density ? 255 : 0);
    const cv::Mat view = big(cv::Rect(5, 5, cols, rows));
    for (const auto &[op, cv_op] : {std::pair{RectMorphology::kOpen, int(cv::MORPH_OPEN)},
                                    std::pair{RectMorphology::kClose, int(cv::MORPH_CLOSE)}}) {
      const cv::Mat expected = ByOpenCv(view, cv_op, size);
      cv::Mat out(rows, cols, CV_8U, cv::Scalar(7));
      filter.Apply(op, size, view.data, view.step, out.data, out.step, rows, cols);
      ASSERT_EQ(cv::countNonZero(out != expected), 0)
          << "trial " << trial << " size " << size << " " << rows << "x" << cols << " op " << cv_op;
    }
  }
}

TEST(RectMorphology, OpeningRemovesASpeckAndClosingFillsAHole) {
  cv::Mat speck = cv::Mat::zeros(9, 9, CV_8U), out(9, 9, CV_8U);
  speck.at<uint8_t>(4, 4) = 255;
  RectMorphologyFilter filter;
  filter.Apply(RectMorphology::kOpen, 3, speck.data, speck.step, out.data, out.step, 9, 9);
  EXPECT_EQ(cv::countNonZero(out), 0);
  cv::Mat hole(9, 9, CV_8U, cv::Scalar(255));
  hole.at<uint8_t>(4, 4) = 0;
  filter.Apply(RectMorphology::kClose, 3, hole.data, hole.step, out.data, out.step, 9, 9);
  EXPECT_EQ(cv::countNonZero(out), 81);
  // Size 1: a copy.
  filter.Apply(RectMorphology::kOpen, 1, speck.data, speck.step, out.data, out.step, 9, 9);
  EXPECT_EQ(cv::countNonZero(out != speck), 0);
}
