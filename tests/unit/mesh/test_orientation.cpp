// Oriented block interfaces (mesh/orientation.hpp): every permutation and reversal of the index
// axes, 2D and 3D. A grid split into blocks that are then re-indexed (mesh::reorient) stays valid,
// and its halo exchange fills every ghost with the value of the cell it stands for in the single
// block, the per-cell reference (exchange_halos) and the strided one (HaloExchange) bit for bit;
// connect_blocks finds the same interfaces from the nodes alone, and splits a one-block C-grid at
// the ends of its wake cut.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "hilde/mesh/block_topology.hpp"
#include "hilde/mesh/connect.hpp"
#include "hilde/mesh/metrics.hpp"
#include "hilde/parallel/block_partition.hpp"
#include "hilde/parallel/communicator.hpp"
#include "hilde/solver/halo.hpp"
#include "hilde/solver/halo_exchange.hpp"
#include "support/ellipse_ogrid.hpp"
#include "support/orientations.hpp"

using namespace hilde;
using testing::all_orientations;

namespace {

/// A split grid with every block re-indexed, and per block what it was: the first global cell of its
/// part, its cells before and its orientation, so any cell index of it (ghosts too) has a global cell.
template <int D>
struct Oriented {
  mesh::MultiBlockGrid<D> grid;
  std::vector<std::array<Index, D>> origin, old_cells;
  std::vector<mesh::Orientation> orientation;
  std::array<Index, D> global{};
  std::array<bool, D> periodic{};

  Oriented(mesh::MultiBlockGrid<D> split, const std::array<Index, D>& global_cells,
           const std::array<bool, D>& periodic_axes, const std::vector<mesh::Orientation>& o)
      : grid(std::move(split)), global(global_cells), periodic(periodic_axes) {
    for (int b = 0; b < grid.size(); ++b) {
      origin.push_back(grid.origin[std::size_t(b)]);
      std::array<Index, D> n{};
      for (int t = 0; t < D; ++t) n[t] = grid.blocks[std::size_t(b)].cells(t);
      old_cells.push_back(n);
      orientation.push_back(o[std::size_t(b) % o.size()]);
      mesh::reorient<D>(grid, b, orientation.back());
    }
  }

  /// The global cell of cell c of block b, false when it lies beyond a physical boundary.
  bool global_cell(int b, const std::array<Index, D>& c, std::array<Index, D>& out) const {
    const auto& o = orientation[std::size_t(b)];
    for (int t = 0; t < D; ++t) {
      const int to = o.axis[std::size_t(t)];
      const Index old = o.reversed[std::size_t(t)] ? old_cells[std::size_t(b)][std::size_t(to)] - 1 - c[std::size_t(t)]
                                                    : c[std::size_t(t)];
      Index g = origin[std::size_t(b)][std::size_t(to)] + old;
      if (periodic[std::size_t(to)]) g = (g % global[std::size_t(to)] + global[std::size_t(to)]) % global[std::size_t(to)];
      if (g < 0 || g >= global[std::size_t(to)]) return false;
      out[std::size_t(to)] = g;
    }
    return true;
  }

  /// Fields holding the global cell index of every interior cell (D values per cell), ghosts -1.
  std::vector<solver::BlockField<D>> fields(int ghosts) const {
    std::vector<solver::BlockField<D>> f;
    for (int b = 0; b < grid.size(); ++b) {
      f.emplace_back(grid.blocks[std::size_t(b)].cells(), ghosts, D);
      std::fill(f.back().raw(), f.back().raw() + f.back().size(), -1.0);
      field::for_each_cell<D>(f.back().cells(), [&](const std::array<Index, D>& c) {
        std::array<Index, D> g{};
        REQUIRE(global_cell(b, c, g));
        for (int t = 0; t < D; ++t) f.back().cell(c)[t] = Real(g[std::size_t(t)]);
      });
    }
    return f;
  }

