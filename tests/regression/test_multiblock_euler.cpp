// Steady Euler flow past a 12 % thick ellipse on an O-grid with the explicit multi-block solver:
// splitting into 4 x 2 blocks reproduces the single-block iteration history bitwise, a symmetric
// flow gives zero lift, and local time stepping drives the residual down.
#include <catch2/catch.hpp>
#include <cmath>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/multiblock_solver.hpp"

using namespace hilde;

namespace {
constexpr Real pi = 3.14159265358979323846;
using Solver = solver::MultiBlockSolver<2, reconstruction::Weno5, flux::LowDiffusionECusp>;

/// O-grid between the ellipse (semi-axes 0.5, 0.06) and a circle of radius 20, geometric growth.
mesh::StructuredGrid<2> ellipse_ogrid(Index ni, Index nj) {
  mesh::StructuredGrid<2> g({ni, nj});
  const Real q = 1.15;
  for (Index i = 0; i <= ni; ++i)
    for (Index j = 0; j <= nj; ++j) {
      const Real th = -2 * pi * Real(i % ni) / Real(ni);  // i = ni is node 0 again: the seam
      const Real s = (std::pow(q, Real(j)) - 1) / (std::pow(q, Real(nj)) - 1);
      const Eigen::Vector2d a(0.5 * std::cos(th), 0.06 * std::sin(th)), b(20 * std::cos(th), 20 * std::sin(th));
      g.set_node({i, j}, a + s * (b - a));
    }
  return g;
}

mesh::MultiBlockGrid<2> ellipse_blocks(Index ni, Index nj, std::array<int, 2> parts) {
  mesh::BlockSides<2> s;
  s(0, mesh::Side::low) = {mesh::SideKind::interface, 0};
  s(0, mesh::Side::high) = {mesh::SideKind::interface, 0};
  s(1, mesh::Side::low) = {mesh::SideKind::slip_wall, -1};
  s(1, mesh::Side::high) = {mesh::SideKind::far_field, -1};
  return mesh::split_block<2>(ellipse_ogrid(ni, nj), s, parts);
}

gas::IdealGas<2>::Primitive free_stream(Real alpha) {
  gas::IdealGas<2>::Primitive w;
  w.rho = 1;
  w.u << std::cos(alpha), std::sin(alpha);
  w.p = 1 / (1.4 * 0.5 * 0.5);
  return w;
}
}  // namespace

TEST_CASE("multi-block split reproduces the single-block history bitwise", "[regression][multiblock]") {
  Solver one(ellipse_blocks(48, 24, {1, 1}), free_stream(0.02));
  Solver eight(ellipse_blocks(48, 24, {4, 2}), free_stream(0.02));
  for (int it = 0; it < 25; ++it) {
    const Real r1 = one.pseudo_step(), r8 = eight.pseudo_step();
    REQUIRE(r1 == Approx(r8).epsilon(1e-13));  // the norm sums cells in another order
  }
  // the states themselves are the same numbers
  Real diff = 0;
  for (int b = 0; b < eight.blocks(); ++b) {
    const auto o = eight.grid().origin[std::size_t(b)];
    solver::for_each_cell<2>(eight.geometry(b).cells(), [&](const std::array<Index, 2>& i) {
      diff = std::max(diff, (eight.cell(b, i) - one.cell(0, {i[0] + o[0], i[1] + o[1]})).cwiseAbs().maxCoeff());
    });
  }
  CHECK(diff == 0.0);
  const auto f1 = one.forces(), f8 = eight.forces();
  CHECK(f1.cl == f8.cl);
  CHECK(f1.cd == f8.cd);
  CHECK(f1.cm == f8.cm);
}

TEST_CASE("symmetric flow has zero lift and moment; the residual falls with local time steps",
          "[regression][multiblock]") {
  Solver s(ellipse_blocks(48, 24, {2, 1}), free_stream(0.0), {}, {}, {}, solver::MultiBlockOptions{1.2});
  const Real r0 = s.pseudo_step();
  Real r = r0;
  for (int it = 1; it < 1500; ++it) r = s.pseudo_step();
  const auto f = s.forces(1.0, 0.0, 0.0);
  INFO("residual drop " << r / r0 << ", cl " << f.cl << ", cd " << f.cd << ", cm " << f.cm);
  CHECK(r < 1e-3 * r0);  // measured: 2.0e-5 after 1500 iterations
  CHECK(std::abs(f.cl) < 1e-10);
  CHECK(std::abs(f.cm) < 1e-10);
  CHECK(std::abs(f.cd) < 0.05);
  // surface data: upper and lower surfaces mirror each other
  const auto surf = s.surface();
  REQUIRE(surf.size() == 48);
  Real asym = 0;
  int pairs = 0;
  for (const auto& p : surf)
    for (const auto& q : surf)
      if (std::abs(p.x - q.x) < 1e-12 && std::abs(p.y + q.y) < 1e-12) {
        asym = std::max(asym, std::abs(p.cp - q.cp));
        ++pairs;
      }
  CHECK(pairs == 48);
  CHECK(asym < 1e-10);
}
