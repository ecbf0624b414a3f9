// Ghost layers of block interfaces: copies of the neighbour's interior cells, in any orientation
// (mesh/block_topology.hpp, mesh/orientation.hpp); a cell at a time, the reference of the exchange. Serial exchange within one process; the distributed exchange
// (solver/halo_exchange.hpp) packs the same layers in the same order, so both fill identical values.
#pragma once

#include <array>
#include <vector>

#include "hilde/core/types.hpp"
#include "hilde/mesh/block_topology.hpp"
#include "hilde/solver/block_field.hpp"

namespace hilde::solver {

namespace detail {
/// Calls f(a) for every allocated index a of the side slab: along `axis` the ghost layers
/// (m = 1..g: index -m for low, n-1+m for high, in interior numbering), across it the interior
/// cells plus, when `with_corners`, the transverse ghosts too.
template <int D, class F>
void for_each_side_cell(const BlockField<D>& u, int axis, mesh::Side side, bool with_corners, F&& f) {
  const int g = u.ghosts();
  std::array<Index, D> lo{}, ext{};
  for (int t = 0; t < D; ++t) {
    lo[t] = (t != axis && with_corners) ? -g : 0;
    ext[t] = t == axis ? g : u.cells(t) + (with_corners ? 2 * g : 0);
  }
  for_each_cell<D>(ext, [&](const std::array<Index, D>& k) {
    std::array<Index, D> i{};
    for (int t = 0; t < D; ++t) i[t] = k[t] + lo[t];
    const Index m = k[axis] + 1;  // ghost layer 1..g
    i[axis] = side == mesh::Side::low ? -m : u.cells(axis) - 1 + m;
    f(i, m);
  });
}
}  // namespace detail

/// Fills the interface ghost layers of every block from its neighbours' interior cells.
/// Transverse ghosts (corners) are included when `with_corners` (they must be filled already
/// in the neighbour, i.e. call twice or after the boundary conditions when corners matter).
template <int D>
void exchange_halos(std::vector<BlockField<D>>& u, const mesh::MultiBlockGrid<D>& topo, bool with_corners = false) {
  for (int b = 0; b < topo.size(); ++b) {
    auto& ub = u[static_cast<std::size_t>(b)];
    const int nv = ub.n_vars();
    for (int a = 0; a < D; ++a)
      for (mesh::Side s : {mesh::Side::low, mesh::Side::high}) {
        const auto& sp = topo.sides[static_cast<std::size_t>(b)](a, s);
        if (!sp.is_interface()) continue;
        const auto& un = u[static_cast<std::size_t>(sp.neighbour)];
        const mesh::IndexMap<D> map = mesh::interface_map<D>(ub.cells(), un.cells(), a, s, sp.orientation);
        detail::for_each_side_cell<D>(ub, a, s, with_corners, [&](const std::array<Index, D>& i, Index) {
          const Real* from = un.cell(map(i));
          Real* to = ub.cell(i);
          for (int v = 0; v < nv; ++v) to[v] = from[v];
        });
      }
  }
}

}  // namespace hilde::solver
