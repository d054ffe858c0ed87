#include "pipeline/vision/temporal_median.h"

#include <algorithm>
#include <stdexcept>

namespace windbob::vision {

cv::Mat temporal_median(const std::vector<cv::Mat>& planes, const std::vector<cv::Mat>& exclude,
                        int min_samples, cv::Mat* known) {
  if (planes.empty()) throw std::invalid_argument("temporal_median: no planes");
  const cv::Size size = planes.front().size();
  for (const auto& p : planes)
    if (p.size() != size || p.type() != CV_8U)
      throw std::invalid_argument("temporal_median: planes differ");
  if (!exclude.empty() && exclude.size() != planes.size())
    throw std::invalid_argument("temporal_median: one exclusion mask per plane");
  cv::Mat out(size, CV_8U, cv::Scalar(0));
  if (known) known->create(size, CV_8U);
  std::vector<uchar> v;
  v.reserve(planes.size());
  std::vector<const uchar*> rows(planes.size()), masks(exclude.size());
  for (int y = 0; y < size.height; ++y) {
    for (size_t k = 0; k < planes.size(); ++k) rows[k] = planes[k].ptr<uchar>(y);
    for (size_t k = 0; k < exclude.size(); ++k) masks[k] = exclude[k].ptr<uchar>(y);
    uchar* op = out.ptr<uchar>(y);
    uchar* kp = known ? known->ptr<uchar>(y) : nullptr;
    for (int x = 0; x < size.width; ++x) {
      v.clear();
      for (size_t k = 0; k < planes.size(); ++k)
        if (masks.empty() || !masks[k][x]) v.push_back(rows[k][x]);
      const bool ok = static_cast<int>(v.size()) >= std::max(1, min_samples);
      if (ok) {
        std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
        op[x] = v[v.size() / 2];
      }
      if (kp) kp[x] = ok ? 255 : 0;
    }
  }
  return out;
}

}  // namespace windbob::vision
