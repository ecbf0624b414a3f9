// The connectivity of a user's multi-block grid, found from its nodes: every pair of block sides
// whose nodes coincide becomes an interface in the orientation under which they do
// (mesh/orientation.hpp); in 2D a side that coincides with others over part of its length only (the
// wake cut on the j = 0 side of a one-block C-grid, a side facing two blocks) first has its block
// split where its partner changes, so every interface covers whole sides. The sides left over are
// the physical boundaries, for the caller to name (docs/grids.md, "A user's multi-block grid").
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "hilde/core/assert.hpp"
#include "hilde/core/index_loops.hpp"
#include "hilde/core/types.hpp"
#include "hilde/mesh/block_topology.hpp"
#include "hilde/mesh/structured_grid.hpp"

namespace hilde::mesh {

/// A physical boundary side of a connected grid.
struct BoundarySide {
  int block = 0;
  int axis = 0;
  Side side = Side::low;
  friend bool operator==(const BoundarySide&, const BoundarySide&) = default;
};

/// What connect_blocks found.
template <int D>
struct Connection {
  /// The blocks (the input's, or pieces of them), with their interfaces; every other side is marked
  /// far_field until the caller names it. origin[b]: the first cell of block b in its input block.
  MultiBlockGrid<D> grid;
  std::vector<int> source;               ///< input block of each block
  std::vector<BoundarySide> boundaries;  ///< the sides that are no interface, in block, axis, side order
  int splits = 0;                        ///< pieces made by splitting at partial interfaces
};

namespace detail {

/// Whether side (a, s) of g0 and the neighbour side of g1 met through orientation o coincide: the
/// transverse sizes match and every face node of g0 lies on g1's node through the node map, to
/// `tol` times the local cell size.
template <int D>
bool sides_coincide(const StructuredGrid<D>& g0, int a, Side s, const StructuredGrid<D>& g1, const Orientation& o,
                    Real tol) {
  std::array<Index, D> n0{}, n1{}, ext{};
  for (int t = 0; t < D; ++t) {
    n0[t] = g0.cells(t);
    n1[t] = g1.cells(t);
  }
  for (int t = 0; t < D; ++t) {
    if (t != a && n0[t] != n1[o.axis[std::size_t(t)]]) return false;
    ext[t] = t == a ? 1 : g0.nodes(t);
  }
  const IndexMap<D> to = interface_map<D>(n0, n1, a, s, o, true);
  bool ok = true;
  for_each_index_in_box<D>(ext, [&](std::array<Index, D> i) {
    if (!ok) return;
    i[a] = s == Side::high ? n0[a] : 0;
    std::array<Index, D> in = i;
    in[a] = s == Side::high ? n0[a] - 1 : 1;
    const Real h = (g0.node(i) - g0.node(in)).norm();
    ok = (g0.node(i) - g1.node(to(i))).norm() <= tol * std::max(h, Real(1e-300));
  });
  return ok;
}

/// The orientations under which side (a, s) can meet side (na, ns) of another block.
template <int D>
std::vector<Orientation> candidate_orientations(int a, Side s, int na, Side ns) {
  std::vector<Orientation> out;
  std::array<int, D> perm{};
  for (int t = 0; t < D; ++t) perm[std::size_t(t)] = t;
  do {
    if (perm[std::size_t(a)] != na) continue;
    for (int flips = 0; flips < (1 << D); ++flips) {
      Orientation o;
      for (int t = 0; t < D; ++t) {
        o.axis[std::size_t(t)] = perm[std::size_t(t)];
        o.reversed[std::size_t(t)] = ((flips >> t) & 1) != 0;
      }
      if (o.neighbour_side(a, s) == ns) out.push_back(o);
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  return out;
}

/// A block's nodes [from, to] along axis t (all nodes along the other axes).
template <int D>
StructuredGrid<D> piece(const StructuredGrid<D>& g, int t, Index from, Index to) {
  std::array<Index, D> n{};
  for (int d = 0; d < D; ++d) n[d] = d == t ? to - from : g.cells(d);
  StructuredGrid<D> p(n);
  std::array<Index, D> ext{};
  for (int d = 0; d < D; ++d) ext[d] = n[d] + 1;
  for_each_index_in_box<D>(ext, [&](const std::array<Index, D>& i) {
    std::array<Index, D> src = i;
    src[t] += from;
    p.set_node(i, g.node(src));
  });
  return p;
}

/// 2D: per block and axis t, the node indices along t where one of the block's two sides along t
/// changes partner (another side whose nodes coincide with a run of its nodes, or none).
inline std::vector<std::array<std::vector<Index>, 2>> partial_split_points(const std::vector<StructuredGrid<2>>& blocks,
                                                                           Real tol) {
  struct Node {
    Real x, y, h;
    int block, axis, side;
    Index k, i, j;  // position along the side; node indices in the block
  };
  std::vector<Node> nodes;
  for (int b = 0; b < int(blocks.size()); ++b) {
    const auto& g = blocks[std::size_t(b)];
    for (int a = 0; a < 2; ++a)
      for (int s = 0; s < 2; ++s) {
        const int t = 1 - a;
        for (Index k = 0; k <= g.cells(t); ++k) {
          std::array<Index, 2> i{}, in{};
          i[std::size_t(a)] = s ? g.cells(a) : 0;
          i[std::size_t(t)] = k;
          in = i;
          in[std::size_t(a)] = s ? g.cells(a) - 1 : 1;
          const auto x = g.node(i);
          nodes.push_back({x[0], x[1], (x - g.node(in)).norm(), b, a, s, k, i[0], i[1]});
        }
      }
  }
  std::vector<std::size_t> order(nodes.size());
  for (std::size_t q = 0; q < order.size(); ++q) order[q] = q;
  std::sort(order.begin(), order.end(), [&](std::size_t p, std::size_t q) { return nodes[p].x < nodes[q].x; });
  Real h_max = 0;
  for (const auto& n : nodes) h_max = std::max(h_max, n.h);
  // partners[q]: the sides (block, axis, side) of the other nodes at node q's place
  std::vector<std::vector<std::array<int, 3>>> partners(nodes.size());
  for (std::size_t p = 0; p < order.size(); ++p) {
    const Node& u = nodes[order[p]];
    for (std::size_t r = p + 1; r < order.size() && nodes[order[r]].x - u.x <= tol * h_max; ++r) {
      const Node& v = nodes[order[r]];
      if (u.block == v.block && u.i == v.i && u.j == v.j) continue;  // a block's corner, on two of its sides
      if (std::hypot(u.x - v.x, u.y - v.y) > tol * std::max(std::min(u.h, v.h), Real(1e-300))) continue;
      partners[order[p]].push_back({v.block, v.axis, v.side});
      partners[order[r]].push_back({u.block, u.axis, u.side});
    }
  }
  std::vector<std::array<std::vector<Index>, 2>> cuts(blocks.size());
  std::size_t q = 0;
  for (int b = 0; b < int(blocks.size()); ++b)
    for (int a = 0; a < 2; ++a)
      for (int s = 0; s < 2; ++s) {
        const int t = 1 - a;
        const Index n = blocks[std::size_t(b)].cells(t);
        // the partner of segment [k, k + 1]: a side both its ends coincide with
        auto partner = [&](Index k) {
          for (const auto& x : partners[q + std::size_t(k)])
            for (const auto& y : partners[q + std::size_t(k + 1)])
              if (x == y) return x;
          return std::array<int, 3>{-1, -1, -1};
        };
        for (Index k = 1; k < n; ++k)
          if (partner(k - 1) != partner(k)) cuts[std::size_t(b)][std::size_t(t)].push_back(k);
        q += std::size_t(n + 1);
      }
  for (auto& c : cuts)
    for (auto& v : c) {
      std::sort(v.begin(), v.end());
      v.erase(std::unique(v.begin(), v.end()), v.end());
    }
  return cuts;
}

}  // namespace detail

/// Connects `blocks` (a user's grid: any number of blocks, any index orientation): first, in 2D,
/// splits blocks where a side coincides with others over part of its length, then makes every pair
/// of coinciding whole sides an interface (the first orientation under which all face nodes lie
/// within `tolerance` times the local cell size of each other). The blocks must be right-handed
/// (make_right_handed). In 3D only whole faces are matched: a face that meets others over part of
/// it stays a boundary, so such a block must be split first. Validates the result.
template <int D>
[[nodiscard]] Connection<D> connect_blocks(std::vector<StructuredGrid<D>> blocks, Real tolerance = 1e-9) {
  require(!blocks.empty(), "connect_blocks: no blocks");
  Connection<D> c;
  for (int b = 0; b < int(blocks.size()); ++b) {
    c.source.push_back(b);
    c.grid.origin.push_back({});
  }
  if constexpr (D == 2) {
    for (int pass = 0;; ++pass) {
      require(pass < 8, "connect_blocks: the splitting at partial interfaces does not settle");
      const auto cuts = detail::partial_split_points(blocks, tolerance);
      bool any = false;
      for (const auto& c2 : cuts) any = any || !c2[0].empty() || !c2[1].empty();
      if (!any) break;
      std::vector<StructuredGrid<2>> next;
      std::vector<int> source;
      std::vector<std::array<Index, 2>> origin;
      for (int b = 0; b < int(blocks.size()); ++b) {
        std::vector<StructuredGrid<2>> parts{blocks[std::size_t(b)]};
        std::vector<std::array<Index, 2>> starts{c.grid.origin[std::size_t(b)]};
        for (int t = 0; t < 2; ++t) {
          const auto& at = cuts[std::size_t(b)][std::size_t(t)];
          if (at.empty()) continue;
          std::vector<StructuredGrid<2>> split;
          std::vector<std::array<Index, 2>> split_starts;
          for (std::size_t p = 0; p < parts.size(); ++p) {
            Index from = 0;
            std::vector<Index> ends = at;
            ends.push_back(parts[p].cells(t));
            for (const Index e : ends) {
              split.push_back(detail::piece<2>(parts[p], t, from, e));
              auto o = starts[p];
              o[std::size_t(t)] += from;
              split_starts.push_back(o);
              from = e;
            }
          }
          parts = std::move(split);
          starts = std::move(split_starts);
        }
        c.splits += int(parts.size()) - 1;
        for (std::size_t p = 0; p < parts.size(); ++p) {
          next.push_back(std::move(parts[p]));
          source.push_back(c.source[std::size_t(b)]);
          origin.push_back(starts[p]);
        }
      }
      blocks = std::move(next);
      c.source = std::move(source);
      c.grid.origin = std::move(origin);
    }
  }
  const int nb = int(blocks.size());
  c.grid.blocks = std::move(blocks);
  c.grid.sides.assign(std::size_t(nb), BlockSides<D>{});
  std::vector<std::array<std::array<bool, 2>, D>> done(std::size_t(nb), std::array<std::array<bool, 2>, D>{});
  for (int b = 0; b < nb; ++b)
    for (int a = 0; a < D; ++a)
      for (int s = 0; s < 2; ++s) {
        if (done[std::size_t(b)][std::size_t(a)][std::size_t(s)]) continue;
        bool found = false;
        for (int q = b; q < nb && !found; ++q)
          for (int na = 0; na < D && !found; ++na)
            for (int ns = 0; ns < 2 && !found; ++ns) {
              if (q == b && (na < a || (na == a && ns <= s))) continue;  // each pair once, never a side with itself
              if (done[std::size_t(q)][std::size_t(na)][std::size_t(ns)]) continue;
              for (const auto& o : detail::candidate_orientations<D>(a, Side(s), na, Side(ns)))
                if (detail::sides_coincide<D>(c.grid.blocks[std::size_t(b)], a, Side(s), c.grid.blocks[std::size_t(q)], o,
                                              tolerance)) {
                  c.grid.sides[std::size_t(b)](a, Side(s)) = {SideKind::interface, q, {}, o};
                  c.grid.sides[std::size_t(q)](na, Side(ns)) = {SideKind::interface, b, {}, o.template inverse<D>()};
                  done[std::size_t(b)][std::size_t(a)][std::size_t(s)] = true;
                  done[std::size_t(q)][std::size_t(na)][std::size_t(ns)] = true;
                  found = true;
                  break;
                }
            }
        if (!found) c.boundaries.push_back({b, a, Side(s)});
      }
  c.grid.validate(tolerance);
  return c;
}

/// 2D: names the physical boundaries of a connected grid around bodies. The boundary sides chain
/// (by coincident end nodes) into closed curves; the one that encloses the largest area is the far
/// field, every other is a body and gets `wall`. Returns the number of curves. Throws
/// std::invalid_argument, naming the side, when the sides do not close into curves, and when there
/// is only one curve (no body inside the far field).
inline int name_body_and_far_field(Connection<2>& c, SideKind wall, Real tolerance = 1e-9) {
  using V = StructuredGrid<2>::Vector;
  const auto& bs = c.boundaries;
  auto polyline = [&](const BoundarySide& b) {
    const auto& g = c.grid.blocks[std::size_t(b.block)];
    const int t = 1 - b.axis;
    std::vector<V> p;
    for (Index k = 0; k <= g.cells(t); ++k) {
      std::array<Index, 2> i{};
      i[std::size_t(b.axis)] = b.side == Side::high ? g.cells(b.axis) : 0;
      i[std::size_t(t)] = k;
      p.push_back(g.node(i));
    }
    return p;
  };
  auto name = [](const BoundarySide& b) {
    return "block " + std::to_string(b.block) + " axis " + std::to_string(b.axis) + (b.side == Side::high ? " high" : " low");
  };
  std::vector<std::vector<V>> lines;
  Real scale = 0;
  for (const auto& b : bs) {
    lines.push_back(polyline(b));
    for (std::size_t k = 1; k < lines.back().size(); ++k)
      scale = std::max(scale, (lines.back()[k] - lines.back()[k - 1]).norm());
  }
  const Real eps = tolerance * std::max(scale, Real(1e-300));
  std::vector<bool> used(bs.size(), false);
  std::vector<std::vector<std::size_t>> curves;
  std::vector<Real> areas;
  for (std::size_t first = 0; first < bs.size(); ++first) {
    if (used[first]) continue;
    std::vector<std::size_t> curve{first};
    used[first] = true;
    std::vector<V> pts = lines[first];
    while ((pts.back() - pts.front()).norm() > eps) {
      bool next = false;
      for (std::size_t q = 0; q < bs.size() && !next; ++q) {
        if (used[q]) continue;
        const auto& l = lines[q];
        if ((l.front() - pts.back()).norm() <= eps) {
          pts.insert(pts.end(), l.begin() + 1, l.end());
          next = true;
        } else if ((l.back() - pts.back()).norm() <= eps) {
          pts.insert(pts.end(), l.rbegin() + 1, l.rend());
          next = true;
        }
        if (next) {
          used[q] = true;
          curve.push_back(q);
        }
      }
      require(next, "the boundary sides do not close into curves: " + name(bs[curve.back()]) +
                        " ends where no other boundary side begins");
    }
    Real area = 0;
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) area += pts[k][0] * pts[k + 1][1] - pts[k + 1][0] * pts[k][1];
    curves.push_back(curve);
    areas.push_back(std::abs(0.5 * area));
  }
  require(curves.size() >= 2, "the grid's physical boundary is one closed curve (" + std::to_string(bs.size()) +
                                  " block sides): there is no body inside the far field");
  const std::size_t outer = std::size_t(std::max_element(areas.begin(), areas.end()) - areas.begin());
  for (std::size_t k = 0; k < curves.size(); ++k)
    for (const std::size_t q : curves[k])
      c.grid.sides[std::size_t(bs[q].block)](bs[q].axis, bs[q].side).kind = k == outer ? SideKind::far_field : wall;
  return int(curves.size());
}

}  // namespace hilde::mesh
