// Cartesian solver behaviour: uniform flow stays uniform for every scheme, reflective walls keep a
// symmetric problem symmetric, and 1D/2D runs of an axis-aligned problem agree.
#include <catch2/catch.hpp>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/flux/roe.hpp"
#include "hilde/flux/rusanov.hpp"
#include "hilde/reconstruction/muscl.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/cartesian_solver.hpp"

using namespace hilde;
using V2 = Eigen::Matrix<Real, 2, 1>;
using V1 = Eigen::Matrix<Real, 1, 1>;

TEMPLATE_TEST_CASE("uniform flow stays uniform to round-off", "[solver]", flux::LowDiffusionECusp, flux::Roe,
                   flux::Rusanov) {
  using S = solver::CartesianSolver<2, reconstruction::Weno5, TestType>;
  const mesh::CartesianGrid<2> grid(V2(0, 0), V2(1, 2), {12, 10});
  const std::array<solver::BoundaryPair, 2> bcs{
      solver::BoundaryPair{solver::Boundary::periodic, solver::Boundary::periodic},
      solver::BoundaryPair{solver::Boundary::transmissive, solver::Boundary::transmissive}};
  S s(grid, bcs);
  const gas::IdealGas<2> gas;
  gas::IdealGas<2>::Primitive w;
  w.rho = 1.3;
  w.u << 0.7, -0.4;
  w.p = 0.8;
  const auto q0 = gas.to_conserved(w);
  s.set_cell_averages([&](const V2&) { return q0; }, 1);
  s.advance_to(0.5);
  Real err = 0;
  solver::for_each_cell<2>(grid.cells(), [&](const std::array<Index, 2>& i) {
    err = std::max(err, (s.cell(i) - q0).cwiseAbs().maxCoeff());
  });
  CHECK(err < 1e-13);
}

TEST_CASE("reflective walls: a centred blast stays mirror-symmetric", "[solver]") {
  using S = solver::CartesianSolver<2, reconstruction::Weno5, flux::LowDiffusionECusp>;
  const mesh::CartesianGrid<2> grid(V2(-1, -1), V2(1, 1), {24, 24});
  const solver::BoundaryPair wall{solver::Boundary::reflective, solver::Boundary::reflective};
  S s(grid, {wall, wall});
  const gas::IdealGas<2> gas;
  s.set_cell_averages(
      [&](const V2& x) {
        gas::IdealGas<2>::Primitive w;
        w.rho = 1.0;
        w.p = x.squaredNorm() < 0.16 ? 5.0 : 1.0;
        return gas.to_conserved(w);
      },
      1);
  const auto m0 = s.totals();
  s.advance_to(0.3);
  Real asym = 0;
  solver::for_each_cell<2>(grid.cells(), [&](const std::array<Index, 2>& i) {
    const std::array<Index, 2> mx{23 - i[0], i[1]}, tr{i[1], i[0]};
    asym = std::max(asym, std::abs(s.cell(i)[0] - s.cell(mx)[0]));
    asym = std::max(asym, std::abs(s.cell(i)[1] + s.cell(mx)[1]));
    asym = std::max(asym, std::abs(s.cell(i)[3] - s.cell(tr)[3]));
  });
  CHECK(asym < 1e-12);
  // walls conserve mass and energy
  const auto m1 = s.totals();
  CHECK(m1[0] == Approx(m0[0]).epsilon(1e-13));
  CHECK(m1[3] == Approx(m0[3]).epsilon(1e-13));
}

TEST_CASE("an x-aligned 2D problem reproduces the 1D solution", "[solver]") {
  using S1 = solver::CartesianSolver<1, reconstruction::Muscl<>, flux::Roe>;
  using S2 = solver::CartesianSolver<2, reconstruction::Muscl<>, flux::Roe>;
  const gas::IdealGas<1> g1;
  const gas::IdealGas<2> g2;
  const solver::BoundaryPair tr{solver::Boundary::transmissive, solver::Boundary::transmissive};
  const solver::BoundaryPair per{solver::Boundary::periodic, solver::Boundary::periodic};
  S1 a(mesh::CartesianGrid<1>(V1(0), V1(1), {40}), {tr});
  S2 b(mesh::CartesianGrid<2>(V2(0, 0), V2(1, 0.1), {40, 4}), {tr, per});
  a.set_cell_averages([&](const V1& x) {
    gas::IdealGas<1>::Primitive w;
    w.rho = x[0] < 0.5 ? 1.0 : 0.125;
    w.p = x[0] < 0.5 ? 1.0 : 0.1;
    return g1.to_conserved(w);
  }, 1);
  b.set_cell_averages([&](const V2& x) {
    gas::IdealGas<2>::Primitive w;
    w.rho = x[0] < 0.5 ? 1.0 : 0.125;
    w.p = x[0] < 0.5 ? 1.0 : 0.1;
    return g2.to_conserved(w);
  }, 1);
  const Real dt = 0.002;  // same step in both
  for (int n = 0; n < 50; ++n) {
    a.step(dt);
    b.step(dt);
  }
  Real diff = 0;
  for (Index i = 0; i < 40; ++i)
    for (Index j = 0; j < 4; ++j) {
      diff = std::max(diff, std::abs(a.cell({i})[0] - b.cell({i, j})[0]));
      diff = std::max(diff, std::abs(a.cell({i})[2] - b.cell({i, j})[3]));
      diff = std::max(diff, std::abs(b.cell({i, j})[2]));
    }
  CHECK(diff < 1e-13);
}
