// Steady manufactured solution through the whole implicit Navier–Stokes solver (issue 4, the
// second half of its order verification): WENO5 + LDE inviscid fluxes, Shen–Zha 4th-order
// viscous terms (Central4) with Sutherland's law, M = 0.4, Re = 200, line Gauss–Seidel pseudo
// iterations with a CFL ramp until the residual has dropped to round-off, on three grids.
//
// Problem. Q_m = free stream (rho = 1, u = (1, 0), p = 1/(gamma M^2)) plus smooth O(0.2-0.4)
// perturbations of rho, u, v, p in x, y (not separable, wave numbers 1..2.3), each multiplied by
// w = sin^6(pi s), s = (r^2 - r0^2)/(r1^2 - r0^2), which vanishes with its first five derivatives
// at both radii. The source of set_source is S = div F(Q_m) - div F_v(Q_m) of the exact PDE
// (nested dual numbers of tests/unit/viscous, exact derivatives), averaged over each cell by 4 x 4
// Gauss points on the bilinear cell map: the steady discrete solution then approximates the cell
// averages of Q_m, computed by the same quadrature, and the errors are those of the scheme.
//
// Grid and boundaries. The block topology connects a side only to a side whose nodes coincide
// (MultiBlockGrid::validate; the viscous ghost centres are also copied across interfaces), so a
// translation-periodic (doubly periodic) square is not expressible without new machinery. What
// it does support is an annulus periodic in the angle (the O-grid seam), r0 = 0.5 <= r <= r1 =
// 1.5, here with nodes distorted smoothly (sheared in the angle, stretched in the radius: skewed,
// non-orthogonal cells, the grid still closing on itself), 4n x n cells split into 2 blocks (one
// interface inside, one across the seam). Both circles are characteristic far fields towards the
// free stream, and there Q_m is the free stream to O(d^6) (d the distance to the circle), so the
// far field imposes the exact solution up to O(h^6); the uniform stream crosses the annulus and
// its hole, so inflow, outflow and tangential flow occur on both circles.
//
// Grids. On 64 x 16 and 96 x 24 cells the LDE run diverges (the error grows at the outer far
// field where the stream is tangential to it), while the same runs with flux::Roe converge
// (64 x 16: 226 iterations to 1e-10) and the LDE at M = 0.5 converges on 96 x 24: the LDE
// far-field instability at low Mach of docs/numerics.md ("LDE at a characteristic far field").
// From 128 x 32 on the LDE converges, so the CI grids are n = 32, 48, 64.
//
// Measured (WENO5 + LDE + Central4, implicit CFL 1 -> 100 in 50 iterations, residual to 1e-10
// of its start; L1 / L2 of the cell averages, volume-weighted, and max, against the exact ones):
//   cells      iter  rho L2    rho u L2  rho v L2  rho E L2   orders L1 / L2 / max vs previous
//   128 x 32    213  2.74e-4   4.83e-4   4.21e-4   1.62e-3
//   192 x 48    355  9.69e-5   2.03e-4   1.61e-4   6.50e-4    2.14-2.51 / 2.14-2.57 / 1.99-3.09
//   256 x 64    543  5.30e-5   1.13e-4   9.00e-5   3.61e-4    2.00-2.08 / 2.03-2.09 / 1.81-2.46
//   512 x 128  1500  1.32e-5   2.82e-5   2.26e-5   9.02e-5    1.99-2.01 / 1.99-2.01 / 1.90-2.08
// (the last row: hidden test, from 256 x 64, the residual 7.7e-10 of its start at the iteration
// limit, 6 minutes with the other core busy; the CI test cases about 30 s in Release on one
// core). The scheme is formally 2nd order (reconstruction of cell averages with one flux per
// face: docs/numerics.md, WENO5 "Formal order"; docs/references.md "Formal order, honestly"), and WENO5
// and Central4 do not raise that: the test asks >= 1.8 in L1 and L2 and >= 1.5 in max on the
// finest pair (measured 2.00-2.09 and 1.81-2.46; the max norm wanders by +-0.5 between pairs).
// Can it fail? (each tried on the CI grids): the whole source with the wrong sign, or only its
// viscous part (S = div F + div F_v): no steady state is reached (the residual stalls at 0.2-50
// times its start, errors 0.05-0.3), all 15 order and residual checks fail; the source's heat
// conduction with Pr = 0.70 instead of the solver's 0.72 (a 3 % error in one term): converges,
// but the finest-pair orders drop below 0, all 12 order checks fail; the viscous part left out:
// the error of rho u stays 59 times larger on 128 x 32 (a test case below).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/multiblock_solver.hpp"
#include "hilde/viscous/central4.hpp"
#include "hilde/viscous/transport.hpp"
#include "unit/viscous/dual.hpp"
#include "unit/viscous/manufactured.hpp"

