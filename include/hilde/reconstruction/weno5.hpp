// Fifth-order WENO reconstruction of Jiang & Shu (1996), doi:10.1006/jcph.1996.0130, as used in
// section 4.2 of the source paper, with its misprints corrected (docs/numerics.md): the second
// terms of IS_1 and IS_2 are 1/4 (Q_{i-1} - Q_{i+1})^2 and 1/4 (3 Q_i - 4 Q_{i+1} + Q_{i+2})^2, and
// alpha_k = C_k / (eps + IS_k)^p with exponent p a parameter (Jiang & Shu: p = 2; the paper prints 1).
// Evaluation (detail::weno5_cell_edges, docs/performance.md): both edge values of a cell share the
// reciprocals (eps + IS_k)^-p and each takes one division, so the values agree with the textbook
// sequence of operations to round-off, not bitwise; face_values and the residual loop use the
// same kernel and agree bitwise with each other.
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

/// Jiang-Shu edge values of N cells at once, one cell (and variable) per lane: the window of
/// lane l is {a, b, c, d, e}[l] = Q_{i-2} .. Q_{i+2}; `right` gets the value at x_{i+1/2} and
/// `left` the value at x_{i-1/2} (the mirrored stencil), each only if requested. Written as
///   value = (sum_k alpha_k N_k) / (6 sum_k alpha_k),   alpha_k = C_k r_k,   r_k = (eps + IS_k)^-P,
/// with N_k = 6 q_k the candidates with integer coefficients: the weights and candidates of
/// Jiang & Shu, evaluated with 5 divisions per cell for both edges (the three r_k serve both,
/// since mirroring the stencil swaps IS_0 and IS_2) instead of 7 per edge value. The result
/// differs from the textbook sequence of operations by round-off only. Each lane is independent
/// and branch-free, so the compiler evaluates the lanes with SIMD instructions.
template <int P, bool Left, bool Right, std::size_t N>
inline void weno5_cell_edges(const std::array<Real, N>& a, const std::array<Real, N>& b,
                             const std::array<Real, N>& c, const std::array<Real, N>& d,
                             const std::array<Real, N>& e, Real eps, std::array<Real, N>& left,
                             std::array<Real, N>& right) {
  constexpr Real k13_12 = 13.0 / 12.0;
  constexpr Real c0 = 0.1, c1 = 0.6, c2 = 0.3;  // Weno5::linear_weights
  std::array<Real, N> lo, hi;  // local results: no possible aliasing with the inputs in the loop
  for (std::size_t l = 0; l < N; ++l) {
    // Each term is written so that reversing the window (a <-> e, b <-> d) turns the one of
    // stencil 0 into that of stencil 2 bit for bit: the reconstruction is exactly mirror-symmetric.
    const Real t0 = (a[l] + c[l]) - 2.0 * b[l], u0 = (a[l] + 3.0 * c[l]) - 4.0 * b[l];
    const Real t1 = (b[l] + d[l]) - 2.0 * c[l], u1 = b[l] - d[l];
    const Real t2 = (c[l] + e[l]) - 2.0 * d[l], u2 = (3.0 * c[l] + e[l]) - 4.0 * d[l];
    Real b0 = eps + (k13_12 * t0 * t0 + 0.25 * u0 * u0);  // eps + IS_k, then to the power P
    Real b1 = eps + (k13_12 * t1 * t1 + 0.25 * u1 * u1);
    Real b2 = eps + (k13_12 * t2 * t2 + 0.25 * u2 * u2);
    const Real x0 = b0, x1 = b1, x2 = b2;
    for (int k = 1; k < P; ++k) {
      b0 *= x0;
      b1 *= x1;
      b2 *= x2;
    }
    const Real r0 = 1.0 / b0, r1 = 1.0 / b1, r2 = 1.0 / b2;
    if constexpr (Right) {  // stencils {i-2..i}, {i-1..i+1}, {i..i+2}
      const Real al0 = c0 * r0, al1 = c1 * r1, al2 = c2 * r2;
      const Real n0 = 2.0 * a[l] - 7.0 * b[l] + 11.0 * c[l];
      const Real n1 = -b[l] + 5.0 * c[l] + 2.0 * d[l];
      const Real n2 = 2.0 * c[l] + 5.0 * d[l] - e[l];
      hi[l] = (al0 * n0 + al1 * n1 + al2 * n2) / (6.0 * (al0 + al1 + al2));
    }
    if constexpr (Left) {  // mirrored: stencils {i+2..i}, {i+1..i-1}, {i..i-2}
      const Real al0 = c0 * r2, al1 = c1 * r1, al2 = c2 * r0;
      const Real n0 = 2.0 * e[l] - 7.0 * d[l] + 11.0 * c[l];
      const Real n1 = -d[l] + 5.0 * c[l] + 2.0 * b[l];
      const Real n2 = 2.0 * c[l] + 5.0 * b[l] - a[l];
      lo[l] = (al0 * n0 + al1 * n1 + al2 * n2) / (6.0 * (al0 + al1 + al2));
    }
  }
  if constexpr (Left) left = lo;
  if constexpr (Right) right = hi;
}

/// The same for a run-time exponent p (1..4): dispatches to the compile-time one, so that no
/// loop is left around the products. Used by Weno5 and by the residual loop, which reconstructs
/// all variables of several cells in one call.
template <bool Left, bool Right, std::size_t N>
inline void weno5_cell_edges(Real eps, int p, const std::array<Real, N>& a, const std::array<Real, N>& b,
                             const std::array<Real, N>& c, const std::array<Real, N>& d,
                             const std::array<Real, N>& e, std::array<Real, N>& left, std::array<Real, N>& right) {
  switch (p) {
    case 1: weno5_cell_edges<1, Left, Right>(a, b, c, d, e, eps, left, right); break;
    case 2: weno5_cell_edges<2, Left, Right>(a, b, c, d, e, eps, left, right); break;
    case 3: weno5_cell_edges<3, Left, Right>(a, b, c, d, e, eps, left, right); break;
    default: weno5_cell_edges<4, Left, Right>(a, b, c, d, e, eps, left, right); break;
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
    std::array<Real, 1> unused, r;
    detail::weno5_cell_edges<false, true, 1>(m_eps, m_p, {a}, {b}, {c}, {d}, {e}, unused, r);
    return r[0];
  }

  [[nodiscard]] FacePair<Real> face_values(std::span<const Real, 6> s) const {
    // s = Q_{i-2} .. Q_{i+3}; face i+1/2. Left: right edge of cell i. Right: left edge of cell
    // i+1 (its mirrored stencil). The same numbers as the residual loop's, which reconstructs
    // both edges of every cell at once.
    std::array<Real, 1> unused, l, r;
    detail::weno5_cell_edges<false, true, 1>(m_eps, m_p, {s[0]}, {s[1]}, {s[2]}, {s[3]}, {s[4]}, unused, l);
    detail::weno5_cell_edges<true, false, 1>(m_eps, m_p, {s[1]}, {s[2]}, {s[3]}, {s[4]}, {s[5]}, r, unused);
    return {l[0], r[0]};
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
              "detail::weno5_cell_edges hard-codes the linear weights");

}  // namespace hilde::reconstruction
