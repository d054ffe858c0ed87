#pragma once
// The per-throttle table of the wind in three dimensions, printed below the
// planar one when a run has 3-D estimates: per wind run the speed of
// equilibrium_3d and ekf_3d and the EKF's direction ψ (mean ± std over the
// same window), beside the planar EKF's reading, whose shortfall on a yawed
// wind is its bias.

#include <string>
#include <vector>

#include "pipeline/store/estimates.h"
#include "pipeline/store/runs.h"

namespace windbob::estimate {

// Empty when no summary is of a 3-D method.
std::string format_direction_table(const std::vector<store::RunRecord>& runs,
                                   const std::vector<store::SummaryRecord>& summaries);

}  // namespace windbob::estimate
