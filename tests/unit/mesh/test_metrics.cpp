// Curvilinear metrics: face vectors close every cell, volumes are exact for affine cells, folded
// grids are refused, and a uniform flow has a round-off residual on a randomly perturbed smooth
// grid for every reconstruction and flux (free-stream preservation).
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <tuple>

#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/flux/physical_flux.hpp"
#include "hilde/flux/roe.hpp"
#include "hilde/flux/rusanov.hpp"
#include "hilde/mesh/metrics.hpp"
#include "hilde/reconstruction/first_order.hpp"
#include "hilde/reconstruction/muscl.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/residual.hpp"

using namespace hilde;

namespace {
constexpr Real pi = 3.14159265358979323846;

/// Smoothly distorted, randomly perturbed 2D grid of [0,2] x [0,1].
mesh::StructuredGrid<2> wavy_grid_2d(Index n0, Index n1, unsigned seed) {
  mesh::StructuredGrid<2> g({n0, n1});
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(-0.15, 0.15);
  for (Index i = 0; i <= n0; ++i)
    for (Index j = 0; j <= n1; ++j) {
      const Real xi = 2.0 * i / n0, eta = 1.0 * j / n1;
      Eigen::Vector2d x(xi + 0.1 * std::sin(pi * xi) * std::sin(2 * pi * eta),
                        eta + 0.08 * std::sin(2 * pi * xi) * std::sin(pi * eta));
      x[0] += u(rng) * 2.0 / n0;  // random jitter of a fraction of a cell
      x[1] += u(rng) * 1.0 / n1;
      g.set_node({i, j}, x);
    }
  return g;
}

mesh::StructuredGrid<3> wavy_grid_3d(Index n, unsigned seed) {
  mesh::StructuredGrid<3> g({n, n, n});
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> u(-0.1, 0.1);
  for (Index i = 0; i <= n; ++i)
    for (Index j = 0; j <= n; ++j)
      for (Index k = 0; k <= n; ++k) {
        const Real a = Real(i) / n, b = Real(j) / n, c = Real(k) / n;
        Eigen::Vector3d x(a + 0.05 * std::sin(2 * pi * b) * std::sin(pi * c), b + 0.05 * std::sin(pi * a * c),
                          c + 0.04 * std::sin(2 * pi * a) * std::sin(pi * b));
        for (int d = 0; d < 3; ++d) x[d] += u(rng) / n;
        g.set_node({i, j, k}, x);
      }
  return g;
}

template <int D, class R, class F>
Real free_stream_defect(const mesh::CurvilinearGeometry<D>& geo) {
  using G = gas::IdealGas<D>;
  const G gas;
  typename G::Primitive w;
  w.rho = 1.0;
  for (int d = 0; d < D; ++d) w.u[d] = 0.7 - 0.3 * d;
  w.p = 1.0 / (1.4 * 0.768 * 0.768);
  const auto q = gas.to_conserved(w);
  constexpr int g = reconstruction::ghost_layers<R>;
  solver::BlockField<D> u(geo.cells(), g, G::n_vars), rhs(geo.cells(), g, G::n_vars);
  for (std::size_t k = 0; k < u.size(); k += G::n_vars)
    for (int v = 0; v < G::n_vars; ++v) u.raw()[k + v] = q[v];
  solver::add_inviscid_residual<D>(u, rhs, geo, R{}, F{}, gas);
  // residual relative to the flux scale: |dQ/dt| V / (|f(q)| * face area)
  Real worst = 0;
  flux::FaceGeometry<D> unit;
  const Real fscale = flux::physical_flux(q, unit, gas).cwiseAbs().maxCoeff();
  solver::for_each_cell<D>(geo.cells(), [&](const std::array<Index, D>& c) {
    Real amax = 0;
    for (int d = 0; d < D; ++d) amax = std::max(amax, geo.face(d, c).area());
    const Eigen::Map<const typename G::Conserved> r(rhs.cell(c));
    worst = std::max(worst, r.cwiseAbs().maxCoeff() * geo.volume(c) / (fscale * amax));
  });
  return worst;
}
}  // namespace