  /// Ghosts (with their corners when `corners`) that hold another value than the cell they stand for.
  int wrong_ghosts(const std::vector<solver::BlockField<D>>& f, bool corners) const {
    int wrong = 0;
    for (int b = 0; b < grid.size(); ++b) {
      const auto& fb = f[std::size_t(b)];
      const int g = fb.ghosts();
      std::array<Index, D> ext{};
      for (int t = 0; t < D; ++t) ext[t] = fb.cells(t) + 2 * g;
      field::for_each_cell<D>(ext, [&](std::array<Index, D> c) {
        int outside = 0;
        for (int t = 0; t < D; ++t) {
          c[std::size_t(t)] -= g;
          outside += c[std::size_t(t)] < 0 || c[std::size_t(t)] >= fb.cells(t) ? 1 : 0;
        }
        if (outside == 0 || (outside > 1 && !corners)) return;
        std::array<Index, D> want{};
        if (!global_cell(b, c, want)) return;  // beyond a wall or the far field
        for (int t = 0; t < D; ++t) wrong += fb.cell(c)[t] != Real(want[std::size_t(t)]) ? 1 : 0;
      });
    }
    return wrong;
  }
};

template <int D>
void check_exchanges(const Oriented<D>& og, int ghosts) {
  og.grid.validate();
  const parallel::BlockPartition part(std::vector<int>(std::size_t(og.grid.size()), 0), 0, 1);
  solver::HaloExchange<D> halo(og.grid, part);
  parallel::SerialCommunicator comm;
  for (bool corners : {false, true}) {
    auto ref = og.fields(ghosts), strided = ref;
    for (int pass = 0; pass < (corners ? D : 1); ++pass) {
      solver::exchange_halos<D>(ref, og.grid, corners);
      halo(strided, comm, corners);
    }
    CHECK(og.wrong_ghosts(ref, corners) == 0);
    for (std::size_t k = 0; k < ref.size(); ++k)
      CHECK(std::equal(ref[k].raw(), ref[k].raw() + ref[k].size(), strided[k].raw()));
  }
}

}  // namespace

TEST_CASE("orientations: inverse, composition, validity and their description", "[mesh][orientation]") {
  const auto all2 = all_orientations<2>();
  const auto all3 = all_orientations<3>();
  CHECK(all2.size() == 8);
  CHECK(all3.size() == 48);
  for (const auto& o : all3) {
    CHECK(o.valid<3>());
    CHECK(o.inverse<3>().inverse<3>() == o);
    CHECK(o.then<3>(o.inverse<3>()).aligned());
    CHECK(o.inverse<3>().then<3>(o).aligned());
  }
  mesh::Orientation swap;
  swap.axis = {1, 0, 2};
  swap.reversed = {false, true, false};
  CHECK(swap.describe<2>() == "(i, j) -> (-j, i)");
  CHECK(swap.valid<2>());
  CHECK_FALSE(swap.valid<1>());
  mesh::Orientation twice;
  twice.axis = {1, 1, 2};
  CHECK_FALSE(twice.valid<2>());
  // a reversed interface axis: high meets high
  CHECK(swap.neighbour_side(1, mesh::Side::high) == mesh::Side::high);
  CHECK(swap.neighbour_side(0, mesh::Side::high) == mesh::Side::low);
  // the cell map across a reversed high side: ghost layer m -> the neighbour's layer m from its high side
  // (4 x 6 cells; the neighbour 6 x 4, our i along its j)
  const auto map = mesh::interface_map<2>({4, 6}, {6, 4}, 1, mesh::Side::high, swap);
  CHECK(map({0, 6}) == std::array<Index, 2>{5, 0});  // ghost layer 1 of column 0 -> (n'_i - 1, 0)
  CHECK(map({3, 8}) == std::array<Index, 2>{3, 3});  // layer 3 of column 3 -> (n'_i - 3, 3)
  CHECK(map({-1, 6}) == std::array<Index, 2>{5, -1});  // a corner ghost -> the neighbour's transverse ghost
  const auto nodes = mesh::interface_map<2>({4, 6}, {6, 4}, 1, mesh::Side::high, swap, true);
  CHECK(nodes({0, 6}) == std::array<Index, 2>{6, 0});  // the face's nodes -> the neighbour's high face
  CHECK(nodes({4, 6}) == std::array<Index, 2>{6, 4});
}

