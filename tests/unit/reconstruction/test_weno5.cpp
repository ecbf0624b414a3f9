// Jiang-Shu WENO5 (and WENO-Z where it tells something) on plain values: order of the edge value on
// smooth cell averages, recovery of the linear weights, weights at a step, no new extrema next to a
// discontinuity, what the weight exponent does, and rejection of invalid parameters.
//
// About epsilon: the weights use alpha_k = C_k / (eps + IS_k)^p with an *absolute* eps (default
// 1e-2, the paper's value). IS_k scales like (data jump per cell)^2, so for O(1) smooth data and
// h <= 1/20 the indicators are far below 1e-2 and the weights are the linear ones: the default then
// tests the linear 5th-order scheme, not the nonlinear weights. The nonlinear mechanism is tested
// with eps = 1e-12 (negligible next to every IS_k here); the default is tested too, and the last
// sections show what the absolute eps does to a small jump.
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <span>
#include <stdexcept>
#include <vector>

#include "hilde/reconstruction/weno5.hpp"
#include "hilde/reconstruction/weno5z.hpp"

using namespace hilde;
using reconstruction::Weno5;
using reconstruction::Weno5Z;

namespace {
constexpr Real pi = 3.14159265358979323846;

/// Exact cell averages of f on n cells of [x0, x1] plus 3 ghost cells per side, from a primitive F.
std::vector<Real> averages_from_primitive(int n, Real x0, Real x1, const std::function<Real(Real)>& primitive) {
  const Real h = (x1 - x0) / n;
  std::vector<Real> q;
  for (int i = -3; i < n + 3; ++i) {
    const Real a = x0 + i * h;
    q.push_back((primitive(a + h) - primitive(a)) / h);
  }
  return q;
}

/// Cell averages by a composite 5-point Gauss-Legendre rule (8 sub-cells: error ~ (h/8)^10).
std::vector<Real> averages_by_quadrature(int n, Real x0, Real x1, const std::function<Real(Real)>& f) {
  const Real a5 = std::sqrt(5 - 2 * std::sqrt(10.0 / 7)) / 3, b5 = std::sqrt(5 + 2 * std::sqrt(10.0 / 7)) / 3;
  const Real wa = (322 + 13 * std::sqrt(70.0)) / 900, wb = (322 - 13 * std::sqrt(70.0)) / 900;
  const std::array<Real, 5> xg{-b5, -a5, 0.0, a5, b5}, wg{wb, wa, 128.0 / 225, wa, wb};
  const Real h = (x1 - x0) / n;
  constexpr int sub = 8;
  std::vector<Real> q;
  for (int i = -3; i < n + 3; ++i) {
    Real s = 0;
    for (int k = 0; k < sub; ++k) {
      const Real c = x0 + i * h + (k + 0.5) * h / sub;
      for (int m = 0; m < 5; ++m) s += 0.5 * wg[m] * f(c + 0.5 * h / sub * xg[m]);
    }
    q.push_back(s / sub);
  }
  return q;
}

/// Max over the n interior cells of |edge value at the right edge - f(x_{i+1/2})|.
template <class R>
Real max_edge_error(const R& r, int n, Real x0, Real x1, const std::vector<Real>& q,
                    const std::function<Real(Real)>& f) {
  const Real h = (x1 - x0) / n;
  Real e = 0;
  for (int i = 0; i < n; ++i) {
    const std::size_t c = static_cast<std::size_t>(i + 3);
    const Real v = r.edge_value(q[c - 2], q[c - 1], q[c], q[c + 1], q[c + 2]);
    e = std::max(e, std::abs(v - f(x0 + (i + 1) * h)));
  }
  return e;
}

Real order(Real e_coarse, Real e_fine) { return std::log2(e_coarse / e_fine); }

/// Largest excursion of a face value outside [min, max] of the two cells next to the face,
/// relative to `scale`, over all faces of q with a full stencil.
template <class R>
Real worst_excursion(const R& r, const std::vector<Real>& q, Real scale) {
  Real worst = 0;
  for (std::size_t f = 3; f + 3 <= q.size(); ++f) {
    std::array<Real, 6> s;
    for (std::size_t m = 0; m < 6; ++m) s[m] = q[f - 3 + m];
    const auto fp = r.face_values(std::span<const Real, 6>(s));
    const Real lo = std::min(s[2], s[3]), hi = std::max(s[2], s[3]);
    for (Real v : {fp.left, fp.right}) worst = std::max({worst, (v - hi) / scale, (lo - v) / scale});
  }
  return worst;
}

/// Exact cell averages of a step of height `jump` at x_s = 0.5 + (k/8) h on top of b sin(2 pi x),
/// n cells on [0, 1].
std::vector<Real> step_averages(int n, int k, Real jump, Real b) {
  const Real h = 1.0 / n;
  const Real xs = 0.5 + k * h / 8;
  return averages_from_primitive(
      n, 0.0, 1.0, [=](Real x) { return (x > xs ? jump * (x - xs) : 0.0) - b * std::cos(2 * pi * x) / (2 * pi); });
}
}  // namespace

