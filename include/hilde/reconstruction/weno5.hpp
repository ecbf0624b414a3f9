// Fifth-order WENO reconstruction of Jiang & Shu (1996), doi:10.1006/jcph.1996.0130, as used in
// section 4.2 of the source paper, with its misprints corrected (docs/numerics.md): the second
// terms of IS_1 and IS_2 are 1/4 (Q_{i-1} - Q_{i+1})^2 and 1/4 (3 Q_i - 4 Q_{i+1} + Q_{i+2})^2, and
// alpha_k = C_k / (eps + IS_k)^p with exponent p a parameter (Jiang & Shu: p = 2; the paper prints 1).
#pragma once

#include <array>
#include <cmath>
#include <span>
#include <string>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/reconstruction/concepts.hpp"

namespace hilde::reconstruction {

namespace detail {
/// Smoothness indicators of the three candidate stencils for the value at the right edge of
/// cell c (a = Q_{c-2}, b = Q_{c-1}, c = Q_c, d = Q_{c+1}, e = Q_{c+2}).
struct WenoCandidates {
  std::array<Real, 3> q;   // candidate edge values q_0, q_1, q_2
  std::array<Real, 3> is;  // smoothness indicators IS_0, IS_1, IS_2
};

inline WenoCandidates weno5_candidates(Real a, Real b, Real c, Real d, Real e) {
  constexpr Real k13_12 = 13.0 / 12.0;
  WenoCandidates w;
  w.q[0] = (2.0 * a - 7.0 * b + 11.0 * c) / 6.0;
  w.q[1] = (-b + 5.0 * c + 2.0 * d) / 6.0;
  w.q[2] = (2.0 * c + 5.0 * d - e) / 6.0;
  const Real t0 = a - 2.0 * b + c, u0 = a - 4.0 * b + 3.0 * c;
  const Real t1 = b - 2.0 * c + d, u1 = b - d;
  const Real t2 = c - 2.0 * d + e, u2 = 3.0 * c - 4.0 * d + e;
  w.is[0] = k13_12 * t0 * t0 + 0.25 * u0 * u0;
  w.is[1] = k13_12 * t1 * t1 + 0.25 * u1 * u1;
  w.is[2] = k13_12 * t2 * t2 + 0.25 * u2 * u2;
  return w;
}

inline Real ipow(Real x, int p) {
  Real r = x;
  for (int k = 1; k < p; ++k) r *= x;
  return r;
}

/// Jiang-Shu edge values of N independent 5-cell windows at once: out[l] is the value at the
/// right edge of the middle cell of {a, b, c, d, e}[l] (Q_{c-2..c+2} of lane l). Each lane does
/// exactly the operations of Weno5::edge_value in the same order (weno5_candidates, then
/// weights_of with ipow unrolled for the compile-time exponent P), so the result is bitwise the
/// same; written lane by lane so that the compiler turns the loops into SIMD code. WENO5 is
/// bounded by its 7 divisions per edge value, and packed divisions cost about as much as scalar
/// ones, so this is where batching the variables of a stencil pays (docs/performance.md).
template <int P, std::size_t N>
inline void weno5_edge_values(const std::array<Real, N>& a, const std::array<Real, N>& b,
                              const std::array<Real, N>& c, const std::array<Real, N>& d,
                              const std::array<Real, N>& e, Real eps, std::array<Real, N>& out) {
  constexpr Real k13_12 = 13.0 / 12.0;
  constexpr Real c0 = 0.1, c1 = 0.6, c2 = 0.3;  // Weno5::linear_weights
  for (std::size_t l = 0; l < N; ++l) {
    const Real q0 = (2.0 * a[l] - 7.0 * b[l] + 11.0 * c[l]) / 6.0;
    const Real q1 = (-b[l] + 5.0 * c[l] + 2.0 * d[l]) / 6.0;
    const Real q2 = (2.0 * c[l] + 5.0 * d[l] - e[l]) / 6.0;
    const Real t0 = a[l] - 2.0 * b[l] + c[l], u0 = a[l] - 4.0 * b[l] + 3.0 * c[l];
    const Real t1 = b[l] - 2.0 * c[l] + d[l], u1 = b[l] - d[l];
    const Real t2 = c[l] - 2.0 * d[l] + e[l], u2 = 3.0 * c[l] - 4.0 * d[l] + e[l];
    Real b0 = eps + (k13_12 * t0 * t0 + 0.25 * u0 * u0);
    Real b1 = eps + (k13_12 * t1 * t1 + 0.25 * u1 * u1);
    Real b2 = eps + (k13_12 * t2 * t2 + 0.25 * u2 * u2);
    const Real x0 = b0, x1 = b1, x2 = b2;  // (eps + IS_k)^P, multiplied as ipow does
    for (int k = 1; k < P; ++k) {
      b0 *= x0;
      b1 *= x1;
      b2 *= x2;
    }
    const Real al0 = c0 / b0, al1 = c1 / b1, al2 = c2 / b2;
    const Real inv = 1.0 / (al0 + al1 + al2);
    out[l] = (al0 * inv) * q0 + (al1 * inv) * q1 + (al2 * inv) * q2;
  }
}

/// The same for a run-time exponent p (1..4): dispatches to the compile-time one, so that no
/// loop is left around the products. Used by Weno5::face_values and the residual loop, which
/// reconstructs all variables of a stencil, both sides, in one call.
template <std::size_t N>
inline void weno5_edge_values(Real eps, int p, const std::array<Real, N>& a, const std::array<Real, N>& b,
                              const std::array<Real, N>& c, const std::array<Real, N>& d,
                              const std::array<Real, N>& e, std::array<Real, N>& out) {
  switch (p) {
    case 1: weno5_edge_values<1>(a, b, c, d, e, eps, out); break;
    case 2: weno5_edge_values<2>(a, b, c, d, e, eps, out); break;
    case 3: weno5_edge_values<3>(a, b, c, d, e, eps, out); break;
    default: weno5_edge_values<4>(a, b, c, d, e, eps, out); break;
  }
}
}  // namespace detail

/// Jiang-Shu WENO5 on the conservative variables.
/// Parameters: `epsilon` (default 1e-2, the paper's value for transonic flow) and the integer
/// weight exponent `exponent` (default 2, Jiang & Shu; 1 is what the paper prints).
class Weno5 {
 public:
  static constexpr int stencil_size = 6;
  static constexpr int formal_order = 5;
  static constexpr std::array<Real, 3> linear_weights{0.1, 0.6, 0.3};

