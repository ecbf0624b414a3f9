// The 3D RANS solver (WENO5 + LDE + Central4 + SA, lco3d's configuration) on the NLR 7301 O-grid
// extruded in span with periodic ends (issue 19, verification (i)): a spanwise-uniform state has
// the 2D residual in every cell and plane (to round-off; the z-momentum residual exactly 0) and
// the 2D forces per unit span; and the converged 2D flow is a fixed point of the 3D implicit
// iteration.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <utility>
#include <vector>

#include "hilde/mesh/extrude.hpp"
#include "lco3d/lib/solver3d.hpp"
#include "steady_airfoil/lib/run_airfoil_impl.hpp"

using namespace hilde;

namespace {
using Solver2d = examples::detail::RansSolverLDE;
using Solver3d = examples::lco3d::RansSolver3dLDE;

/// The section: steady_airfoil's NLR 7301 O-grid at 65 x 33 nodes (y+ 1, as its case files), in 2 x 2 blocks;
/// subsonic (M 0.5, alpha 2 deg) at the LCO case's Reynolds number (1.727e6, SA).
examples::SteadyAirfoilConfig config(Real alpha_deg) {
  examples::SteadyAirfoilConfig c;
  c.ni = 65;
  c.nj = 33;
  c.y_plus = 1;
  c.blocks = {2, 2};
  c.model = examples::FlowModel::sa;
  c.alpha_deg = alpha_deg;
  c.mach = 0.5;
  return c;
}
const examples::detail::AirfoilProblem& problem() {
  static const auto pb = examples::detail::make_airfoil_problem(config(2.0), {});
  return pb;
}
solver::Rans<viscous::Central4> physics() { return examples::detail::airfoil_rans(config(2.0)); }
/// The same physics in 3D: SA as the hybrid model's RANS mode (SA bit for bit).
examples::lco3d::Rans3d physics3d() { return {physics().transport, turbulence::SpalartAllmarasHybrid()}; }
gas::IdealGas<2, 1>::Primitive free_stream_2d() {
  const auto& f = problem().free_stream;
  gas::IdealGas<2, 1>::Primitive w;
  w.rho = f.rho;
  w.u = f.u;
  w.p = f.p;
  w.phi[0] = physics().model.far_field_value();
  return w;
}
gas::IdealGas<3, 1>::Primitive free_stream_3d() {
  const auto w2 = free_stream_2d();
  gas::IdealGas<3, 1>::Primitive w;
  w.rho = w2.rho;
  w.u << w2.u[0], w2.u[1], 0;
  w.p = w2.p;
  w.phi = w2.phi;
  return w;
}
mesh::MultiBlockGrid<2> section() { return problem().grid; }
/// The section moved by (0.375, 0.25): the same flow problem, its coordinates rounded otherwise;
/// its residual's difference from the section's is the round-off floor of the 2D operator.
mesh::MultiBlockGrid<2> moved_section() {
  auto g = problem().grid;
  for (auto& b : g.blocks)
    for (Index i = 0; i < b.nodes(0); ++i)
      for (Index j = 0; j < b.nodes(1); ++j) b.set_node({i, j}, b.node({i, j}) + Eigen::Vector2d(0.375, 0.25));
  return g;
}
mesh::Extrusion span_of(Index nodes, int blocks) {
  mesh::Extrusion e;
  e.span = 0.5;
  e.nodes = nodes;
  e.blocks = blocks;
  return e;
}
time::ImplicitOptions implicit() { return {}; }  // CFL 1 to 100 over 100 iterations, as steady_airfoil
solver::MultiBlockOptions local_steps() { return {1.0, true}; }  // local pseudo-time steps
/// The 2D state of every 2D block in every span plane of its 3D blocks (w = 0).
void extrude_state(const Solver2d& s2, Solver3d& s3, int span_blocks) {
  for (int b = 0; b < s3.blocks(); ++b) {
    const int b2 = b / span_blocks;
    auto& f = s3.state()[std::size_t(b)];
    solver::for_each_cell<3>(f.cells(), [&](const std::array<Index, 3>& i) {
      const auto q = s2.cell(b2, {i[0], i[1]});
      Real* c = f.cell(i);
      c[0] = q[0], c[1] = q[1], c[2] = q[2], c[3] = 0, c[4] = q[3], c[5] = q[4];
    });
  }
}
}  // namespace