TEST_CASE("WENO5 edge value is 5th order on smooth monotone data", "[reconstruction][weno5]") {
  // f = exp(x): no critical point, so the Jiang-Shu weights are C_k + O(h^2) and the edge value
  // is 5th order. Grids stop at 160 cells: below ~1e-12 the error is round-off of (F(b)-F(a))/h.
  const std::function<Real(Real)> f = [](Real x) { return std::exp(x); };
  for (Real eps : {1e-12, 1e-2}) {
    const Weno5 w(eps);
    std::vector<Real> err;
    for (int n : {20, 40, 80, 160}) err.push_back(max_edge_error(w, n, 0, 1, averages_from_primitive(n, 0, 1, f), f));
    INFO("eps = " << eps << ": errors " << err[0] << " " << err[1] << " " << err[2] << " " << err[3]);
    // measured, eps = 1e-12: orders 4.98, 4.99, 4.98; eps = 1e-2: 5.73, 5.82, 5.34 (the weights
    // move from nonlinear towards linear as h falls, which adds to the apparent order)
    for (std::size_t k = 1; k < err.size(); ++k) CHECK(order(err[k - 1], err[k]) > 4.8);
    CHECK(err.back() < (eps < 1e-6 ? 5e-12 : 1e-12));
  }
}

TEST_CASE("WENO5 edge value is 5th order on a periodic sine (critical points, f''' = 0 there)",
          "[reconstruction][weno5]") {
  const std::function<Real(Real)> f = [](Real x) { return std::sin(2 * pi * x); };
  const std::function<Real(Real)> fi = [](Real x) { return -std::cos(2 * pi * x) / (2 * pi); };
  const Weno5 w(1e-12);
  std::vector<Real> err;
  for (int n : {40, 80, 160, 320}) err.push_back(max_edge_error(w, n, 0, 1, averages_from_primitive(n, 0, 1, fi), f));
  // measured: 1.12e-5, 3.49e-7, 1.09e-8, 3.40e-10 (order 5.00)
  for (std::size_t k = 1; k < err.size(); ++k) CHECK(order(err[k - 1], err[k]) > 4.9);
}

TEST_CASE("Jiang-Shu weights lose order at a critical point with f''' != 0; WENO-Z does not",
          "[reconstruction][weno5]") {
  // Henrick, Aslam & Powers (2005): f = sin(pi x - sin(pi x)/pi) has f' = 0, f''' != 0 at its
  // extrema; with eps -> 0 the Jiang-Shu weights deviate from C_k by O(h) there. This pins the
  // known behaviour (measured max-norm orders 80 -> 160 -> 320: 4.29, 4.14 for Jiang-Shu,
  // 4.99, 5.00 for WENO-Z), and shows that the default eps = 1e-2 hides it at these grids.
  const std::function<Real(Real)> f = [](Real x) { return std::sin(pi * x - std::sin(pi * x) / pi); };
  auto errors = [&](const auto& r) {
    std::vector<Real> e;
    for (int n : {80, 160, 320}) e.push_back(max_edge_error(r, n, -1, 1, averages_by_quadrature(n, -1, 1, f), f));
    return e;
  };
  const auto js = errors(Weno5(1e-40));
  const auto z = errors(Weno5Z(1e-40));
  const auto js_default = errors(Weno5());
  CHECK(order(js[1], js[2]) < 4.5);
  CHECK(order(js[1], js[2]) > 3.5);
  CHECK(order(z[1], z[2]) > 4.9);
  CHECK(order(js_default[1], js_default[2]) > 5.0);  // measured 5.47: weights ~linear at eps = 1e-2
}

