// 3D grids by spanwise extrusion of 2D ones: the O-H grid of a wing section (issue 19, the paper's
// 193 x 97 x 33 grid of the NLR 7301) is its 2D O-grid repeated at nk equally spaced planes
// z = z0 .. z0 + span. The index axes of the 2D grid stay axes 0 and 1, the span is axis 2, so a
// right-handed (counter-clockwise) 2D grid gives positive 3D volumes. The span sides are
// translated periodic interfaces (the default: a nominally 2D section in DES) or slip walls.
#pragma once

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "hilde/core/types.hpp"
#include "hilde/mesh/block_topology.hpp"
#include "hilde/mesh/structured_grid.hpp"

namespace hilde::mesh {

/// What closes the span of an extruded grid.
enum class SpanBoundary {
  periodic,   ///< the two ends are one translated periodic interface (SideSpec::offset = -+span along z)
  slip_wall,  ///< inviscid walls at both ends
};

/// The extrusion: `nodes` planes (nk >= 2) from z0 to z0 + span, split into `blocks` blocks along
/// the span (the extra cells to the first blocks, as split_block does).
struct Extrusion {
  Real span = 1;
  Index nodes = 2;
  int blocks = 1;
  SpanBoundary boundary = SpanBoundary::periodic;
  Real z0 = 0;

  /// Throws std::invalid_argument naming the value and what was expected.
  void validate() const {
    if (!(std::isfinite(span) && span > 0))
      throw std::invalid_argument("extrusion: the span must be positive and finite, got " + std::to_string(span));
    if (nodes < 2)
      throw std::invalid_argument("extrusion: needs at least 2 nodes in span (nk >= 2), got " + std::to_string(nodes));
    if (blocks < 1 || blocks > nodes - 1)
      throw std::invalid_argument("extrusion: blocks in span must be in [1, nk - 1 = " + std::to_string(nodes - 1) +
                                  "], got " + std::to_string(blocks));
    if (!std::isfinite(z0)) throw std::invalid_argument("extrusion: z0 must be finite");
  }
  /// z of node plane k (0 .. nodes - 1); the last is z0 + span exactly.
  [[nodiscard]] Real z(Index k) const {
    return k == nodes - 1 ? z0 + span : z0 + span * Real(k) / Real(nodes - 1);
  }
};

/// The 2D block's nodes at the planes k0 .. k0 + nk_cells of the extrusion.
[[nodiscard]] inline StructuredGrid<3> extrude_block(const StructuredGrid<2>& g, const Extrusion& e, Index k0 = 0,
                                                     Index nk_cells = -1) {
  e.validate();
  if (nk_cells < 0) nk_cells = e.nodes - 1;
  require(k0 >= 0 && nk_cells >= 1 && k0 + nk_cells <= e.nodes - 1, "extrude_block: planes outside the extrusion");
  StructuredGrid<3> out({g.cells(0), g.cells(1), nk_cells});
  for (Index i = 0; i < g.nodes(0); ++i)
    for (Index j = 0; j < g.nodes(1); ++j) {
      const auto x = g.node({i, j});
      for (Index k = 0; k <= nk_cells; ++k) out.set_node({i, j, k}, Eigen::Vector3d(x[0], x[1], e.z(k0 + k)));
    }
  return out;
}

/// Every block of a 2D multi-block grid extruded and split into e.blocks along the span: block
/// b of the 2D grid becomes the blocks b e.blocks + m (m = 0 .. e.blocks - 1, the span's index,
/// last axis fastest as in split_block). The 2D sides stay the sides of axes 0 and 1 (interfaces
/// to the same span piece of the 2D neighbour, periodic offsets kept); along the span the pieces
/// are interfaces to each other, and the two ends are a periodic interface (offset -span at the
/// low end, +span at the high end) or slip walls. Validated.
[[nodiscard]] inline MultiBlockGrid<3> extrude(const MultiBlockGrid<2>& grid, const Extrusion& e) {
  e.validate();
  grid.validate();
  const int m_blocks = e.blocks;
  const Index n = e.nodes - 1;
  std::vector<Index> start;
  for (Index m = 0, at = 0; m <= m_blocks; ++m) {
    start.push_back(at);
    at += n / m_blocks + (m < n % m_blocks ? 1 : 0);
  }
  MultiBlockGrid<3> out;
  for (int b = 0; b < grid.size(); ++b) {
    const auto& s2 = grid.sides[std::size_t(b)];
    const std::array<Index, 2> o2 = grid.origin.size() == grid.blocks.size() ? grid.origin[std::size_t(b)]
                                                                             : std::array<Index, 2>{};
    for (int m = 0; m < m_blocks; ++m) {
      const Index k0 = start[std::size_t(m)], nk = start[std::size_t(m + 1)] - k0;
      out.blocks.push_back(extrude_block(grid.blocks[std::size_t(b)], e, k0, nk));
      BlockSides<3> s3;
      for (int a = 0; a < 2; ++a)
        for (int s = 0; s < 2; ++s) {
          SideSpec sp = s2.sides[a][s];
          if (sp.is_interface()) sp.neighbour = sp.neighbour * m_blocks + m;
          s3.sides[a][s] = sp;
        }
      for (int s = 0; s < 2; ++s) {
        const bool end = s == 0 ? m == 0 : m == m_blocks - 1;
        SideSpec sp;
        if (end && e.boundary == SpanBoundary::slip_wall) {
          sp.kind = SideKind::slip_wall;
        } else {
          sp.kind = SideKind::interface;
          const int mm = s == 0 ? (m == 0 ? m_blocks - 1 : m - 1) : (m == m_blocks - 1 ? 0 : m + 1);
          sp.neighbour = b * m_blocks + mm;
          if (end) sp.offset[2] = s == 0 ? -e.span : e.span;
        }
        s3.sides[2][s] = sp;
      }
      out.sides.push_back(s3);
      out.origin.push_back({o2[0], o2[1], k0});
    }
  }
  out.validate();
  return out;
}

}  // namespace hilde::mesh
