// Manufactured smooth flow and smoothly curved grids for the viscous tests: the fields in any
// scalar type (so nested duals give their exact derivatives), the exact viscous divergence
// div F_v at a point, and block fields of cell centres and states filled from the analytic
// mapping everywhere, ghosts and corners included.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "hilde/core/index_loops.hpp"
#include "hilde/core/types.hpp"
#include "hilde/gas/ideal_gas.hpp"
#include "hilde/solver/block_field.hpp"
#include "unit/viscous/dual.hpp"

namespace hilde::testing {

inline constexpr Real pi = 3.14159265358979323846;

/// Flow parameters of the manufactured problem (Sutherland with T_inf in K, or constant mu).
struct FlowParameters {
  Real mach = 0.5;
  Real reynolds = 1.0;
  Real gamma = 1.4;
  Real prandtl = 0.72;
  Real t_inf = 273.15;
  Real sutherland_s = 110.4;
  bool sutherland = true;
  Real p_inf() const { return 1.0 / (gamma * mach * mach); }
};

/// Smooth mapping of the unit square (cube) of computational coordinates xi onto a curved block.
/// The non-separable terms mix different wave numbers along different axes: with equal ones
/// (a function of xi + eta, or sin(pi xi) sin(pi eta)) the discrete metric identity of the
/// viscous operator would hold exactly by symmetry and the test would miss its defect.
template <int D>
Eigen::Matrix<Real, D, 1> curved_mapping(const std::array<Real, D>& xi, Real amplitude = 1.0) {
  using std::cos;
  using std::sin;
  Eigen::Matrix<Real, D, 1> x;
  const Real a = amplitude;
  if constexpr (D == 2) {
    x[0] = xi[0] + a * (0.05 * sin(2 * pi * xi[1] + 0.3) + 0.03 * sin(pi * xi[0]) * sin(2 * pi * xi[1]));
    x[1] = xi[1] + a * (0.04 * sin(2 * pi * xi[0] + 0.5) + 0.03 * sin(pi * (2 * xi[0] + xi[1])));
  } else {
    x[0] = xi[0] + a * (0.04 * sin(2 * pi * xi[1] + 0.3) + 0.03 * sin(pi * xi[0]) * sin(2 * pi * xi[2]) +
                        0.02 * sin(2 * pi * xi[2]));
    x[1] = xi[1] + a * (0.04 * sin(2 * pi * xi[0] + 0.5) + 0.03 * sin(pi * (xi[1] + 2 * xi[2])));
    x[2] = xi[2] + a * (0.03 * sin(2 * pi * xi[0] + 0.2) + 0.03 * sin(2 * pi * xi[1] + 0.7) +
                        0.02 * sin(2 * pi * xi[2]) * sin(pi * xi[0]) * cos(pi * xi[1]));
  }
  return x;
}

/// Primitive manufactured fields at x: rho, velocity, p (O(1) variations, wave numbers 1..3).
template <int D, class T>
struct Fields {
  T rho;
  std::array<T, D> u;
  T p;
};

template <int D, class T>
T phase(const std::array<T, D>& x, Real k0, Real k1, Real k2, Real c) {
  T s = k0 * x[0] + k1 * x[1] + c;
  if constexpr (D == 3) s = s + k2 * x[2];
  return s;
}

template <int D, class T>
Fields<D, T> manufactured(const std::array<T, D>& x, const FlowParameters& fp) {
  using std::cos;
  using std::sin;
  Fields<D, T> f;
  f.rho = 1.0 + 0.2 * sin(phase<D>(x, 1.1, 1.7, 0.9, 0.4));
  f.u[0] = 0.6 + 0.3 * sin(phase<D>(x, 2.3, -1.3, 1.1, 0.1)) * cos(phase<D>(x, 0.4, 1.2, -0.5, 0.3));
  f.u[1] = -0.2 + 0.4 * cos(phase<D>(x, 1.2, 2.1, -0.8, 0.7));
  if constexpr (D == 3) f.u[2] = 0.1 + 0.3 * sin(phase<D>(x, -0.9, 1.4, 2.2, 1.3));
  f.p = fp.p_inf() * (1.0 + 0.25 * cos(phase<D>(x, 0.8, 1.9, -1.6, 0.2)));
  return f;
}

/// Conserved state of the manufactured fields at x.
template <int D>
Eigen::Matrix<Real, D + 2, 1> manufactured_state(const Eigen::Matrix<Real, D, 1>& x, const FlowParameters& fp) {
  std::array<Real, D> xa;
  for (int d = 0; d < D; ++d) xa[d] = x[d];
  const auto f = manufactured<D>(xa, fp);
  gas::Primitive<D> w;
  w.rho = f.rho;
  for (int d = 0; d < D; ++d) w.u[d] = f.u[d];
  w.p = f.p;
  return gas::IdealGas<D>(fp.gamma).to_conserved(w);
}

/// Exact div F_v at x (components: mass 0, momentum, energy) of the primitive fields
/// `fields(x)` (a generic callable: std::array<T, D> -> Fields<D, T> for any scalar T, nested duals
/// included), with the same physics as viscous::viscous_flux but written independently.
template <int D, class Fn>
Eigen::Matrix<Real, D + 2, 1> exact_viscous_divergence(const Eigen::Matrix<Real, D, 1>& xp, const FlowParameters& fp,
                                                       Fn&& fields) {
  using I = Dual<Real, D>;  // value + gradient
  using O = Dual<I, D>;     // (value + gradient) + gradient: second derivatives
  std::array<O, D> x;
  for (int a = 0; a < D; ++a) {
    x[a].v = I::variable(xp[a], a);
    x[a].d[a] = I(1.0);
  }
  const Fields<D, O> f = fields(x);
  const O t = fp.gamma * fp.mach * fp.mach * f.p / f.rho;
  O mu_o;
  if (fp.sutherland) {
    const Real s = fp.sutherland_s / fp.t_inf;
    mu_o = t * sqrt(t) * (1.0 + s) / (t + s) / fp.reynolds;
  } else {
    mu_o = O(I(1.0 / fp.reynolds));
  }
  // first-order quantities with their gradients (type I)
  const I mu = mu_o.v;
  const I kappa = mu / (fp.prandtl * (fp.gamma - 1.0) * fp.mach * fp.mach);
  std::array<std::array<I, D>, D> g;  // g[i][j] = du_i/dx_j
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) g[i][j] = f.u[i].d[j];
  I div = g[0][0];
  for (int i = 1; i < D; ++i) div = div + g[i][i];
  std::array<std::array<I, D>, D> tau;
  for (int i = 0; i < D; ++i)
    for (int j = 0; j < D; ++j) {
      tau[i][j] = mu * (g[i][j] + g[j][i]);
      if (i == j) tau[i][j] = tau[i][j] - (2.0 / 3.0) * mu * div;
    }
  Eigen::Matrix<Real, D + 2, 1> r = Eigen::Matrix<Real, D + 2, 1>::Zero();
  for (int j = 0; j < D; ++j) {
    I energy = kappa * t.d[j];
    for (int i = 0; i < D; ++i) {
      r[1 + i] += tau[i][j].d[j];
      energy = energy + f.u[i].v * tau[i][j];
    }
    r[D + 1] += energy.d[j];
  }
  return r;
}

