// Interface ghost layers of distributed blocks: each rank holds the fields of the blocks it owns
// (parallel/block_partition.hpp). A ghost slab whose neighbour block lives on the same rank is
// copied directly, exactly as exchange_halos (solver/halo.hpp) does; one whose neighbour lives on
// another rank arrives as a message packed by that rank in the receiver's slab order (through the
// receiver's interface map, so any orientation packs right). Both copy
// Reals without arithmetic, so the ghosts get the values of the serial exchange bit for bit.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/mesh/block_topology.hpp"
#include "hilde/parallel/block_partition.hpp"
#include "hilde/parallel/communicator.hpp"
#include "hilde/solver/block_field.hpp"
#include "hilde/solver/halo.hpp"

namespace hilde::solver {

namespace detail {
/// Storage offsets of one ghost slab, visited in the order of for_each_side_cell (ghost layer
/// m = 1..g along `axis`, last axis fastest), as start + sum_t k_t step_t: either the ghost cells
/// themselves (a field's own ghost layers at `side`) or, through an interface map, the cells of the
/// neighbour's field that fill them (`source`). Both are affine in k, whatever the orientation, so
/// walking offsets instead of indices makes every copy a few strided loops.
template <int D>
struct SlabWalk {
  Index start = 0;
  std::array<Index, D> step{}, ext{};

  SlabWalk() = default;
  /// The ghost cells of f at (axis, side).
  SlabWalk(const BlockField<D>& f, int axis, mesh::Side side, bool with_corners)
      : SlabWalk(f.cells(), f.ghosts(), axis, side, with_corners, [&](const std::array<Index, D>& i) {
          return f.offset(f.shifted(i));
        }) {}

  /// The cells of `src` that fill the ghost slab at (axis, side) of a block with `cells` and the same
  /// ghost layers, ghost cell i reading src's cell map(i).
  static SlabWalk source(const std::array<Index, D>& cells, int axis, mesh::Side side, bool with_corners,
                         const mesh::IndexMap<D>& map, const BlockField<D>& src) {
    return SlabWalk(cells, src.ghosts(), axis, side, with_corners,
                    [&](const std::array<Index, D>& i) { return src.offset(src.shifted(map(i))); });
  }

  /// Cells of a ghost slab at (axis, side) of a block with `cells`.
  static std::size_t cells_of(const std::array<Index, D>& cells, Index g, int axis, bool with_corners) {
    std::size_t n = static_cast<std::size_t>(g);
    for (int t = 0; t < D; ++t)
      if (t != axis) n *= static_cast<std::size_t>(cells[t] + (with_corners ? 2 * g : 0));
    return n;
  }

  /// Calls fn(offset) for every cell of the slab, in order.
  template <class Fn>
  void operator()(Fn&& fn) const {
    walk(*this, *this, [&](Index o, Index) { fn(o); });
  }

  /// Walks two slabs of the same extents (a ghost slab and the cells that fill it) in lockstep:
  /// fn(offset in a, offset in b).
  template <class Fn>
  static void walk(const SlabWalk& a, const SlabWalk& b, Fn&& fn) {
    const auto& e = a.ext;
    if constexpr (D == 1) {
      for (Index k0 = 0; k0 < e[0]; ++k0) fn(a.start + k0 * a.step[0], b.start + k0 * b.step[0]);
    } else if constexpr (D == 2) {
      for (Index k0 = 0; k0 < e[0]; ++k0) {
        Index oa = a.start + k0 * a.step[0], ob = b.start + k0 * b.step[0];
        for (Index k1 = 0; k1 < e[1]; ++k1, oa += a.step[1], ob += b.step[1]) fn(oa, ob);
      }
    } else {
      for (Index k0 = 0; k0 < e[0]; ++k0)
        for (Index k1 = 0; k1 < e[1]; ++k1) {
          Index oa = a.start + k0 * a.step[0] + k1 * a.step[1], ob = b.start + k0 * b.step[0] + k1 * b.step[1];
          for (Index k2 = 0; k2 < e[2]; ++k2, oa += a.step[2], ob += b.step[2]) fn(oa, ob);
        }
    }
  }

