// The data of a distributed multi-block grid, apart from any operator: the global grid (the same
// on every rank, for the topology), this rank's blocks (a greedy partition over the ranks of a
// communicator), their metrics, the interface halo exchange, and the block-ordered collectives that
// make every reduction independent of the partition and the thread count. The operators of the
// flow solver (residual, local time step, wall loads, implicit iteration) take a BlockSet and
// fields shaped by it; docs/architecture.md.
#pragma once

#include <cmath>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/field/block_field.hpp"
#include "hilde/mesh/block_topology.hpp"
#include "hilde/mesh/metrics.hpp"
#include "hilde/parallel/block_partition.hpp"
#include "hilde/parallel/communicator.hpp"
#include "hilde/parallel/for_each.hpp"
#include "hilde/solver/halo_exchange.hpp"

namespace hilde::solver {

/// The blocks of a multi-block grid as one rank holds them. Block ids are those of the global grid:
/// `blocks()` counts all of them, the rank holds `local_blocks()` of them, local block l is global
/// block `global_id(l)`, in ascending order. Members marked collective must be called by every rank.
/// \tparam C communicator policy (parallel::Communicator)
template <int D, parallel::Communicator C = parallel::SerialCommunicator>
class BlockSet {
 public:
  using Field = field::BlockField<D>;
  using CellIndex = std::array<Index, D>;

  BlockSet() = default;
  /// Validates the grid (every rank sees the same global data, so all throw together), checks that
  /// no block is thinner than `ghosts` cells, partitions the blocks over the ranks, builds the
  /// metrics of the local blocks and the halo exchange. Collective.
  BlockSet(mesh::MultiBlockGrid<D> grid, int ghosts, C comm) : m_grid(std::move(grid)), m_comm(std::move(comm)) {
    m_grid.validate();
    std::vector<Index> cells;
    for (int b = 0; b < m_grid.size(); ++b) {
      const auto& g = m_grid.blocks[std::size_t(b)];
      for (int a = 0; a < D; ++a)
        require(g.cells(a) >= ghosts, "MultiBlockSolver: block " + std::to_string(b) +
                                          " is thinner than the ghost layers along axis " + std::to_string(a));
      cells.push_back(g.total_cells());
    }
    m_part = parallel::BlockPartition(parallel::partition_blocks(cells, m_comm.size()), m_comm.rank(), m_comm.size());
    build_geometry();
    m_halo = HaloExchange<D, C>(m_grid, m_part);
  }

  [[nodiscard]] const mesh::MultiBlockGrid<D>& grid() const { return m_grid; }
  [[nodiscard]] const parallel::BlockPartition& partition() const { return m_part; }
  [[nodiscard]] C& communicator() const { return m_comm; }
  [[nodiscard]] const HaloExchange<D, C>& halo() const { return m_halo; }
  /// Fills the interface ghost layers of fields of the local blocks (HaloExchange). Collective.
  void exchange(std::vector<Field>& f, bool with_corners = false) { m_halo(f, m_comm, with_corners); }
  /// The same for coordinate fields (D values per cell): across a translated periodic side the
  /// ghosts get the side's offset added, so they hold the periodic images. Collective.
  void exchange_coordinates(std::vector<Field>& f, bool with_corners = false) { m_halo(f, m_comm, with_corners, true); }

  /// Blocks of the global grid.
  [[nodiscard]] int blocks() const { return m_grid.size(); }
  /// Blocks held by this rank.
  [[nodiscard]] int local_blocks() const { return m_part.local_blocks(); }
  [[nodiscard]] bool owns(int b) const { return m_part.owns(b); }
  [[nodiscard]] int global_id(Index l) const { return m_part.global_id(static_cast<int>(l)); }
  /// Local index of global block b; throws when this rank does not hold it.
  [[nodiscard]] std::size_t local(int b) const {
    require(b >= 0 && b < blocks() && m_part.owns(b),
            "MultiBlockSolver: block " + std::to_string(b) + " is not held by rank " + std::to_string(m_comm.rank()));
    return std::size_t(m_part.local_index(b));
  }
  /// Boundary kinds of local block l's sides.
  [[nodiscard]] const mesh::BlockSides<D>& sides(Index l) const { return m_grid.sides[std::size_t(global_id(l))]; }
  /// Metrics of the local blocks (local order).
  [[nodiscard]] const std::vector<mesh::CurvilinearGeometry<D>>& geometry() const { return m_geometry; }
  [[nodiscard]] std::vector<mesh::CurvilinearGeometry<D>>& geometry() { return m_geometry; }
  [[nodiscard]] const mesh::CurvilinearGeometry<D>& geometry(Index l) const { return m_geometry[std::size_t(l)]; }

