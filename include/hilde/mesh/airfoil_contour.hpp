// Redistribution of nodes along a re-splined airfoil (AirfoilSpline) for an O-grid: a closed,
// periodic node list running clockwise (trailing edge -> lower surface -> leading edge -> upper
// surface -> trailing edge) from a seam at the trailing edge (the middle of the base of a blunt
// trailing edge). The interval length follows a spacing function Delta(s) of arc length on each
// surface: the smallest of a uniform base spacing, the requested LE and TE spacings at the surface
// ends and the curvature limit theta_max / |kappa|, then limited to grow by at most max_ratio per
// interval (|dDelta/ds| <= max_ratio - 1). The base spacing is solved for so that the intervals add
// up to the requested count; nodes sit where the integral of ds / Delta is an integer (exact for the
// geometric parts). See docs/grids.md.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/mesh/airfoil.hpp"

namespace hilde::mesh {

/// Parameters of the node distribution along the contour (lengths are fractions of chord).
struct ContourOptions {
  Index intervals = 192;        ///< number of intervals = distinct nodes around the closed contour
  Real le_spacing = 0.002;      ///< interval length at the leading edge (upper bound: curvature may refine)
  /// interval length at the trailing edge; a blunt base gets the even number of intervals closest to
  /// gap / te_spacing (at least 2), and the surface intervals at its corners equal the base intervals
  Real te_spacing = 0.0005;
  Real max_ratio = 1.15;        ///< largest length ratio of neighbouring intervals along the surface
  Real max_turning_deg = 4.0;   ///< curvature limit: interval <= max_turning / |kappa|
  Real sharp_te_gap = 1e-9;     ///< trailing-edge gaps up to this are treated as a sharp trailing edge
};

/// Closed node list around the airfoil, clockwise, node 0 on the seam (trailing edge). Node
/// `intervals` would be node 0 again and is not stored. A blunt trailing edge is closed by a straight
/// base with `base_intervals` (even) intervals; node 0 is its midpoint.
struct AirfoilContour {
  std::vector<Eigen::Vector2d> nodes;
  Index base_intervals = 0;
  Index te_lower = 0;      ///< node of the lower trailing-edge corner (0 for a sharp trailing edge)
  Index leading_edge = 0;  ///< node at the leading edge
  Index te_upper = 0;      ///< node of the upper trailing-edge corner (== nodes.size(), i.e. node 0, if sharp)
  Real chord = 0;
  Eigen::Vector2d le_point = Eigen::Vector2d::Zero(), te_point = Eigen::Vector2d::Zero();
  Real le_spacing = 0;        ///< achieved: larger of the two intervals at the LE node / chord
  Real te_spacing = 0;        ///< achieved: largest surface interval at a TE corner / chord
  Real max_ratio = 0;         ///< achieved: largest length ratio of neighbouring intervals
  Real max_turning_deg = 0;   ///< achieved: largest angle between neighbouring intervals, TE corners excluded
  /// too few intervals for the requested spacings: the growth ratio was raised (up to 1.3), then
  /// all spacings scaled up
  bool spacing_relaxed = false;
};

namespace detail {

/// Samples of one surface from the trailing edge (s = 0) to the leading edge (s = length).
struct SurfaceTable {
  std::vector<Real> t, s, curvature_limit;
  [[nodiscard]] Real length() const { return s.back(); }
};

inline SurfaceTable make_surface_table(const AirfoilSpline& sp, Real t_te, Real t_le, Real dt_max, Real theta) {
  std::vector<Real> breaks{t_te};
  const Real lo = std::min(t_te, t_le), hi = std::max(t_te, t_le);
  std::vector<Real> inner;
  for (const Real k : sp.knots())
    if (k > lo && k < hi) inner.push_back(k);
  if (t_te > t_le) std::reverse(inner.begin(), inner.end());
  breaks.insert(breaks.end(), inner.begin(), inner.end());
  breaks.push_back(t_le);
  SurfaceTable tab;
  tab.t.push_back(t_te);
  tab.s.push_back(0.0);
  // 3-point Gauss-Legendre on [0, 1]
  const std::array<Real, 3> gx{0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
  const std::array<Real, 3> gw{5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
  for (std::size_t b = 0; b + 1 < breaks.size(); ++b) {
    const Real u0 = breaks[b], u1 = breaks[b + 1];
    const auto pieces = static_cast<int>(std::clamp(std::ceil(std::abs(u1 - u0) / dt_max), 4.0, 1e5));
    for (int q = 0; q < pieces; ++q) {
      const Real a = u0 + (u1 - u0) * q / pieces, c = u0 + (u1 - u0) * (q + 1) / pieces;
      Real len = 0;
      for (int g = 0; g < 3; ++g) len += gw[static_cast<std::size_t>(g)] * sp.derivative(a + (c - a) * gx[static_cast<std::size_t>(g)]).norm();
      tab.t.push_back(q + 1 == pieces ? u1 : c);
      tab.s.push_back(tab.s.back() + len * std::abs(c - a));
    }
  }
  tab.curvature_limit.resize(tab.t.size());
  for (std::size_t q = 0; q < tab.t.size(); ++q) {
    const Real k = std::abs(sp.curvature(tab.t[q]));
    tab.curvature_limit[q] = k > 0 ? theta / k : std::numeric_limits<Real>::max();
  }
  return tab;
}

/// Spacing function on the samples for base spacing `base` (growth-limited envelope). Where Delta
/// grows linearly with slope ln(ratio), the nodes (integer values of int ds / Delta) are in geometric
/// progression with exactly that ratio, and an interval starting at s has the length
/// Delta(s) (ratio - 1) / ln(ratio); the interval-length limits are converted to Delta with that factor.
/// Writes into `d` (resized; reusing one buffer over a search spares a large allocation per call).
inline void surface_spacing(const SurfaceTable& tab, Real base, Real te, Real le, Real ratio, std::vector<Real>& d) {
  const std::size_t n = tab.t.size();
  const Real slope = std::log(ratio), f = slope / (ratio - 1.0);
  d.resize(n);
  for (std::size_t q = 0; q < n; ++q) d[q] = f * std::min(base, tab.curvature_limit[q]);
  d.front() = std::min(d.front(), f * te);
  d.back() = std::min(d.back(), f * le);
  for (std::size_t q = 1; q < n; ++q) d[q] = std::min(d[q], d[q - 1] + slope * (tab.s[q] - tab.s[q - 1]));
  for (std::size_t q = n - 1; q-- > 0;) d[q] = std::min(d[q], d[q + 1] + slope * (tab.s[q + 1] - tab.s[q]));
}

inline std::vector<Real> surface_spacing(const SurfaceTable& tab, Real base, Real te, Real le, Real ratio) {
  std::vector<Real> d;
  surface_spacing(tab, base, te, le, ratio, d);
  return d;
}

/// Integral of ds / Delta over one sample piece, Delta linear in s (exact).
inline Real piece_count(Real ds, Real d0, Real d1) {
  const Real m = d1 - d0;
  if (std::abs(m) <= 1e-9 * d0) return ds * 2.0 / (d0 + d1);
  return ds * std::log(d1 / d0) / m;
}

inline Real interval_count(const SurfaceTable& tab, const std::vector<Real>& d) {
  Real c = 0;
  for (std::size_t q = 0; q + 1 < d.size(); ++q) c += piece_count(tab.s[q + 1] - tab.s[q], d[q], d[q + 1]);
  return c;
}

/// Parameters t of the m + 1 nodes (TE to LE) where the integral of ds / Delta is 0, 1, .., m
/// (the integral is scaled to m first).
inline std::vector<Real> place_nodes(const SurfaceTable& tab, const std::vector<Real>& d, Index m) {
  const Real scale = interval_count(tab, d) / static_cast<Real>(m);
  std::vector<Real> t{tab.t.front()};
  Real acc = 0;  // count up to sample q
  std::size_t q = 0;
  for (Index k = 1; k < m; ++k) {
    const Real target = static_cast<Real>(k) * scale;
    for (;;) {
      const Real ds = tab.s[q + 1] - tab.s[q];
      const Real c = piece_count(ds, d[q], d[q + 1]);
      if (acc + c >= target || q + 2 == d.size()) {
        const Real rem = std::clamp(target - acc, 0.0, c);
        const Real slope = (d[q + 1] - d[q]) / ds;
        // solve int_0^x dx' / (d_q + slope x') = rem
        Real x = std::abs(slope * ds) <= 1e-9 * d[q] ? rem * d[q] : d[q] * std::expm1(slope * rem) / slope;
        x = std::clamp(x, 0.0, ds);
        t.push_back(tab.t[q] + (tab.t[q + 1] - tab.t[q]) * (x / ds));
        break;
      }
      acc += c;
      ++q;
    }
  }
  t.push_back(tab.t.back());
  return t;
}

/// Base spacing for which the surfaces hold `m` intervals together; returns {base, scale}: scale > 1
/// when even an unlimited base spacing needs more than m intervals (all spacings are then scaled).
inline std::array<Real, 2> solve_base_spacing(const std::vector<const SurfaceTable*>& tabs, Real te, Real le,
                                              Real ratio, Index m) {
  std::vector<Real> d;
  auto total = [&](Real base) {
    Real c = 0;
    for (const auto* tab : tabs) {
      surface_spacing(*tab, base, te, le, ratio, d);
      c += interval_count(*tab, d);
    }
    return c;
  };
  Real len = 0;
  for (const auto* tab : tabs) len = std::max(len, tab->length());
  const Real n_inf = total(len);  // a base spacing of a full surface length never binds
  if (n_inf >= static_cast<Real>(m)) return {len, n_inf / static_cast<Real>(m)};
  Real a = std::log(1e-6 * std::min(te, le)), b = std::log(len);
  for (int it = 0; it < 100; ++it) {
    const Real mid = 0.5 * (a + b);
    const bool last = mid == a || mid == b;  // no double between a and b: the bounds stay put from here on
    (total(std::exp(mid)) > static_cast<Real>(m) ? a : b) = mid;
    if (last) break;
  }
  return {std::exp(0.5 * (a + b)), 1.0};
}

}  // namespace detail

/// Redistributes `opt.intervals` nodes along the spline (see the file comment). Throws
/// std::invalid_argument for bad options.
inline AirfoilContour redistribute(const AirfoilSpline& sp, const ContourOptions& opt = {}) {
  require(opt.intervals >= 16, "ContourOptions: intervals must be >= 16");
  require(opt.le_spacing > 0 && opt.te_spacing > 0 && opt.le_spacing < 0.5 && opt.te_spacing < 0.5,
          "ContourOptions: le_spacing and te_spacing must be in (0, 0.5) chords");
  require(opt.max_ratio > 1.0 && opt.max_ratio <= 2.0, "ContourOptions: max_ratio must be in (1, 2]");
  require(opt.max_turning_deg > 0 && opt.max_turning_deg <= 45, "ContourOptions: max_turning_deg must be in (0, 45]");
  const Real chord = sp.chord(), gap = sp.te_gap();
  const Real te = opt.te_spacing * chord, le = opt.le_spacing * chord;
  const bool sharp = gap <= opt.sharp_te_gap * chord;
  const Index nb = sharp ? 0 : 2 * std::max<Index>(1, std::lround(gap / (2.0 * te)));
  // blunt: the surface intervals at the corners equal the base intervals (continuous spacing)
  const Real te_corner = sharp ? te : gap / static_cast<Real>(nb);
  const Index m = opt.intervals - nb;
  require(m >= 8, "ContourOptions: " + std::to_string(opt.intervals) + " intervals leave fewer than 8 for the "
                      "surfaces after the " + std::to_string(nb) + " on the trailing-edge base; raise intervals or te_spacing");

  const Real dt_max = 0.1 * std::min(te_corner, le);
  const Real theta = opt.max_turning_deg * 3.14159265358979323846 / 180.0;
  const auto lower = detail::make_surface_table(sp, sp.t_end(), sp.t_leading_edge(), dt_max, theta);
  const auto upper = detail::make_surface_table(sp, 0.0, sp.t_leading_edge(), dt_max, theta);
  // Too few intervals for the requested spacings at max_ratio: raise the ratio (up to 1.3) before
  // scaling all spacings up.
  Real ratio = opt.max_ratio;
  std::vector<Real> d_scratch;
  auto n_unlimited = [&](Real g) {
    const Real big = std::max(lower.length(), upper.length());
    detail::surface_spacing(lower, big, te_corner, le, g, d_scratch);
    const Real n_low = detail::interval_count(lower, d_scratch);
    detail::surface_spacing(upper, big, te_corner, le, g, d_scratch);
    return n_low + detail::interval_count(upper, d_scratch);
  };
  if (n_unlimited(ratio) > static_cast<Real>(m)) {
    const Real g_max = std::max(opt.max_ratio, 1.3);
    if (n_unlimited(g_max) >= static_cast<Real>(m)) {
      ratio = g_max;
    } else {
      Real a = ratio, b = g_max;
      for (int it = 0; it < 60; ++it) {
        const Real mid = 0.5 * (a + b);
        const bool last = mid == a || mid == b;  // as in solve_base_spacing
        (n_unlimited(mid) > static_cast<Real>(m) ? a : b) = mid;
        if (last) break;
      }
      ratio = b;
    }
  }
  const auto [base, scale] = detail::solve_base_spacing({&lower, &upper}, te_corner, le, ratio, m);
  AirfoilContour c;
  c.spacing_relaxed = scale > 1.0 + 1e-12 || ratio > opt.max_ratio;
  auto spacing_for = [&, base_ = base, scale_ = scale](const detail::SurfaceTable& tab) {
    auto d = detail::surface_spacing(tab, base_, te_corner, le, ratio);
    for (auto& v : d) v *= scale_;
    return d;
  };
  const Real n_lower = detail::interval_count(lower, spacing_for(lower));
  const Index m_lower = std::clamp<Index>(std::lround(n_lower), 4, m - 4);
  const Index m_upper = m - m_lower;
  auto surface_t = [&](const detail::SurfaceTable& tab, Index ms) {
    const auto [b, s] = detail::solve_base_spacing({&tab}, te_corner, le, ratio, ms);
    auto d = detail::surface_spacing(tab, b, te_corner, le, ratio);
    for (auto& v : d) v *= s;
    return detail::place_nodes(tab, d, ms);
  };
  const auto t_lower = surface_t(lower, m_lower);  // TE corner -> LE
  const auto t_upper = surface_t(upper, m_upper);  // TE corner -> LE

  const Eigen::Vector2d p_up = sp.point(0.0), p_lo = sp.point(sp.t_end());
  const Eigen::Vector2d mid = 0.5 * (p_up + p_lo);
  const Index half = nb / 2;
  auto& nodes = c.nodes;
  if (sharp) {
    nodes.push_back(mid);
  } else {
    for (Index q = 0; q < half; ++q) nodes.push_back(mid + (static_cast<Real>(q) / half) * (p_lo - mid));
  }
  for (Index k = sharp ? 1 : 0; k < m_lower; ++k) nodes.push_back(sp.point(t_lower[static_cast<std::size_t>(k)]));
  const Index k_end = sharp ? 1 : 0;
  for (Index k = m_upper; k >= k_end; --k) nodes.push_back(sp.point(t_upper[static_cast<std::size_t>(k)]));
  if (!sharp)
    for (Index q = 1; q < half; ++q) nodes.push_back(p_up + (static_cast<Real>(q) / half) * (mid - p_up));

  c.base_intervals = nb;
  c.te_lower = half;
  c.leading_edge = half + m_lower;
  c.te_upper = half + m_lower + m_upper;
  c.chord = chord;
  c.le_point = sp.leading_edge();
  c.te_point = sp.trailing_edge();
  nodes[static_cast<std::size_t>(c.leading_edge)] = sp.leading_edge();  // the same point, exactly

  // Achieved figures.
  const auto n = static_cast<Index>(nodes.size());
  auto at = [&](Index i) -> const Eigen::Vector2d& { return nodes[static_cast<std::size_t>(((i % n) + n) % n)]; };
  auto len = [&](Index i) { return (at(i + 1) - at(i)).norm(); };  // interval i: node i -> i + 1
  const Index le_i = c.leading_edge;
  c.le_spacing = std::max(len(le_i - 1), len(le_i)) / chord;
  c.te_spacing = std::max(len(c.te_lower), len(c.te_upper - 1)) / chord;
  for (Index i = 0; i < n; ++i) {
    const Real a = len(i - 1), b = len(i);
    c.max_ratio = std::max(c.max_ratio, std::max(a / b, b / a));
    const bool corner = i == c.te_lower || i == c.te_upper % n;
    if (!corner) {
      const Eigen::Vector2d u = at(i) - at(i - 1), v = at(i + 1) - at(i);
      const Real ang = std::atan2(std::abs(detail::cross2(u, v)), u.dot(v)) * 180.0 / 3.14159265358979323846;
      c.max_turning_deg = std::max(c.max_turning_deg, ang);
    }
  }
  return c;
}

}  // namespace hilde::mesh
