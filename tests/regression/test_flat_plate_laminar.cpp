// Laminar flat plate (M = 0.2, Re = 1e5 per unit plate length) with the implicit Navier–Stokes
// solver (WENO5 + Roe, Shen–Zha 4th-order viscous terms, line Gauss–Seidel): the skin friction
// follows Blasius, c_f = 0.664 / sqrt(Re_x), away from the leading-edge singularity and from the
// outflow boundary (the plate runs into it). A symmetric check of the solver's viscous path as a
// whole: metrics from mirrored ghost centres, corner ghosts, no-slip wall, wall shear.
#include <catch2/catch.hpp>

#include <cmath>

#include "hilde/flux/roe.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/multiblock_solver.hpp"
#include "hilde/viscous/central4.hpp"
#include "hilde/mesh/flat_plate.hpp"

using namespace hilde;

TEST_CASE("laminar flat plate: skin friction within 3 % of Blasius", "[regression][viscous][implicit]") {
  using Phys = solver::NavierStokes<viscous::Central4>;
  using Solver = solver::MultiBlockSolver<2, reconstruction::Weno5, flux::Roe, time::SspRk3, 0,
                                          parallel::SerialCommunicator, Phys>;
  const Real mach = 0.2, re = 1e5;
  mesh::FlatPlateGridSpec sp;  // 16 + 48 cells along, 48 across
  sp.wall_spacing = 1.6e-4;
  gas::IdealGas<2>::Primitive w;
  w.rho = 1;
  w.u << 1, 0;
  w.p = 1 / (1.4 * mach * mach);
  Solver s(mesh::flat_plate_grid(sp), w, {}, {}, {}, {}, {}, {}, Phys{viscous::Transport<>(re, mach)});
  time::ImplicitOptions io;
  io.cfl = 100;
  io.cfl_ramp = 50;
  Real peak = 0, last = 0;
  for (int it = 0; it < 1000; ++it) {
    last = s.implicit_pseudo_step(io).l2;
    peak = std::max(peak, last);
  }
  INFO("density residual: peak " << peak << ", last " << last);
  // measured with the Rusanov-type LHS: 1.35 -> 1.0e-5, 5.1 orders below the start-up peak; the
  // Roe-type LHS (default) reaches 2.6e-6 by iteration 975
  CHECK(last < 1e-4 * peak);
  Real worst = 0;
  int samples = 0;
  for (const auto& p : s.surface()) {
    // the plate runs into the outflow boundary, which raises c_f from x = 0.4 on (by 9 % at
    // x = 0.64, 40 % at the last face); the leading-edge cells are singular
    if (p.block != 1 || p.x < 0.015 || p.x > 0.4) continue;
    const Real ratio = p.cf / (0.664 / std::sqrt(re * p.x));
    worst = std::max(worst, std::abs(ratio - 1));
    ++samples;
  }
  INFO(samples << " wall faces in 0.015 < x < 0.4, largest |cf / cf_Blasius - 1| = " << worst);
  CHECK(samples > 20);
  CHECK(worst < 0.03);  // measured 0.026 at x = 0.40, 0.01 around x = 0.1, 0.0003 at x = 0.04
}
