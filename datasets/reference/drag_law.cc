#include <cmath>
#include <stdexcept>

#include "datasets/reference/reference_pendulum.h"

namespace windbob::reference {

double reynolds_number(const Physics& physics, double speed_m_s) {
  return physics.air_density_kg_m3 * speed_m_s * physics.diameter_m / physics.air_viscosity_pa_s;
}

double sphere_drag_curve(double reynolds) {
  // Stokes' 24/Re with Schiller–Naumann's inertial correction, plus the Newton
  // regime's plateau switched in around Re ≈ 1e4 (Clift & Gauvin 1970).
  if (!(reynolds > 0)) throw std::invalid_argument("sphere_drag_curve: Re must be > 0");
  return 24.0 / reynolds * (1.0 + 0.15 * std::pow(reynolds, 0.687)) +
         0.42 / (1.0 + 42500.0 * std::pow(reynolds, -1.16));
}

double drag_coefficient_at(const Physics& physics, double reynolds) {
  const DragLaw& law = physics.drag_law;
  switch (law.kind) {
    case DragLaw::Kind::kConstant:
      return physics.drag_coefficient;
    case DragLaw::Kind::kPowerLaw: {
      const double re_ref = law.reference_re > 0 ? law.reference_re : reynolds_number(physics, 5.0);
      return physics.drag_coefficient * std::pow(reynolds / re_ref, law.exponent);
    }
    case DragLaw::Kind::kSphereCurve:
      return law.scale * sphere_drag_curve(reynolds);
  }
  throw std::logic_error("drag_coefficient_at: unknown drag law");
}

}  // namespace windbob::reference
