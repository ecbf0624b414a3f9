// Multi-block topology of structured grids: what lies beyond each side of each block (a physical
// boundary or an interface to a whole side of another, or the same, block, in any orientation:
// mesh/orientation.hpp), and splitting one block into N x M (x K) blocks with the interfaces between
// them. An O-grid's cut is an interface of the block's axis-0 low side to its own axis-0 high side.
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
#include "hilde/core/index_loops.hpp"
#include "hilde/core/types.hpp"
#include "hilde/mesh/orientation.hpp"
#include "hilde/mesh/structured_grid.hpp"

namespace hilde::mesh {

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

/// One side of a block. For an interface: the neighbour block and how our index axes run in it
/// (`orientation`; the default is aligned: the neighbour's side is the opposite one of the same axis
/// and every transverse index runs the same way). The neighbour's side is the side
/// `orientation.neighbour_side(a, s)` of its axis `orientation.axis[a]`; it covers the whole side.
/// A translationally periodic interface (the span of an extruded grid) carries the shift between
/// the two copies of the interface: this side's nodes are the neighbour's plus `offset` (x, y, z;
/// the first D components are used). The state is copied across unchanged (its vectors are
/// Cartesian, whatever the index directions); coordinates (the cell centres of the viscous metrics)
/// get the offset added (HaloExchange's `translate`).
struct SideSpec {
  SideKind kind = SideKind::far_field;
  int neighbour = -1;  ///< neighbour block for interfaces
  std::array<Real, 3> offset{};  ///< periodic shift: our interface nodes = the neighbour's + offset
  Orientation orientation{};     ///< how our index axes run in the neighbour (interfaces)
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

  /// Checks the topology: neighbours exist, orientations are permutations, interfaces are mutual
  /// (the neighbour's side points back with the inverse orientation and the opposite offset), the
  /// transverse sizes match and the interface nodes coincide, the neighbour's shifted by the side's
  /// offset (to `tolerance` relative to the local cell size).
  void validate(Real tolerance = 1e-9) const {
    require(sides.size() == blocks.size(), "MultiBlockGrid: one BlockSides per block needed");
    const char* axes = "ijk";
    for (int b = 0; b < size(); ++b)
      for (int a = 0; a < D; ++a)
        for (int s = 0; s < 2; ++s) {
          const SideSpec& sp = sides[static_cast<std::size_t>(b)].sides[a][s];
          if (!sp.is_interface()) continue;
          const std::string where = "block " + std::to_string(b) + " axis " + std::to_string(a) +
                                    (s ? " high" : " low") + ": ";
          require(sp.neighbour >= 0 && sp.neighbour < size(), where + "neighbour block does not exist");
          const Orientation& o = sp.orientation;
          require(o.template valid<D>(), where + "the orientation is not a permutation of the " + std::to_string(D) + " axes");
          const int na = o.axis[std::size_t(a)];
          const Side ns = o.neighbour_side(a, Side(s));
          const auto& other = sides[static_cast<std::size_t>(sp.neighbour)](na, ns);
          const std::string there = std::string("block ") + std::to_string(sp.neighbour) + " axis " + std::to_string(na) +
                                    (ns == Side::high ? " high" : " low");
          require(other.is_interface() && other.neighbour == b,
                  where + "interface is not mutual (" + there + " does not point back)");
          require(other.orientation == o.template inverse<D>(),
                  where + "orientation " + o.template describe<D>() + " is not the inverse of " + there + "'s " +
                      other.orientation.template describe<D>());
          require(na != a || ns != Side(s) || sp.neighbour != b, where + "interface to itself");
          for (int c = 0; c < 3; ++c)
            require(std::abs(sp.offset[c] + other.offset[c]) <= tolerance * std::max({std::abs(sp.offset[c]), Real(1)}),
                    where + "periodic offset is not the opposite of the neighbour's");
          for (int c = D; c < 3; ++c)
            require(sp.offset[c] == 0, where + "periodic offset has a component beyond the grid's dimension");
          const auto& g0 = blocks[static_cast<std::size_t>(b)];
          const auto& g1 = blocks[static_cast<std::size_t>(sp.neighbour)];
          for (int t = 0; t < D; ++t)
            if (t != a)
              require(g0.cells(t) == g1.cells(o.axis[std::size_t(t)]),
                      where + "transverse size along " + axes[t] + " (" + std::to_string(g0.cells(t)) + " cells) differs from " +
                          there + "'s along " + axes[o.axis[std::size_t(t)]] + " (" +
                          std::to_string(g1.cells(o.axis[std::size_t(t)])) + ")");
          check_nodes(g0, g1, a, Side(s), sp, tolerance, where);
        }
  }

