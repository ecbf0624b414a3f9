// Free-stream reference state in hilde's non-dimensionalization (docs/conventions.md): lengths by chord c,
// velocity by U_inf, density by rho_inf, pressure by rho_inf U_inf^2, time by c/U_inf.
#pragma once

#include <cmath>
#include <string>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"

namespace hilde::gas {

/// Non-dimensional free stream from Mach number, Reynolds number (based on chord) and the
/// dimensional free-stream temperature (needed by Sutherland's law).
struct ReferenceState {
  Real mach;           ///< free-stream Mach number
  Real reynolds;       ///< Re = rho_inf U_inf c / mu_inf
  Real t_inf_kelvin;   ///< dimensional free-stream static temperature
  Real gamma = 1.4;    ///< ratio of specific heats
  Real r_gas = 287.05; ///< specific gas constant, J/(kg K)

  ReferenceState(Real m, Real re, Real t_inf, Real g = 1.4, Real r = 287.05)
      : mach(m), reynolds(re), t_inf_kelvin(t_inf), gamma(g), r_gas(r) {
    require(std::isfinite(m) && m > 0, "ReferenceState: Mach number must be > 0, got " + std::to_string(m));
    require(std::isfinite(re) && re > 0, "ReferenceState: Reynolds number must be > 0, got " + std::to_string(re));
    require(std::isfinite(t_inf) && t_inf > 0,
            "ReferenceState: T_inf must be > 0 K, got " + std::to_string(t_inf));
    require(std::isfinite(g) && g > 1, "ReferenceState: gamma must be > 1, got " + std::to_string(g));
    require(std::isfinite(r) && r > 0, "ReferenceState: gas constant must be > 0, got " + std::to_string(r));
  }

  /// Non-dimensional free-stream values.
  [[nodiscard]] Real rho() const { return 1.0; }
  [[nodiscard]] Real speed() const { return 1.0; }
  [[nodiscard]] Real pressure() const { return 1.0 / (gamma * mach * mach); }
  [[nodiscard]] Real sound_speed() const { return 1.0 / mach; }
  /// Non-dimensional temperature T/T_inf = 1; the scaled gas constant follows from p = rho R T.
  [[nodiscard]] Real temperature() const { return 1.0; }
  [[nodiscard]] Real scaled_gas_constant() const { return pressure(); }

  /// Dimensional free-stream speed of sound and velocity, m/s.
  [[nodiscard]] Real sound_speed_si() const { return std::sqrt(gamma * r_gas * t_inf_kelvin); }
  [[nodiscard]] Real speed_si() const { return mach * sound_speed_si(); }
  /// Total temperature, K.
  [[nodiscard]] Real total_temperature_si() const {
    return t_inf_kelvin * (1.0 + 0.5 * (gamma - 1.0) * mach * mach);
  }
  /// Dimensional frequency (Hz) of a non-dimensional circular frequency omega (per c/U_inf).
  [[nodiscard]] Real frequency_hz(Real omega, Real chord_m) const {
    return omega * speed_si() / (2.0 * 3.14159265358979323846 * chord_m);
  }
};

}  // namespace hilde::gas
