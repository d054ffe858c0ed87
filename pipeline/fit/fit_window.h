#pragma once
// Where in a run the model applies: a free swing from the release (the ball may
// be held still first), a wind run from after the blower's ramp (whose shape the
// model does not know) once the ball has started to respond.

#include <cstddef>
#include <vector>

namespace windbob::fit {

// Angle noise from the first `span_s` seconds: the RMS of second differences,
// which a smooth motion barely feeds, divided by sqrt(6) (white noise).
double angle_noise_rad(const std::vector<double>& t_s, const std::vector<double>& theta_rad,
                       double span_s = 1.0);

// Index of the first sample of the motion: the last sample before θ leaves its
// starting value by more than max(10 noise, 0.2°). 0 when it moves at once.
std::size_t motion_start_index(const std::vector<double>& t_s,
                               const std::vector<double>& theta_rad);

// First sample at least `settle_s` after a wind run's onset (θ leaving its still
// start by half of its final mean deflection). Throws std::invalid_argument
// when no onset is found.
std::size_t wind_window_start_index(const std::vector<double>& t_s,
                                    const std::vector<double>& theta_rad, double settle_s = 1.0);

}  // namespace windbob::fit