  Weno5() : Weno5(1e-2, 2) {}
  explicit Weno5(Real epsilon, int exponent = 2) : m_eps(epsilon), m_p(exponent) {
    require(std::isfinite(epsilon) && epsilon > 0, "Weno5: epsilon must be > 0, got " + std::to_string(epsilon));
    require(exponent >= 1 && exponent <= 4, "Weno5: weight exponent must be 1..4, got " + std::to_string(exponent));
  }
  [[nodiscard]] Real epsilon() const { return m_eps; }
  [[nodiscard]] int exponent() const { return m_p; }

  /// Nonlinear weights of the value at the right edge of the middle cell of a 5-cell window.
  [[nodiscard]] std::array<Real, 3> weights(Real a, Real b, Real c, Real d, Real e) const {
    const auto w = detail::weno5_candidates(a, b, c, d, e);
    return weights_of(w);
  }

  /// Value at the right edge of cell c from {a, b, c, d, e} = Q_{c-2..c+2}.
  [[nodiscard]] Real edge_value(Real a, Real b, Real c, Real d, Real e) const {
    const auto w = detail::weno5_candidates(a, b, c, d, e);
    const auto om = weights_of(w);
    return om[0] * w.q[0] + om[1] * w.q[1] + om[2] * w.q[2];
  }

  [[nodiscard]] FacePair<Real> face_values(std::span<const Real, 6> s) const {
    // s = Q_{i-2} .. Q_{i+3}; face i+1/2. Left: right edge of cell i. Right: left edge of
    // cell i+1, i.e. the mirrored stencil. Both at once (2 lanes); same values as
    // {edge_value(s[0], .., s[4]), edge_value(s[5], .., s[1])}.
    std::array<Real, 2> out;
    detail::weno5_edge_values(m_eps, m_p, {s[0], s[5]}, {s[1], s[4]}, {s[2], s[3]}, {s[3], s[2]}, {s[4], s[1]}, out);
    return {out[0], out[1]};
  }

 private:
  [[nodiscard]] std::array<Real, 3> weights_of(const detail::WenoCandidates& w) const {
    std::array<Real, 3> al;
    for (int k = 0; k < 3; ++k) al[k] = linear_weights[k] / detail::ipow(m_eps + w.is[k], m_p);
    const Real inv = 1.0 / (al[0] + al[1] + al[2]);
    return {al[0] * inv, al[1] * inv, al[2] * inv};
  }
  Real m_eps;
  int m_p;
};

static_assert(Reconstruction<Weno5>);
static_assert(Weno5::linear_weights[0] == 0.1 && Weno5::linear_weights[1] == 0.6 && Weno5::linear_weights[2] == 0.3,
              "detail::weno5_edge_values hard-codes the linear weights");

}  // namespace hilde::reconstruction
