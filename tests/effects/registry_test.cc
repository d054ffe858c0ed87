// What every registered effect must satisfy, checked one effect at a time at the
// generator's default magnitude: its Cartesian and planar forms describe the
// same force; it changes the motion; it survives the JSON and fit-block round
// trips; the generator and the diagnosis know it with the registry's domain.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>
#include <string>

#include "datasets/effects.h"
#include "pipeline/diagnose/candidates.h"
#include "pipeline/fit/fit_parameters.h"
#include "pipeline/model/effect_registry.h"
#include "pipeline/model/params_json.h"
#include "pipeline/model/pendulum.h"
#include "pipeline/model/simulator.h"

namespace windbob {
namespace {

// The base parameters with effect e alone switched on at its default magnitude.
model::ParamsD with_effect(int e) {
  model::ParamsD P;
  const model::EffectInfo& info = model::effect_infos()[e];
  P.terms[e] = model::effect_coefficient_of(info, info.synth_default);
  if (e == model::effect_index<model::AddedMass>()) P.terms.buoyancy = true;
  return P;
}

class EachEffect : public ::testing::TestWithParam<int> {};

std::string effect_name(const ::testing::TestParamInfo<int>& i) {
  return model::effect_infos()[i.param].text.id;
}

INSTANTIATE_TEST_SUITE_P(Registry, EachEffect, ::testing::Range(0, model::kNumEffects),
                         effect_name);

TEST_P(EachEffect, PlanarFormIsTheCartesianFormInThePlane) {
  const model::ParamsD P = with_effect(GetParam());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> th(-1.3, 1.3), rate(-5.0, 5.0), wind(-7.0, 7.0);
  for (int i = 0; i < 300; ++i) {
    const double t = th(rng), td = rate(rng), W = wind(rng);
    const model::CartesianState s = model::state_from_spherical(P.length_m, t, 0.0, td, 0.0);
    const Eigen::Vector3d a = model::cartesian_acceleration<double>(P, s.p_m, s.v_m_s, {W, 0.0});
    const Eigen::Vector3d e_theta(std::cos(t), 0, std::sin(t));
    EXPECT_NEAR(a.y(), 0.0, 1e-12);
    EXPECT_NEAR(a.dot(e_theta) / P.length_m, model::planar_theta_ddot<double>(P, t, td, W),
                1e-9 * (1 + a.norm()))
        << "θ=" << t << " θ̇=" << td << " W=" << W;
  }
}

TEST_P(EachEffect, ChangesTheMotion) {
  const model::ParamsD base, P = with_effect(GetParam());
  // Largest relative change of θ̈ over a few states of a swing in wind: each
  // default magnitude is meant to matter by about a percent somewhere.
  double largest = 0;
  for (double t : {-0.6, -0.1, 0.2, 0.7})
    for (double td : {-2.0, -0.3, 0.4, 1.8})
      for (double W : {0.0, 2.5, 5.0}) {
        const double a0 = model::planar_theta_ddot<double>(base, t, td, W);
        const double a1 = model::planar_theta_ddot<double>(P, t, td, W);
        largest = std::max(largest, std::abs(a1 - a0) / (1e-3 + std::abs(a0)));
      }
  EXPECT_GT(largest, 1e-3);
}

TEST_P(EachEffect, RoundTripsThroughJsonTheFitBlockAndItsMagnitude) {
  const int e = GetParam();
  const model::ParamsD P = with_effect(e);
  const nlohmann::json j = model::terms_to_json(P.terms);
  const model::ExtraTerms<double> back = model::terms_from_json(JsonReader(j, "terms"));
  EXPECT_EQ(back.coeff, P.terms.coeff);
  EXPECT_EQ(back.buoyancy, P.terms.buoyancy);

  const fit::GlobalVector g = fit::global_vector(P);
  const model::ParamsD Q = fit::params_from_global<double>(model::ParamsD{}, g.data());
  EXPECT_EQ(Q.terms.coeff, P.terms.coeff);
  const fit::GlobalParam p = fit::GlobalParam::effect(e);
  EXPECT_EQ(fit::global_param_from_name(fit::name(p)), p);

  const model::EffectInfo& info = model::effect_infos()[e];
  EXPECT_NEAR(model::effect_magnitude_of(info, P.terms[e]), info.synth_default,
              1e-12 * std::abs(info.synth_default));
}

TEST_P(EachEffect, TheGeneratorAndTheDiagnosisKnowIt) {
  const model::EffectInfo& info = model::effect_infos()[GetParam()];
  const synth::EffectInfo* gen = synth::find_effect(info.text.id);
  ASSERT_NE(gen, nullptr) << info.text.id;
  EXPECT_EQ(gen->default_value, info.synth_default);
  const diagnose::Candidate* c = diagnose::find_candidate(info.text.id);
  ASSERT_NE(c, nullptr) << info.text.id;
  EXPECT_EQ(c->global, fit::GlobalParam::effect(GetParam()));
  // Its default magnitude is admissible; a value outside its domain is not.
  const diagnose::MeasurementPriors priors;
  const double at_default = info.domain_on_fitted
                                ? model::effect_coefficient_of(info, info.synth_default)
                                : info.synth_default;
  EXPECT_TRUE(diagnose::judge(*c, at_default, 0.0, priors, 4).admissible()) << info.text.id;
  if (std::isfinite(info.domain.min))
    EXPECT_FALSE(diagnose::judge(*c, info.domain.min - 1, 1e-6, priors, 4).physical)
        << info.text.id;
}

TEST(Registry, NamesAreUniqueAndDistinctFromTheBaseParameters) {
  std::set<std::string> ids, params = {"cd", "length_m", "time_scale"};
  for (const model::EffectInfo& e : model::effect_infos()) {
    EXPECT_TRUE(ids.insert(e.text.id).second) << e.text.id;
    EXPECT_TRUE(params.insert(e.text.param).second) << e.text.param;
  }
  EXPECT_EQ(fit::kNumGlobalParams, model::kNumEffects + 3);
}

}  // namespace
}  // namespace windbob