 private:
  /// Slab k of the ghost layers at (axis, side): cell i(k) with i_axis = -1 - k_axis (low) or
  /// n + k_axis (high), i_t = k_t (- g with corners) across; `offset` of i(k) is affine in k.
  template <class Offset>
  SlabWalk(const std::array<Index, D>& cells, Index g, int axis, mesh::Side side, bool with_corners, Offset&& offset) {
    const bool low = side == mesh::Side::low;
    auto index = [&](const std::array<Index, D>& k) {
      std::array<Index, D> i{};
      for (int t = 0; t < D; ++t)
        i[t] = t == axis ? (low ? -1 - k[t] : cells[t] + k[t]) : k[t] - (with_corners ? g : 0);
      return i;
    };
    for (int t = 0; t < D; ++t) ext[t] = t == axis ? g : cells[t] + (with_corners ? 2 * g : 0);
    const std::array<Index, D> k0{};
    start = offset(index(k0));
    for (int t = 0; t < D; ++t) {
      std::array<Index, D> k = k0;
      k[t] = 1;
      step[t] = offset(index(k)) - start;
    }
  }
};
}  // namespace detail

/// Halo exchange plan of one rank: local copies, receives and sends of interface ghost slabs.
/// A message fills the ghost slab (block b, axis a, side s) of its receiver and carries the tag
/// (b D + a) 2 + s, unique per slab, so several slabs between the same two ranks (even between
/// the same two blocks, as across a periodic seam of two blocks) never mix.
/// \tparam D dimension \tparam C communicator (parallel::Communicator)
template <int D, parallel::Communicator C = parallel::SerialCommunicator>
class HaloExchange {
 public:
  HaloExchange() = default;
  /// \param topo the global grid (validated) \param part this rank's blocks
  HaloExchange(const mesh::MultiBlockGrid<D>& topo, const parallel::BlockPartition& part)
      : m_max_tag(2 * D * topo.size() - 1) {
    require(part.blocks() == topo.size(), "HaloExchange: the partition has another number of blocks than the grid");
    auto cells = [&](int b) {
      std::array<Index, D> n{};
      for (int t = 0; t < D; ++t) n[t] = topo.blocks[std::size_t(b)].cells(t);
      return n;
    };
    for (int l = 0; l < part.local_blocks(); ++l) {
      const int b = part.global_id(l);
      for (int a = 0; a < D; ++a)
        for (mesh::Side s : {mesh::Side::low, mesh::Side::high}) {
          const auto& sp = topo.sides[static_cast<std::size_t>(b)](a, s);
          if (!sp.is_interface()) continue;
          const int nb = sp.neighbour;
          const auto map = mesh::interface_map<D>(cells(b), cells(nb), a, s, sp.orientation);
          // receives and local copies: the ghosts of local block b from nb
          if (part.owns(nb))
            m_copies.push_back({l, a, s, part.local_index(nb), -1, sp.offset, cells(b), map});
          else
            m_recvs.push_back({l, a, s, part.owner(nb), tag(b, a, s), sp.offset, cells(b), map});
          // sends: b's cells near side s fill the ghosts of nb's side that meets it, in that slab's
          // order (nb's map back to b)
          if (!part.owns(nb)) {
            const int na = sp.orientation.axis[std::size_t(a)];
            const mesh::Side ns = sp.orientation.neighbour_side(a, s);
            const auto& back = topo.sides[static_cast<std::size_t>(nb)](na, ns);
            m_sends.push_back({l, na, ns, part.owner(nb), tag(nb, na, ns), {}, cells(nb),
                               mesh::interface_map<D>(cells(nb), cells(b), na, ns, back.orientation)});
          }
        }
    }
  }

