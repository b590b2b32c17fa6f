#include <gtest/gtest.h>

#include <random>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "common/connected_runs.h"

using divertrack::ConnectedRuns;
using divertrack::RunComponent;

namespace {

// Labels `mask` both ways and checks that the components, in order, and every run's pixels
// agree with OpenCV's default 8-way labelling.
void ExpectSameAsOpenCv(const cv::Mat &mask) {
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  ConnectedRuns runs;
  runs.Label(mask.data, mask.rows, mask.cols, mask.step);
  ASSERT_EQ(int(runs.components().size()), n - 1);
  for (int i = 1; i < n; ++i) {
    const RunComponent &c = runs.components()[i - 1];
    const int *s = stats.ptr<int>(i);
    EXPECT_EQ(c.area, s[cv::CC_STAT_AREA]) << i;
    EXPECT_EQ(c.left, s[cv::CC_STAT_LEFT]) << i;
    EXPECT_EQ(c.top, s[cv::CC_STAT_TOP]) << i;
    EXPECT_EQ(c.width, s[cv::CC_STAT_WIDTH]) << i;
    EXPECT_EQ(c.height, s[cv::CC_STAT_HEIGHT]) << i;
    EXPECT_NEAR(c.column_sum / c.area, centroids.ptr<double>(i)[0], 1e-9) << i;
    EXPECT_NEAR(c.row_sum / c.area, centroids.ptr<double>(i)[1], 1e-9) << i;
  }
  for (const auto &run : runs.runs())
    for (int x = run.begin; x < run.end; ++x)
      ASSERT_EQ(labels.at<int>(run.row, x), run.component + 1) << run.row << "," << x;
  int set = 0, in_runs = 0;
  for (const auto &run : runs.runs())
    in_runs += run.end - run.begin;
  set = cv::countNonZero(mask);
  EXPECT_EQ(in_runs, set);
}

}  // namespace

TEST(ConnectedRuns, MatchesOpenCvOnRandomMasks) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = 1 + int(rng() % 60), cols = 1 + int(rng() % 90);
    const double density = (rng() % 100) / 100.0;
    cv::Mat mask(rows, cols, CV_8U);
    for (int y = 0; y < rows; ++y)
      for (int x = 0; x < cols; ++x)
        mask.at<uint8_t>(y, x) = (rng() % 1000) < density * 1000 ? uint8_t(1 + rng() % 255) : 0;
    ExpectSameAsOpenCv(mask);
  }
}

TEST(ConnectedRuns, DiagonalsJoinAndAViewWithAStride) {
  // Diagonal neighbours are one component (8-way); two apart are two.
  cv::Mat big = cv::Mat::zeros(10, 20, CV_8U);
  cv::Mat view = big(cv::Rect(3, 2, 12, 6));
  view.at<uint8_t>(0, 0) = 1;
  view.at<uint8_t>(1, 1) = 1;
  view.at<uint8_t>(2, 3) = 1;
  view.at<uint8_t>(5, 11) = 255;
  ExpectSameAsOpenCv(view.clone());
  ConnectedRuns runs;
  runs.Label(view.data, view.rows, view.cols, view.step);
  ASSERT_EQ(runs.components().size(), 3u);
  EXPECT_EQ(runs.components()[0].area, 2);
  EXPECT_EQ(runs.components()[2].left, 11);
}

TEST(ConnectedRuns, EmptyAndFull) {
  ConnectedRuns runs;
  cv::Mat empty = cv::Mat::zeros(7, 33, CV_8U);
  runs.Label(empty.data, empty.rows, empty.cols, empty.step);
  EXPECT_TRUE(runs.components().empty());
  cv::Mat full(7, 33, CV_8U, cv::Scalar(1));
  runs.Label(full.data, full.rows, full.cols, full.step);
  ASSERT_EQ(runs.components().size(), 1u);
  EXPECT_EQ(runs.components()[0].area, 7 * 33);
  EXPECT_EQ(runs.runs().size(), 7u);
}
