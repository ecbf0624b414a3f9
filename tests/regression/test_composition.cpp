// Compositions that did not compile before the solver kept the widest of its stencils' ghost
// layers: MUSCL (2 layers) with the Shen-Zha 4th-order viscous terms (3 layers) and SA. The
// composition builds, and on the NASA TMR flat plate (M = 0.2, Re = 5e6, the flat_plate driver's
// level-1 grid, 60 x 48 cells) converges and gives the skin friction of the TMR codes at x = 0.97.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "hilde/flux/roe.hpp"
#include "hilde/mesh/flat_plate.hpp"
#include "hilde/reconstruction/first_order.hpp"
#include "hilde/reconstruction/muscl.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/multiblock_solver.hpp"
#include "hilde/viscous/central2.hpp"
#include "hilde/viscous/central4.hpp"
#include "support/ellipse_ogrid.hpp"

using namespace hilde;

namespace {
using Muscl = reconstruction::Muscl<reconstruction::VanLeer>;
template <class R, class P, int S = 1>
using Solver2d = solver::MultiBlockSolver<2, R, flux::Roe, time::SspRk3, S, parallel::SerialCommunicator, P>;
// the state's ghost layers: the widest stencil's
static_assert(Solver2d<reconstruction::Weno5, solver::Euler, 0>::ghosts == 3);
static_assert(Solver2d<Muscl, solver::Euler, 0>::ghosts == 2);
static_assert(Solver2d<Muscl, solver::NavierStokes<viscous::Central2>, 0>::ghosts == 2);
static_assert(Solver2d<Muscl, solver::Rans<viscous::Central4>>::ghosts == 3);
static_assert(Solver2d<reconstruction::FirstOrder, solver::NavierStokes<viscous::Central4>, 0>::ghosts == 3);
}  // namespace

TEST_CASE("composition: MUSCL + Central4 + SA runs the TMR flat plate", "[regression][composition][turbulence]") {
  using Phys = solver::Rans<viscous::Central4>;
  mesh::FlatPlateGridSpec sp;  // the flat_plate driver's level 1
  sp.x0 = -0.33;
  sp.x1 = 2.0;
  sp.height = 1.0;
  sp.n_ahead = 12;
  sp.n_plate = 48;
  sp.n_normal = 48;
  sp.le_spacing = 2e-3;
  sp.wall_spacing = 4e-6;
  const Real mach = 0.2;
  gas::IdealGas<2, 1>::Primitive w;
  w.rho = 1;
  w.u << 1, 0;
  w.p = 1 / (1.4 * mach * mach);
  const Phys phys{viscous::Transport<>(5e6, mach, 1.4, gas::Sutherland(300.0))};
  w.phi[0] = phys.model.far_field_value();
  Solver2d<Muscl, Phys> s(mesh::flat_plate_grid(sp), w, gas::IdealGas<2, 1>{}, {}, {}, {}, {}, {}, phys);
  time::ImplicitOptions io;
  io.cfl = 50;
  io.cfl_ramp = 100;
  Real peak = 0, last = 0;
  for (int it = 0; it < 2000; ++it) {
    last = s.implicit_pseudo_step(io).l2;
    peak = std::max(peak, last);
  }
  Real cf = 0, dist = 1e9;
  for (const auto& p : s.surface())
    if (p.block == 1 && std::abs(p.x - 0.97) < dist) dist = std::abs(p.x - 0.97), cf = p.cf;
  INFO("residual " << last << ", " << std::log10(peak / last) << " orders below the peak; cf(0.97) = " << cf);
  CHECK(std::log10(peak / last) > 4);  // measured 5.15 orders
  // TMR, CFL3D on 545 x 385 (docs/references.md); measured 0.0027285, +0.85 % (WENO5 + Roe on the
  // same grid: within 2 %, tests/regression/test_flat_plate_sa.cpp)
  CHECK(std::abs(cf / 0.00270562 - 1) < 0.05);
}

TEST_CASE("composition: a grid whose mirrored boundary centres fold names the block and what to do",
          "[regression][composition]") {
  // the tests' coarse ellipse O-grid (48 x 24 cells, 1.15 growth to a far field 20 axes away) folds
  // the viscous stencils' mirror images of its cells across the wall (face (0, -1) of block 0)
  using Phys = solver::Rans<viscous::Central4>;
  const Phys phys{viscous::Transport<>(1e5, 0.5, 1.4, gas::Sutherland(300.0))};
  gas::IdealGas<2, 1>::Primitive w;
  w.rho = 1;
  w.u << 1, 0;
  w.p = 1 / (1.4 * 0.25);
  w.phi[0] = phys.model.far_field_value();
  auto build = [&] { Solver2d<Muscl, Phys> s(testing::ellipse_blocks(48, 24, {2, 1}), w, gas::IdealGas<2, 1>{}, {}, {}, {}, {}, {}, phys); };
  CHECK_THROWS_AS(build(), mesh::FoldedGrid);
  CHECK_THROWS_WITH(build(), Catch::Contains("block ") && Catch::Contains("ViscousMetrics") &&
                                 Catch::Contains("smooth or refine the grid near that side"));
}
