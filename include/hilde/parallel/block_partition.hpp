// Distribution of the blocks of a multi-block grid over ranks: greedy longest-processing-time
// balancing by cell count (Graham 1969, doi:10.1137/0117039: within 4/3 of the best makespan),
// deterministic, so every rank computes the same owner table from the same block sizes.
// BlockPartition is one rank's view of it: which blocks it owns, in ascending global order.
#pragma once

#include <algorithm>
#include <numeric>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"

namespace hilde::parallel {

/// Rank of every block: blocks in order of decreasing cell count (ties: lower block id first) go
/// to the rank with the fewest cells so far (ties: lower rank). Ranks may get no block when there
/// are more ranks than blocks.
[[nodiscard]] inline std::vector<int> partition_blocks(std::span<const Index> cells, int n_ranks) {
  require(n_ranks >= 1, "partition_blocks: need at least one rank, got " + std::to_string(n_ranks));
  for (std::size_t b = 0; b < cells.size(); ++b)
    require(cells[b] >= 0, "partition_blocks: block " + std::to_string(b) + " has a negative cell count");
  std::vector<int> order(cells.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return cells[static_cast<std::size_t>(a)] > cells[static_cast<std::size_t>(b)];
  });
  std::vector<Index> load(static_cast<std::size_t>(n_ranks), 0);
  std::vector<int> owner(cells.size(), 0);
  for (int b : order) {
    const auto r = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    owner[static_cast<std::size_t>(b)] = static_cast<int>(r);
    load[r] += cells[static_cast<std::size_t>(b)];
  }
  return owner;
}

/// The blocks of one rank under an owner table.
class BlockPartition {
 public:
  BlockPartition() = default;
  /// \param owner rank of every block (e.g. from partition_blocks); \param rank this rank.
  BlockPartition(std::vector<int> owner, int rank, int n_ranks) : m_owner(std::move(owner)), m_rank(rank), m_ranks(n_ranks) {
    require(n_ranks >= 1 && rank >= 0 && rank < n_ranks, "BlockPartition: rank out of range");
    m_local.assign(m_owner.size(), -1);
    for (std::size_t b = 0; b < m_owner.size(); ++b) {
      require(m_owner[b] >= 0 && m_owner[b] < n_ranks,
              "BlockPartition: block " + std::to_string(b) + " has an owner outside [0, ranks)");
      if (m_owner[b] == rank) {
        m_local[b] = static_cast<int>(m_ids.size());
        m_ids.push_back(static_cast<int>(b));
      }
    }
  }

  /// Blocks in the whole grid.
  [[nodiscard]] int blocks() const { return static_cast<int>(m_owner.size()); }
  /// Blocks owned by this rank.
  [[nodiscard]] int local_blocks() const { return static_cast<int>(m_ids.size()); }
  /// Global id of local block l (ascending in l).
  [[nodiscard]] int global_id(int l) const { return m_ids[static_cast<std::size_t>(l)]; }
  /// Local index of global block b, or -1 if another rank owns it.
  [[nodiscard]] int local_index(int b) const { return m_local[static_cast<std::size_t>(b)]; }
  [[nodiscard]] bool owns(int b) const { return local_index(b) >= 0; }
  [[nodiscard]] int owner(int b) const { return m_owner[static_cast<std::size_t>(b)]; }
  [[nodiscard]] int rank() const { return m_rank; }
  [[nodiscard]] int ranks() const { return m_ranks; }
  [[nodiscard]] const std::vector<int>& owners() const { return m_owner; }
  [[nodiscard]] const std::vector<int>& global_ids() const { return m_ids; }

 private:
  std::vector<int> m_owner;  ///< rank of every block
  std::vector<int> m_local;  ///< local index of every block, -1 if remote
  std::vector<int> m_ids;    ///< owned blocks, ascending
  int m_rank = 0;
  int m_ranks = 1;
};

}  // namespace hilde::parallel