TEST_CASE("2D O-grid split 2 x 2, blocks in each of the 8 orientations: halos equal the single block's cells",
          "[mesh][orientation][multiblock]") {
  const auto all = all_orientations<2>();
  for (int variant = 0; variant < 2; ++variant) {
    std::vector<mesh::Orientation> o;
    for (int k = 0; k < 4; ++k) o.push_back(all[std::size_t(variant * 4 + k)]);
    INFO("variant " << variant);
    // 25 x 13 cells: parts of 13/12 and 7/6 cells, so transposed sizes would show
    const Oriented<2> og(testing::ellipse_blocks(25, 13, {2, 2}), {25, 13}, {true, false}, o);
    check_exchanges(og, 3);
  }
}

TEST_CASE("3D box periodic on all axes, split 2 x 2 x 2, blocks in each of the 48 orientations",
          "[mesh][orientation][multiblock]") {
  const std::array<Index, 3> n{9, 7, 8};
  mesh::StructuredGrid<3> g(n);
  for_each_index_in_box<3>({n[0] + 1, n[1] + 1, n[2] + 1}, [&](const std::array<Index, 3>& i) {
    g.set_node(i, Eigen::Vector3d(Real(i[0]), 1.5 * Real(i[1]), 0.5 * Real(i[2]) + 0.1 * Real(i[0])));
  });
  mesh::BlockSides<3> s;
  for (int a = 0; a < 3; ++a) {
    Eigen::Vector3d span = g.node({a == 0 ? n[0] : 0, a == 1 ? n[1] : 0, a == 2 ? n[2] : 0}) - g.node({0, 0, 0});
    s(a, mesh::Side::low) = {mesh::SideKind::interface, 0, {-span[0], -span[1], -span[2]}};
    s(a, mesh::Side::high) = {mesh::SideKind::interface, 0, {span[0], span[1], span[2]}};
  }
  const auto all = all_orientations<3>();
  for (int variant = 0; variant < 6; ++variant) {
    std::vector<mesh::Orientation> o;
    for (int k = 0; k < 8; ++k) o.push_back(all[std::size_t((variant * 8 + 5 * k) % 48)]);
    INFO("variant " << variant);
    const Oriented<3> og(mesh::split_block<3>(g, s, {2, 2, 2}), n, {true, true, true}, o);
    check_exchanges(og, 2);
  }
}

TEST_CASE("oriented interfaces that do not fit are refused, naming the sides", "[mesh][orientation][input]") {
  const auto all = all_orientations<2>();
  const Oriented<2> og(testing::ellipse_blocks(24, 12, {2, 2}), {24, 12}, {true, false}, {all[3], all[6], all[1], all[4]});
  REQUIRE_NOTHROW(og.grid.validate());
  // block 0's interface across its axis a (side s) to another block, and the transverse axis
  const int a = og.grid.sides[0](0, mesh::Side::low).neighbour != 0 ? 0 : 1;
  const mesh::Side s = og.grid.sides[0](a, mesh::Side::low).is_interface() && og.grid.sides[0](a, mesh::Side::low).neighbour != 0
                           ? mesh::Side::low
                           : mesh::Side::high;
  REQUIRE(og.grid.sides[0](a, s).is_interface());
  REQUIRE(og.grid.sides[0](a, s).neighbour != 0);
  const int t = 1 - a;
  // the transverse direction flipped on one side only: no longer the inverse of the neighbour's
  auto one_sided = og.grid;
  auto& sp = one_sided.sides[0](a, s);
  sp.orientation.reversed[std::size_t(t)] = !sp.orientation.reversed[std::size_t(t)];
  CHECK_THROWS_WITH(one_sided.validate(), Catch::Contains("block 0 axis") && Catch::Contains("is not the inverse of"));
  // flipped on both sides: mutual, but the nodes no longer meet
  auto both = one_sided;
  const auto& flipped = both.sides[0](a, s);
  both.sides[std::size_t(flipped.neighbour)](flipped.orientation.axis[std::size_t(a)],
                                             flipped.orientation.neighbour_side(a, s))
      .orientation = flipped.orientation.inverse<2>();
  CHECK_THROWS_WITH(both.validate(), Catch::Contains("interface nodes do not coincide") &&
                                         Catch::Contains("orientation (i, j) ->"));
  auto copy = og.grid;
  CHECK_THROWS_WITH(mesh::reorient<2>(copy, 7, all[0]), Catch::Contains("block 7 does not exist"));
  mesh::Orientation twice;
  twice.axis = {0, 0, 2};
  CHECK_THROWS_WITH(mesh::reorient<2>(copy, 0, twice), Catch::Contains("not a permutation"));
}

