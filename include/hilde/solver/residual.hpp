// Inviscid finite-volume residual of one block, dimension by dimension:
//   dQ_i/dt = -(1/V_i) sum_d (F_{d, i+1/2} - F_{d, i-1/2}),
// with F from a two-point flux applied to the reconstructed states along each grid line.
// The loop is generic over the grid geometry (face area vectors, volumes), so the Cartesian
// solver and the curvilinear multi-block solver share it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "hilde/core/types.hpp"
#include "hilde/flux/face_geometry.hpp"
#include "hilde/parallel/for_each.hpp"
#include "hilde/reconstruction/concepts.hpp"
#include "hilde/solver/block_field.hpp"

namespace hilde::solver {

/// Reconstructs every component of a state stencil: `cells[m]` points at the state of stencil
/// cell m (m = 0..stencil_size-1, face between m = k-1 and m = k).
template <reconstruction::Reconstruction R, class State>
void reconstruct_states(const R& r, const Real* first, Index stride, State& left, State& right) {
  constexpr int ns = R::stencil_size;
  std::array<Real, ns> s;
  for (int v = 0; v < static_cast<int>(left.size()); ++v) {
    for (int m = 0; m < ns; ++m) s[m] = first[m * stride + v];
    const auto fp = r.face_values(std::span<const Real, ns>(s));
    left[v] = fp.left;
    right[v] = fp.right;
  }
}

/// Adds the inviscid residual of `u` (ghosts filled) to `rhs`.
/// \param geometry provides face(d, i) -> flux::FaceGeometry<D> (face at the low side of interior
///        cell i along d) and volume(i).
template <int D, reconstruction::Reconstruction R, class F, class G, class Geometry>
void add_inviscid_residual(const BlockField<D>& u, BlockField<D>& rhs, const Geometry& geometry, const R& recon,
                           const F& flux, const G& gas) {
  using Conserved = typename G::Conserved;
  constexpr int nv = G::n_vars;
  constexpr int k = R::stencil_size / 2;
  static_assert(nv > 0);
  for (int d = 0; d < D; ++d) {
    const Index n = u.cells(d);
    const Index sd = u.stride(d);
    // lines along d: transverse interior indices
    std::array<Index, D> tn = u.cells();
    tn[d] = 1;
    Index n_lines = 1;
    for (int a = 0; a < D; ++a) n_lines *= tn[a];
    parallel::for_each_index(n_lines, [&](Index line) {
      std::array<Index, D> i{};
      Index rem = line;
      for (int a = D - 1; a >= 0; --a) {
        i[a] = rem % tn[a];
        rem /= tn[a];
      }
      i[d] = 0;
      std::vector<Conserved> face_flux(static_cast<std::size_t>(n + 1));
      const Real* base = u.cell(i);
      Conserved ql, qr;
      for (Index f = 0; f <= n; ++f) {
        // face f lies between interior cells f-1 and f
        const Real* first = base + (f - k) * sd;
        reconstruct_states(recon, first, sd, ql, qr);
        std::array<Index, D> fi = i;
        fi[d] = f;
        face_flux[static_cast<std::size_t>(f)] = flux(ql, qr, geometry.face(d, fi), gas);
      }
      Real* out = rhs.cell(i);
      for (Index c = 0; c < n; ++c) {
        std::array<Index, D> ci = i;
        ci[d] = c;
        const Real inv_v = 1.0 / geometry.volume(ci);
        Eigen::Map<Conserved> r(out + c * sd);
        r -= inv_v * (face_flux[static_cast<std::size_t>(c + 1)] - face_flux[static_cast<std::size_t>(c)]);
      }
    });
  }
}

}  // namespace hilde::solver
