#pragma once
// The frame-to-frame noise of a sampled signal from its fourth differences:
// blind to smooth motion (a 2° swing at 30 fps leaves < 1e-5 rad in them),
// while white noise keeps 1 + 16 + 36 + 16 + 1 = 70 times its variance. Error
// correlated over many frames is not counted.

#include <vector>

namespace windbob::signal {

// RMS of the fourth differences of consecutive samples over √70; 0 with fewer
// than 5 samples.
double fourth_difference_sigma(const std::vector<double>& x);

// σ of zero-mean Gaussian values from the RMS of the smallest 95 % in
// magnitude (the rest: glitches, motion), corrected for that trimming (their
// RMS is 0.871σ). Nearly as efficient as the plain RMS, and unlike the median
// absolute deviation not pulled to 0 when most values are exactly 0 (a
// tracker that repeats a centre). NaN with fewer than 5 values.
double trimmed_rms_sigma(std::vector<double> values);

// The fourth-difference noise over every run of five consecutive finite
// samples (NaN: a gap), robustly (trimmed_rms_sigma of the differences, over
// √70), so that a few tracking glitches do not count. NaN with fewer than 5
// such runs.
double robust_fourth_difference_sigma(const std::vector<double>& x);

}  // namespace windbob::signal