TEST_CASE("3D RANS: a spanwise-uniform state has the 2D residual and forces", "[regression][3d][turbulence]") {
  Solver2d s2(section(), free_stream_2d(), gas::IdealGas<2, 1>{}, {}, {}, local_steps(), {}, {}, physics());
  for (int it = 0; it < 60; ++it) (void)s2.implicit_pseudo_step(implicit());  // a developing boundary layer
  const int span_blocks = 2;
  Solver3d s3(mesh::extrude(section(), span_of(7, span_blocks)), free_stream_3d(), gas::IdealGas<3, 1>{}, {}, {},
              local_steps(), {}, {}, physics3d());
  extrude_state(s2, s3, span_blocks);

  auto u2 = s2.state();
  auto k2 = u2;
  s2.residual(u2, k2);
  auto u3 = s3.state();
  auto k3 = u3;
  s3.residual(u3, k3);
  // the round-off floor: the 2D residual of the same state on the moved section
  Solver2d t2(moved_section(), free_stream_2d(), gas::IdealGas<2, 1>{}, {}, {}, local_steps(), {}, {}, physics());
  auto ut = s2.state();
  auto kt = ut;
  t2.residual(ut, kt);
  // per variable: the largest 2D residual, the largest 3D - 2D difference over all planes and
  // the largest moved - unmoved 2D difference
  const int map3[5] = {0, 1, 2, 4, 5};
  std::array<Real, 5> scale{}, diff{}, floor{};
  Real w_res = 0;
  for (int b = 0; b < s3.blocks(); ++b) {
    const int b2 = b / span_blocks;
    solver::for_each_cell<3>(k3[std::size_t(b)].cells(), [&](const std::array<Index, 3>& i) {
      const Real* r3 = k3[std::size_t(b)].cell(i);
      const Real* r2 = k2[std::size_t(b2)].cell({i[0], i[1]});
      const Real* rt = kt[std::size_t(b2)].cell({i[0], i[1]});
      for (int v = 0; v < 5; ++v) {
        const auto sv = std::size_t(v);
        scale[sv] = std::max(scale[sv], std::abs(r2[v]));
        diff[sv] = std::max(diff[sv], std::abs(r3[map3[v]] - r2[v]));
        floor[sv] = std::max(floor[sv], std::abs(rt[v] - r2[v]));
      }
      w_res = std::max(w_res, std::abs(r3[3]));
    });
  }
  // measured (y+ 1 grid, wall cells 1.4e-5 c thick, 6 000 times thinner than their span): the 3D
  // differences are 1e-10 (rho nu_tilde) to 2e-12 (rho, rho E) of the largest residual and 0.3 to
  // 0.5 times the floor of the moved section: the 3D operator is the 2D one to round-off
  for (int v = 0; v < 5; ++v) {
    const auto sv = std::size_t(v);
    INFO("variable " << v << ": max |R_2D| " << scale[sv] << ", max |R_3D - R_2D| " << diff[sv]
                     << ", round-off floor (moved section) " << floor[sv]);
    CHECK(scale[sv] > 0);
    CHECK(diff[sv] <= 1e-9 * scale[sv]);
    CHECK(diff[sv] <= 2 * floor[sv]);
  }
  // the z faces of a cell carry the same flux and the in-plane faces' normals have no z component
  // (exactly); what is left comes from the round-off of the ghost centres' z across the periodic
  // ends in the viscous metrics
  INFO("max |R_rho_w| " << w_res << " against max |R_rho_u| " << scale[1]);
  CHECK(w_res <= 1e-13 * scale[1]);

  const auto f2 = s2.forces(problem().chord, problem().x_ref, problem().y_ref), f3 = s3.forces(problem().chord, problem().x_ref, problem().y_ref);
  INFO(std::setprecision(17) << "2D cl " << f2.cl << " cd " << f2.cd << " cm " << f2.cm << "; 3D cl " << f3.cl << " cd " << f3.cd << " cm " << f3.cm);
  CHECK(std::abs(f3.cl - f2.cl) < 1e-12 * std::abs(f2.cl));
  CHECK(std::abs(f3.cd - f2.cd) < 1e-12 * std::abs(f2.cd));
  CHECK(std::abs(f3.cm - f2.cm) < 1e-12 * std::abs(f2.cm));
  CHECK(std::abs(f3.cz) < 1e-14);
  CHECK(s3.surface().size() == 6 * s2.surface().size());
}

