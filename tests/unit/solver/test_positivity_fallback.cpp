// The residual on curvilinear blocks replaces a reconstructed face state with non-positive density
// or pressure by its cell's average: a near-vacuum jump where WENO5's conservative reconstruction
// undershoots still gives a finite residual.
#include <catch2/catch.hpp>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/mesh/metrics.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/residual.hpp"

using namespace hilde;
using G = gas::IdealGas<2>;

TEST_CASE("positivity fallback of the curvilinear residual", "[solver][positivity]") {
  const G gas;
  // six physical cells (found by a random search) whose WENO5 face states are not physical
  const std::array<std::array<Real, 3>, 6> prim{{{0.0010196369737001411, 17.302294454726621, 0.41269257631920675},
                                                  {0.001006649897391805, -10.556440948073231, 0.064603763931829428},
                                                  {0.068591101815436289, 6.7898416178818843, 0.001560927679419917},
                                                  {0.002891127501957001, -7.4690594764501377, 0.026690426361463442},
                                                  {0.046734900089723232, -10.816911190020688, 0.02493206660072457},
                                                  {0.0018118153398840472, -1.7118076289323647, 0.051039250626542104}}};
  std::array<G::Conserved, 6> cells;
  for (std::size_t m = 0; m < 6; ++m) {
    G::Primitive w;
    w.rho = prim[m][0];
    w.u << prim[m][1], 0.0;
    w.p = prim[m][2];
    cells[m] = gas.to_conserved(w);
  }
  std::array<Real, 6 * 4> line{};
  for (int m = 0; m < 6; ++m)
    for (int v = 0; v < 4; ++v) line[std::size_t(m * 4 + v)] = cells[std::size_t(m)][v];
  G::Conserved ql, qr;
  solver::reconstruct_states(reconstruction::Weno5{}, line.data(), 4, ql, qr);
  const bool physical = solver::detail::positive_state(ql, gas) && solver::detail::positive_state(qr, gas);
  REQUIRE_FALSE(physical);  // the situation the fallback is for
  solver::detail::limit_to_positive(ql, qr, line.data() + 2 * 4, line.data() + 3 * 4, gas);
  CHECK(solver::detail::positive_state(ql, gas));
  CHECK(solver::detail::positive_state(qr, gas));

  // the same pattern inside a curvilinear block: the residual stays finite
  mesh::StructuredGrid<2> grid({12, 3});
  for (Index i = 0; i <= 12; ++i)
    for (Index j = 0; j <= 3; ++j) grid.set_node({i, j}, Eigen::Vector2d(0.1 * i + 0.01 * j * j, 0.1 * j + 0.005 * i));
  const mesh::CurvilinearGeometry<2> geo(grid);
  solver::BlockField<2> u(geo.cells(), 3, 4), r(geo.cells(), 3, 4);
  for (Index i = -3; i < 15; ++i)
    for (Index j = -3; j < 6; ++j) Eigen::Map<G::Conserved>(u.cell({i, j})) = cells[std::size_t((i + 3) % 6)];
  solver::add_inviscid_residual<2>(u, r, geo, reconstruction::Weno5{}, flux::LowDiffusionECusp{}, gas);
  bool finite = true;
  solver::for_each_cell<2>(geo.cells(), [&](const std::array<Index, 2>& c) {
    finite = finite && Eigen::Map<const G::Conserved>(r.cell(c)).allFinite();
  });
  CHECK(finite);
}