TEST_CASE("metrics of an affine 2D grid are exact", "[mesh]") {
  mesh::StructuredGrid<2> g({3, 2});
  for (Index i = 0; i <= 3; ++i)
    for (Index j = 0; j <= 2; ++j) g.set_node({i, j}, Eigen::Vector2d(0.5 * i + 0.2 * j, 0.3 * j));
  const mesh::CurvilinearGeometry<2> geo(g);
  CHECK(geo.volume({1, 1}) == Approx(0.15));
  CHECK(geo.face(0, {1, 0}).normal[0] == Approx(0.3));
  CHECK(geo.face(0, {1, 0}).normal[1] == Approx(-0.2));
  CHECK(geo.face(1, {0, 1}).normal[0] == Approx(0.0).margin(1e-15));
  CHECK(geo.face(1, {0, 1}).normal[1] == Approx(0.5));
  CHECK(geo.centroid({0, 0})[0] == Approx(0.35));
}

TEST_CASE("metrics of a unit 3D cube", "[mesh]") {
  mesh::StructuredGrid<3> g({1, 1, 1});
  for (Index i = 0; i <= 1; ++i)
    for (Index j = 0; j <= 1; ++j)
      for (Index k = 0; k <= 1; ++k) g.set_node({i, j, k}, Eigen::Vector3d(2.0 * i, 1.0 * j, 0.5 * k));
  const mesh::CurvilinearGeometry<3> geo(g);
  CHECK(geo.volume({0, 0, 0}) == Approx(1.0));
  CHECK(geo.face(0, {0, 0, 0}).normal[0] == Approx(0.5));
  CHECK(geo.face(1, {0, 0, 0}).normal[1] == Approx(1.0));
  CHECK(geo.face(2, {0, 0, 0}).normal[2] == Approx(2.0));
}

TEST_CASE("face vectors close every cell of perturbed grids", "[mesh]") {
  CHECK(mesh::CurvilinearGeometry<2>(wavy_grid_2d(30, 17, 1)).max_closure_defect() < 1e-14);
  CHECK(mesh::CurvilinearGeometry<3>(wavy_grid_3d(8, 2)).max_closure_defect() < 1e-14);
}

TEST_CASE("a folded grid is refused with the cell named", "[mesh][input]") {
  auto g = wavy_grid_2d(6, 5, 3);
  g.set_node({3, 2}, g.node({4, 3}) + Eigen::Vector2d(0.3, 0.3));  // push a node across its neighbours
  CHECK_THROWS_AS(mesh::CurvilinearGeometry<2>(g), mesh::FoldedGrid);
  CHECK_THROWS_WITH(mesh::CurvilinearGeometry<2>(g), Catch::Contains("non-positive volume"));
}

using Combos2 = std::tuple<std::tuple<reconstruction::Weno5, flux::LowDiffusionECusp>,
                           std::tuple<reconstruction::Weno5, flux::Roe>,
                           std::tuple<reconstruction::Weno5, flux::Rusanov>,
                           std::tuple<reconstruction::Muscl<>, flux::LowDiffusionECusp>,
                           std::tuple<reconstruction::FirstOrder, flux::Roe>>;

TEMPLATE_LIST_TEST_CASE("free-stream preservation on perturbed curvilinear grids", "[mesh][freestream]", Combos2) {
  using R = std::tuple_element_t<0, TestType>;
  using F = std::tuple_element_t<1, TestType>;
  const mesh::CurvilinearGeometry<2> geo2(wavy_grid_2d(40, 24, 5));
  const Real d2 = free_stream_defect<2, R, F>(geo2);
  INFO("2D relative residual " << d2);
  CHECK(d2 < 1e-12);
  const mesh::CurvilinearGeometry<3> geo3(wavy_grid_3d(10, 6));
  const Real d3 = free_stream_defect<3, R, F>(geo3);
  INFO("3D relative residual " << d3);
  CHECK(d3 < 1e-12);
}

TEST_CASE("free-stream check detects a face vector that does not close its cells", "[mesh][freestream]") {
  mesh::CurvilinearGeometry<2> geo(wavy_grid_2d(20, 12, 9));
  geo.face(0, {7, 5}).normal[1] += 1e-6 * geo.face(0, {7, 5}).area();
  CHECK(geo.max_closure_defect() > 1e-7);
  CHECK(free_stream_defect<2, reconstruction::Weno5, flux::LowDiffusionECusp>(geo) > 1e-8);
}
