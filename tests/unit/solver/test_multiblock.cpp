// Multi-block topology, interface halos and physical boundaries on curvilinear blocks: an annular
// O-grid (periodic seam, wall inside, far field outside) split into 4 x 2 blocks gives the same
// residual, cell by cell, as the single block; boundary kernels behave as stated.
#include <catch2/catch.hpp>
#include <cmath>

#include "hilde/boundary/far_field.hpp"
#include "hilde/boundary/no_slip_wall.hpp"
#include "hilde/boundary/slip_wall.hpp"
#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/mesh/block_topology.hpp"
#include "hilde/mesh/metrics.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/curvilinear_boundary.hpp"
#include "hilde/solver/halo.hpp"
#include "hilde/solver/residual.hpp"
#include "support/orientations.hpp"

using namespace hilde;
using G2 = gas::IdealGas<2>;

namespace {
constexpr Real pi = 3.14159265358979323846;

/// Annulus 1 <= r <= 3, axis 0 clockwise around (right-handed with axis 1 outward).
mesh::StructuredGrid<2> annulus(Index ni, Index nj) {
  mesh::StructuredGrid<2> g({ni, nj});
  for (Index i = 0; i <= ni; ++i)
    for (Index j = 0; j <= nj; ++j) {
      const Real th = -2 * pi * Real(i) / Real(ni), r = 1.0 + 2.0 * std::pow(Real(j) / Real(nj), 1.3);
      g.set_node({i, j}, Eigen::Vector2d(r * std::cos(th), r * std::sin(th)));
    }
  // the seam: last nodes are exactly the first
  for (Index j = 0; j <= nj; ++j) g.set_node({ni, j}, g.node({0, j}));
  return g;
}

mesh::BlockSides<2> annulus_sides() { return mesh::o_grid_sides(mesh::SideKind::slip_wall); }

G2::Primitive free_stream() {
  G2::Primitive w;
  w.rho = 1;
  w.u << 1, 0.1;
  w.p = 1 / (1.4 * 0.5 * 0.5);
  return w;
}

/// A smooth non-uniform state at x.
G2::Conserved smooth_state(const Eigen::Vector2d& x) {
  const G2 gas;
  G2::Primitive w = free_stream();
  w.rho += 0.1 * std::sin(x[0]) * std::cos(0.7 * x[1]);
  w.u[0] += 0.2 * std::cos(x[1]);
  w.u[1] += 0.1 * std::sin(1.3 * x[0]);
  w.p *= 1 + 0.05 * std::cos(x[0] + x[1]);
  return gas.to_conserved(w);
}

using Fields = std::vector<solver::BlockField<2>>;

/// Residuals of all blocks of `mb` for the smooth state.
Fields residuals(const mesh::MultiBlockGrid<2>& mb) {
  const G2 gas;
  solver::BoundaryKernels<2> kernels;
  kernels.far_field.free_stream = free_stream();
  Fields u, r;
  std::vector<mesh::CurvilinearGeometry<2>> geo;
  for (int b = 0; b < mb.size(); ++b) {
    geo.emplace_back(mb.blocks[static_cast<std::size_t>(b)]);
    u.emplace_back(geo.back().cells(), 3, G2::n_vars);
    r.emplace_back(geo.back().cells(), 3, G2::n_vars);
    solver::for_each_cell<2>(geo.back().cells(), [&](const std::array<Index, 2>& i) {
      Eigen::Map<G2::Conserved>(u.back().cell(i)) = smooth_state(geo.back().centroid(i));
    });
  }
  solver::exchange_halos<2>(u, mb);
  for (int b = 0; b < mb.size(); ++b)
    solver::apply_boundaries<2, 0>(u[std::size_t(b)], geo[std::size_t(b)], mb.sides[std::size_t(b)], kernels, gas);
  for (int b = 0; b < mb.size(); ++b)
    solver::add_inviscid_residual<2>(u[std::size_t(b)], r[std::size_t(b)], geo[std::size_t(b)], reconstruction::Weno5{},
                                     flux::LowDiffusionECusp{}, gas);
  return r;
}
}  // namespace

