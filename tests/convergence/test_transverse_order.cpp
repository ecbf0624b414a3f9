// The transverse-corrected residual form keeps WENO5's high order on the 2D isentropic vortex where
// the paper's dimension-by-dimension form drops towards 2nd order (Zhang, Zhang & Shu 2011).
// Vortex of strength 5 on [-10, 10]^2, run to t = 2 (a fifth of a period) against the exactly
// translated vortex; eps = 1e-12 so the weights do not limit the order; dt ~ h^(5/3) so RK3's time
// error stays below the space error. Measured (docs/validation.md, section 3):
//   n = 80 -> 160: dimension-by-dimension L1 1.470e-4 -> 1.814e-5 (order 3.02),
//                  transverse-corrected   L1 1.180e-4 -> 7.301e-6 (order 4.01; 4.31 at 160 -> 320).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/cartesian_solver.hpp"
#include "hilde/solver/residual_form.hpp"
#include "isentropic_vortex/isentropic_vortex.hpp"

using namespace hilde;
using V2 = Eigen::Matrix<Real, 2, 1>;

namespace {
/// Exact vortex at time t: the t = 0 field translated by (t, t), wrapped into the periodic box.
gas::IdealGas<2>::Conserved exact(const examples::VortexConfig& cfg, const V2& x, Real t) {
  const Real l = 2 * cfg.half_width;
  Real xx = x[0] - cfg.u_inf * t, yy = x[1] - cfg.v_inf * t;
  xx -= l * std::round(xx / l);
  yy -= l * std::round(yy / l);
  const auto w = examples::vortex_state(cfg, xx, yy);
  gas::IdealGas<2>::Primitive p;
  p.rho = w[0];
  p.u << w[1], w[2];
  p.p = w[3];
  return gas::IdealGas<2>(cfg.gamma).to_conserved(p);
}

template <class Form>
Real l1_error(Index n, Real t_end) {
  using S = solver::CartesianSolver<2, reconstruction::Weno5, flux::LowDiffusionECusp, time::SspRk3, 0, Form>;
  const examples::VortexConfig cfg;
  const solver::BoundaryPair per{solver::Boundary::periodic, solver::Boundary::periodic};
  const mesh::CartesianGrid<2> grid(V2(-10, -10), V2(10, 10), {n, n});
  S s(grid, {per, per}, gas::IdealGas<2>(cfg.gamma), reconstruction::Weno5(1e-12, 2));
  s.set_cell_averages([&](const V2& x) { return exact(cfg, x, 0); }, 5);
  const Real h = 20.0 / static_cast<Real>(n);
  s.advance_to(t_end, 0.25 * std::pow(h, 5.0 / 3.0));
  S e(grid, {per, per}, gas::IdealGas<2>(cfg.gamma));
  e.set_cell_averages([&](const V2& x) { return exact(cfg, x, t_end); }, 5);
  Real l1 = 0;
  solver::for_each_cell<2>(grid.cells(), [&](const std::array<Index, 2>& i) { l1 += std::abs(s.cell(i)[0] - e.cell(i)[0]); });
  return l1 / static_cast<Real>(n * n);
}
}  // namespace

TEST_CASE("transverse-corrected WENO5 keeps high order in 2D; dimension-by-dimension does not",
          "[convergence][vortex][transverse]") {
  const Real d80 = l1_error<solver::DimensionByDimension>(80, 2.0);
  const Real d160 = l1_error<solver::DimensionByDimension>(160, 2.0);
  const Real t80 = l1_error<solver::TransverseCorrected>(80, 2.0);
  const Real t160 = l1_error<solver::TransverseCorrected>(160, 2.0);
  const Real order_d = std::log2(d80 / d160), order_t = std::log2(t80 / t160);
  std::printf("vortex t = 2: dimension-by-dimension L1 %.4e -> %.4e (order %.2f); transverse-corrected %.4e -> %.4e "
              "(order %.2f)\n", d80, d160, order_d, t80, t160, order_t);
  CHECK(order_t > 3.7);
  CHECK(order_d < 3.4);
  CHECK(t160 < 0.6 * d160);
}
