#pragma once
// The uncertainty budget of one summary's mean wind (GUM, JCGM 100 §8): each
// source with the standard uncertainty of its input quantity, the sensitivity
// of the steady wind to it (first order, at the measured equilibrium angle),
// and its part u_i = |c_i| u(x_i) in m/s; the parts combined in quadrature
// (the sources are taken as uncorrelated). docs/physics.md §6.5.

#include <string>
#include <vector>

#include "pipeline/model/parameters.h"

namespace windbob::estimate {

// A pivot given in the manifest is taken as read off the image to this (1σ).
inline constexpr double kManifestPivotSigmaPx = 1.0;

struct BudgetInputs {
  double wind_m_s = 0;               // the window mean
  double u_scatter_m_s = 0;          // batch-means scatter of the window (NaN: none)
  double u_fitted_m_s = 0;           // every fitted parameter (covariance, or leave-one-run-out)
  double cd_sigma = 0;               // σ of the fitted C_d (NaN: not fitted)
  double theta_tracking_rad = 0;     // the angle's error: the fit's residual RMS (NaN: no fit)
  double pivot_sigma_px = 0;         // σ of the pivot pixel (NaN: no camera geometry)
  double pivot_to_rest_px = 0;       // its distance from the ball at rest
  double string_length_sigma_m = 0;  // the manifest's
  bool length_fitted = false;        // the fit already carries L (its part is in u_fitted)
  double fps_sigma = 0;              // fractional σ of the frame rate (the manifest's)
  // The diagnosis could not tell its chosen effect from look-alikes: how far
  // their winds lie from the chosen one's (0: no ambiguity; see reestimate_stage.h).
  double model_choice_m_s = 0;
};

struct BudgetLine {
  std::string source;      // turbulence | tracking | pivot | drag_coefficient | fitted_other |
                           // string_length | frame_rate | model_choice
  double input_sigma = 0;  // standard uncertainty of the input, in input_unit (NaN: none)
  std::string input_unit;
  double sensitivity = 0;  // |∂W/∂input| in m/s per input_unit (NaN: not one input)
  double u_m_s = 0;        // the source's part of the mean's standard uncertainty
};

struct UncertaintyBudget {
  std::vector<BudgetLine> lines;
  double combined_m_s = 0;  // √Σ u_i² over the finite parts
};

// Sensitivities by central differences through the model's equilibrium
// (model_uncertainty.h), except the pivot's: θ is the angle between the rays
// from the pivot to the ball and to its rest position, so a pivot off by δ in
// either image direction moves θ by δ·2 sin(θ/2)/ℓ (ℓ the pivot-to-rest
// distance), which dW/dθ carries to the wind. The frame rate's sensitivity is
// 0: a steady balance holds no time.
UncertaintyBudget uncertainty_budget(const model::ParamsD& params, const BudgetInputs& in);

}  // namespace windbob::estimate