TEST_CASE("3D RANS: the converged 2D flow, extruded, is a fixed point of the 3D iteration", "[regression][3d][turbulence]") {
  Solver2d s2(section(), free_stream_2d(), gas::IdealGas<2, 1>{}, {}, {}, local_steps(), {}, {}, physics());
  Real first = 0, last = 0;
  int its = 0;
  for (; its < 4000 && (its == 0 || last > 1e-11 * first); ++its) {
    last = s2.implicit_pseudo_step(implicit()).l2;
    if (its == 0) first = last;
  }
  const auto f2 = s2.forces(problem().chord, problem().x_ref, problem().y_ref);
  Solver3d s3(mesh::extrude(section(), span_of(4, 1)), free_stream_3d(), gas::IdealGas<3, 1>{}, {}, {}, local_steps(),
              {}, {}, physics3d());
  extrude_state(s2, s3, 1);
  time::ImplicitOptions io = implicit();
  io.cfl_start = io.cfl;  // no ramp: the state is converged
  Real worst = 0;
  for (int it = 0; it < 50; ++it) worst = std::max(worst, s3.implicit_pseudo_step(io).l2);
  const auto f3 = s3.forces(problem().chord, problem().x_ref, problem().y_ref);
  // the span stays uniform: every plane's cells agree
  Real spread = 0;
  const auto& f = s3.state()[0];
  solver::for_each_cell<3>(f.cells(), [&](const std::array<Index, 3>& i) {
    for (int v = 0; v < 6; ++v) spread = std::max(spread, std::abs(f.cell(i)[v] - f.cell({i[0], i[1], 0})[v]));
  });
  INFO(std::setprecision(12) << "2D: " << std::log10(first / last) << " orders in " << its << " iterations, residual " << last
                             << ", cl " << f2.cl << " cd " << f2.cd << " cm " << f2.cm << "; 3D: largest residual of 50 "
                             << worst << ", cl " << f3.cl << " cd " << f3.cd << " cm " << f3.cm
                             << ", largest difference between span planes " << spread);
  CHECK(std::log10(first / last) > 10);
  // measured: 11.0 orders in 1 222 iterations; the 3D residual stays at the 2D's (6.7e-8 against
  // 6.9e-8), the forces move by 2.4e-10 (cl), 1e-11 (cd), 3.3e-10 (cm), the planes by 7e-11
  CHECK(worst < 2 * last);
  CHECK(std::abs(f3.cl / f2.cl - 1) < 2e-9);
  CHECK(std::abs(f3.cd / f2.cd - 1) < 2e-9);
  CHECK(std::abs(f3.cm / f2.cm - 1) < 2e-9);
  CHECK(spread < 1e-9);
}

