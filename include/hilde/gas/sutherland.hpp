// Sutherland's law for the molecular viscosity of air:
// mu/mu_ref = (T/T_ref)^{3/2} (T_ref + S)/(T + S), S = 110.4 K (White, Viscous Fluid Flow, 3rd ed.).
#pragma once

#include <cmath>
#include <string>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"

namespace hilde::gas {

/// Sutherland viscosity, dimensional or scaled: `operator()(T)` returns mu(T) in units of mu(T_ref)
/// when `T` is given in units of T_ref (the non-dimensional form used by the solvers), and
/// `dimensional(T_kelvin)` returns Pa s.
class Sutherland {
 public:
  /// \param t_ref reference temperature in K (the free stream T_inf for hilde's scaling)
  /// \param s     Sutherland temperature in K (110.4 K for air)
  explicit Sutherland(Real t_ref = 273.15, Real s = 110.4) : m_t_ref(t_ref), m_s(s) {
    require(std::isfinite(t_ref) && t_ref > 0, "Sutherland: reference temperature must be > 0 K, got " +
                                                    std::to_string(t_ref));
    require(std::isfinite(s) && s > 0, "Sutherland: constant S must be > 0 K, got " + std::to_string(s));
  }
  [[nodiscard]] Real reference_temperature() const { return m_t_ref; }
  [[nodiscard]] Real constant() const { return m_s; }

  /// mu(T)/mu(T_ref) for T given in units of T_ref.
  [[nodiscard]] Real operator()(Real t_scaled) const {
    const Real s = m_s / m_t_ref;
    return t_scaled * std::sqrt(t_scaled) * (1.0 + s) / (t_scaled + s);
  }

  /// Dimensional viscosity of air in Pa s: mu_0 = 1.716e-5 Pa s at T_0 = 273.15 K.
  [[nodiscard]] Real dimensional(Real t_kelvin) const {
    constexpr Real mu0 = 1.716e-5, t0 = 273.15;
    return mu0 * std::pow(t_kelvin / t0, 1.5) * (t0 + m_s) / (t_kelvin + m_s);
  }

 private:
  Real m_t_ref;
  Real m_s;
};

}  // namespace hilde::gas
