#pragma once
// The centre of a sharp ball's outline in luma, the reference the coverage
// centre's offsets are calibrated against: full resolution, so no chroma
// siting or subsampling in it, and local levels, so shading does not move it.

#include <optional>

#include <opencv2/core.hpp>

#include "pipeline/video/yuv_frame.h"

namespace windbob::vision {

// Along rays from c0, the point where luma crosses halfway between its levels
// just inside and just outside radius r, then a least-squares circle with
// outliers (the string, clutter) dropped. nullopt when too few rays see an
// edge. radius_px (if given) gets the circle's radius.
std::optional<cv::Point2d> luma_circle_centre(const video::YuvFrame& frame, cv::Point2d c0,
                                              double r, double* radius_px = nullptr);

}  // namespace windbob::vision
