// Inviscid finite-volume residual of one block, dimension by dimension:
//   dQ_i/dt = -(1/V_i) sum_d (F_{d, i+1/2} - F_{d, i-1/2}),
// with F from a two-point flux applied to the reconstructed states along each grid line.
// The loop is generic over the grid geometry (face area vectors, volumes), so the Cartesian
// solver and the curvilinear multi-block solver share it.
//
// Performance notes (docs/performance.md, bench/solver/bench_residual.cpp): each line streams
// its faces, keeping only the flux of the previous face (no per-line buffer, no allocation). A
// geometry that declares `uniform = true` has its face and volume read once per line, and its
// faces go in blocks of face_block: WENO5 reconstructs every cell of the line once (both edges,
// all variables, several cells per call) and the LDE flux evaluates a block in SIMD lanes. The
// results are bitwise those of the plain loop over faces with reconstruct_states and the flux's
// operator(), which the non-uniform path below still is.
#pragma once

#include <Eigen/Core>
#include <array>
#include <type_traits>

#include "hilde/core/types.hpp"
#include "hilde/flux/face_geometry.hpp"
#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/gas/ideal_gas.hpp"
#include "hilde/parallel/for_each.hpp"
#include "hilde/reconstruction/concepts.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "hilde/solver/block_field.hpp"