TEST_CASE("splitting an O-grid: topology, seam and interface nodes", "[mesh][multiblock]") {
  const auto g = annulus(48, 20);
  const auto mb = mesh::split_block<2>(g, annulus_sides(), {4, 2});
  REQUIRE(mb.size() == 8);
  mb.validate();
  // block numbering: last axis fastest; block (p0, p1) = 2 p0 + p1
  CHECK(mb.sides[0](0, mesh::Side::low).neighbour == 6);   // seam: first part <- last part
  CHECK(mb.sides[6](0, mesh::Side::high).neighbour == 0);
  CHECK(mb.sides[0](1, mesh::Side::low).kind == mesh::SideKind::slip_wall);
  CHECK(mb.sides[0](1, mesh::Side::high).neighbour == 1);
  CHECK(mb.sides[1](1, mesh::Side::high).kind == mesh::SideKind::far_field);
  CHECK(mb.blocks[0].cells(0) == 12);
  CHECK(mb.blocks[1].cells(1) == 10);
  // a wrong seam is refused
  auto bad = annulus(48, 20);
  bad.set_node({48, 5}, bad.node({48, 5}) + Eigen::Vector2d(1e-3, 0));
  CHECK_THROWS_WITH(mesh::split_block<2>(bad, annulus_sides(), {1, 1}).validate(), Catch::Contains("do not coincide"));
}

TEST_CASE("the 4 x 2 split gives the single block's residual exactly", "[solver][multiblock]") {
  const auto g = annulus(48, 20);
  const auto one = mesh::split_block<2>(g, annulus_sides(), {1, 1});
  const auto eight = mesh::split_block<2>(g, annulus_sides(), {4, 2});
  const auto r1 = residuals(one);
  const auto r8 = residuals(eight);
  Real diff = 0, scale = 0;
  for (int b = 0; b < eight.size(); ++b) {
    const auto o = eight.origin[std::size_t(b)];
    solver::for_each_cell<2>(eight.blocks[std::size_t(b)].cells(), [&](const std::array<Index, 2>& i) {
      const Eigen::Map<const G2::Conserved> a(r8[std::size_t(b)].cell(i));
      const Eigen::Map<const G2::Conserved> c(r1[0].cell({i[0] + o[0], i[1] + o[1]}));
      diff = std::max(diff, (a - c).cwiseAbs().maxCoeff());
      scale = std::max(scale, c.cwiseAbs().maxCoeff());
    });
  }
  CHECK(scale > 1e-3);  // a non-trivial residual
  CHECK(diff == 0.0);   // the same operations on the same numbers
}

TEST_CASE("the 4 x 2 split with its blocks rotated gives the single block's residual to round-off",
          "[solver][multiblock][orientation]") {
  // every block re-indexed by one of the four rotations (right-handed, as the metrics need), so the
  // interfaces carry every orientation that occurs between right-handed blocks and the walls and
  // far field lie on other axes and sides; a reversed axis evaluates each face with the states and
  // the normal swapped, hence round-off, not bits
  const auto g = annulus(48, 20);
  const auto one = mesh::split_block<2>(g, annulus_sides(), {1, 1});
  for (int variant = 0; variant < 2; ++variant) {
    auto rotated = mesh::split_block<2>(g, annulus_sides(), {4, 2});
    std::vector<mesh::Orientation> orient;
    for (int b = 0; b < rotated.size(); ++b) {
      const mesh::Orientation o = testing::quarter_turn((b + variant) % 4);
      orient.push_back(o);
      mesh::reorient<2>(rotated, b, o);
      REQUIRE(mesh::right_handed(rotated.blocks[std::size_t(b)]));
    }
    rotated.validate();
    const auto r1 = residuals(one);
    const auto rr = residuals(rotated);
    const auto plain = mesh::split_block<2>(g, annulus_sides(), {4, 2});
    Real diff = 0, scale = 0;
    for (int b = 0; b < rotated.size(); ++b) {
      const auto o = plain.origin[std::size_t(b)];
      const auto& ori = orient[std::size_t(b)];
      solver::for_each_cell<2>(rotated.blocks[std::size_t(b)].cells(), [&](const std::array<Index, 2>& i) {
        std::array<Index, 2> c{};
        for (int t = 0; t < 2; ++t) {
          const int to = ori.axis[std::size_t(t)];
          c[std::size_t(to)] = o[std::size_t(to)] +
                               (ori.reversed[std::size_t(t)] ? plain.blocks[std::size_t(b)].cells(to) - 1 - i[std::size_t(t)]
                                                             : i[std::size_t(t)]);
        }
        const Eigen::Map<const G2::Conserved> a(rr[std::size_t(b)].cell(i));
        const Eigen::Map<const G2::Conserved> ref(r1[0].cell(c));
        diff = std::max(diff, (a - ref).cwiseAbs().maxCoeff());
        scale = std::max(scale, ref.cwiseAbs().maxCoeff());
      });
    }
    INFO("variant " << variant << ": largest difference " << diff << " of " << scale);
    CHECK(scale > 1e-3);
    CHECK(diff > 0);  // not the same operations (a reversed face swaps its states)
    CHECK(diff <= 1e-13 * scale);
  }
}