 private:
  static void check_nodes(const StructuredGrid<D>& g0, const StructuredGrid<D>& g1, int a, Side s, const SideSpec& sp,
                          Real tol, const std::string& where) {
    typename StructuredGrid<D>::Vector shift;
    for (int c = 0; c < D; ++c) shift[c] = sp.offset[std::size_t(c)];
    std::array<Index, D> n0{}, n1{}, ext{};
    for (int t = 0; t < D; ++t) {
      n0[t] = g0.cells(t);
      n1[t] = g1.cells(t);
      ext[t] = t == a ? 1 : g0.nodes(t);
    }
    const IndexMap<D> to = interface_map<D>(n0, n1, a, s, sp.orientation, true);
    const Index total = [&] {
      Index p = 1;
      for (int t = 0; t < D; ++t) p *= ext[t];
      return p;
    }();
    for (Index k = 0; k < total; ++k) {
      std::array<Index, D> i{};
      Index rem = k;
      for (int t = D - 1; t >= 0; --t) {
        i[t] = rem % ext[t];
        rem /= ext[t];
      }
      std::array<Index, D> i0 = i, in = i;
      i0[a] = s == Side::high ? g0.cells(a) : 0;
      in[a] = s == Side::high ? g0.cells(a) - 1 : 1;  // a neighbouring node inside block 0, for the length scale
      const Real h = (g0.node(i0) - g0.node(in)).norm();
      const Real gap = (g0.node(i0) - g1.node(to(i0)) - shift).norm();
      if (gap > tol * std::max(h, Real(1e-300))) {
        std::ostringstream os;
        os << where << "interface nodes do not coincide (gap " << gap << ", cell size " << h << ", orientation "
           << sp.orientation.template describe<D>() << ")";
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
      require(sp[0].is_interface() && sp[1].is_interface() && sp[0].neighbour == 0 && sp[1].neighbour == 0 &&
                  sp[0].orientation.aligned() && sp[1].orientation.aligned(),
              "split_block: the only interfaces of a single block are aligned periodic seams to itself");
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

/// Re-indexes block b of `grid` (its nodes and the side specs of every block that refer to it):
/// the new index axis t of b runs along its old axis `o.axis[t]`, reversed where `o.reversed[t]`
/// (old node index along o.axis[t] = N - new index there). The grid stays valid; a rotated or
/// mirrored copy of a block, as a user's grid may hold (and as the tests make them).
template <int D>
void reorient(MultiBlockGrid<D>& grid, int b, const Orientation& o) {
  require(b >= 0 && b < grid.size(), "reorient: block " + std::to_string(b) + " does not exist");
  require(o.template valid<D>(), "reorient: the orientation is not a permutation of the " + std::to_string(D) + " axes");
  const auto bs = std::size_t(b);
  const StructuredGrid<D>& old = grid.blocks[bs];
  std::array<Index, D> n{};
  for (int t = 0; t < D; ++t) n[t] = old.cells(o.axis[std::size_t(t)]);
  StructuredGrid<D> g(n);
  std::array<Index, D> ext{};
  for (int t = 0; t < D; ++t) ext[t] = n[t] + 1;
  for_each_index_in_box<D>(ext, [&](const std::array<Index, D>& j) {
    std::array<Index, D> src{};
    for (int t = 0; t < D; ++t) {
      const int to = o.axis[std::size_t(t)];
      src[to] = o.reversed[std::size_t(t)] ? old.cells(to) - j[t] : j[t];
    }
    g.set_node(j, old.node(src));
  });
  const Orientation back = o.template inverse<D>();  // old axes of b into the new ones
  // sides of other blocks that point to b: their axes into old b, then old b into new b
  for (int q = 0; q < grid.size(); ++q) {
    if (q == b) continue;
    for (auto& axis_sides : grid.sides[std::size_t(q)].sides)
      for (auto& sp : axis_sides)
        if (sp.is_interface() && sp.neighbour == b) sp.orientation = sp.orientation.template then<D>(back);
  }
  // b's own sides: new side (t, s) is old side (o.axis[t], s, or the other one where reversed)
  const BlockSides<D> old_sides = grid.sides[bs];
  for (int t = 0; t < D; ++t)
    for (Side s : {Side::low, Side::high}) {
      const int ot = o.axis[std::size_t(t)];
      SideSpec sp = old_sides(ot, o.reversed[std::size_t(t)] ? opposite(s) : s);
      if (sp.is_interface()) {
        sp.orientation = o.template then<D>(sp.orientation);
        if (sp.neighbour == b) sp.orientation = sp.orientation.template then<D>(back);
      }
      grid.sides[bs](t, s) = sp;
    }
  grid.blocks[bs] = std::move(g);
}

/// Per block, the axis of the line solver's lines: normal to the block's walls (slip or no-slip)
/// where it has some, else carried on from a neighbour across an interface (the neighbour's axis
/// through the interface's orientation, so lines keep running the same way through rotated blocks),
/// `fallback` for blocks that no wall reaches. Throws when a block has walls on two axes.
template <int D>
[[nodiscard]] std::vector<int> wall_normal_axes(const MultiBlockGrid<D>& grid, int fallback) {
  std::vector<int> axes(std::size_t(grid.size()), -1);
  std::vector<int> queue;
  for (int b = 0; b < grid.size(); ++b) {
    for (int a = 0; a < D; ++a)
      for (Side s : {Side::low, Side::high}) {
        const SideKind k = grid.sides[std::size_t(b)](a, s).kind;
        if (k != SideKind::slip_wall && k != SideKind::no_slip_wall) continue;
        require(axes[std::size_t(b)] < 0 || axes[std::size_t(b)] == a,
                "wall_normal_axes: block " + std::to_string(b) + " has walls on two axes");
        axes[std::size_t(b)] = a;
      }
    if (axes[std::size_t(b)] >= 0) queue.push_back(b);
  }
  for (std::size_t k = 0; k < queue.size(); ++k) {  // breadth first from the blocks at walls
    const int b = queue[k];
    for (int a = 0; a < D; ++a)
      for (Side s : {Side::low, Side::high}) {
        const SideSpec& sp = grid.sides[std::size_t(b)](a, s);
        if (!sp.is_interface() || axes[std::size_t(sp.neighbour)] >= 0) continue;
        axes[std::size_t(sp.neighbour)] = sp.orientation.axis[std::size_t(axes[std::size_t(b)])];
        queue.push_back(sp.neighbour);
      }
  }
  for (int& a : axes)
    if (a < 0) a = fallback;
  return axes;
}

/// Whether block g is right-handed (the metrics need positive volumes): the sign of the Jacobian of
/// its first cell from the edges at node 0.
template <int D>
[[nodiscard]] bool right_handed(const StructuredGrid<D>& g) {
  std::array<Index, D> o{};
  std::array<typename StructuredGrid<D>::Vector, D> e;
  for (int t = 0; t < D; ++t) {
    std::array<Index, D> i{};
    i[t] = 1;
    e[t] = g.node(i) - g.node(o);
  }
  if constexpr (D == 2)
    return e[0][0] * e[1][1] - e[0][1] * e[1][0] > 0;
  else
    return e[0].cross(e[1]).dot(e[2]) > 0;
}

/// Reverses axis 0 of every left-handed block (reorient), so every block is right-handed as the
/// metrics require (a user's grid may mirror some blocks); returns the blocks it reversed.
template <int D>
std::vector<int> make_right_handed(MultiBlockGrid<D>& grid) {
  std::vector<int> flipped;
  Orientation mirror;
  mirror.reversed[0] = true;
  for (int b = 0; b < grid.size(); ++b)
    if (!right_handed(grid.blocks[std::size_t(b)])) {
      reorient<D>(grid, b, mirror);
      flipped.push_back(b);
    }
  return flipped;
}

}  // namespace hilde::mesh