TEST_CASE("WENO5 recovers the linear weights {0.1, 0.6, 0.3} on smooth data", "[reconstruction][weno5]") {
  const std::function<Real(Real)> fi = [](Real x) { return std::exp(x); };
  auto max_deviation = [&](const Weno5& w, int n) {
    const auto q = averages_from_primitive(n, 0, 1, fi);
    Real dev = 0;
    for (std::size_t c = 3; c < q.size() - 3; ++c) {
      const auto om = w.weights(q[c - 2], q[c - 1], q[c], q[c + 1], q[c + 2]);
      CHECK(om[0] + om[1] + om[2] == Approx(1.0).epsilon(1e-14));
      for (int k = 0; k < 3; ++k) dev = std::max(dev, std::abs(om[k] - Weno5::linear_weights[k]));
    }
    return dev;
  };
  const Weno5 tiny(1e-12);
  // measured: 2.93e-4 (40), 7.42e-5 (80), 1.87e-5 (160): omega_k - C_k = O(h^2), the condition
  // for 5th order of Jiang & Shu
  const Real d80 = max_deviation(tiny, 80), d160 = max_deviation(tiny, 160);
  CHECK(d160 < 2.5e-5);
  CHECK(order(d80, d160) > 1.9);
  // with the absolute eps = 1e-2 the IS_k (~h^2 e^2) vanish next to eps: O(h^4), measured 5.2e-7
  CHECK(max_deviation(Weno5(), 160) < 1e-6);
  // exactly linear data: all IS_k equal, so the weights are the linear ones to round-off
  const auto om = tiny.weights(1, 2, 3, 4, 5);
  for (int k = 0; k < 3; ++k) CHECK(om[k] == Approx(Weno5::linear_weights[k]).margin(1e-14));
}

TEST_CASE("WENO5 weights at a step: ~0 on every stencil that crosses it", "[reconstruction][weno5]") {
  // Window {a, b, c, d, e} = Q_{c-2..c+2}; S0 = {a,b,c}, S1 = {b,c,d}, S2 = {c,d,e}.
  const Weno5 w;  // eps = 1e-2, p = 2; unit jump
  {
    const auto om = w.weights(0, 0, 0, 1, 1);  // jump between c and d: S1, S2 cross it
    CHECK(om[0] > 0.999);
    CHECK(om[1] < 5e-4);  // measured 3.32e-4
    CHECK(om[2] < 5e-5);  // measured 2.68e-5
  }
  {
    const auto om = w.weights(0, 0, 1, 1, 1);  // jump between b and c: S0, S1 cross it
    CHECK(om[2] > 0.999);
    CHECK(om[0] < 1e-5);  // measured 2.98e-6
    CHECK(om[1] < 2e-4);  // measured 1.11e-4
  }
  {
    const auto om = w.weights(0, 1, 1, 1, 1);       // jump between a and b: only S0 crosses it
    CHECK(om[0] < 1e-5);                            // measured 6.16e-6
    CHECK(om[1] == Approx(2.0 / 3).epsilon(1e-4));  // S1, S2 keep their linear ratio 0.6 : 0.3
    CHECK(om[2] == Approx(1.0 / 3).epsilon(1e-4));
  }
  {
    const auto om = w.weights(0, 0, 0, 0, 1);  // jump between d and e: only S2 crosses it
    CHECK(om[2] < 5e-5);                       // measured 2.38e-5
    CHECK(om[0] == Approx(1.0 / 7).epsilon(1e-3));
    CHECK(om[1] == Approx(6.0 / 7).epsilon(1e-3));
  }
  // With a negligible eps the crossing weights scale like (eps / IS)^p: ~1e-12 for p = 2.
  const auto om = Weno5(1e-6).weights(0, 0, 0, 1, 1);
  CHECK(om[1] < 1e-11);
  CHECK(om[2] < 1e-12);
}

