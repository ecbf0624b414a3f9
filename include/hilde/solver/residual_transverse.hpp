// Transverse-corrected inviscid residual of a 2D Cartesian block (see residual_form.hpp):
//   1. rows of line values  W = Qbar - delta_t^2 Qbar / 24 + 3 delta_t^4 Qbar / 640,
//   2. point fluxes F at face centres from W reconstructed along the line,
//   3. face averages  Fbar = F + delta_t^2 F / 24 - 17 delta_t^4 F / 5760,
// where delta_t is the undivided central difference across the line. Both corrections are 6th
// order, so the scheme keeps the reconstruction's 5th order on smooth 2D flow.
#pragma once

#include <Eigen/Core>
#include <array>
#include <stdexcept>
#include <vector>

#include "hilde/core/types.hpp"
#include "hilde/flux/face_geometry.hpp"
#include "hilde/parallel/for_each.hpp"
#include "hilde/reconstruction/concepts.hpp"
#include "hilde/solver/block_field.hpp"
#include "hilde/solver/residual.hpp"

namespace hilde::solver {

/// Adds the transverse-corrected inviscid residual of `u` (ghosts filled, at least 4 layers) to
/// `rhs`. `geometry` must be uniform (Cartesian): face(d, i) and volume(i) independent of i.
template <reconstruction::Reconstruction R, class F, class G, class Geometry>
void add_inviscid_residual_transverse(const BlockField<2>& u, BlockField<2>& rhs, const Geometry& geometry,
                                      const R& recon, const F& flux, const G& gas) {
  static_assert(Geometry::uniform, "the transverse correction is derived for uniform Cartesian blocks");
  using Conserved = typename G::Conserved;
  constexpr int nv = G::n_vars;
  constexpr int k = R::stencil_size / 2;
  constexpr int halo = 2;  // flux rows needed on each side of the interior for delta^4
  if (u.ghosts() < halo + 2 || u.ghosts() < k)
    throw std::invalid_argument("transverse-corrected residual needs at least 4 ghost layers");
  for (int d = 0; d < 2; ++d) {
    const int t = 1 - d;
    const Index nd = u.cells(d), nt = u.cells(t);
    const Index sd = u.stride(d), st = u.stride(t);
    const flux::FaceGeometry<2> face = geometry.face(d, {0, 0});
    const Real inv_v = 1.0 / geometry.volume({0, 0});
    const Index rows = nt + 2 * halo;
    // point fluxes of all faces of rows -halo .. nt+halo-1: ff[(row + halo) * (nd + 1) + f]
    std::vector<Conserved> ff(static_cast<std::size_t>(rows * (nd + 1)));
    parallel::for_each_index(rows, [&](Index r) {
      const Index jt = r - halo;
      std::array<Index, 2> start{};
      start[d] = -k;
      start[t] = jt;
      const Real* q = u.cell(start);
      // line values of cells -k .. nd+k-1 of this row
      std::vector<Real> w(static_cast<std::size_t>((nd + 2 * k) * nv));
      for (Index c = 0; c < nd + 2 * k; ++c)
        for (int v = 0; v < nv; ++v) {
          const Real* p = q + c * sd + v;
          const Real d2 = p[st] - 2 * p[0] + p[-st];
          const Real d4 = p[2 * st] - 4 * p[st] + 6 * p[0] - 4 * p[-st] + p[-2 * st];
          w[static_cast<std::size_t>(c * nv + v)] = p[0] - d2 / 24.0 + 3.0 * d4 / 640.0;
        }
      Conserved ql, qr;
      for (Index f = 0; f <= nd; ++f) {
        // face f lies between cells f-1 and f: its stencil starts at cell f-k, i.e. w index f
        reconstruct_states(recon, w.data() + f * nv, nv, ql, qr);
        ff[static_cast<std::size_t>(r * (nd + 1) + f)] = flux(ql, qr, face, gas);
      }
    });
    parallel::for_each_index(nt, [&](Index jt) {
      auto at = [&](Index row, Index f) -> const Conserved& {
        return ff[static_cast<std::size_t>((row + halo) * (nd + 1) + f)];
      };
      auto face_average = [&](Index f) -> Conserved {
        const Conserved d2 = at(jt + 1, f) - 2 * at(jt, f) + at(jt - 1, f);
        const Conserved d4 = at(jt + 2, f) - 4 * at(jt + 1, f) + 6 * at(jt, f) - 4 * at(jt - 1, f) + at(jt - 2, f);
        return at(jt, f) + d2 / 24.0 - 17.0 * d4 / 5760.0;
      };
      std::array<Index, 2> start{};
      start[t] = jt;
      Real* out = rhs.cell(start);
      Conserved f_low = face_average(0);
      for (Index c = 0; c < nd; ++c) {
        const Conserved f_high = face_average(c + 1);
        Eigen::Map<Conserved> res(out + c * sd);
        res -= inv_v * (f_high - f_low);
        f_low = f_high;
      }
    });
  }
}

}  // namespace hilde::solver