TEST_CASE("3D DDES and DES97: the RANS/LES switch of every cell; RANS at the wall", "[regression][3d][turbulence][des]") {
  // the section extruded over 6 cells of 0.5 c: Delta is at least 0.083 c, so C_DES Delta >= 0.054,
  // more than the boundary layer is thick after 40 iterations: DES97 and DDES switch the same cells
  // here (outside it; measured 2 568 of 12 288); DDES's shielding inside a boundary layer that the
  // grid resolves finer than C_DES Delta is the flat plate's test (docs/validation.md section 5)
  auto run = [&](turbulence::HybridMode mode) {
    examples::lco3d::Rans3d phys{physics().transport, turbulence::SpalartAllmarasHybrid(mode)};
    Solver3d s3(mesh::extrude(section(), span_of(7, 2)), free_stream_3d(), gas::IdealGas<3, 1>{}, {}, {}, local_steps(),
                {}, {}, phys);
    for (int it = 0; it < 40; ++it) (void)s3.implicit_pseudo_step(implicit());
    auto u = s3.state();
    auto k = u;
    s3.residual(u, k);  // the switch of this state
    return std::pair{s3.des_switch(), s3.forces()};
  };
  const auto [rans, f_rans] = run(turbulence::HybridMode::rans);
  const auto [des, f_des] = run(turbulence::HybridMode::des97);
  const auto [ddes, f_ddes] = run(turbulence::HybridMode::ddes);
  REQUIRE(rans.size() == 8);  // 4 x 2 blocks
  Index cells = 0, les_des = 0, les_ddes = 0, les_rans = 0, wall_les_ddes = 0, wall_cells = 0;
  for (std::size_t l = 0; l < ddes.size(); ++l) {
    REQUIRE(ddes[l].size() % 2 == 0);
    const Index n = Index(ddes[l].size() / 2);
    cells += n;
    for (Index c = 0; c < n; ++c) {
      const Real le = ddes[l][2 * std::size_t(c)], fd = ddes[l][2 * std::size_t(c) + 1];
      CHECK((le == 0 || le == 1));
      CHECK((fd >= 0 && fd <= 1));
      les_ddes += le == 1;
      les_des += des[l][2 * std::size_t(c)] == 1;
      les_rans += rans[l][2 * std::size_t(c)] == 1;
      CHECK(rans[l][2 * std::size_t(c) + 1] == 0);
    }
  }
  // the cells next to the wall (j = 0 of the blocks at the wall, the low blocks of axis 1: even 2D ids)
  for (int b = 0; b < 8; ++b) {
    if ((b / 2) % 2 != 0) continue;  // 2D block b / 2 = (i part, j part): j part 0 at the wall
    const Index ni = 16, nj = 16, nk = 3;  // 64 x 32 cells in 2 x 2, 6 span cells in 2
    for (Index i = 0; i < ni; ++i)
      for (Index k = 0; k < nk; ++k) {
        const std::size_t c = std::size_t((i * nj + 0) * nk + k);
        ++wall_cells;
        wall_les_ddes += ddes[std::size_t(b)][2 * c] == 1;
      }
  }
  INFO("cells " << cells << ": LES cells DES97 " << les_des << ", DDES " << les_ddes << ", SA " << les_rans
                << "; wall cells " << wall_cells << " of which LES in DDES " << wall_les_ddes << "; cl SA "
                << f_rans.cl << ", DES97 " << f_des.cl << ", DDES " << f_ddes.cl);
  CHECK(les_rans == 0);
  CHECK(les_des > cells / 10);
  CHECK(les_ddes > 0);
  CHECK(les_ddes <= les_des);  // shielding only takes cells back to RANS
  CHECK(wall_les_ddes == 0);
  CHECK(wall_cells == 4 * 16 * 3);
}

// Verification (i) of issue 19 in full (docs/validation.md): the 3D iteration from the uniform
// state converges to the 2D forces. Hidden (about 2 minutes); run with
//   build/tests/hilde_regression "[.span_uniform_full]" -s
TEST_CASE("3D RANS from the uniform state converges to the 2D forces", "[.span_uniform_full]") {
  Solver2d s2(section(), free_stream_2d(), gas::IdealGas<2, 1>{}, {}, {}, local_steps(), {}, {}, physics());
  Solver3d s3(mesh::extrude(section(), span_of(4, 1)), free_stream_3d(), gas::IdealGas<3, 1>{}, {}, {}, local_steps(),
              {}, {}, physics3d());
  Real first2 = 0, first3 = 0, last2 = 0, last3 = 0;
  int it2 = 0, it3 = 0;
  for (; it2 < 20000 && (it2 == 0 || last2 > 1e-11 * first2); ++it2) {
    last2 = s2.implicit_pseudo_step(implicit()).l2;
    if (it2 == 0) first2 = last2;
  }
  for (; it3 < 20000 && (it3 == 0 || last3 > 1e-11 * first3); ++it3) {
    last3 = s3.implicit_pseudo_step(implicit()).l2;
    if (it3 == 0) first3 = last3;
    if (it3 % 500 == 0) std::cout << "3D iteration " << it3 << " residual " << last3 << std::endl;
  }
  const auto f2 = s2.forces(problem().chord, problem().x_ref, problem().y_ref);
  const auto f3 = s3.forces(problem().chord, problem().x_ref, problem().y_ref);
  std::cout << std::setprecision(12) << "2D: " << it2 << " iterations, " << std::log10(first2 / last2) << " orders, cl "
            << f2.cl << " cd " << f2.cd << " cm " << f2.cm << "\n3D: " << it3 << " iterations, "
            << std::log10(first3 / last3) << " orders, cl " << f3.cl << " cd " << f3.cd << " cm " << f3.cm << "\n";
  CHECK(std::abs(f3.cl / f2.cl - 1) < 1e-6);
  CHECK(std::abs(f3.cd / f2.cd - 1) < 1e-6);
  CHECK(std::abs(f3.cm / f2.cm - 1) < 1e-6);
}