TEST_CASE("wall_normal_axes: off each block's wall, carried through rotated blocks; right-handed blocks",
          "[mesh][orientation]") {
  const auto all = all_orientations<2>();
  // the four rotations (all[0], all[3], all[5], all[6]: an even number of reversals and swaps)
  const Oriented<2> og(testing::ellipse_blocks(24, 12, {2, 2}), {24, 12}, {true, false}, {all[0], all[5], all[3], all[6]});
  for (const auto& g : og.grid.blocks) CHECK(mesh::right_handed(g));
  const auto axes = mesh::wall_normal_axes<2>(og.grid, 1);
  // the lines run along the original j in every block, wall or not: the new axis that runs along it
  for (int b = 0; b < 4; ++b) CHECK(axes[std::size_t(b)] == (og.orientation[std::size_t(b)].axis[0] == 1 ? 0 : 1));
  mesh::MultiBlockGrid<2> lone;
  lone.blocks.push_back(mesh::StructuredGrid<2>({2, 2}));
  lone.sides.emplace_back();
  CHECK(mesh::wall_normal_axes<2>(lone, 1) == std::vector<int>{1});  // no wall: the fallback
  // an odd number of reversals mirrors a block: left-handed, and made right-handed again
  auto mirrored = og.grid;
  mesh::Orientation flip;
  flip.reversed = {false, true, false};
  mesh::reorient<2>(mirrored, 2, flip);
  CHECK_FALSE(mesh::right_handed(mirrored.blocks[2]));
  CHECK(mesh::make_right_handed(mirrored) == std::vector<int>{2});
  for (const auto& g : mirrored.blocks) CHECK(mesh::right_handed(g));
  CHECK_NOTHROW(mirrored.validate());
  CHECK(mesh::make_right_handed(mirrored).empty());
}

TEST_CASE("connect_blocks finds the interfaces of rotated blocks from their nodes alone", "[mesh][orientation][connect]") {
  const auto all = all_orientations<2>();
  const Oriented<2> og(testing::ellipse_blocks(24, 12, {2, 2}), {24, 12}, {true, false}, {all[0], all[5], all[3], all[6]});
  auto c = mesh::connect_blocks<2>(og.grid.blocks);
  CHECK(c.splits == 0);
  REQUIRE(c.grid.size() == 4);
  int interfaces = 0;
  for (int b = 0; b < 4; ++b)
    for (int a = 0; a < 2; ++a)
      for (mesh::Side s : {mesh::Side::low, mesh::Side::high}) {
        const auto& want = og.grid.sides[std::size_t(b)](a, s);
        const auto& got = c.grid.sides[std::size_t(b)](a, s);
        CHECK(got.is_interface() == want.is_interface());
        if (!want.is_interface()) continue;
        ++interfaces;
        CHECK(got.neighbour == want.neighbour);
        CHECK(got.orientation == want.orientation);
      }
  CHECK(interfaces == 12);  // per block: both sides along i (seam or inner cut) and one along j
  CHECK(c.boundaries.size() == 4);
  CHECK(mesh::name_body_and_far_field(c, mesh::SideKind::slip_wall) == 2);
  for (int b = 0; b < 4; ++b)
    for (int a = 0; a < 2; ++a)
      for (mesh::Side s : {mesh::Side::low, mesh::Side::high})
        CHECK(c.grid.sides[std::size_t(b)](a, s).kind == og.grid.sides[std::size_t(b)](a, s).kind);
}

