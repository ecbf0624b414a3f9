// Multi-block topology of structured grids: what lies beyond each side of each block (a physical
// boundary or an aligned interface to a side of another, or the same, block), and splitting one
// block into N x M (x K) blocks with the interfaces between them. An O-grid's cut is an interface
// of the block's axis-0 low side to its own axis-0 high side.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"
#include "hilde/mesh/structured_grid.hpp"

namespace hilde::mesh {

enum class Side : int { low = 0, high = 1 };

/// What lies beyond a block side.
enum class SideKind { far_field, slip_wall, no_slip_wall, symmetry, interface };

[[nodiscard]] inline std::string_view to_string(SideKind k) {
  switch (k) {
    case SideKind::far_field: return "far_field";
    case SideKind::slip_wall: return "slip_wall";
    case SideKind::no_slip_wall: return "no_slip_wall";
    case SideKind::symmetry: return "symmetry";
    case SideKind::interface: return "interface";
  }
  return "?";
}

/// One side of a block. For an interface: the neighbour block and its side along the same axis
/// (the opposite side), with the same index orientation (aligned interfaces only, for now).
/// A translationally periodic interface (the span of an extruded grid) carries the shift between
/// the two copies of the interface: this side's nodes are the neighbour's plus `offset` (x, y, z;
/// the first D components are used). The state is copied across unchanged; coordinates (the cell
/// centres of the viscous metrics) get the offset added (HaloExchange's `translate`).
struct SideSpec {
  SideKind kind = SideKind::far_field;
  int neighbour = -1;  ///< neighbour block for interfaces
  std::array<Real, 3> offset{};  ///< periodic shift: our interface nodes = the neighbour's + offset
  [[nodiscard]] bool is_interface() const { return kind == SideKind::interface; }
  [[nodiscard]] bool is_translated() const { return offset[0] != 0 || offset[1] != 0 || offset[2] != 0; }
};

/// Sides of one block: sides[axis][0 = low, 1 = high].
template <int D>
struct BlockSides {
  std::array<std::array<SideSpec, 2>, D> sides{};
  [[nodiscard]] SideSpec& operator()(int axis, Side s) { return sides[axis][static_cast<int>(s)]; }
  [[nodiscard]] const SideSpec& operator()(int axis, Side s) const { return sides[axis][static_cast<int>(s)]; }
};

/// Sides of one 2D O-grid block: axis 0 runs around the body and closes on itself (a periodic
/// seam, the O-cut), the wall at the low end of axis 1, the far field at its high end.
[[nodiscard]] inline BlockSides<2> o_grid_sides(SideKind wall = SideKind::slip_wall) {
  BlockSides<2> s;
  s(0, Side::low) = {SideKind::interface, 0};
  s(0, Side::high) = {SideKind::interface, 0};
  s(1, Side::low) = {wall, -1};
  s(1, Side::high) = {SideKind::far_field, -1};
  return s;
}

/// Blocks with their sides, plus where each block sits in the split of the original block.
template <int D>
struct MultiBlockGrid {
  std::vector<StructuredGrid<D>> blocks;
  std::vector<BlockSides<D>> sides;
  std::vector<std::array<Index, D>> origin;  ///< first cell of each block in the original block

  [[nodiscard]] int size() const { return static_cast<int>(blocks.size()); }

  /// Checks the topology: neighbours exist, interfaces are mutual (offsets opposite), transverse
  /// sizes match and the interface nodes coincide, the neighbour's shifted by the side's offset (to
  /// `tolerance` relative to the local cell size).
  void validate(Real tolerance = 1e-9) const {
    require(sides.size() == blocks.size(), "MultiBlockGrid: one BlockSides per block needed");
    for (int b = 0; b < size(); ++b)
      for (int a = 0; a < D; ++a)
        for (int s = 0; s < 2; ++s) {
          const SideSpec& sp = sides[static_cast<std::size_t>(b)].sides[a][s];
          if (!sp.is_interface()) continue;
          const std::string where = "block " + std::to_string(b) + " axis " + std::to_string(a) +
                                    (s ? " high" : " low") + ": ";
          require(sp.neighbour >= 0 && sp.neighbour < size(), where + "neighbour block does not exist");
          const auto& other = sides[static_cast<std::size_t>(sp.neighbour)].sides[a][1 - s];
          require(other.is_interface() && other.neighbour == b, where + "interface is not mutual");
          for (int c = 0; c < 3; ++c)
            require(std::abs(sp.offset[c] + other.offset[c]) <= tolerance * std::max({std::abs(sp.offset[c]), Real(1)}),
                    where + "periodic offset is not the opposite of the neighbour's");
          for (int c = D; c < 3; ++c)
            require(sp.offset[c] == 0, where + "periodic offset has a component beyond the grid's dimension");
          const auto& g0 = blocks[static_cast<std::size_t>(b)];
          const auto& g1 = blocks[static_cast<std::size_t>(sp.neighbour)];
          for (int t = 0; t < D; ++t)
            if (t != a) require(g0.cells(t) == g1.cells(t), where + "transverse sizes differ from the neighbour's");
          check_nodes(g0, g1, a, s, sp.offset, tolerance, where);
        }
  }

