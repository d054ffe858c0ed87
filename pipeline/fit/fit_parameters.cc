#include "pipeline/fit/fit_parameters.h"

namespace windbob::fit {

namespace {
constexpr std::array<std::string_view, kNumGlobalParams> kGlobalNames = {
    "cd",          "added_mass_coeff", "linear_damping_kg_s", "coulomb_torque_n_m",
    "pivot_stiffness_n_m_rad", "reynolds_cd_exponent", "wind_shear_per_m",
    "wake_asymmetry", "length_m", "time_scale", "jet_curvature_per_m2"};
constexpr std::array<std::string_view, kNumRunParams> kRunNames = {
    "theta0_rad", "theta_dot0_rad_s", "time_offset_s", "angle_offset_rad", "wind_m_s"};
}  // namespace

std::string_view name(GlobalParam p) { return kGlobalNames[static_cast<int>(p)]; }
std::string_view name(RunParam p) { return kRunNames[static_cast<int>(p)]; }

std::optional<GlobalParam> global_param_from_name(std::string_view s) {
  for (int i = 0; i < kNumGlobalParams; ++i)
    if (kGlobalNames[i] == s) return static_cast<GlobalParam>(i);
  return std::nullopt;
}

GlobalVector global_vector(const model::ParamsD& P, double time_scale) {
  return {P.drag_coefficient,
          P.terms.added_mass_coeff,
          P.terms.linear_damping_kg_s,
          P.terms.coulomb_torque_n_m,
          P.terms.pivot_stiffness_n_m_rad,
          P.terms.reynolds_cd_exponent,
          P.terms.wind_shear_per_m,
          P.terms.wake_asymmetry,
          P.length_m,
          time_scale,
          P.terms.jet_curvature_per_m2};
}

}  // namespace windbob::fit