/// Exact div F_v of the manufactured fields (manufactured()) at x.
template <int D>
Eigen::Matrix<Real, D + 2, 1> exact_viscous_divergence(const Eigen::Matrix<Real, D, 1>& xp, const FlowParameters& fp) {
  return exact_viscous_divergence<D>(xp, fp, [&](const auto& x) { return manufactured<D>(x, fp); });
}

/// Cell centres x((i + 1/2)/n) of an n^D block of the unit square/cube under curved_mapping,
/// ghosts and corner ghosts included.
template <int D>
solver::BlockField<D> curved_centres(Index n, int ghosts, Real amplitude = 1.0) {
  std::array<Index, D> cells;
  cells.fill(n);
  solver::BlockField<D> c(cells, ghosts, D);
  std::array<Index, D> box;
  box.fill(n + 2 * ghosts);
  for_each_index_in_box<D>(box, [&](std::array<Index, D> i) {
    std::array<Real, D> xi;
    for (int d = 0; d < D; ++d) {
      i[d] -= ghosts;
      xi[d] = (static_cast<Real>(i[d]) + 0.5) / static_cast<Real>(n);
    }
    const auto x = curved_mapping<D>(xi, amplitude);
    for (int d = 0; d < D; ++d) c.cell(i)[d] = x[d];
  });
  return c;
}

/// State field of the manufactured flow at the given cell centres (every allocated cell).
template <int D>
solver::BlockField<D> manufactured_field(const solver::BlockField<D>& centres, const FlowParameters& fp) {
  const int g = centres.ghosts();
  solver::BlockField<D> u(centres.cells(), g, D + 2);
  std::array<Index, D> box;
  for (int d = 0; d < D; ++d) box[d] = centres.extent(d);
  for_each_index_in_box<D>(box, [&](std::array<Index, D> i) {
    for (int d = 0; d < D; ++d) i[d] -= g;
    const Eigen::Map<const Eigen::Matrix<Real, D, 1>> x(centres.cell(i));
    const auto q = manufactured_state<D>(x, fp);
    for (int v = 0; v < D + 2; ++v) u.cell(i)[v] = q[v];
  });
  return u;
}

}  // namespace hilde::testing
