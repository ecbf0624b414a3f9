// The residual's two paths give the same numbers: the Cartesian fast path (uniform geometry, blocked
// WENO5 and blocked LDE fluxes) and the general per-face path (curvilinear geometry, one flux call
// per face), on a grid where both geometries are exact (spacing 1/8).
#include <catch2/catch.hpp>
#include <cmath>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/flux/roe.hpp"
#include "hilde/mesh/cartesian_grid.hpp"
#include "hilde/mesh/metrics.hpp"
#include "hilde/reconstruction/muscl.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/residual.hpp"

using namespace hilde;
using G = gas::IdealGas<2, 1>;

TEMPLATE_TEST_CASE("Cartesian fast path equals the per-face path bitwise", "[solver][residual]",
                   flux::LowDiffusionECusp, flux::Roe) {
  const Index nx = 24, ny = 16;
  const Real h = 0.125;
  const mesh::CartesianGrid<2> cart(Eigen::Vector2d(0, 0), Eigen::Vector2d(nx * h, ny * h), {nx, ny});
  mesh::StructuredGrid<2> nodes({nx, ny});
  for (Index i = 0; i <= nx; ++i)
    for (Index j = 0; j <= ny; ++j) nodes.set_node({i, j}, Eigen::Vector2d(Real(i) * h, Real(j) * h));
  const mesh::CartesianGeometry<2> fast(cart);
  const mesh::CurvilinearGeometry<2> general(nodes);
  const G gas;
  solver::BlockField<2> u({nx, ny}, 3, G::n_vars), r1({nx, ny}, 3, G::n_vars), r2({nx, ny}, 3, G::n_vars);
  for (Index i = -3; i < nx + 3; ++i)
    for (Index j = -3; j < ny + 3; ++j) {
      G::Primitive w;
      const Real x = Real(i) * h, y = Real(j) * h;
      w.rho = 1 + 0.3 * std::sin(2 * x + y) + (x > 1.5 ? 0.5 : 0.0);  // smooth plus a jump
      w.u << 0.6 * std::cos(y), -0.4 + 0.2 * std::sin(x);
      w.p = 1 + 0.2 * std::cos(x - 2 * y);
      w.phi[0] = 0.5 + 0.1 * x;
      Eigen::Map<G::Conserved>(u.cell({i, j})) = gas.to_conserved(w);
    }
  solver::add_inviscid_residual<2>(u, r1, fast, reconstruction::Weno5{}, TestType{}, gas);
  solver::add_inviscid_residual<2>(u, r2, general, reconstruction::Weno5{}, TestType{}, gas);
  Real diff = 0, scale = 0;
  solver::for_each_cell<2>({nx, ny}, [&](const std::array<Index, 2>& c) {
    const Eigen::Map<const G::Conserved> a(r1.cell(c)), b(r2.cell(c));
    diff = std::max(diff, (a - b).cwiseAbs().maxCoeff());
    scale = std::max(scale, a.cwiseAbs().maxCoeff());
  });
  CHECK(scale > 0.1);
  CHECK(diff == 0.0);
}