using namespace hilde;

namespace {

using Phys = solver::NavierStokes<viscous::Central4>;
using Solver = solver::MultiBlockSolver<2, reconstruction::Weno5, flux::LowDiffusionECusp, time::SspRk3, 0,
                                        parallel::SerialCommunicator, Phys>;
using Vec = Eigen::Vector2d;
using Q = Eigen::Matrix<Real, 4, 1>;
constexpr Real pi = testing::pi;
constexpr Real r0 = 0.5, r1 = 1.5;

testing::FlowParameters flow() {
  testing::FlowParameters fp;
  fp.mach = 0.4;
  fp.reynolds = 200;
  return fp;  // Sutherland (T_inf = 273.15 K, S = 110.4 K), Pr = 0.72: viscous::Transport<>'s defaults
}

/// Variants of the source for the failure checks: its sign (+1 the right one; -1 was tried by
/// hand, see the header) and whether its viscous part is there (a test case drops it).
struct SourceVariant {
  Real sign = 1;
  bool viscous = true;
};

/// Primitive manufactured fields at x in any scalar type (plain, dual, nested dual).
template <class T>
testing::Fields<2, T> fields(const std::array<T, 2>& x, const testing::FlowParameters& fp) {
  using std::cos;
  using std::sin;
  const T s = (x[0] * x[0] + x[1] * x[1] - r0 * r0) / (r1 * r1 - r0 * r0);
  T w = sin(pi * s);
  w = w * w;
  w = w * w * w;  // sin^6: flat to the 5th derivative at both circles
  testing::Fields<2, T> f;
  f.rho = 1.0 + w * (0.2 * sin(1.1 * x[0] + 1.7 * x[1] + 0.4));
    f.u[0] = 1.0 + w * (0.3 * sin(2.3 * x[0] - 1.3 * x[1] + 0.1) * cos(0.4 * x[0] + 1.2 * x[1] + 0.3));
  f.u[1] = w * (0.4 * cos(1.2 * x[0] + 2.1 * x[1] + 0.7));
  f.p = fp.p_inf() * (1.0 + w * (0.25 * cos(0.8 * x[0] + 1.9 * x[1] + 0.2)));
  return f;
}

Q exact_state(const Vec& x, const testing::FlowParameters& fp) {
  const auto f = fields<Real>({x[0], x[1]}, fp);
  gas::Primitive<2> w;
  w.rho = f.rho;
  w.u << f.u[0], f.u[1];
  w.p = f.p;
  return gas::IdealGas<2>(fp.gamma).to_conserved(w);
}

/// Exact div F (inviscid flux of the Euler equations) of the manufactured fields at x.
Q exact_inviscid_divergence(const Vec& xp, const testing::FlowParameters& fp) {
  using I = testing::Dual<Real, 2>;
  const std::array<I, 2> x{I::variable(xp[0], 0), I::variable(xp[1], 1)};
  const auto f = fields<I>(x, fp);
  const I e = f.p / (fp.gamma - 1.0) + 0.5 * f.rho * (f.u[0] * f.u[0] + f.u[1] * f.u[1]);
  Q r = Q::Zero();
  for (int j = 0; j < 2; ++j) {
    const I m = f.rho * f.u[j];
    std::array<I, 4> flux{m, m * f.u[0], m * f.u[1], (e + f.p) * f.u[j]};
    flux[std::size_t(1 + j)] = flux[std::size_t(1 + j)] + f.p;
    for (int c = 0; c < 4; ++c) r[c] += flux[std::size_t(c)].d[std::size_t(j)];
  }
  return r;
}

/// The annulus of 4n x n cells, axis 0 around (the seam), axis 1 outwards, in 2 blocks.
mesh::MultiBlockGrid<2> annulus(Index n) {
  const Index ni = 4 * n, nj = n;
  mesh::StructuredGrid<2> g({ni, nj});
  for (Index i = 0; i <= ni; ++i)
    for (Index j = 0; j <= nj; ++j) {
      const Real xi = Real(i % ni) / Real(ni), eta = Real(j) / Real(nj);
      // smooth, periodic in xi: the angle sheared by up to 0.15 rad, the radius stretched
      const Real th = -2 * pi * xi - 0.15 * std::sin(pi * eta) * (1 + 0.5 * std::cos(2 * pi * xi));
      const Real r = r0 + (r1 - r0) * (eta + 0.05 * std::sin(2 * pi * eta) * (1 + 0.5 * std::sin(4 * pi * xi)));
      g.set_node({i, j}, Vec(r * std::cos(th), r * std::sin(th)));
    }
  mesh::BlockSides<2> s = mesh::o_grid_sides(mesh::SideKind::far_field);
  return mesh::split_block<2>(g, s, {2, 1});
}

/// 4-point Gauss rule on [0, 1].
constexpr std::array<Real, 4> gauss_x{0.5 - 0.5 * 0.8611363115940526, 0.5 - 0.5 * 0.3399810435848563,
                                      0.5 + 0.5 * 0.3399810435848563, 0.5 + 0.5 * 0.8611363115940526};
constexpr std::array<Real, 4> gauss_w{0.5 * 0.3478548451374538, 0.5 * 0.6521451548625461,
                                      0.5 * 0.6521451548625461, 0.5 * 0.3478548451374538};

/// Average of f over cell c of block b: 4 x 4 Gauss points on the bilinear map of its nodes.
template <class Fn>
Q cell_average(const mesh::StructuredGrid<2>& g, const std::array<Index, 2>& c, Fn&& f) {
  const Vec x00 = g.node({c[0], c[1]}), x10 = g.node({c[0] + 1, c[1]}), x01 = g.node({c[0], c[1] + 1}),
            x11 = g.node({c[0] + 1, c[1] + 1});
  Q sum = Q::Zero();
  Real area = 0;
  for (std::size_t a = 0; a < 4; ++a)
    for (std::size_t b = 0; b < 4; ++b) {
      const Real s = gauss_x[a], t = gauss_x[b];
      const Vec x = (1 - s) * (1 - t) * x00 + s * (1 - t) * x10 + (1 - s) * t * x01 + s * t * x11;
      const Vec xs = (1 - t) * (x10 - x00) + t * (x11 - x01), xt = (1 - s) * (x01 - x00) + s * (x11 - x10);
      const Real jac = std::abs(xs[0] * xt[1] - xs[1] * xt[0]) * gauss_w[a] * gauss_w[b];
      sum += jac * f(x);
      area += jac;
    }
  return sum / area;
}

struct Errors {
  std::array<Real, 4> l1{}, l2{}, max{};  // of rho, rho u, rho v, rho E
  Real residual_drop = 0;                 // last / first density residual
  Index iterations = 0;
  double seconds = 0;
};

/// The steady implicit run on the 4n x n annulus and its errors against the exact cell averages.
Errors run(Index n, SourceVariant variant = {}) {
  const auto t0 = std::chrono::steady_clock::now();
  const testing::FlowParameters fp = flow();
  gas::IdealGas<2>::Primitive w;
  w.rho = 1;
  w.u << 1, 0;
  w.p = fp.p_inf();
  Solver s(annulus(n), w, {}, {}, {}, {}, {}, {}, Phys{viscous::Transport<>(fp.reynolds, fp.mach)});
  Solver::State source, exact;
  for (int l = 0; l < s.local_blocks(); ++l) {
    const int b = s.partition().global_id(l);
    const auto& g = s.grid().blocks[std::size_t(b)];
    const auto cells = s.geometry(b).cells();
    source.emplace_back(cells, 0, 4);
    exact.emplace_back(cells, 0, 4);
    solver::for_each_cell<2>(cells, [&](const std::array<Index, 2>& c) {
      const Q src = cell_average(g, c, [&](const Vec& x) {
        Q r = exact_inviscid_divergence(x, fp);
        if (variant.viscous)
          r -= testing::exact_viscous_divergence<2>(x, fp, [&](const auto& y) { return fields(y, fp); });
        return Q(variant.sign * r);
      });
      const Q qm = cell_average(g, c, [&](const Vec& x) { return exact_state(x, fp); });
      Eigen::Map<Q>(source.back().cell(c)) = src;
      Eigen::Map<Q>(exact.back().cell(c)) = qm;
      Eigen::Map<Q>(s.state()[std::size_t(l)].cell(c)) = qm;  // start from the exact cell averages
    });
  }
  s.set_source(std::move(source));
  time::ImplicitOptions io;  // Roe-type LHS, one symmetric sweep, radial lines
  io.cfl = 100;
  io.cfl_start = 1;
  io.cfl_ramp = 50;
  Errors e;
  Real first = 0, best = 0, last = 0;
  Index since_best = 0;
  for (Index it = 0; it < 1500; ++it) {
    last = s.implicit_pseudo_step(io).l2;
    e.iterations = it + 1;
    if (it == 0) first = best = last;
    if (last < 1e-10 * first) break;
    if (last < 0.5 * best) {
      best = last;
      since_best = 0;
    } else if (++since_best > 100) {
      break;  // stalled (at round-off)
    }
  }
  e.residual_drop = last / first;
  Real vol = 0;
  for (int l = 0; l < s.local_blocks(); ++l) {
    const auto& geo = s.geometry(s.partition().global_id(l));
    solver::for_each_cell<2>(geo.cells(), [&](const std::array<Index, 2>& c) {
      const Real v = geo.volume(c);
      vol += v;
      for (std::size_t k = 0; k < 4; ++k) {
        const Real d = std::abs(s.state()[std::size_t(l)].cell(c)[k] - exact[std::size_t(l)].cell(c)[k]);
        e.l1[k] += v * d;
        e.l2[k] += v * d * d;
        e.max[k] = std::max(e.max[k], d);
      }
    });
  }
  for (std::size_t k = 0; k < 4; ++k) {
    e.l1[k] /= vol;
    e.l2[k] = std::sqrt(e.l2[k] / vol);
  }
  e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return e;
}

struct Study {
  std::vector<Index> n;
  std::vector<Errors> err;
  /// Observed order of norm `which` (0 L1, 1 L2, 2 max) of component k between grids i-1 and i.
  [[nodiscard]] Real order(std::size_t i, int which, std::size_t k) const {
    auto pick = [&](const Errors& e) { return which == 0 ? e.l1[k] : which == 1 ? e.l2[k] : e.max[k]; };
    return std::log(pick(err[i - 1]) / pick(err[i])) / std::log(Real(n[i]) / Real(n[i - 1]));
  }
};

Study study(const std::vector<Index>& grids) {
  Study st;
  st.n = grids;
  const char* names[4] = {"rho", "rho u", "rho v", "rho E"};
  for (std::size_t i = 0; i < grids.size(); ++i) {
    st.err.push_back(run(grids[i]));
    const auto& e = st.err.back();
    std::printf("steady MMS, %3td x %3td cells: %4td implicit iterations, residual drop %.2e, %.1f s\n",
                4 * grids[i], grids[i], e.iterations, e.residual_drop, e.seconds);
    for (std::size_t k = 0; k < 4; ++k) {
      std::printf("  %-6s L1 %.3e  L2 %.3e  max %.3e", names[k], e.l1[k], e.l2[k], e.max[k]);
      if (i > 0) std::printf("   orders %.2f %.2f %.2f", st.order(i, 0, k), st.order(i, 1, k), st.order(i, 2, k));
      std::printf("\n");
    }
  }
  return st;
}

}  // namespace