TEST_CASE("WENO5 weight exponent: p = 1 (as printed in the paper) vs p = 2 (Jiang-Shu)", "[reconstruction][weno5]") {
  // Recorded at eps = 1e-2, unit jump between c and d (window 0, 0, 0, 1, 1):
  //   p = 1: omega = {0.949, 4.24e-2, 8.52e-3}   p = 2: omega = {0.9996, 3.32e-4, 2.68e-5}
  // p = 1 leaves ~5% of the weight on the stencils that cross the jump, p = 2 ~0.04%. On smooth
  // data both exponents give linear weights (same window, jump 1e-3: all weights within 1e-4
  // of C_k), so the exponent only matters where the data are rough.
  const Weno5 p1(1e-2, 1), p2(1e-2, 2);
  const auto o1 = p1.weights(0, 0, 0, 1, 1), o2 = p2.weights(0, 0, 0, 1, 1);
  CHECK(o1[1] + o1[2] == Approx(0.0509).epsilon(0.01));
  CHECK(o2[1] + o2[2] == Approx(3.59e-4).epsilon(0.01));
  CHECK(o1[1] + o1[2] > 100 * (o2[1] + o2[2]));
  // Excursions beyond the two cells of a face at a unit step (next test), worst over the step
  // positions: p = 1 7.83e-3, p = 2 3.61e-3 of the jump; for a step exactly on a face (no
  // intermediate cell) p = 1 3.26e-3, p = 2 2.10e-5.
  Real worst_p1 = 0, worst_p2 = 0;
  for (int k = 0; k < 8; ++k) {
    const auto q = step_averages(40, k, 1.0, 0.0);
    worst_p1 = std::max(worst_p1, worst_excursion(p1, q, 1.0));
    worst_p2 = std::max(worst_p2, worst_excursion(p2, q, 1.0));
  }
  CHECK(worst_p1 == Approx(7.83e-3).epsilon(0.02));
  CHECK(worst_p2 == Approx(3.61e-3).epsilon(0.02));
  const auto q0 = step_averages(40, 0, 1.0, 0.0);
  CHECK(worst_excursion(p1, q0, 1.0) == Approx(3.26e-3).epsilon(0.02));
  CHECK(worst_excursion(p2, q0, 1.0) == Approx(2.10e-5).epsilon(0.02));
  CHECK(p1.exponent() == 1);
  CHECK(p2.exponent() == 2);
}

TEST_CASE("WENO5 creates no new extrema next to a discontinuity", "[reconstruction][weno5]") {
  // A step of height 1 placed at 8 positions inside a cell (so one cell holds an intermediate
  // average). Face values may leave [min, max] of the two cells next to the face only by what the
  // weights leave on the crossing stencils.
  SECTION("pure step: excursions are small, and set by eps and p") {
    // The worst case is two cells from a cell that holds the step 1/8 or 7/8 into it: there the
    // crossing stencil's IS_k ~ (1/8)^2 is not far above eps = 1e-2.
    auto worst_over_positions = [](const Weno5& w, Real jump) {
      Real worst = 0;
      for (int k = 0; k < 8; ++k) worst = std::max(worst, worst_excursion(w, step_averages(40, k, jump, 0.0), jump));
      return worst;
    };
    CHECK(worst_over_positions(Weno5(), 1.0) < 4e-3);         // measured 3.61e-3 of the jump
    CHECK(worst_over_positions(Weno5(1e-6), 1.0) < 2e-10);    // measured 9.6e-11
    CHECK(worst_over_positions(Weno5(1e-6, 1), 1.0) < 3e-6);  // measured 1.9e-6
    // a large jump makes IS >> eps (the same as a smaller eps): round-off level
    CHECK(worst_over_positions(Weno5(), 1e3) < 1e-13);
  }
  SECTION("step on a sloped background: the excursion is the correct one-sided limit, O(h)") {
    // On 0.3 sin(2 pi x) + step at x = 0.5 the exact left limit f(0.5-) = 0 lies below both cell
    // averages next to the face (slope -0.3*2*pi): a one-sided 5th-order value must leave their
    // range by ~|f'| h / 2. Measured 2.38e-2, 1.18e-2, 5.89e-3 on 40, 80, 160 cells (eps = 1e-6):
    // it halves with h, so it is accuracy, not oscillation.
    const Real slope = 0.3 * 2 * pi;
    Real prev = 0;
    for (int n : {40, 80, 160}) {
      Real worst = 0;
      for (int k = 0; k < 8; ++k)
        worst = std::max(worst, worst_excursion(Weno5(1e-6), step_averages(n, k, 1.0, 0.3), 1.0));
      CHECK(worst < 0.55 * slope / n);
      if (prev > 0) CHECK(order(prev, worst) > 0.95);
      prev = worst;
    }
  }
  SECTION("absolute eps: a jump far below sqrt(eps) is taken for smooth data") {
    // Jump 1e-3 with eps = 1e-2: IS ~ 1e-6 << eps, the weights stay linear (previous tests) and
    // the linear 5th-order stencil overshoots by 18% of the jump. Scaling eps with the square of
    // the data scale (eps = 1e-2 * J^2) restores the unit-jump behaviour exactly.
    Real worst_abs = 0, worst_scaled = 0;
    for (int k = 0; k < 8; ++k) {
      const auto q = step_averages(40, k, 1e-3, 0.0);
      worst_abs = std::max(worst_abs, worst_excursion(Weno5(), q, 1e-3));
      worst_scaled = std::max(worst_scaled, worst_excursion(Weno5(1e-2 * 1e-6), q, 1e-3));
    }
    CHECK(worst_abs == Approx(0.1833).epsilon(0.01));
    Real worst_unit = 0;
    for (int k = 0; k < 8; ++k)
      worst_unit = std::max(worst_unit, worst_excursion(Weno5(), step_averages(40, k, 1.0, 0.0), 1.0));
    CHECK(worst_scaled == Approx(worst_unit).epsilon(1e-6));
  }
}