  /// Cells of the global grid.
  [[nodiscard]] Index total_cells() const {
    Index n = 0;
    for (const auto& g : m_grid.blocks) n += g.total_cells();
    return n;
  }
  /// Cells of this rank's blocks.
  [[nodiscard]] Index local_cells() const {
    Index n = 0;
    for (const auto& geo : m_geometry) n += total(geo.cells());
    return n;
  }
  static Index total(const CellIndex& n) {
    Index p = 1;
    for (int d = 0; d < D; ++d) p *= n[d];
    return p;
  }

  /// One field per local block, shaped by its cells, with `ghosts` layers and n_vars per cell.
  [[nodiscard]] std::vector<Field> make_fields(int ghosts, int n_vars) const {
    std::vector<Field> f;
    for (const auto& geo : m_geometry) f.emplace_back(geo.cells(), ghosts, n_vars);
    return f;
  }

  /// Calls f(l) for every local block l. With OpenMP, the blocks go to the threads when there are
  /// at least as many of them as threads, and each block's own line loops then run serially in
  /// its thread (parallel::for_each_index does not nest); with fewer blocks than threads the
  /// blocks run one after another, each with its line loops on all threads. Either way every
  /// value is computed by the same operations, so the thread count never changes a result.
  template <class Fn>
  void for_each_local_block(Fn&& f) const {
    const Index n = local_blocks();
    if (n > 1 && n >= parallel::max_threads())
      parallel::for_each_index(n, f);
    else
      for (Index l = 0; l < n; ++l) f(l);
  }

  /// Every rank's per-block data, in global block order on every rank: `mine` holds this rank's
  /// blocks one after another (ascending ids), per_block[b] Reals for block b (known everywhere).
  /// Values are copied, not combined, so they arrive bit for bit. Collective.
  [[nodiscard]] std::vector<Real> gather_by_block(std::span<const Real> mine, const std::vector<int>& per_block) const {
    std::vector<int> counts(std::size_t(m_comm.size()), 0);
    for (int b = 0; b < blocks(); ++b) counts[std::size_t(m_part.owner(b))] += per_block[std::size_t(b)];
    std::vector<int> offset(counts.size(), 0);
    std::size_t total_count = 0;
    for (std::size_t r = 0; r < counts.size(); ++r) {
      offset[r] = static_cast<int>(total_count);
      total_count += std::size_t(counts[r]);
    }
    std::vector<Real> all(total_count), out;
    out.reserve(total_count);
    m_comm.allgatherv(mine, all, counts);
    // each rank's piece lists its blocks in ascending order, so walking the blocks in order
    // consumes every piece front to back
    for (int b = 0; b < blocks(); ++b) {
      int& at = offset[std::size_t(m_part.owner(b))];
      out.insert(out.end(), all.begin() + at, all.begin() + at + per_block[std::size_t(b)]);
      at += per_block[std::size_t(b)];
    }
    return out;
  }
  /// The sum of one value per local block over all blocks of all ranks, added in global block
  /// order: the same for any partition. Collective.
  [[nodiscard]] Real sum_by_block(std::span<const Real> per_local_block) const {
    const std::vector<Real> all = gather_by_block(per_local_block, std::vector<int>(std::size_t(blocks()), 1));
    Real s = 0;
    for (Real x : all) s += x;
    return s;
  }

  static bool is_wall(mesh::SideKind k) { return k == mesh::SideKind::slip_wall || k == mesh::SideKind::no_slip_wall; }
  /// Wall faces of block b: the cells along each wall side (2D), the cells of each wall side's
  /// face (3D).
  [[nodiscard]] Index wall_faces(int b) const {
    Index n = 0;
    const auto& g = m_grid.blocks[std::size_t(b)];
    for (int a = 0; a < D; ++a)
      for (mesh::Side s : {mesh::Side::low, mesh::Side::high})
        if (is_wall(m_grid.sides[std::size_t(b)](a, s).kind)) n += g.total_cells() / g.cells(a);
    return n;
  }

 private:
  /// Metrics of the local blocks. A folded block throws on its owner only, so the ranks agree on
  /// the first failing block and all rebuild it to throw the same error as one process would.
  void build_geometry() {
    int first_bad = blocks();
    for (int l = 0; l < local_blocks(); ++l) {
      const int b = m_part.global_id(l);
      try {
        m_geometry.emplace_back(m_grid.blocks[std::size_t(b)]);
      } catch (const std::exception&) {
        first_bad = b;
        break;
      }
    }
    const Real bad = parallel::allreduce_min(m_comm, Real(first_bad));
    if (bad < Real(blocks())) {
      const mesh::CurvilinearGeometry<D> again(m_grid.blocks[std::size_t(bad)]);  // throws
      throw std::logic_error("MultiBlockSolver: block " + std::to_string(int(bad)) + " failed on its owner only");
    }
  }

  mesh::MultiBlockGrid<D> m_grid;
  mutable C m_comm;  ///< collectives in const members
  parallel::BlockPartition m_part;
  std::vector<mesh::CurvilinearGeometry<D>> m_geometry;  ///< local blocks
  HaloExchange<D, C> m_halo;
};

}  // namespace hilde::solver
