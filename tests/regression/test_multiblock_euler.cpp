// Steady Euler flow past a 12 % thick ellipse on an O-grid with the explicit multi-block solver:
// splitting into 4 x 2 blocks reproduces the single-block iteration history bitwise, a symmetric
// flow gives zero lift, and local time stepping drives the residual down.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/multiblock_solver.hpp"
#include "support/ellipse_ogrid.hpp"
#include "support/orientations.hpp"

using namespace hilde;

namespace {
using Solver = solver::MultiBlockSolver<2, reconstruction::Weno5, flux::LowDiffusionECusp>;
using testing::ellipse_blocks;
gas::IdealGas<2>::Primitive free_stream(Real alpha) { return testing::ellipse_free_stream(alpha); }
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
  // the forces: integrated block by block and the blocks' sums added (one reduction), so the split
  // adds the same face loads in another grouping (round-off); with one block they are the sums of
  // the gathered surface bit for bit
  const auto f1 = one.forces(), f8 = eight.forces();
  INFO("split - whole: cl " << f8.cl - f1.cl << ", cd " << f8.cd - f1.cd << ", cm " << f8.cm - f1.cm);
  CHECK(std::abs(f1.cl - f8.cl) < 1e-15);
  CHECK(std::abs(f1.cd - f8.cd) < 1e-15);
  CHECK(std::abs(f1.cm - f8.cm) < 1e-15);
  const auto& fs = one.free_stream();
  const auto g1 = solver::integrate_forces(one.surface(), fs.rho, fs.u, fs.p);
  CHECK(g1.cl == f1.cl);
  CHECK(g1.cd == f1.cd);
  CHECK(g1.cm == f1.cm);
  const auto g8 = solver::integrate_forces(eight.surface(), fs.rho, fs.u, fs.p);
  CHECK(g8.cl == g1.cl);  // the gathered surface is the same in both, face by face
  CHECK(g8.cm == g1.cm);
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

TEST_CASE("a left-hand side kept over implicit iterations (lhs_every) converges to the same steady state",
          "[regression][multiblock][implicit]") {
  // the LHS steers the iteration only: rebuilt every iteration or every 4th (and at every change
  // of the ramp's CFL), both runs reach the same converged state; the kept one is not the same
  // computation (its iterates differ); so does a kept LHS in single precision, refactored in the
  // ramp (lhs_single, lhs_refactor): the residual stays double
  auto run = [](Index every, std::vector<Real>& l2, bool single = false) {
    Solver s(ellipse_blocks(48, 24, {2, 2}), free_stream(0.02));
    time::ImplicitOptions io;
    io.cfl = 50;
    io.cfl_ramp = 10;
    io.cache_lines = true;
    io.lhs_every = every;
    io.lhs_single = io.lhs_refactor = single;
    for (int it = 0; it < 400; ++it) l2.push_back(s.implicit_pseudo_step(io).l2);
    return s.forces(1.0, 0.25, 0.0);
  };
  std::vector<Real> a, b;
  const auto fa = run(1, a);
  const auto fb = run(4, b);
  INFO("drop " << a.back() / a.front() << " (every iteration), " << b.back() / b.front() << " (every 4th)");
  CHECK(a.back() < 1e-9 * a.front());
  CHECK(b.back() < 1e-9 * b.front());
  CHECK(std::abs(fa.cl - fb.cl) < 1e-9);
  CHECK(std::abs(fa.cm - fb.cm) < 1e-9);
  CHECK(std::abs(fa.cd - fb.cd) < 1e-9);
  CHECK(a[5] == b[5]);    // the ramp rebuilds every iteration: the same iterates
  CHECK(a[20] != b[20]);  // after it the kept LHS gives other iterates
  std::vector<Real> c;
  const auto fc = run(4, c, true);
  INFO("drop " << c.back() / c.front() << " (every 4th, single precision, refactored in the ramp)");
  CHECK(c.back() < 1e-9 * c.front());
  CHECK(std::abs(fa.cl - fc.cl) < 1e-9);
  CHECK(std::abs(fa.cm - fc.cm) < 1e-9);
  CHECK(std::abs(fa.cd - fc.cd) < 1e-9);
  CHECK(c[1] != b[1]);  // the float sweeps give other iterates from the first backward half sweep on
}

TEST_CASE("rotated blocks: the implicit iteration of the aligned split, the same steady state",
          "[regression][multiblock][implicit][orientation]") {
  // the 2 x 2 split with blocks re-indexed by rotations and the lines following them
  // (wall_normal_axes). Where a block keeps the direction of its transverse axis, its line
  // Gauss-Seidel sweeps visit the lines in the aligned block's order and a line is solved the other
  // way round: the iterates agree to the noise of the finite-difference wall Jacobians (the
  // reflection about a reversed normal rounds otherwise; measured 1.6e-9); a reversed transverse
  // axis reverses the sweep order, which gives other iterates, and with one sweep per iteration
  // sweeps that oppose each other across interfaces converge slower (all four rotations: 3.5e-8
  // after 400 iterations against 9e-15), with two sweeps as fast as the aligned split
  auto rotated = [](const std::array<int, 4>& quarters) {
    auto g = ellipse_blocks(48, 24, {2, 2});
    for (int b = 0; b < 4; ++b) mesh::reorient<2>(g, b, testing::quarter_turn(quarters[std::size_t(b)]));
    return g;
  };
  auto run = [](mesh::MultiBlockGrid<2> g, int iterations, int sweeps, std::vector<Real>& l2) {
    time::ImplicitOptions io;
    io.cfl = 50;
    io.cfl_ramp = 10;
    io.sweeps = sweeps;
    io.block_line_axis = mesh::wall_normal_axes<2>(g, 1);
    Solver s(std::move(g), free_stream(0.02));
    for (int it = 0; it < iterations; ++it) l2.push_back(s.implicit_pseudo_step(io).l2);
    return s.forces(1.0, 0.25, 0.0);
  };
  std::vector<Real> aligned, kept, turned;
  // quarter 3: new i along the old j (the line axis) reversed, new j along the old i (kept);
  // quarter 2: both reversed
  run(rotated({0, 0, 0, 0}), 6, 1, aligned);
  run(rotated({3, 0, 3, 3}), 6, 1, kept);
  run(rotated({2, 0, 2, 2}), 6, 1, turned);
  for (std::size_t it = 0; it < 6; ++it) {
    CHECK(kept[it] == Approx(aligned[it]).epsilon(1e-7));
    if (it >= 1) CHECK(std::abs(turned[it] - aligned[it]) > 1e-5 * aligned[it]);  // measured 1.2e-4 at iteration 1
  }
  std::vector<Real> a, all;
  const auto fa = run(rotated({0, 0, 0, 0}), 150, 2, a);
  const auto fr = run(rotated({0, 1, 2, 3}), 150, 2, all);
  INFO("drop " << a.back() / a.front() << " (aligned), " << all.back() / all.front() << " (all four rotations)");
  CHECK(a.back() < 1e-11 * a.front());
  CHECK(all.back() < 1e-11 * all.front());
  CHECK(std::abs(fr.cl - fa.cl) < 1e-10);
  CHECK(std::abs(fr.cd - fa.cd) < 1e-10);
  CHECK(std::abs(fr.cm - fa.cm) < 1e-10);
}
