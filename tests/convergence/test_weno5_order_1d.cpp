// Observed order of WENO5 + LDE + SSP-RK3 on a smooth nonlinear 1D Euler solution: an isentropic
// simple wave before it steepens into a shock.
//
// Exact solution. With J- = u - 2c/(g-1) uniform, the flow is a simple wave: u + c is constant
// along the C+ characteristics dx/dt = u + c, and c = c0 + (g-1)/2 u everywhere, so
//   u(x, t) = u0(xi)  with  x = xi + (c0 + (g+1)/2 u0(xi)) t,
// solved for xi by Newton (the map is monotone before breaking, t < t_b = 1 / ((g+1)/2 A 2 pi)).
// Isentropy p = rho^g / g with rho = (c/c0)^(2/(g-1)) (c0 = 1 at rho = 1) closes the state.
// Exact cell averages of the conserved variables: 5-point Gauss-Legendre per cell.
//
// Time step. SSP-RK3 contributes O(dt^3); with dt = C h^(5/3) that is O(h^5), the same order as
// the space error, so the observed order measures the scheme and not the time integrator. C is
// chosen so that the coarsest grid runs at CFL ~ 0.4; advance_to's max_dt imposes the cap on
// every grid (the stable CFL step then never binds on the finer ones).
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <vector>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/cartesian_solver.hpp"

using namespace hilde;

namespace {
constexpr Real pi = 3.14159265358979323846;
using G1 = gas::IdealGas<1>;
using Solver = solver::CartesianSolver<1, reconstruction::Weno5, flux::LowDiffusionECusp>;

struct SimpleWave {
  Real gamma = 1.4;
  Real amplitude = 0.2;  // u0 = A sin(2 pi x); |u| <= 0.2, c in [0.96, 1.04]: subsonic
  [[nodiscard]] Real breaking_time() const { return 1.0 / (0.5 * (gamma + 1) * amplitude * 2 * pi); }
  [[nodiscard]] Real u0(Real xi) const { return amplitude * std::sin(2 * pi * xi); }
  /// u(x, t) by Newton on xi + (1 + (g+1)/2 u0(xi)) t - x = 0.
  [[nodiscard]] Real velocity(Real x, Real t) const {
    const Real k = 0.5 * (gamma + 1);
    Real xi = x - t;  // the linear-acoustics guess
    for (int it = 0; it < 50; ++it) {
      const Real f = xi + (1 + k * u0(xi)) * t - x;
      const Real df = 1 + k * amplitude * 2 * pi * std::cos(2 * pi * xi) * t;  // > 0 before breaking
      const Real d = f / df;
      xi -= d;
      if (std::abs(d) < 1e-15) break;
    }
    return u0(xi);
  }
  [[nodiscard]] G1::Conserved state(const G1& gas, Real u) const {
    const Real c = 1 + 0.5 * (gamma - 1) * u;
    G1::Primitive w;
    w.rho = std::pow(c, 2 / (gamma - 1));
    w.u[0] = u;
    w.p = std::pow(w.rho, gamma) / gamma;
    return gas.to_conserved(w);
  }
};

struct OrderStudy {
  std::vector<Index> n;
  std::vector<Real> l1_rho, l1_all;
  std::vector<Index> steps;
};

OrderStudy run_study(const reconstruction::Weno5& recon, const std::vector<Index>& grids, Real t_end) {
  const SimpleWave wave;
  const G1 gas(wave.gamma);
  const auto [xg, wg] = Solver::gauss_legendre(5);
  const Real h0 = 1.0 / static_cast<Real>(grids.front());
  const Real c_dt = 0.4 * h0 / 1.25 / std::pow(h0, 5.0 / 3.0);  // CFL ~0.4 on the coarsest grid
  OrderStudy out;
  for (Index n : grids) {
    const mesh::CartesianGrid<1> grid(Eigen::Matrix<Real, 1, 1>(0.0), Eigen::Matrix<Real, 1, 1>(1.0), {n});
    Solver s(grid, {}, gas, recon, flux::LowDiffusionECusp{}, solver::CartesianOptions{0.9});
    s.set_cell_averages([&](const Eigen::Matrix<Real, 1, 1>& x) { return wave.state(gas, wave.u0(x[0])); }, 5);
    const Real h = grid.spacing(0);
    const Index steps = s.advance_to(t_end, c_dt * std::pow(h, 5.0 / 3.0));
    Real e_rho = 0, e_all = 0;
    for (Index i = 0; i < n; ++i) {
      G1::Conserved exact = G1::Conserved::Zero();
      const Real xc = grid.center({i})[0];
      for (std::size_t m = 0; m < xg.size(); ++m)
        exact += 0.5 * wg[m] * wave.state(gas, wave.velocity(xc + 0.5 * h * xg[m], t_end));
      const G1::Conserved d = s.cell({i}) - exact;
      e_rho += std::abs(d[0]) * h;
      e_all += d.cwiseAbs().sum() * h;
    }
    out.n.push_back(n);
    out.l1_rho.push_back(e_rho);
    out.l1_all.push_back(e_all);
    out.steps.push_back(steps);
  }
  return out;
}

void print(const char* title, const OrderStudy& s) {
  std::printf("%s\n  %6s %8s %14s %7s %14s %7s\n", title, "n", "steps", "L1(rho)", "order", "L1(all)", "order");
  for (std::size_t k = 0; k < s.n.size(); ++k) {
    if (k == 0) {
      std::printf("  %6td %8td %14.6e %7s %14.6e %7s\n", s.n[k], s.steps[k], s.l1_rho[k], "-", s.l1_all[k], "-");
    } else {
      std::printf("  %6td %8td %14.6e %7.3f %14.6e %7.3f\n", s.n[k], s.steps[k], s.l1_rho[k],
                  std::log2(s.l1_rho[k - 1] / s.l1_rho[k]), s.l1_all[k], std::log2(s.l1_all[k - 1] / s.l1_all[k]));
    }
  }
}
}  // namespace

TEST_CASE("WENO5 + LDE + SSP-RK3 is 5th order on a 1D isentropic simple wave", "[convergence][weno5][euler1d]") {
  const SimpleWave wave;
  const Real t_end = 0.3;  // t_b = 0.663: the wave has steepened by 1/(1 - t/t_b) ~ 1.8
  REQUIRE(t_end < 0.5 * wave.breaking_time());
  const std::vector<Index> grids{20, 40, 80, 160, 320};

  const auto def = run_study(reconstruction::Weno5(), grids, t_end);  // eps = 1e-2 (paper), p = 2
  print("simple wave, WENO5(eps = 1e-2, p = 2) + LDE, t = 0.3", def);
  const auto small = run_study(reconstruction::Weno5(1e-6), grids, t_end);
  print("simple wave, WENO5(eps = 1e-6, p = 2) + LDE, t = 0.3", small);

  const std::size_t f = grids.size() - 1;
  CHECK(std::log2(def.l1_rho[f - 1] / def.l1_rho[f]) >= 4.7);
  CHECK(std::log2(small.l1_rho[f - 1] / small.l1_rho[f]) >= 4.7);
  CHECK(std::log2(def.l1_all[f - 1] / def.l1_all[f]) >= 4.7);
  for (std::size_t k = 1; k < grids.size(); ++k) CHECK(def.l1_rho[k] < def.l1_rho[k - 1] / 16);
}
