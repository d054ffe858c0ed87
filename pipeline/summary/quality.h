#pragma once
// Whether a summary row rests on bad data (docs/quality.md): too few of its
// window's frames with an angle, frames the video file has damaged, an EKF
// whose innovations disagree with its own noise model, or a dynamic estimator
// that had to throw away much of the window. Each reason is a short sentence
// with the numbers, e.g. "coverage 48 % < 80 %" or "EKF NIS 25.8 outside
// [0.80, 1.22]"; a row without reasons is clean.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pipeline/store/estimates.h"

namespace windbob::estimate {

// Below this share of the window's frames with an angle the mean is suspect:
// the missing fifth is where the tracker lost the ball, not a random sample.
constexpr double kSuspectCoverage = 0.80;
// Any damaged frame inside the window makes the row suspect: the file is not
// what the camera recorded, and frames around the damage may be wrong unflagged.
constexpr std::int64_t kSuspectCorruptFrames = 1;
// Probability content of the EKF's consistency band.
constexpr double kNisBandProbability = 0.95;
// How far outside that band the mean NIS must lie (as a factor above its top
// or below its bottom) to make the EKF row suspect. The filter's noise model
// is only approximately right on video: turbulent buffeting beyond its process
// noise and tracking error that is not white push the mean NIS of clean runs
// above the band, more so at high throttle (quarter-scale synthetic runs at
// 20-70 %: 1.3-3.0 against a top of 1.2-1.3). A damaged or mistracked run
// lies far beyond (a damaged video tracked as if whole: 25.8).
constexpr double kNisSuspectFactor = 4.0;
// Above this share of the window's dynamic estimates flagged as outliers the
// dynamic mean is suspect (clean runs flag a few per cent).
constexpr double kSuspectOutlierShare = 0.20;

// The band a consistent filter's mean of n NIS values (one-dimensional
// measurements) lies in with kNisBandProbability: the χ²_n quantiles over n.
// nullopt for n < 1.
std::optional<std::pair<double, double>> nis_band(std::int64_t n);

// The reasons the row is suspect, from its coverage, corrupt_frames,
// ekf_mean_nis with its band (kNisSuspectFactor beyond), and outlier_share;
// empty when clean.
std::vector<std::string> suspect_reasons(const store::SummaryRecord& row);

// Whether the row rests on frames the video file has damaged: the one reason
// `windbob run` fails on by default (docs/quality.md); the others warn.
bool rests_on_damaged_frames(const store::SummaryRecord& row);

}  // namespace windbob::estimate