namespace hilde::solver {

namespace detail {
/// Geometry whose face(d, i) and volume(i) do not depend on i (it declares `uniform = true`).
template <class Geometry>
concept UniformGeometry = requires { requires Geometry::uniform; };

/// Number of components of State when it is known at compile time (Eigen fixed-size), else 0.
template <class State>
constexpr int fixed_size() {
  if constexpr (requires { State::SizeAtCompileTime; })
    return State::SizeAtCompileTime > 0 ? static_cast<int>(State::SizeAtCompileTime) : 0;
  else
    return 0;
}

/// WENO5 edge values of K consecutive cells, all N components: cell j (j < K) starts at
/// `first + j * stride`; lo[j] and hi[j] get its values at its low and high face (only those
/// requested). One call reconstructs K * N lanes (see reconstruction::detail::weno5_cell_edges).
template <int N, int K, bool Lo, bool Hi, class State>
void weno5_cells(const reconstruction::Weno5& r, const Real* first, Index stride, State* lo, State* hi) {
  std::array<Real, static_cast<std::size_t>(K * N)> a, b, c, d, e, left, right;
  for (int j = 0; j < K; ++j)
    for (int v = 0; v < N; ++v) {
      const Real* q = first + j * stride + v;
      const auto l = static_cast<std::size_t>(j * N + v);
      a[l] = q[-2 * stride];
      b[l] = q[-stride];
      c[l] = q[0];
      d[l] = q[stride];
      e[l] = q[2 * stride];
    }
  reconstruction::detail::weno5_cell_edges<Lo, Hi>(r.epsilon(), r.exponent(), a, b, c, d, e, left, right);
  for (int j = 0; j < K; ++j)
    for (int v = 0; v < N; ++v) {
      const auto l = static_cast<std::size_t>(j * N + v);
      if constexpr (Lo) lo[j][v] = left[l];
      if constexpr (Hi) hi[j][v] = right[l];
    }
}

/// Faces per block in the streaming loop of a uniform geometry: the fluxes of a block are
/// independent, which the LDE kernel evaluates side by side in SIMD lanes.
inline constexpr int face_block = 4;

/// Fluxes of B faces with a common geometry: out[j] = flux(ql[j], qr[j], face, gas), bitwise.
template <int B, class F, class G, int D>
void face_fluxes(const F& flux, const typename G::Conserved* ql, const typename G::Conserved* qr,
                 const flux::FaceGeometry<D>& face, const G& gas, typename G::Conserved* out) {
  if constexpr (std::is_same_v<F, flux::LowDiffusionECusp> && std::is_same_v<G, gas::IdealGas<D, G::n_scalars>>) {
    flux::detail::lde_faces<D, G::n_scalars, B>(flux, ql, qr, face, gas, out);
  } else {
    for (int j = 0; j < B; ++j) out[j] = flux(ql[j], qr[j], face, gas);
  }
}
}  // namespace detail

/// Reconstructs every component of a state stencil: stencil cell m (m = 0..stencil_size-1, face
/// between m = k-1 and m = k) starts at `first + m * stride`, its components are contiguous.
template <reconstruction::Reconstruction R, class State>
void reconstruct_states(const R& r, const Real* first, Index stride, State& left, State& right) {
  constexpr int ns = R::stencil_size;
  constexpr int nv = detail::fixed_size<State>();
  if constexpr (std::is_same_v<R, reconstruction::Weno5> && nv > 0) {
    // high edge of stencil cell 2, low edge of stencil cell 3
    detail::weno5_cells<nv, 1, false, true>(r, first + 2 * stride, stride, &left, &left);
    detail::weno5_cells<nv, 1, true, false>(r, first + 3 * stride, stride, &right, &right);
  } else {
    std::array<Real, ns> s;
    for (int v = 0; v < static_cast<int>(left.size()); ++v) {
      for (int m = 0; m < ns; ++m) s[m] = first[m * stride + v];
      const auto fp = r.face_values(std::span<const Real, ns>(s));
      left[v] = fp.left;
      right[v] = fp.right;
    }
  }
}

namespace detail {
/// Left and right states of the faces of one grid line, face f between cells f-1 and f of the
/// line starting at `base`; next<B>(f0, ql, qr) fills faces f0 .. f0+B-1 and must be called for
/// consecutive runs of faces. Generic reconstructions: reconstruct_states per face.
template <class R, class State>
struct LineStates {
  const R& recon;
  const Real* base;
  Index stride;
  template <int B>
  void next(Index f0, State* ql, State* qr) {
    constexpr int k = R::stencil_size / 2;
    for (int j = 0; j < B; ++j) reconstruct_states(recon, base + (f0 + j - k) * stride, stride, ql[j], qr[j]);
  }
};

/// WENO5 with fixed-size states: every cell is reconstructed once, both edges together; the high
/// edge of the last cell of a run is kept as the left state of the next face. The same values
/// as reconstruct_states.
template <class State>
  requires(fixed_size<State>() > 0)
struct LineStates<reconstruction::Weno5, State> {
  static constexpr int nv = fixed_size<State>();
  const reconstruction::Weno5& recon;
  const Real* base;
  Index stride;
  State carry{};  // value at the high face of cell f0 - 1
  Index next_face = -1;
  template <int B>
  void next(Index f0, State* ql, State* qr) {
    if (f0 != next_face) weno5_cells<nv, 1, false, true>(recon, base + (f0 - 1) * stride, stride, &carry, &carry);
    std::array<State, B> lo, hi;  // edges of cells f0 .. f0+B-1
    weno5_cells<nv, B, true, true>(recon, base + f0 * stride, stride, lo.data(), hi.data());
    for (int j = 0; j < B; ++j) {
      ql[j] = j == 0 ? carry : hi[j - 1];
      qr[j] = lo[j];
    }
    carry = hi[B - 1];
    next_face = f0 + B;
  }
};
}  // namespace detail

namespace detail {
/// Positivity fallback: a reconstructed face state with non-positive (or non-finite) density or
/// pressure is replaced by the average of the cell on its side (first order at that face only).
/// High-order reconstruction of conservative variables can undershoot next to strong jumps on
/// stretched, skewed cells (the blunt trailing-edge base of the NLR 7301 O-grid at y+ = 1).
template <class G>
bool positive_state(const typename G::Conserved& q, const G& gas) {
  if (!(q[0] > 0) || !q.allFinite()) return false;
  return gas.pressure(q) > 0;
}
template <class G>
void limit_to_positive(typename G::Conserved& ql, typename G::Conserved& qr, const Real* cell_left,
                       const Real* cell_right, const G& gas) {
  using Conserved = typename G::Conserved;
  if (!positive_state(ql, gas)) ql = Eigen::Map<const Conserved>(cell_left);
  if (!positive_state(qr, gas)) qr = Eigen::Map<const Conserved>(cell_right);
}
}  // namespace detail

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
      const Real* base = u.cell(i);
      Real* out = rhs.cell(i);
      // Face f lies between interior cells f-1 and f; its stencil starts k cells before f.
      // Cell c gets F_{c+1} - F_c as soon as F_{c+1} is known.
      if constexpr (detail::UniformGeometry<Geometry>) {
        // A local copy: loop-invariant and not aliased by the stores to rhs, so whatever the
        // flux derives from the face alone (its area) can be computed once per line.
        const flux::FaceGeometry<D> face = geometry.face(d, i);
        const Real inv_v = 1.0 / geometry.volume(i);
        constexpr int B = detail::face_block;
        detail::LineStates<R, Conserved> states{recon, base, sd};
        std::array<Conserved, B> qlb, qrb, fb;
        states.template next<1>(0, qlb.data(), qrb.data());
        Conserved f_low = flux(qlb[0], qrb[0], face, gas);
        Index c = 0;
        for (; c + B <= n; c += B) {  // faces c+1 .. c+B, closing cells c .. c+B-1
          states.template next<B>(c + 1, qlb.data(), qrb.data());
          detail::face_fluxes<B>(flux, qlb.data(), qrb.data(), face, gas, fb.data());
          for (int j = 0; j < B; ++j) {
            Eigen::Map<Conserved> r(out + (c + j) * sd);
            r -= inv_v * (fb[j] - (j == 0 ? f_low : fb[j - 1]));
          }
          f_low = fb[B - 1];
        }
        for (; c < n; ++c) {
          states.template next<1>(c + 1, qlb.data(), qrb.data());
          const Conserved f_high = flux(qlb[0], qrb[0], face, gas);
          Eigen::Map<Conserved> r(out + c * sd);
          r -= inv_v * (f_high - f_low);
          f_low = f_high;
        }
      } else {
        std::array<Index, D> fi = i;
        Conserved ql, qr;
        // curvilinear blocks: with the positivity fallback of detail::limit_to_positive
        reconstruct_states(recon, base - k * sd, sd, ql, qr);
        detail::limit_to_positive(ql, qr, base - sd, base, gas);
        Conserved f_low = flux(ql, qr, geometry.face(d, fi), gas);
        for (Index c = 0; c < n; ++c) {
          fi[d] = c + 1;
          reconstruct_states(recon, base + (c + 1 - k) * sd, sd, ql, qr);
          detail::limit_to_positive(ql, qr, base + c * sd, base + (c + 1) * sd, gas);
          const Conserved f_high = flux(ql, qr, geometry.face(d, fi), gas);
          fi[d] = c;
          const Real inv_v = 1.0 / geometry.volume(fi);
          Eigen::Map<Conserved> r(out + c * sd);
          r -= inv_v * (f_high - f_low);
          f_low = f_high;
        }
      }
    });
  }
}

}  // namespace hilde::solver
