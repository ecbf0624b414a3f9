// The ellipse O-grid case of the multi-block tests and benchmarks: a 12 % thick ellipse
// (semi-axes 0.5, 0.06) inside a circle of radius 20, geometric wall-normal growth, the O-cut as
// a periodic seam, split into N x M blocks; a one-block C-grid round the same ellipse; and its free
// stream (M = 0.5 at angle alpha).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "hilde/core/types.hpp"
#include "hilde/gas/ideal_gas.hpp"
#include "hilde/mesh/block_topology.hpp"
#include "hilde/mesh/structured_grid.hpp"

namespace hilde::testing {

/// O-grid of ni x nj cells between the ellipse and the far-field circle; ratio 1.15 wall-normal.
inline mesh::StructuredGrid<2> ellipse_ogrid(Index ni, Index nj) {
  constexpr Real pi = 3.14159265358979323846;
  mesh::StructuredGrid<2> g({ni, nj});
  const Real q = 1.15;
  for (Index i = 0; i <= ni; ++i)
    for (Index j = 0; j <= nj; ++j) {
      const Real th = -2 * pi * Real(i % ni) / Real(ni);  // i = ni is node 0 again: the seam
      const Real s = (std::pow(q, Real(j)) - 1) / (std::pow(q, Real(nj)) - 1);
      const Eigen::Vector2d a(0.5 * std::cos(th), 0.06 * std::sin(th)), b(20 * std::cos(th), 20 * std::sin(th));
      g.set_node({i, j}, a + s * (b - a));
    }
  return g;
}

/// The O-grid split into parts[0] x parts[1] blocks: seam along axis 0, slip wall at j = 0, far
/// field at j = nj.
inline mesh::MultiBlockGrid<2> ellipse_blocks(Index ni, Index nj, std::array<int, 2> parts) {
  const mesh::BlockSides<2> s = mesh::o_grid_sides(mesh::SideKind::slip_wall);
  return mesh::split_block<2>(ellipse_ogrid(ni, nj), s, parts);
}

/// One-block C-grid around the same ellipse: i runs from the far wake below the body (x = 20)
/// along the wake cut y = 0 to the trailing point (x = 0.5, i = nw), clockwise round the ellipse
/// (nb cells, the O-grid's angles) and back out along the cut above (i = 2 nw + nb); j from the
/// cut and the wall out to the far field (radius 20 round the trailing point, and y = -+20 over
/// the wake), 1.15 growth; the wake cells grow 1.15 downstream. Right-handed like the O-grid.
inline mesh::StructuredGrid<2> ellipse_cgrid(Index nw, Index nb, Index nj) {
  constexpr Real pi = 3.14159265358979323846;
  const Real q = 1.15, far = 20;
  const Index ni = 2 * nw + nb;
  mesh::StructuredGrid<2> g({ni, nj});
  auto wake_x = [&](Index k) {  // k cells downstream of the trailing point
    return 0.5 + (far - 0.5) * (std::pow(q, Real(k)) - 1) / (std::pow(q, Real(nw)) - 1);
  };
  for (Index i = 0; i <= ni; ++i) {
    Eigen::Vector2d a, b;
    if (i <= nw) {
      a = {wake_x(nw - i), 0.0};
      b = {a[0], -far};
    } else if (i < nw + nb) {
      const Real u = Real(i - nw) / Real(nb), th = -2 * pi * u, phi = -pi / 2 - pi * u;
      a = {0.5 * std::cos(th), 0.06 * std::sin(th)};
      b = {0.5 + far * std::cos(phi), far * std::sin(phi)};
    } else {
      a = {wake_x(i - nw - nb), 0.0};
      b = {a[0], far};
    }
    for (Index j = 0; j <= nj; ++j) {
      const Real s = (std::pow(q, Real(j)) - 1) / (std::pow(q, Real(nj)) - 1);
      g.set_node({i, j}, a + s * (b - a));
    }
  }
  return g;
}

/// Free stream of unit density and speed at angle alpha (radians), Mach 0.5.
inline gas::IdealGas<2>::Primitive ellipse_free_stream(Real alpha) {
  gas::IdealGas<2>::Primitive w;
  w.rho = 1;
  w.u << std::cos(alpha), std::sin(alpha);
  w.p = 1 / (1.4 * 0.5 * 0.5);
  return w;
}

}  // namespace hilde::testing