 private:
  static void check_nodes(const StructuredGrid<D>& g0, const StructuredGrid<D>& g1, int a, int s,
                          const std::array<Real, 3>& offset, Real tol, const std::string& where) {
    typename StructuredGrid<D>::Vector shift;
    for (int c = 0; c < D; ++c) shift[c] = offset[std::size_t(c)];
    std::array<Index, D> ext{};
    for (int t = 0; t < D; ++t) ext[t] = t == a ? 1 : g0.nodes(t);
    std::array<Index, D> i{};
    const Index total = [&] {
      Index p = 1;
      for (int t = 0; t < D; ++t) p *= ext[t];
      return p;
    }();
    for (Index k = 0; k < total; ++k) {
      Index rem = k;
      for (int t = D - 1; t >= 0; --t) {
        i[t] = rem % ext[t];
        rem /= ext[t];
      }
      std::array<Index, D> i0 = i, i1 = i, in = i;
      i0[a] = s ? g0.cells(a) : 0;
      i1[a] = s ? 0 : g1.cells(a);
      in[a] = s ? g0.cells(a) - 1 : 1;  // a neighbouring node inside block 0, for the length scale
      const Real h = (g0.node(i0) - g0.node(in)).norm();
      const Real gap = (g0.node(i0) - g1.node(i1) - shift).norm();
      if (gap > tol * std::max(h, Real(1e-300))) {
        std::ostringstream os;
        os << where << "interface nodes do not coincide (gap " << gap << ", cell size " << h << ")";
        throw std::invalid_argument(os.str());
      }
    }
  }
};

/// Splits `grid` (with sides `outer`) into parts[0] x ... blocks of nearly equal size (the first
/// blocks get the extra cells). Blocks are numbered with the last axis fastest. Interfaces of the
/// original block to itself (periodic seams such as an O-cut, or a translated periodic span) connect
/// the outermost parts and keep their offsets; the new interfaces between parts have none.
template <int D>
[[nodiscard]] MultiBlockGrid<D> split_block(const StructuredGrid<D>& grid, const BlockSides<D>& outer,
                                            const std::array<int, D>& parts) {
  MultiBlockGrid<D> mb;
  std::array<std::vector<Index>, D> starts;  // first cell of each part along each axis, plus n
  for (int a = 0; a < D; ++a) {
    require(parts[a] >= 1 && parts[a] <= grid.cells(a),
            "split_block: parts along axis " + std::to_string(a) + " must be in [1, cells]");
    const Index n = grid.cells(a), p = parts[a];
    starts[a].push_back(0);
    for (Index k = 0; k < p; ++k) starts[a].push_back(starts[a].back() + n / p + (k < n % p ? 1 : 0));
    const auto& sp = outer.sides[a];
    if (sp[0].is_interface() || sp[1].is_interface())
      require(sp[0].is_interface() && sp[1].is_interface() && sp[0].neighbour == 0 && sp[1].neighbour == 0,
              "split_block: the only interfaces of a single block are periodic seams to itself");
  }
  Index nblocks = 1;
  for (int a = 0; a < D; ++a) nblocks *= parts[a];
  auto block_id = [&](const std::array<Index, D>& p) {
    Index id = 0;
    for (int a = 0; a < D; ++a) id = id * parts[a] + p[a];
    return static_cast<int>(id);
  };
  for (Index id = 0; id < nblocks; ++id) {
    std::array<Index, D> p{};
    Index rem = id;
    for (int a = D - 1; a >= 0; --a) {
      p[a] = rem % parts[a];
      rem /= parts[a];
    }
    std::array<Index, D> n{}, o{};
    for (int a = 0; a < D; ++a) {
      o[a] = starts[a][static_cast<std::size_t>(p[a])];
      n[a] = starts[a][static_cast<std::size_t>(p[a] + 1)] - o[a];
    }
    StructuredGrid<D> g(n);
    std::array<Index, D> ext{};
    for (int a = 0; a < D; ++a) ext[a] = n[a] + 1;
    Index total = 1;
    for (int a = 0; a < D; ++a) total *= ext[a];
    for (Index k = 0; k < total; ++k) {
      std::array<Index, D> i{};
      Index r2 = k;
      for (int a = D - 1; a >= 0; --a) {
        i[a] = r2 % ext[a];
        r2 /= ext[a];
      }
      std::array<Index, D> src = i;
      for (int a = 0; a < D; ++a) src[a] += o[a];
      g.set_node(i, grid.node(src));
    }
    BlockSides<D> bs;
    for (int a = 0; a < D; ++a)
      for (int s = 0; s < 2; ++s) {
        const bool at_outer = s == 0 ? p[a] == 0 : p[a] == parts[a] - 1;
        if (at_outer && !outer.sides[a][s].is_interface()) {
          bs.sides[a][s] = outer.sides[a][s];
          continue;
        }
        std::array<Index, D> q = p;
        q[a] = s == 0 ? (p[a] == 0 ? parts[a] - 1 : p[a] - 1) : (p[a] == parts[a] - 1 ? 0 : p[a] + 1);
        bs.sides[a][s] = SideSpec{SideKind::interface, block_id(q), at_outer ? outer.sides[a][s].offset : std::array<Real, 3>{}};
      }
    mb.blocks.push_back(std::move(g));
    mb.sides.push_back(bs);
    mb.origin.push_back(o);
  }
  return mb;
}

}  // namespace hilde::mesh
