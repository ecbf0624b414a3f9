// Discrete conservation of the Cartesian finite-volume solver: on a periodic 2D box every face
// flux enters two cells with opposite signs, so the totals of mass, momentum and energy may only
// change by round-off. Checked over 50 SSP-RK3 steps of a smooth, non-symmetric state.
#include <catch2/catch.hpp>
#include <cmath>
#include <tuple>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/flux/roe.hpp"
#include "hilde/flux/rusanov.hpp"
#include "hilde/reconstruction/muscl.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/cartesian_solver.hpp"

using namespace hilde;

namespace {
template <class R, class F>
struct Config {
  using recon = R;
  using flux = F;
};
using Configs =
    std::tuple<Config<reconstruction::Weno5, flux::LowDiffusionECusp>, Config<reconstruction::Weno5, flux::Roe>,
               Config<reconstruction::Muscl<reconstruction::VanLeer>, flux::Rusanov>>;
constexpr Real pi = 3.14159265358979323846;
}  // namespace

TEMPLATE_LIST_TEST_CASE("mass, momentum and energy totals are conserved to round-off on a periodic box",
                        "[solver][conservation]", Configs) {
  using Solver = solver::CartesianSolver<2, typename TestType::recon, typename TestType::flux>;
  using G = gas::IdealGas<2>;
  const G gas(1.4);
  // 26 x 21 cells on [0, 1] x [0, 1.5]: unequal counts and spacings, so no axis symmetry helps.
  const mesh::CartesianGrid<2> grid(Eigen::Vector2d(0, 0), Eigen::Vector2d(1.0, 1.5), {26, 21});
  const std::array<solver::BoundaryPair, 2> periodic{};
  Solver s(grid, periodic, gas, {}, {}, solver::CartesianOptions{0.6});
  s.set_cell_averages(
      [&](const Eigen::Vector2d& x) {
        const Real a = 2 * pi * x[0], b = 2 * pi * x[1] / 1.5;
        G::Primitive w;
        w.rho = 1.0 + 0.3 * std::sin(a + 0.4) * std::cos(2 * b + 1.1) + 0.1 * std::cos(3 * a - b);
        w.u << 0.7 + 0.4 * std::sin(b - 0.3) * std::cos(a), -0.2 + 0.5 * std::cos(2 * a + b);
        w.p = 1.0 + 0.25 * std::cos(a - 2 * b + 0.2) + 0.1 * std::sin(a);
        return gas.to_conserved(w);
      },
      3);
  const G::Conserved t0 = s.totals();
  // scale of each component: integral of |q_k|, so a total near zero (y momentum) is still judged
  // against the size of what is being moved around
  G::Conserved scale = G::Conserved::Zero();
  for (Index i = 0; i < 26; ++i)
    for (Index j = 0; j < 21; ++j) scale += s.cell({i, j}).cwiseAbs() * grid.cell_volume();
  Real worst = 0;
  for (int n = 0; n < 50; ++n) {
    s.step(s.stable_dt());
    const G::Conserved d = (s.totals() - t0).cwiseAbs().cwiseQuotient(scale);
    worst = std::max(worst, d.maxCoeff());
  }
  INFO("largest relative change of a total over 50 steps: " << worst);
  CHECK(worst < 1e-13);
  // and the solution did change, i.e. the fluxes were not trivially zero
  CHECK(s.time() > 0.1);
}
