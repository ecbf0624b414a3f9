// Spanwise extrusion of 2D grids (mesh/extrude.hpp) and translated periodic interfaces: the span
// ends meet with the offset +-span, the validation checks the shifted nodes, the halo exchange
// of coordinates puts ghost centres at the periodic images, and bad extrusions are refused with
// what was expected.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "hilde/mesh/extrude.hpp"
#include "hilde/mesh/metrics.hpp"
#include "hilde/solver/block_set.hpp"
#include "support/ellipse_ogrid.hpp"

using namespace hilde;

namespace {
std::string what_of(const auto& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no exception";
}
}  // namespace

TEST_CASE("extrusion of a multi-block O-grid: blocks, sides, offsets and volumes", "[mesh][extrude]") {
  const auto g2 = testing::ellipse_blocks(16, 8, {2, 2});
  mesh::Extrusion e;
  e.span = 0.75;
  e.nodes = 7;  // 6 cells in span
  e.blocks = 3;
  const auto g3 = mesh::extrude(g2, e);
  REQUIRE(g3.size() == 12);
  for (int b = 0; b < g3.size(); ++b) {
    const int b2 = b / 3, m = b % 3;
    const auto& s2 = g2.sides[std::size_t(b2)];
    const auto& s3 = g3.sides[std::size_t(b)];
    CHECK(g3.blocks[std::size_t(b)].cells(2) == 2);
    for (int a = 0; a < 2; ++a)
      for (auto s : {mesh::Side::low, mesh::Side::high}) {
        CHECK(s3(a, s).kind == s2(a, s).kind);
        if (s2(a, s).is_interface()) CHECK(s3(a, s).neighbour == s2(a, s).neighbour * 3 + m);
      }
    CHECK(s3(2, mesh::Side::low).neighbour == b2 * 3 + (m + 2) % 3);
    CHECK(s3(2, mesh::Side::high).neighbour == b2 * 3 + (m + 1) % 3);
    CHECK(s3(2, mesh::Side::low).offset[2] == (m == 0 ? -0.75 : 0.0));
    CHECK(s3(2, mesh::Side::high).offset[2] == (m == 2 ? 0.75 : 0.0));
    CHECK(g3.origin[std::size_t(b)][2] == 2 * m);
    // every 3D cell is its 2D cell times dz (right-handed: positive)
    const mesh::CurvilinearGeometry<3> geo(g3.blocks[std::size_t(b)]);
    const mesh::CurvilinearGeometry<2> geo2(g2.blocks[std::size_t(b2)]);
    Real worst = 0;
    for (Index i = 0; i < geo.cells()[0]; ++i)
      for (Index j = 0; j < geo.cells()[1]; ++j)
        for (Index k = 0; k < geo.cells()[2]; ++k)
          worst = std::max(worst, std::abs(geo.volume({i, j, k}) / (geo2.volume({i, j}) * 0.125) - 1));
    CHECK(worst < 1e-13);
  }
  // the last plane is z0 + span exactly, the planes equally spaced
  CHECK(e.z(6) == 0.75);
  CHECK(e.z(3) == Approx(0.375).epsilon(1e-15));
}

TEST_CASE("slip-wall span ends and a single span block", "[mesh][extrude]") {
  const auto g2 = testing::ellipse_blocks(16, 8, {1, 1});
  mesh::Extrusion e;
  e.span = 2;
  e.nodes = 3;
  e.boundary = mesh::SpanBoundary::slip_wall;
  const auto g3 = mesh::extrude(g2, e);
  REQUIRE(g3.size() == 1);
  CHECK(g3.sides[0](2, mesh::Side::low).kind == mesh::SideKind::slip_wall);
  CHECK(g3.sides[0](2, mesh::Side::high).kind == mesh::SideKind::slip_wall);
  e.boundary = mesh::SpanBoundary::periodic;
  const auto p = mesh::extrude(g2, e);
  CHECK(p.sides[0](2, mesh::Side::low).neighbour == 0);
  CHECK(p.sides[0](2, mesh::Side::low).offset[2] == -2);
  CHECK(p.sides[0](2, mesh::Side::high).offset[2] == 2);
  // the O-cut of the 2D grid stays an interface to itself without an offset
  CHECK(p.sides[0](0, mesh::Side::low).neighbour == 0);
  CHECK(!p.sides[0](0, mesh::Side::low).is_translated());
}