  /// Fills the interface ghost layers of the local blocks `u` (u[l] is local block l). Collective
  /// over the ranks that share interfaces. With `with_corners`, a slab carries the neighbour's
  /// transverse ghosts as they are when the call starts (see exchange_halos for why corners need
  /// the call repeated; after D calls both give the same corners).
  /// With `translate` the fields hold coordinates (D values per cell) and the ghosts of a
  /// translated periodic side get the side's offset added (mesh::SideSpec::offset), so a ghost
  /// cell lies where the periodic image of the neighbour's cell does; other sides are copied.
  void operator()(std::vector<BlockField<D>>& u, C& comm, bool with_corners = false, bool translate = false) {
    // (checks with the message built only when thrown: this runs several times per iteration)
    if (m_max_tag > comm.max_tag())
      throw std::invalid_argument("HaloExchange: " + std::to_string(m_max_tag) + " exceeds the communicator's largest tag");
    const int nv = u.empty() ? 0 : u.front().n_vars();
    const Index g = u.empty() ? 0 : u.front().ghosts();
    for (const auto& f : u) {
      if (f.n_vars() != nv || f.ghosts() != g)
        throw std::invalid_argument("HaloExchange: the blocks' fields differ in ghost layers or values per cell");
      if (translate && f.n_vars() != D)
        throw std::invalid_argument("HaloExchange: translated exchange of a field that does not hold coordinates");
    }
    // buffers: receives first, then sends; offsets in Reals
    auto slab_size = [&](const Slab& m) {
      return detail::SlabWalk<D>::cells_of(m.cells, g, m.axis, with_corners) * std::size_t(nv);
    };
    std::size_t n_recv = 0, n_send = 0;
    m_recv_offset.clear();
    m_send_offset.clear();
    for (const auto& m : m_recvs) {
      m_recv_offset.push_back(n_recv);
      n_recv += slab_size(m);
    }
    for (const auto& m : m_sends) {
      m_send_offset.push_back(n_send);
      n_send += slab_size(m);
    }
    m_recv_buf.resize(n_recv);
    m_send_buf.resize(n_send);
    m_requests.clear();
    for (std::size_t k = 0; k < m_recvs.size(); ++k) {
      const auto& m = m_recvs[k];
      m_requests.push_back(comm.irecv(std::span<Real>(m_recv_buf.data() + m_recv_offset[k], slab_size(m)), m.peer, m.tag));
    }
    for (std::size_t k = 0; k < m_sends.size(); ++k) {
      const auto& m = m_sends[k];
      const BlockField<D>& un = u[static_cast<std::size_t>(m.local)];
      Real* out = m_send_buf.data() + m_send_offset[k];
      const Real* from = un.raw();
      // the receiver's slab, so the cells come in the order the receiver unpacks them
      detail::SlabWalk<D>::source(m.cells, m.axis, m.side, with_corners, m.map, un)([&](Index o) {
        for (int v = 0; v < nv; ++v) *out++ = from[o + v];
      });
      m_requests.push_back(comm.isend(std::span<const Real>(m_send_buf.data() + m_send_offset[k], slab_size(m)), m.peer, m.tag));
    }
    // local neighbours while the messages travel, in the serial exchange's order
    for (const auto& m : m_copies) copy_local(u, m, with_corners, translate);
    comm.wait_all(m_requests);
    for (std::size_t k = 0; k < m_recvs.size(); ++k) {
      const auto& m = m_recvs[k];
      BlockField<D>& ub = u[static_cast<std::size_t>(m.local)];
      const Real* in = m_recv_buf.data() + m_recv_offset[k];
      Real* to = ub.raw();
      if (translate && is_translated(m)) {
        detail::SlabWalk<D>(ub, m.axis, m.side, with_corners)([&](Index o) {
          for (int v = 0; v < nv; ++v) to[o + v] = *in++ + m.offset[std::size_t(v)];
        });
      } else {
        detail::SlabWalk<D>(ub, m.axis, m.side, with_corners)([&](Index o) {
          for (int v = 0; v < nv; ++v) to[o + v] = *in++;
        });
      }
    }
  }

  /// Slabs this rank receives from, sends to other ranks, and copies locally per exchange.
  [[nodiscard]] std::size_t receives() const { return m_recvs.size(); }
  [[nodiscard]] std::size_t sends() const { return m_sends.size(); }
  [[nodiscard]] std::size_t local_copies() const { return m_copies.size(); }

 private:
  struct Slab {
    int local;   ///< local block whose ghosts are filled (copies, receives) or that is packed (sends)
    int axis;
    mesh::Side side;  ///< side of the ghosts being filled (for sends: the receiver's side)
    int peer;    ///< rank (messages) or local source block (copies)
    int tag;
    std::array<Real, 3> offset;  ///< periodic shift of the filled ghosts (copies, receives)
    std::array<Index, D> cells;  ///< cells of the block whose ghosts are filled
    mesh::IndexMap<D> map;       ///< from the filled ghosts to the cells that fill them
  };

  static bool is_translated(const Slab& m) { return m.offset[0] != 0 || m.offset[1] != 0 || m.offset[2] != 0; }

  static int tag(int b, int a, mesh::Side s) { return (b * D + a) * 2 + static_cast<int>(s); }

  static void copy_local(std::vector<BlockField<D>>& u, const Slab& m, bool with_corners, bool translate) {
    auto& ub = u[static_cast<std::size_t>(m.local)];
    const auto& un = u[static_cast<std::size_t>(m.peer)];
    const int nv = ub.n_vars();
    const detail::SlabWalk<D> to(ub, m.axis, m.side, with_corners);
    const auto from = detail::SlabWalk<D>::source(m.cells, m.axis, m.side, with_corners, m.map, un);
    Real* dst = ub.raw();
    const Real* src = un.raw();
    if (translate && is_translated(m)) {
      detail::SlabWalk<D>::walk(to, from, [&](Index o, Index q) {
        for (int v = 0; v < nv; ++v) dst[o + v] = src[q + v] + m.offset[std::size_t(v)];
      });
    } else {
      detail::SlabWalk<D>::walk(to, from, [&](Index o, Index q) {
        for (int v = 0; v < nv; ++v) dst[o + v] = src[q + v];
      });
    }
  }

  std::vector<Slab> m_copies, m_recvs, m_sends;
  std::vector<std::size_t> m_recv_offset, m_send_offset;
  std::vector<Real> m_recv_buf, m_send_buf;
  std::vector<typename C::Request> m_requests;
  int m_max_tag = 0;
};

}  // namespace hilde::solver
