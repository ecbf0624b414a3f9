// Time accuracy of dual time stepping (paper eq. 40-41): smooth acoustic waves running around
// an annulus (periodic in the angle, slip walls inside and outside) by the implicit multi-block
// solver, inner iterations converged tightly, on one grid with dt, dt/2, dt/4, dt/8. The spatial error is the same for every dt, so the
// differences of successive solutions measure the temporal error alone: their ratio is 2^p.
// BDF2 (the first step BDF1) must show p = 2, BDF1 throughout p = 1.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/multiblock_solver.hpp"

using namespace hilde;

namespace {
using Solver = solver::MultiBlockSolver<2, reconstruction::Weno5, flux::LowDiffusionECusp>;
constexpr Real pi = 3.14159265358979323846;
constexpr Index ni = 32, nj = 4;

mesh::MultiBlockGrid<2> annulus() {
  mesh::StructuredGrid<2> g({ni, nj});
  for (Index i = 0; i <= ni; ++i)
    for (Index j = 0; j <= nj; ++j) {
      const Real th = -2 * pi * Real(i % ni) / Real(ni), r = 1 + 0.2 * Real(j) / Real(nj);
      g.set_node({i, j}, Eigen::Vector2d(r * std::cos(th), r * std::sin(th)));
    }
  mesh::BlockSides<2> s = mesh::o_grid_sides(mesh::SideKind::slip_wall);
  s(1, mesh::Side::high) = {mesh::SideKind::slip_wall, -1};
  return mesh::split_block<2>(g, s, {2, 1});
}

/// Density of every cell at t_end after steps of dt.
std::vector<Real> run(Real dt, int steps, bool bdf2) {
  gas::IdealGas<2>::Primitive w;
  w.rho = 1;
  w.u << 0.0, 0.0;
  w.p = 1 / (1.4 * 0.5 * 0.5);
  Solver s(annulus(), w);
  // an isentropic pressure wave of 10 % in the angle: it splits and runs both ways round
  for (int b = 0; b < s.blocks(); ++b) {
    const auto& geo = s.geometry(b);
    solver::for_each_cell<2>(geo.cells(), [&](const std::array<Index, 2>& i) {
      const Eigen::Vector2d x = geo.centroid(i);
      auto wi = w;
      wi.p = w.p * (1 + 0.1 * std::sin(std::atan2(x[1], x[0])));
      wi.rho = std::pow(wi.p / w.p, 1 / 1.4);
      Eigen::Map<gas::IdealGas<2>::Conserved>(s.state()[std::size_t(b)].cell(i)) = s.gas().to_conserved(wi);
    });
  }
  time::ImplicitOptions io;
  io.cfl = 1e4;
  io.cfl_start = 1e4;
  io.cfl_ramp = 0;
  io.sweeps = 2;
  time::DualTimeOptions dto;
  dto.dt = dt;
  dto.bdf2 = bdf2;
  dto.max_inner = 200;
  dto.criterion = time::InnerCriterion::max_norm;
  dto.max_norm = 1e-12;
  s.start_physical_time();
  for (int n = 0; n < steps; ++n) {
    const auto rep = s.dual_time_step(dto, io);
    REQUIRE(rep.converged);
  }
  std::vector<Real> rho;
  for (int b = 0; b < s.blocks(); ++b)
    solver::for_each_cell<2>(s.geometry(b).cells(), [&](const std::array<Index, 2>& i) { rho.push_back(s.cell(b, i)[0]); });
  return rho;
}

Real max_difference(const std::vector<Real>& a, const std::vector<Real>& b) {
  Real d = 0;
  for (std::size_t k = 0; k < a.size(); ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

std::vector<Real> observed_orders(bool bdf2) {
  const Real t_end = 0.4;
  std::vector<std::vector<Real>> sol;
  for (int steps : {10, 20, 40, 80}) sol.push_back(run(t_end / steps, steps, bdf2));
  std::vector<Real> diff, orders;
  for (std::size_t k = 0; k + 1 < sol.size(); ++k) diff.push_back(max_difference(sol[k], sol[k + 1]));
  for (std::size_t k = 0; k + 1 < diff.size(); ++k) {
    orders.push_back(std::log2(diff[k] / diff[k + 1]));
    UNSCOPED_INFO((bdf2 ? "BDF2" : "BDF1") << ": |Q(dt) - Q(dt/2)| " << diff[k] << " -> " << diff[k + 1]
                                             << ", order " << orders.back());
  }
  return orders;
}
}  // namespace

TEST_CASE("dual time stepping: BDF2 is second order in time, BDF1 first", "[convergence][implicit]") {
  const auto p2 = observed_orders(true);
  const auto p1 = observed_orders(false);
  INFO("BDF2 orders " << p2[0] << ", " << p2[1] << "; BDF1 " << p1[0] << ", " << p1[1]);
  CHECK(p2.back() > 1.8);
  CHECK(p2.back() < 2.3);
  CHECK(p1.back() > 0.85);
  CHECK(p1.back() < 1.15);
  // measured (32 x 4 annulus, WENO5 + LDE, t = 0.4 in 10/20/40/80 steps): BDF2 1.74, 1.97;
  // BDF1 0.93, 0.95 (the last pair is the one checked)
}
