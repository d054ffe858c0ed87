#include "pipeline/fit/fit_parameters.h"

namespace windbob::fit {

namespace {
constexpr std::array<std::string_view, kNumRunParams> kRunNames = {"theta0_rad", "theta_dot0_rad_s",
                                                                   "time_offset_s",
                                                                   "angle_offset_rad", "wind_m_s"};
}  // namespace

std::string_view name(GlobalParam p) {
  if (p == GlobalParam::cd) return "cd";
  if (p == GlobalParam::length) return "length_m";
  if (p == GlobalParam::time_scale) return "time_scale";
  return model::effect_infos()[*p.effect_index()].text.param;
}
std::string_view name(RunParam p) { return kRunNames[static_cast<int>(p)]; }

std::optional<GlobalParam> global_param_from_name(std::string_view s) {
  for (int i = 0; i < kNumGlobalParams; ++i)
    if (name(GlobalParam{i}) == s) return GlobalParam{i};
  return std::nullopt;
}

GlobalVector global_vector(const model::ParamsD& P, double time_scale) {
  GlobalVector g{};
  g[GlobalParam::cd.index] = P.drag_coefficient;
  for (int e = 0; e < model::kNumEffects; ++e) g[GlobalParam::effect(e).index] = P.terms[e];
  g[GlobalParam::length.index] = P.length_m;
  g[GlobalParam::time_scale.index] = time_scale;
  return g;
}

}  // namespace windbob::fit
