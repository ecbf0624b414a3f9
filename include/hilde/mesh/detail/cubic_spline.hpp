// Interpolating cubic spline of one scalar over strictly increasing knots, with not-a-knot end
// conditions (the third derivative is continuous at the second and the last-but-one knot), so the
// ends carry no artificial zero-curvature condition. Second-derivative (moment) form; the
// not-a-knot rows are folded into a tridiagonal system solved by the Thomas algorithm.
// Reference: C. de Boor, A Practical Guide to Splines (Springer, 2001), ch. IV.
#pragma once

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "hilde/core/types.hpp"

namespace hilde::mesh::detail {

/// Cubic spline s(t) through (t_k, y_k), not-a-knot ends (natural ends for 3 knots, a line for 2).
class CubicSpline {
 public:
  CubicSpline() = default;
  CubicSpline(std::vector<Real> t, std::vector<Real> y) : m_t(std::move(t)), m_y(std::move(y)) {
    const std::size_t n = m_t.size();
    if (n < 2 || m_y.size() != n) throw std::invalid_argument("CubicSpline: need at least 2 knots and one value per knot");
    for (std::size_t k = 1; k < n; ++k)
      if (!(m_t[k] > m_t[k - 1])) throw std::invalid_argument("CubicSpline: knots must increase strictly");
    m_m.assign(n, 0.0);
    if (n == 2) return;
    std::vector<Real> h(n - 1), r(n, 0.0);
    for (std::size_t k = 0; k + 1 < n; ++k) h[k] = m_t[k + 1] - m_t[k];
    for (std::size_t k = 1; k + 1 < n; ++k)
      r[k] = 6.0 * ((m_y[k + 1] - m_y[k]) / h[k] - (m_y[k] - m_y[k - 1]) / h[k - 1]);
    if (n == 3) {  // natural ends: 2 (h0 + h1) M1 = r1
      m_m[1] = r[1] / (2.0 * (h[0] + h[1]));
      return;
    }
    // Unknowns M_1 .. M_{n-2}; rows k = 1 .. n-2: a_k M_{k-1} + b_k M_k + c_k M_{k+1} = r_k.
    const std::size_t m = n - 2;
    std::vector<Real> a(m), b(m), c(m), d(m);
    for (std::size_t q = 0; q < m; ++q) {
      const std::size_t k = q + 1;
      a[q] = h[k - 1];
      b[q] = 2.0 * (h[k - 1] + h[k]);
      c[q] = h[k];
      d[q] = r[k];
    }
    // not-a-knot at t_1: M_0 = ((h0 + h1) M_1 - h0 M_2) / h1, substituted into row 1
    b[0] += h[0] * (h[0] + h[1]) / h[1];
    c[0] -= h[0] * h[0] / h[1];
    a[0] = 0.0;
    // not-a-knot at t_{n-2}: M_{n-1} = ((h_{n-2} + h_{n-3}) M_{n-2} - h_{n-2} M_{n-3}) / h_{n-3}
    const Real hl = h[n - 2], hp = h[n - 3];
    b[m - 1] += hl * (hl + hp) / hp;
    a[m - 1] -= hl * hl / hp;
    c[m - 1] = 0.0;
    for (std::size_t q = 1; q < m; ++q) {  // Thomas forward sweep (m >= 2 here)
      const Real w = a[q] / b[q - 1];
      b[q] -= w * c[q - 1];
      d[q] -= w * d[q - 1];
    }
    std::vector<Real> x(m);
    x[m - 1] = d[m - 1] / b[m - 1];
    for (std::size_t q = m - 1; q-- > 0;) x[q] = (d[q] - c[q] * x[q + 1]) / b[q];
    for (std::size_t q = 0; q < m; ++q) m_m[q + 1] = x[q];
    m_m[0] = ((h[0] + h[1]) * m_m[1] - h[0] * m_m[2]) / h[1];
    m_m[n - 1] = ((hl + hp) * m_m[n - 2] - hl * m_m[n - 3]) / hp;
  }

  [[nodiscard]] const std::vector<Real>& knots() const { return m_t; }
  [[nodiscard]] Real value(Real t) const { return eval(t, 0); }
  [[nodiscard]] Real first(Real t) const { return eval(t, 1); }
  [[nodiscard]] Real second(Real t) const { return eval(t, 2); }

  /// Interval k with t_k <= t <= t_{k+1} (clamped to the end intervals).
  [[nodiscard]] std::size_t interval(Real t) const {
    const auto it = std::upper_bound(m_t.begin(), m_t.end(), t);
    const std::size_t k = it == m_t.begin() ? 0 : static_cast<std::size_t>(it - m_t.begin()) - 1;
    return std::min(k, m_t.size() - 2);
  }

 private:
  [[nodiscard]] Real eval(Real t, int derivative) const {
    const std::size_t k = interval(t);
    const Real h = m_t[k + 1] - m_t[k];
    const Real a = (m_t[k + 1] - t) / h, b = (t - m_t[k]) / h;
    const Real m0 = m_m[k], m1 = m_m[k + 1];
    switch (derivative) {
      case 0:
        return a * m_y[k] + b * m_y[k + 1] + ((a * a * a - a) * m0 + (b * b * b - b) * m1) * h * h / 6.0;
      case 1:
        return (m_y[k + 1] - m_y[k]) / h + ((1.0 - 3.0 * a * a) * m0 + (3.0 * b * b - 1.0) * m1) * h / 6.0;
      default:
        return a * m0 + b * m1;
    }
  }

  std::vector<Real> m_t, m_y, m_m;
};

}  // namespace hilde::mesh::detail
