// MUSCL (van Leer 1979, doi:10.1016/0021-9991(79)90145-1): piecewise-linear reconstruction
// with a limited slope s_i = phi(Q_i - Q_{i-1}, Q_{i+1} - Q_i); face values Q_i + s_i/2, Q_{i+1} - s_{i+1}/2.
#pragma once

#include <algorithm>
#include <cmath>
#include <span>

#include "hilde/core/types.hpp"
#include "hilde/reconstruction/concepts.hpp"

namespace hilde::reconstruction {

/// minmod limiter (most dissipative TVD limiter).
struct Minmod {
  [[nodiscard]] Real operator()(Real a, Real b) const {
    if (a * b <= 0) return 0;
    return std::abs(a) < std::abs(b) ? a : b;
  }
};

/// van Leer's harmonic limiter: 2ab/(a+b) for ab > 0.
struct VanLeer {
  [[nodiscard]] Real operator()(Real a, Real b) const {
    const Real ab = a * b;
    if (ab <= 0) return 0;
    return 2 * ab / (a + b);
  }
};

/// Monotonized-central limiter: minmod(2a, (a+b)/2, 2b).
struct MonotonizedCentral {
  [[nodiscard]] Real operator()(Real a, Real b) const {
    if (a * b <= 0) return 0;
    const Real s = a > 0 ? 1.0 : -1.0;
    return s * std::min({2 * std::abs(a), 0.5 * std::abs(a + b), 2 * std::abs(b)});
  }
};

/// Limited piecewise-linear reconstruction; the limiter gets the two one-sided differences.
/// \tparam Limiter a callable (Real a, Real b) -> limited slope (Minmod, VanLeer, MonotonizedCentral)
template <class Limiter = VanLeer>
struct Muscl {
  static constexpr int stencil_size = 4;
  static constexpr int formal_order = 2;
  [[no_unique_address]] Limiter limiter{};

  [[nodiscard]] FacePair<Real> face_values(std::span<const Real, 4> s) const {
    // s = {Q_{i-1}, Q_i, Q_{i+1}, Q_{i+2}}, face between Q_i and Q_{i+1}.
    const Real slope_l = limiter(s[1] - s[0], s[2] - s[1]);
    const Real slope_r = limiter(s[2] - s[1], s[3] - s[2]);
    return {s[1] + 0.5 * slope_l, s[2] - 0.5 * slope_r};
  }
};

static_assert(Reconstruction<Muscl<Minmod>>);
static_assert(Reconstruction<Muscl<VanLeer>>);
static_assert(Reconstruction<Muscl<MonotonizedCentral>>);

}  // namespace hilde::reconstruction
