#pragma once
// The scene of a fixed camera from frames in which something moves: per pixel,
// the median over the frames, leaving out in each frame the pixels its mask
// marks (where the ball was). A pixel seen fewer than min_samples times stays
// unknown. (OpenCV has no masked median over a stack of images, hence a loop.)

#include <vector>

#include <opencv2/core.hpp>

namespace windbob::vision {

// planes: CV_8U, one size. exclude: empty, or one CV_8U mask per plane (255 =
// leave out). known (if given): CV_8U, 255 where the median is defined; the
// median is 0 elsewhere.
cv::Mat temporal_median(const std::vector<cv::Mat>& planes, const std::vector<cv::Mat>& exclude,
                        int min_samples, cv::Mat* known = nullptr);

}  // namespace windbob::vision
