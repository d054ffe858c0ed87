#pragma once
// The median of a sample (for an even count, the upper of the two middle
// values: robust centres and offsets, where the difference is below the noise).

#include <algorithm>
#include <vector>

namespace windbob {

inline double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace windbob