TEST_CASE("connect_blocks splits a one-block C-grid at the ends of its wake cut", "[mesh][connect]") {
  const Index nw = 8, nb = 32, nj = 12;
  auto c = mesh::connect_blocks<2>({testing::ellipse_cgrid(nw, nb, nj)});
  CHECK(c.splits == 2);
  REQUIRE(c.grid.size() == 3);
  CHECK(c.source == std::vector<int>{0, 0, 0});
  CHECK(c.grid.origin[1][0] == nw);
  CHECK(c.grid.origin[2][0] == nw + nb);
  // the wake cut: the lower wake's j = 0 meets the upper wake's j = 0, both indices turned back
  const auto& cut = c.grid.sides[0](1, mesh::Side::low);
  REQUIRE(cut.is_interface());
  CHECK(cut.neighbour == 2);
  CHECK(cut.orientation.axis == std::array<int, 3>{0, 1, 2});
  CHECK(cut.orientation.reversed == std::array<bool, 3>{true, true, false});
  CHECK(c.grid.sides[0](0, mesh::Side::high).neighbour == 1);  // the two cuts made by the split
  CHECK(c.grid.sides[1](0, mesh::Side::high).neighbour == 2);
  CHECK(c.grid.sides[1](0, mesh::Side::high).orientation.aligned());
  CHECK(c.boundaries.size() == 6);
  CHECK(mesh::name_body_and_far_field(c, mesh::SideKind::no_slip_wall) == 2);
  CHECK(c.grid.sides[1](1, mesh::Side::low).kind == mesh::SideKind::no_slip_wall);  // the ellipse
  int far = 0;
  for (const auto& b : c.boundaries) far += c.grid.sides[std::size_t(b.block)](b.axis, b.side).kind == mesh::SideKind::far_field;
  CHECK(far == 5);
  for (const auto& g : c.grid.blocks) CHECK_NOTHROW(mesh::CurvilinearGeometry<2>(g));  // right-handed, unfolded
  // the halo across the cut holds the cells on the other side of it
  const parallel::BlockPartition part(std::vector<int>(3, 0), 0, 1);
  solver::HaloExchange<2> halo(c.grid, part);
  std::vector<solver::BlockField<2>> x;
  for (const auto& g : c.grid.blocks) {
    const mesh::CurvilinearGeometry<2> geo(g);
    x.emplace_back(g.cells(), 3, 2);
    field::for_each_cell<2>(g.cells(), [&](const std::array<Index, 2>& i) {
      Eigen::Map<Eigen::Vector2d>(x.back().cell(i)) = geo.centroid(i);
    });
  }
  parallel::SerialCommunicator comm;
  halo(x, comm);
  for (Index i = 0; i < nw; ++i) {
    const Eigen::Map<const Eigen::Vector2d> inside(x[0].cell({i, 0})), ghost(x[0].cell({i, -1}));
    CHECK(inside[1] < 0);
    CHECK(ghost[1] == -inside[1]);  // the grid is mirror-symmetric about the cut
    CHECK(ghost[0] == inside[0]);
  }
}

TEST_CASE("connect_blocks splits a side that faces two blocks; unclosed boundaries are refused", "[mesh][connect][input]") {
  // the O-grid's inner half as one block round the body, the outer half in two blocks
  const auto g = testing::ellipse_ogrid(24, 12);
  std::vector<mesh::StructuredGrid<2>> blocks{mesh::detail::piece<2>(g, 1, 0, 6)};
  const auto outer = mesh::detail::piece<2>(g, 1, 6, 12);
  blocks.push_back(mesh::detail::piece<2>(outer, 0, 0, 10));
  blocks.push_back(mesh::detail::piece<2>(outer, 0, 10, 24));
  auto c = mesh::connect_blocks<2>(blocks);
  CHECK(c.splits == 1);
  REQUIRE(c.grid.size() == 4);
  CHECK(c.source == std::vector<int>{0, 0, 1, 2});
  CHECK(c.boundaries.size() == 4);  // the ellipse in two pieces, the far field in two
  CHECK(mesh::name_body_and_far_field(c, mesh::SideKind::slip_wall) == 2);
  // the outer ring alone: its inner circle is a body too; one piece of it: one curve, no body
  auto ring = mesh::connect_blocks<2>({outer});
  CHECK(mesh::name_body_and_far_field(ring, mesh::SideKind::slip_wall) == 2);
  auto piece = mesh::connect_blocks<2>({blocks[1]});
  CHECK_THROWS_WITH(mesh::name_body_and_far_field(piece, mesh::SideKind::slip_wall),
                    Catch::Contains("one closed curve (4 block sides)") && Catch::Contains("no body"));
  // a boundary side lost: the curve cannot close
  auto lost = c;
  lost.boundaries.pop_back();
  CHECK_THROWS_WITH(mesh::name_body_and_far_field(lost, mesh::SideKind::slip_wall),
                    Catch::Contains("do not close into curves") && Catch::Contains("ends where no other boundary side begins"));
}