TEST_CASE("boundary kernels", "[boundary]") {
  const G2 gas;
  boundary::BoundaryFace<2> face;
  face.outward_normal << 0.6, -0.8;
  G2::Primitive w = free_stream();
  const auto q = gas.to_conserved(w);
  SECTION("slip wall: mirrored normal velocity, same tangential, density and pressure") {
    const auto wg = gas.to_primitive(boundary::SlipWall{}.ghost(q, q, face, gas));
    CHECK((wg.u + w.u).dot(face.outward_normal) == Approx(0.0).margin(1e-14));
    const Eigen::Vector2d t(0.8, 0.6);
    CHECK(wg.u.dot(t) == Approx(w.u.dot(t)));
    CHECK(wg.p == Approx(w.p));
    CHECK(wg.rho == Approx(w.rho));
  }
  SECTION("no-slip wall: the average of interior and ghost velocity is the wall velocity") {
    face.velocity << 0.2, 0.3;
    const auto wg = gas.to_primitive(boundary::NoSlipAdiabaticWall{}.ghost(q, q, face, gas));
    CHECK(((wg.u + w.u) / 2 - face.velocity).norm() < 1e-14);
  }
  SECTION("far field: a free-stream interior gives the free stream; the incoming invariant is the free stream's") {
    boundary::CharacteristicFarField<2> ff{free_stream()};
    const auto g0 = ff.ghost(q, q, face, gas);
    CHECK((g0 - q).cwiseAbs().maxCoeff() < 1e-13);
    // perturb the interior pressure: the outgoing invariant changes, the incoming one does not
    G2::Primitive wi = w;
    wi.p *= 1.1;
    wi.rho *= std::pow(1.1, 1 / 1.4);  // isentropic
    const auto wb = gas.to_primitive(ff.ghost(gas.to_conserved(wi), gas.to_conserved(wi), face, gas));
    const Real n_in = w.u.dot(face.outward_normal) - 2 * gas.sound_speed(w) / 0.4;
    const Real n_b = wb.u.dot(face.outward_normal) - 2 * gas.sound_speed(wb) / 0.4;
    CHECK(n_b == Approx(n_in));
    const Real out_i = wi.u.dot(face.outward_normal) + 2 * gas.sound_speed(wi) / 0.4;
    const Real out_b = wb.u.dot(face.outward_normal) + 2 * gas.sound_speed(wb) / 0.4;
    CHECK(out_b == Approx(out_i));
  }
}

TEST_CASE("uniform free stream with far-field sides: zero residual on the split O-grid", "[solver][multiblock][freestream]") {
  auto sides = annulus_sides();
  sides(1, mesh::Side::low) = {mesh::SideKind::far_field, -1};  // no wall: a uniform flow is a solution
  const auto mb = mesh::split_block<2>(annulus(48, 20), sides, {4, 2});
  const G2 gas;
  solver::BoundaryKernels<2> kernels;
  kernels.far_field.free_stream = free_stream();
  const auto q = gas.to_conserved(free_stream());
  Real worst = 0;
  std::vector<solver::BlockField<2>> u;
  std::vector<mesh::CurvilinearGeometry<2>> geo;
  for (int b = 0; b < mb.size(); ++b) {
    geo.emplace_back(mb.blocks[std::size_t(b)]);
    u.emplace_back(geo.back().cells(), 3, 4);
    solver::for_each_cell<2>(geo.back().cells(),
                             [&](const std::array<Index, 2>& i) { Eigen::Map<G2::Conserved>(u.back().cell(i)) = q; });
  }
  solver::exchange_halos<2>(u, mb);
  for (int b = 0; b < mb.size(); ++b) {
    solver::apply_boundaries<2, 0>(u[std::size_t(b)], geo[std::size_t(b)], mb.sides[std::size_t(b)], kernels, gas);
    solver::BlockField<2> r(geo[std::size_t(b)].cells(), 3, 4);
    solver::add_inviscid_residual<2>(u[std::size_t(b)], r, geo[std::size_t(b)], reconstruction::Weno5{},
                                     flux::LowDiffusionECusp{}, gas);
    solver::for_each_cell<2>(geo[std::size_t(b)].cells(), [&](const std::array<Index, 2>& i) {
      const Eigen::Map<const G2::Conserved> res(r.cell(i));
      worst = std::max(worst, res.cwiseAbs().maxCoeff() * geo[std::size_t(b)].volume(i) /
                                  (q.cwiseAbs().maxCoeff() * geo[std::size_t(b)].face(1, i).area() * 4));
    });
  }
  CHECK(worst < 1e-12);
}