TEST_CASE("bad extrusions and periodic offsets are refused with what was expected", "[mesh][extrude][input]") {
  const auto g2 = testing::ellipse_blocks(16, 8, {1, 1});
  mesh::Extrusion e;
  e.nodes = 1;
  CHECK_THAT(what_of([&] { (void)mesh::extrude(g2, e); }), Catch::Contains("at least 2 nodes in span (nk >= 2), got 1"));
  e.nodes = 5;
  e.span = 0;
  CHECK_THAT(what_of([&] { (void)mesh::extrude(g2, e); }), Catch::Contains("span must be positive"));
  e.span = -1;
  CHECK_THAT(what_of([&] { (void)mesh::extrude(g2, e); }), Catch::Contains("got -1"));
  e.span = std::nan("");
  CHECK_THAT(what_of([&] { (void)mesh::extrude(g2, e); }), Catch::Contains("span must be positive and finite"));
  e.span = 1;
  e.blocks = 5;
  CHECK_THAT(what_of([&] { (void)mesh::extrude(g2, e); }), Catch::Contains("blocks in span must be in [1, nk - 1 = 4], got 5"));
  e.blocks = 2;
  auto g3 = mesh::extrude(g2, e);
  // a wrong shift: the nodes do not meet
  auto bad = g3;
  bad.sides[0](2, mesh::Side::low).offset[2] = -0.9;
  bad.sides[1](2, mesh::Side::high).offset[2] = 0.9;
  CHECK_THAT(what_of([&] { bad.validate(); }), Catch::Contains("block 0 axis 2 low: interface nodes do not coincide"));
  // offsets that are not opposite
  bad = g3;
  bad.sides[1](2, mesh::Side::high).offset[2] = 0;
  CHECK_THAT(what_of([&] { bad.validate(); }), Catch::Contains("block 0 axis 2 low: periodic offset is not the opposite"));
  // a 2D grid cannot carry a z offset
  auto g2b = g2;
  g2b.sides[0](0, mesh::Side::low).offset[2] = 1;
  g2b.sides[0](0, mesh::Side::high).offset[2] = -1;
  CHECK_THAT(what_of([&] { g2b.validate(); }), Catch::Contains("component beyond the grid's dimension"));
}

TEST_CASE("split_block keeps the periodic offset at the wrapped interfaces only", "[mesh][extrude]") {
  mesh::Extrusion e;
  e.span = 1.5;
  e.nodes = 7;
  const auto one = mesh::extrude(testing::ellipse_blocks(12, 6, {1, 1}), e);
  const auto parts = mesh::split_block<3>(one.blocks[0], one.sides[0], {2, 1, 3});
  REQUIRE(parts.size() == 6);
  parts.validate();
  for (int b = 0; b < parts.size(); ++b) {
    const int m = b % 3;
    CHECK(parts.sides[std::size_t(b)](2, mesh::Side::low).offset[2] == (m == 0 ? -1.5 : 0.0));
    CHECK(parts.sides[std::size_t(b)](2, mesh::Side::high).offset[2] == (m == 2 ? 1.5 : 0.0));
    CHECK(!parts.sides[std::size_t(b)](0, mesh::Side::low).is_translated());
  }
}

TEST_CASE("coordinate halo exchange: ghost centres at the periodic images, corners included", "[mesh][extrude][halo]") {
  mesh::Extrusion e;
  e.span = 0.5;
  e.nodes = 9;
  e.blocks = 2;
  const auto g3 = mesh::extrude(testing::ellipse_blocks(16, 8, {2, 1}), e);
  solver::BlockSet<3, parallel::SerialCommunicator> bs(g3, 3, {});
  std::vector<field::BlockField<3>> c, raw;
  for (const auto& geo : bs.geometry()) {
    c.emplace_back(geo.cells(), 3, 3);
    field::for_each_cell<3>(geo.cells(), [&](const std::array<Index, 3>& i) {
      Eigen::Map<Eigen::Vector3d>(c.back().cell(i)) = geo.centroid(i);
    });
  }
  raw = c;
  bs.exchange(raw);
  bs.exchange(raw, true);
  bs.exchange_coordinates(c);
  bs.exchange_coordinates(c, true);
  // block 0 is the first span piece (z in [0, 0.25]): its low span ghosts are block 1's top cells
  // moved down by the span, its high ones block 1's bottom cells as they are
  const auto& f = c[0];
  const auto& r = raw[0];
  Real low_gap = 0, high_gap = 0, corner_gap = 0, inplane = 0;
  for (Index i = -3; i < f.cells(0) + 3; ++i)
    for (Index j = 0; j < f.cells(1); ++j)
      for (Index m = 1; m <= 3; ++m) {
        const Eigen::Vector3d lo = Eigen::Map<const Eigen::Vector3d>(f.cell({i, j, -m})),
                              lo_raw = Eigen::Map<const Eigen::Vector3d>(r.cell({i, j, -m}));
        const Eigen::Vector3d hi = Eigen::Map<const Eigen::Vector3d>(f.cell({i, j, f.cells(2) - 1 + m})),
                              hi_raw = Eigen::Map<const Eigen::Vector3d>(r.cell({i, j, f.cells(2) - 1 + m}));
        const Real expect_z = -(Real(m) - 0.5) * 0.0625;  // cell centres below z = 0
        const bool corner = i < 0 || i >= f.cells(0);  // beyond the O-cut as well
        Real& worst = corner ? corner_gap : low_gap;
        worst = std::max(worst, std::abs(lo[2] - expect_z));
        high_gap = std::max(high_gap, (hi - hi_raw).norm());
        inplane = std::max({inplane, std::abs(lo[0] - lo_raw[0]), std::abs(lo[1] - lo_raw[1])});
      }
  CHECK(low_gap < 1e-15);
  CHECK(corner_gap < 1e-15);
  CHECK(high_gap == 0);  // an interface without offset: copied as the state is
  CHECK(inplane == 0);
  // the state exchange itself is not shifted
  CHECK(Eigen::Map<const Eigen::Vector3d>(r.cell({0, 0, -1}))[2] > 0.4);
  // a field with other than D values per cell cannot be exchanged as coordinates
  std::vector<field::BlockField<3>> u = bs.make_fields(3, 5);
  CHECK_THROWS_WITH(bs.exchange_coordinates(u), Catch::Contains("does not hold coordinates"));
}
