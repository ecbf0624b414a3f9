// Entropy fixes for Roe-type fluxes: Harten & Hyman's smooth |lambda| near zero (Harten 1983,
// doi:10.1016/0021-9991(83)90136-5), applied to the acoustic (genuinely nonlinear) waves only.
#pragma once

#include <cmath>
#include <string>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"

namespace hilde::flux {

/// Harten's fix: |lambda| -> (lambda^2 + delta^2) / (2 delta) for |lambda| < delta,
/// delta = `coefficient` * (|u_n| + c) (the spectral radius of the face).
struct HartenEntropyFix {
  Real coefficient = 0.1;
  HartenEntropyFix() = default;
  explicit HartenEntropyFix(Real c) : coefficient(c) {
    require(std::isfinite(c) && c >= 0 && c < 1, "HartenEntropyFix: coefficient must be in [0, 1), got " +
                                                     std::to_string(c));
  }
  [[nodiscard]] Real operator()(Real lambda, Real spectral_radius) const {
    const Real a = std::abs(lambda);
    const Real delta = coefficient * spectral_radius;
    if (a >= delta) return a;
    return 0.5 * (lambda * lambda + delta * delta) / delta;
  }
};

/// No entropy fix.
struct NoEntropyFix {
  [[nodiscard]] Real operator()(Real lambda, Real /*spectral_radius*/) const { return std::abs(lambda); }
};

}  // namespace hilde::flux
