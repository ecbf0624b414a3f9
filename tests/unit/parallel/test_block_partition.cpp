// Block partition over ranks (greedy by cells, deterministic) and the single-rank halo exchange,
// which must fill exactly the ghosts of the serial exchange_halos.
#include <catch2/catch.hpp>

#include <algorithm>
#include <utility>
#include <vector>

#include "hilde/parallel/block_partition.hpp"
#include "hilde/parallel/communicator.hpp"
#include "hilde/solver/halo.hpp"
#include "hilde/solver/halo_exchange.hpp"
#include "support/ellipse_ogrid.hpp"

using namespace hilde;

TEST_CASE("partition_blocks balances cells greedily and deterministically", "[parallel]") {
  const std::vector<Index> equal(8, 144);
  CHECK(parallel::partition_blocks(equal, 2) == std::vector<int>{0, 1, 0, 1, 0, 1, 0, 1});
  CHECK(parallel::partition_blocks(equal, 1) == std::vector<int>(8, 0));
  CHECK(parallel::partition_blocks(equal, 4) == std::vector<int>{0, 1, 2, 3, 0, 1, 2, 3});
  // largest first, each to the lightest rank: 10 -> 0, 7 -> 1, 6 -> 1, 5 -> 0, 2 -> 1 (loads 15, 15)
  const std::vector<Index> mixed{5, 10, 2, 7, 6};
  const auto owner = parallel::partition_blocks(mixed, 2);
  CHECK(owner == std::vector<int>{0, 0, 1, 1, 1});
  CHECK(parallel::partition_blocks(mixed, 2) == owner);
  // more ranks than blocks: some ranks stay empty
  CHECK(parallel::partition_blocks(std::vector<Index>{3, 3}, 4) == std::vector<int>{0, 1});
  CHECK_THROWS_AS(parallel::partition_blocks(equal, 0), std::invalid_argument);

  const parallel::BlockPartition p(owner, 1, 2);
  CHECK(p.local_blocks() == 3);
  CHECK(p.global_ids() == std::vector<int>{2, 3, 4});
  CHECK(p.local_index(3) == 1);
  CHECK(p.local_index(0) == -1);
  CHECK_FALSE(p.owns(1));
  CHECK_THROWS_AS(parallel::BlockPartition({0, 2}, 0, 2), std::invalid_argument);
}

TEST_CASE("single-rank HaloExchange fills the ghosts of exchange_halos bitwise", "[parallel][multiblock]") {
  // 25 x 13 cells: blocks of 7 or 6 cells, so neighbours differ in size (and strides) along the interface
  const auto cells = GENERATE(std::pair<Index, Index>{24, 12}, std::pair<Index, Index>{25, 13});
  const auto mb = testing::ellipse_blocks(cells.first, cells.second, {4, 2});
  std::vector<solver::BlockField<2>> a, b;
  for (int k = 0; k < mb.size(); ++k) {
    solver::BlockField<2> f(mb.blocks[std::size_t(k)].cells(), 3, 4);
    for (std::size_t m = 0; m < f.size(); ++m) f.raw()[m] = 1000.0 * k + 0.001 * static_cast<Real>(m);
    a.push_back(f);
    b.push_back(f);
  }
  const parallel::BlockPartition part(std::vector<int>(std::size_t(mb.size()), 0), 0, 1);
  solver::HaloExchange<2> halo(mb, part);
  CHECK(halo.local_copies() == 8 * 3);  // 2 seam/axis-0 sides + 1 axis-1 interface per block
  CHECK(halo.sends() == 0);
  parallel::SerialCommunicator comm;
  for (bool corners : {false, true}) {
    solver::exchange_halos<2>(a, mb, corners);
    halo(b, comm, corners);
    for (std::size_t k = 0; k < a.size(); ++k)
      CHECK(std::equal(a[k].raw(), a[k].raw() + a[k].size(), b[k].raw()));
  }
}

TEST_CASE("single-rank HaloExchange in 3D, blocks of unequal size", "[parallel][multiblock]") {
  // 13 x 7 x 8 cells of a unit-spaced box, periodic along axis 0, split 3 x 2 x 2 (5/4/4, 4/3, 4/4)
  mesh::StructuredGrid<3> g({13, 7, 8});
  for (Index i = 0; i <= 13; ++i)
    for (Index j = 0; j <= 7; ++j)
      for (Index k = 0; k <= 8; ++k) g.set_node({i, j, k}, Eigen::Vector3d(Real(i), Real(j), Real(k)));
  mesh::BlockSides<3> s;
  s(0, mesh::Side::low) = {mesh::SideKind::interface, 0};
  s(0, mesh::Side::high) = {mesh::SideKind::interface, 0};
  const auto mb = mesh::split_block<3>(g, s, {3, 2, 2});
  std::vector<solver::BlockField<3>> a, b;
  for (int k = 0; k < mb.size(); ++k) {
    solver::BlockField<3> f(mb.blocks[std::size_t(k)].cells(), 3, 5);
    for (std::size_t m = 0; m < f.size(); ++m) f.raw()[m] = 1000.0 * k + 0.001 * static_cast<Real>(m);
    a.push_back(f);
    b.push_back(f);
  }
  const parallel::BlockPartition part(std::vector<int>(std::size_t(mb.size()), 0), 0, 1);
  solver::HaloExchange<3> halo(mb, part);
  parallel::SerialCommunicator comm;
  for (bool corners : {false, true}) {
    solver::exchange_halos<3>(a, mb, corners);
    halo(b, comm, corners);
    for (std::size_t k = 0; k < a.size(); ++k)
      CHECK(std::equal(a[k].raw(), a[k].raw() + a[k].size(), b[k].raw()));
  }
}