TEST_CASE("steady manufactured Navier-Stokes solution: 2nd order through the implicit solver", "[convergence][mms]") {
  const Study st = study({32, 48, 64});
  for (const auto& e : st.err) CHECK(e.residual_drop < 1e-8);
  const std::size_t last = st.n.size() - 1;
  for (std::size_t k = 0; k < 4; ++k) {
    INFO("component " << k);
    CHECK(st.order(last, 0, k) >= 1.8);  // L1
    CHECK(st.order(last, 1, k) >= 1.8);  // L2
    CHECK(st.order(last, 2, k) >= 1.5);  // max
  }
}

TEST_CASE("steady manufactured solution: the source without its viscous part is not converged to",
          "[convergence][mms]") {
  // the same run with S = div F(Q_m) only: the steady state solves another problem (the viscous
  // terms of Q_m unbalanced), its error stays O(div F_v), far above that of the full source;
  // measured (L2 of rho u) 2.84e-2 against 4.83e-4
  const Errors right = run(32), inviscid_only = run(32, {1.0, false});
  INFO("L2 error of rho u: full source " << right.l2[1] << ", without the viscous part " << inviscid_only.l2[1]);
  CHECK(inviscid_only.l2[1] > 20 * right.l2[1]);
}

TEST_CASE("MultiBlockSolver::set_source checks shapes and an empty source changes nothing", "[convergence][mms]") {
  const testing::FlowParameters fp = flow();
  gas::IdealGas<2>::Primitive w;
  w.rho = 1;
  w.u << 1, 0;
  w.p = fp.p_inf();
  Solver s(annulus(8), w, {}, {}, {}, {}, {}, {}, Phys{viscous::Transport<>(fp.reynolds, fp.mach)});
  // a non-uniform state, so that the residual is not zero
  for (int l = 0; l < s.local_blocks(); ++l) {
    const auto& geo = s.geometry(s.partition().global_id(l));
    solver::for_each_cell<2>(geo.cells(), [&](const std::array<Index, 2>& c) {
      Eigen::Map<Q>(s.state()[std::size_t(l)].cell(c)) = exact_state(geo.centroid(c), fp);
    });
  }
  Solver::State good, wrong_vars, wrong_cells, k0, k1, k2;
  for (int l = 0; l < s.local_blocks(); ++l) {
    const auto cells = s.geometry(s.partition().global_id(l)).cells();
    good.emplace_back(cells, 0, 4);
    wrong_vars.emplace_back(cells, 0, 3);
    wrong_cells.emplace_back(std::array<Index, 2>{cells[0], cells[1] + 1}, 0, 4);
  }
  Solver::State one_block(good.begin(), good.begin() + 1);
  CHECK_THROWS_AS(s.set_source(one_block), std::invalid_argument);
  CHECK_THROWS_AS(s.set_source(wrong_vars), std::invalid_argument);
  CHECK_THROWS_AS(s.set_source(wrong_cells), std::invalid_argument);
  CHECK(s.source().empty());
  Solver::State u = s.state();
  s.residual(u, k0);
  for (auto& f : good) std::fill(f.raw(), f.raw() + f.size(), 0.5);
  s.set_source(good);
  s.residual(u, k1);
  s.set_source({});
  s.residual(u, k2);
  bool same = true, shifted = true;
  for (std::size_t l = 0; l < k0.size(); ++l)
    solver::for_each_cell<2>(k0[l].cells(), [&](const std::array<Index, 2>& c) {
      for (int v = 0; v < 4; ++v) {
        same = same && k2[l].cell(c)[v] == k0[l].cell(c)[v];
        shifted = shifted && k1[l].cell(c)[v] == k0[l].cell(c)[v] + 0.5;
      }
    });
  CHECK(same);     // bit for bit: an empty source is no source
  CHECK(shifted);  // the source is added to k as it is (per unit volume)
}

TEST_CASE("steady manufactured solution on 128 x 32 to 512 x 128 cells (minutes)", "[.][convergence][mms]") {
  const Study st = study({32, 64, 128});
  for (const auto& e : st.err) CHECK(e.residual_drop < 1e-8);
  for (std::size_t k = 0; k < 4; ++k) {
    CHECK(st.order(2, 0, k) >= 1.8);
    CHECK(st.order(2, 1, k) >= 1.8);
  }
}
