// temporal_median against values worked out by hand: a pixel's median over
// the frames, leaving out what each frame's mask marks, unknown below the
// minimum count.

#include "pipeline/vision/temporal_median.h"

#include <gtest/gtest.h>

namespace windbob::vision {
namespace {

TEST(TemporalMedian, MedianPerPixelWithTheMaskedSamplesLeftOut) {
  // Pixel (0, 0) sees 10, 50, 20, 200, 30 -> 30; pixel (1, 0) sees 7 five
  // times except in frame 3, where a "ball" of 250 passes (masked out).
  const int values[5] = {10, 50, 20, 200, 30};
  std::vector<cv::Mat> planes, masks;
  for (int k = 0; k < 5; ++k) {
    cv::Mat p(1, 2, CV_8U);
    p.at<uchar>(0, 0) = static_cast<uchar>(values[k]);
    p.at<uchar>(0, 1) = k == 3 ? 250 : 7;
    planes.push_back(p);
    cv::Mat m = cv::Mat::zeros(1, 2, CV_8U);
    if (k == 3) m.at<uchar>(0, 1) = 255;
    masks.push_back(m);
  }
  cv::Mat known;
  const cv::Mat plain = temporal_median(planes, {}, 1);
  EXPECT_EQ(plain.at<uchar>(0, 0), 30);
  EXPECT_EQ(plain.at<uchar>(0, 1), 7);
  const cv::Mat masked = temporal_median(planes, masks, 4, &known);
  EXPECT_EQ(masked.at<uchar>(0, 0), 30);  // the upper middle of five
  EXPECT_EQ(masked.at<uchar>(0, 1), 7);
  EXPECT_EQ(known.at<uchar>(0, 0), 255);
  EXPECT_EQ(known.at<uchar>(0, 1), 255);  // four samples left: enough
  temporal_median(planes, masks, 5, &known);
  EXPECT_EQ(known.at<uchar>(0, 0), 255);
  EXPECT_EQ(known.at<uchar>(0, 1), 0);  // only four: unknown
}

TEST(TemporalMedian, PlanesOfDifferentSizesAreRefused) {
  std::vector<cv::Mat> planes = {cv::Mat::zeros(2, 2, CV_8U), cv::Mat::zeros(3, 2, CV_8U)};
  EXPECT_THROW(temporal_median(planes, {}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace windbob::vision
