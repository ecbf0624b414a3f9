// WENO-Z fifth-order reconstruction (Borges, Carmona, Costa & Don 2008, doi:10.1016/j.jcp.2007.11.038):
// alpha_k = C_k (1 + (tau_5 / (eps + IS_k))^p), tau_5 = |IS_0 - IS_2|; same candidates as Weno5.
#pragma once

#include <array>
#include <cmath>
#include <span>
#include <string>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/reconstruction/concepts.hpp"
#include "hilde/reconstruction/weno5.hpp"

namespace hilde::reconstruction {

/// WENO-Z: less dissipative weights near critical points than Jiang-Shu at the same epsilon.
class Weno5Z {
 public:
  static constexpr int stencil_size = 6;
  static constexpr int formal_order = 5;

  Weno5Z() : Weno5Z(1e-40, 2) {}
  explicit Weno5Z(Real epsilon, int exponent = 2) : m_eps(epsilon), m_p(exponent) {
    require(std::isfinite(epsilon) && epsilon > 0, "Weno5Z: epsilon must be > 0, got " + std::to_string(epsilon));
    require(exponent >= 1 && exponent <= 4, "Weno5Z: exponent must be 1..4, got " + std::to_string(exponent));
  }

  [[nodiscard]] std::array<Real, 3> weights(Real a, Real b, Real c, Real d, Real e) const {
    return weights_of(detail::weno5_candidates(a, b, c, d, e));
  }

  [[nodiscard]] Real edge_value(Real a, Real b, Real c, Real d, Real e) const {
    const auto w = detail::weno5_candidates(a, b, c, d, e);
    const auto om = weights_of(w);
    return om[0] * w.q[0] + om[1] * w.q[1] + om[2] * w.q[2];
  }

  [[nodiscard]] FacePair<Real> face_values(std::span<const Real, 6> s) const {
    return {edge_value(s[0], s[1], s[2], s[3], s[4]), edge_value(s[5], s[4], s[3], s[2], s[1])};
  }

 private:
  [[nodiscard]] std::array<Real, 3> weights_of(const detail::WenoCandidates& w) const {
    const Real tau = std::abs(w.is[0] - w.is[2]);
    std::array<Real, 3> al;
    for (int k = 0; k < 3; ++k)
      al[k] = Weno5::linear_weights[k] * (1.0 + detail::ipow(tau / (m_eps + w.is[k]), m_p));
    const Real inv = 1.0 / (al[0] + al[1] + al[2]);
    return {al[0] * inv, al[1] * inv, al[2] * inv};
  }
  Real m_eps;
  int m_p;
};

static_assert(Reconstruction<Weno5Z>);

}  // namespace hilde::reconstruction
