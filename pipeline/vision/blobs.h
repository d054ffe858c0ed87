#pragma once
// Connected components of a colour mask as ball candidates: small components
// dropped, holes filled (the ball's specular glare is not pink), and the shape
// measured by image moments — the centroid is the subpixel centre (for a blurred
// ball, the centre at mid-exposure) and the minor axis gives the radius even
// when motion blur stretches the ball along its path.

#include <cmath>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

namespace windbob::vision {

struct Blob {
  cv::Point2d centre_px;                  // image coordinates (pixel centres at integers)
  std::optional<double> centre_sigma_px;  // its 1σ, where the centre model gives one
  double area_px = 0;                     // after hole filling
  double r_minor_px = 0, r_major_px = 0;  // 2 sqrt(eigenvalues of the second moments)
  double solidity = 0;                    // area / convex hull area
  cv::Rect bbox;                          // image coordinates
  bool touches_edge = false;              // reaches the border of the searched region
  cv::Mat filled;    // the filled component in mask pixels (bbox at mask scale)
  double scale = 1;  // image pixels per mask pixel
  // area_px is the ball's total coverage (refined): π r² however blurred.
  bool coverage_area = false;
  double mask_area_px = 0;  // the filled mask's area (kept when area_px is refined)
  double r_area_px() const { return std::sqrt(area_px / CV_PI); }
  double elongation() const { return r_minor_px > 0 ? r_major_px / r_minor_px : 1e9; }
};

inline double distance_px(cv::Point2d a, cv::Point2d b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Components of mask (255 = ball colour) with at least min_area_px mask pixels.
// A mask pixel (x, y) maps to image pixel (offset + scale * (x, y) + (scale - 1) / 2).
std::vector<Blob> find_blobs(const cv::Mat& mask, double min_area_px, cv::Point2d offset = {0, 0},
                             double scale = 1);

// The best circle OpenCV's circular Hough transform finds in a blob (image
// coordinates: centre x, y and radius), radius within [r_min, r_max] image px.
std::optional<cv::Vec3d> hough_circle(const Blob& blob, double r_min_px, double r_max_px);

// Mean hue of a blob's pixels, circular (0..180), from the half-res HSV image
// (whose pixel (0, 0) is image pixel `offset`).
double blob_hue(const cv::Mat& hsv_half, const Blob& b, cv::Point2d offset);

// RMS deviation of the outline from a circle about the blob's centre (a chord
// cut by an occluder shows up here long before it shows in the area).
double radial_spread_px(const Blob& b);

// How far a blob is from central symmetry: the fraction of its area that does
// not overlap its own copy turned 180° about the centroid. A ball, blurred or
// not, is symmetric (disc, stadium); one partly hidden is not, and then its
// centroid is not its centre.
double asymmetry(const Blob& b);

}  // namespace windbob::vision