TEST_CASE("WENO5 face values: left is the right edge of cell i, right the mirrored left edge of cell i+1",
          "[reconstruction][weno5]") {
  const Weno5 w(1e-6);
  const std::array<Real, 6> s{0.3, 1.1, 0.7, 2.0, 1.5, 0.2};
  const auto fp = w.face_values(std::span<const Real, 6>(s));
  // equal up to round-off (an implementation may evaluate both edges of a cell at once)
  CHECK(fp.left == Approx(w.edge_value(s[0], s[1], s[2], s[3], s[4])).epsilon(1e-14));
  CHECK(fp.right == Approx(w.edge_value(s[5], s[4], s[3], s[2], s[1])).epsilon(1e-14));
  // mirroring the stencil swaps the face values
  const std::array<Real, 6> m{s[5], s[4], s[3], s[2], s[1], s[0]};
  const auto fm = w.face_values(std::span<const Real, 6>(m));
  CHECK(fm.left == Approx(fp.right).epsilon(1e-14));
  CHECK(fm.right == Approx(fp.left).epsilon(1e-14));
  // constants are reproduced exactly
  const std::array<Real, 6> k{2.5, 2.5, 2.5, 2.5, 2.5, 2.5};
  const auto fk = w.face_values(std::span<const Real, 6>(k));
  CHECK(fk.left == Approx(2.5).epsilon(1e-15));
  CHECK(fk.right == Approx(2.5).epsilon(1e-15));
}

TEST_CASE("WENO5 and WENO-Z reject invalid parameters", "[reconstruction][weno5]") {
  CHECK_THROWS_AS(Weno5(0.0), std::invalid_argument);
  CHECK_THROWS_AS(Weno5(-1e-6), std::invalid_argument);
  CHECK_THROWS_AS(Weno5(std::nan("")), std::invalid_argument);
  CHECK_THROWS_AS(Weno5(HUGE_VAL), std::invalid_argument);
  CHECK_THROWS_AS(Weno5(1e-2, 0), std::invalid_argument);
  CHECK_THROWS_AS(Weno5(1e-2, 5), std::invalid_argument);
  CHECK_THROWS_WITH(Weno5(-1.0), Catch::Contains("epsilon"));
  CHECK_NOTHROW(Weno5(1e-40, 1));
  CHECK(Weno5().epsilon() == 1e-2);
  CHECK(Weno5().exponent() == 2);
  CHECK_THROWS_AS(Weno5Z(0.0), std::invalid_argument);
  CHECK_THROWS_AS(Weno5Z(-1.0), std::invalid_argument);
  CHECK_THROWS_AS(Weno5Z(1e-40, 0), std::invalid_argument);
}
