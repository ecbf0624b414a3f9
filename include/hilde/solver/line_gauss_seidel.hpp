// Unfactored Gauss–Seidel line relaxation of the implicit (pseudo-time) system of one block:
//   D_i dQ_i + sum_{faces f of i} O_f dQ_{nb(f)} = b_i,
// with the first-order upwind linearisation of the face fluxes (flux/flux_jacobian.hpp): for the
// face f of cell i with outward area vector n (and l_t) and its dissipation block R_f,
//   O_f  = (A(Q_nb; n) - R_f) / 2,              the neighbour's block,
//   D_i  = d_i + sum_f (A(Q_i; n) + R_f) / 2 = d_i + sum_f (R_f + l_t,f I) / 2  (closure),
// R_f = r_f I (Rusanov-type split) or |A|_f + r_f I (Roe-type, `roe`),
// where r_f is the face coefficient (inviscid spectral radius, plus twice a viscous one when the
// caller adds it) and d_i the caller's diagonal (V/dtau + the physical-time term + sources).
// Lines run along `line_axis` (block-tridiagonal Thomas solves, solver/block_tridiagonal.hpp);
// the sweep goes across the other axes forward or backward using the latest dQ of the lines
// already solved (Gauss–Seidel) and the ghost dQ for cells beyond the block (the halo of the
// neighbour block's latest values, zero at physical boundaries). The R_f are computed once per
// pseudo iteration (prepare(): u and r stay fixed during its sweeps) and stored per face; the
// neighbours' Jacobians A(Q_nb; n) are formed on the fly, or once per iteration with `cache`
// (the line systems kept for the later sweeps). Usable on one block alone.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <span>
#include <stdexcept>
#include <utility>
#include <vector>

#include "hilde/core/index_loops.hpp"
#include "hilde/core/types.hpp"
#include "hilde/flux/face_geometry.hpp"
#include "hilde/flux/flux_jacobian.hpp"
#include "hilde/solver/block_field.hpp"
#include "hilde/solver/block_tridiagonal.hpp"

namespace hilde::solver {

/// One value of type T per face of a block, faces numbered as in the geometry: face(d, f) for f
/// with f_d in 0..n_d (the low face of cell f along d).
template <int D, class T>
class FaceValues {
 public:
  using CellIndex = std::array<Index, D>;
  FaceValues() = default;
  explicit FaceValues(const CellIndex& cells, const T& value = T{}) { resize(cells, value); }
  /// Reshapes for `cells`, every value set to `value`.
  void resize(const CellIndex& cells, const T& value = T{}) {
    m_n = cells;
    for (int d = 0; d < D; ++d) {
      CellIndex s = cells;
      s[d] += 1;
      m_shape[d] = s;
      Index count = 1;
      for (int a = 0; a < D; ++a) count *= s[a];
      m_v[d].assign(static_cast<std::size_t>(count), value);
    }
  }
  /// Frees the storage (cells() keeps its value).
  void clear() {
    for (auto& v : m_v) std::vector<T>().swap(v);
  }
  [[nodiscard]] T& operator()(int d, const CellIndex& f) { return m_v[d][flat(d, f)]; }
  [[nodiscard]] const T& operator()(int d, const CellIndex& f) const { return m_v[d][flat(d, f)]; }
  [[nodiscard]] const CellIndex& cells() const { return m_n; }
  [[nodiscard]] const CellIndex& shape(int d) const { return m_shape[d]; }
  [[nodiscard]] bool empty() const { return m_v[0].empty(); }
  void fill(const T& x) {
    for (auto& v : m_v) std::fill(v.begin(), v.end(), x);
  }

 private:
  std::size_t flat(int d, const CellIndex& f) const {
    Index o = 0;
    for (int a = 0; a < D; ++a) o = o * m_shape[d][a] + f[a];
    return static_cast<std::size_t>(o);
  }
  CellIndex m_n{};
  std::array<CellIndex, D> m_shape{};
  std::array<std::vector<T>, D> m_v;
};

/// One scalar per face (the face coefficients r_f of the implicit left-hand side).
template <int D>
using FaceScalars = FaceValues<D, Real>;

/// Inviscid face coefficients r_f = scale * spectral radius at the mean of the two cells' states
/// (ghost states at the block sides must be filled). Adds to `r` (so viscous parts can be added
/// before or after).
template <int D, class G, class Geometry>
void add_inviscid_face_radii(const BlockField<D>& u, const Geometry& geo, const G& gas, Real scale,
                             FaceScalars<D>& r) {
  using Conserved = typename G::Conserved;
  for (int d = 0; d < D; ++d)
    for_each_index_in_box<D>(r.shape(d), [&](const std::array<Index, D>& f) {
      std::array<Index, D> lo = f;
      lo[d] -= 1;
      const Conserved qm = 0.5 * (Eigen::Map<const Conserved>(u.cell(lo)) + Eigen::Map<const Conserved>(u.cell(f)));
      r(d, f) += scale * flux::inviscid_spectral_radius<G>(qm, geo.face(d, f), gas);
    });
}

/// Workspace and sweep of the line Gauss–Seidel relaxation for gas G (N = G::n_vars).
/// prepare() stores the faces' dissipation blocks R_f once per pseudo iteration (u and r do not
/// change during its sweeps); diagonal(), off_diagonal() and sweep() then use them. The blocks
/// of the Roe-type LHS take D N^2 doubles per cell (the Rusanov-type only a copy of r).
template <int D, class G>
class LineGaussSeidel {
 public:
  static constexpr int N = G::n_vars;
  using Block = Eigen::Matrix<Real, N, N>;
  using Vec = Eigen::Matrix<Real, N, 1>;
  using Conserved = typename G::Conserved;
  using CellIndex = std::array<Index, D>;

  /// Left-hand-side dissipation: false, r_f I (the Rusanov-type split); true, the Roe-type
  /// |A| of the face's mean state (flux::roe_dissipation_matrix, entropy fix `delta`) plus the
  /// non-inviscid part of r_f (the caller then leaves the inviscid radius out of r).
  /// Read by prepare(); changing them takes a new prepare() before the next sweep.
  bool roe = false;
  Real delta = 0.1;
  /// Keep each line's system (its block factorisation and the blocks coupling it to the lines
  /// beside it and to the halo) from the first sweep after prepare() for the later sweeps of the
  /// same iteration (the backward half sweep, further sweeps): they then only multiply and
  /// substitute. The same result bit for bit; (2 D + 1) N^2 more doubles per cell (2D, N = 5:
  /// 1 kB). The diagonal d, u and the boundary Jacobians must not change until the next prepare().
  bool cache = false;
  /// With cache: also keep every line's raw blocks (lower blocks, diagonal blocks less the
  /// caller's diagonal d) from the first sweep, so that refactor() can form the line systems for
  /// another d (a new pseudo CFL) without forming a Jacobian or a dissipation block again; 2 N^2
  /// more doubles per cell. Read by prepare().
  bool keep_blocks = false;
  /// With cache: keep the line systems in single precision (float blocks: half the memory and
  /// the memory traffic of the kept systems) and run the later sweeps' products and substitutions
  /// in float; the first sweep after prepare() and the factorisations stay double. The residual the
  /// caller forms stays double, so a converged state is the same; the iterates differ in the
  /// 7th digit of dQ. Read by prepare().
  bool single = false;

  /// The face (its index) and the neighbour cell of cell c on `side` of `axis`.
  static std::pair<CellIndex, CellIndex> face_and_neighbour(const CellIndex& c, int axis, bool high) {
    CellIndex f = c, nb = c;
    f[axis] += high ? 1 : 0;
    nb[axis] += high ? 1 : -1;
    return {f, nb};
  }

  /// Stores every face's dissipation block from the state u (ghosts filled: they enter the faces
  /// at the block sides) and the face coefficients r; once per pseudo iteration, before the
  /// sweeps (and after any change of u, r, roe or delta).
  template <class Geometry>
  void prepare(const BlockField<D>& u, const Geometry& geo, const FaceScalars<D>& r, const G& gas) {
    if (r.cells() != u.cells())
      throw std::invalid_argument("LineGaussSeidel::prepare: face coefficients and state of different blocks");
    m_prepared_roe = roe;
    m_cached = false;
    m_keep_blocks = keep_blocks && cache;
    m_single = single && cache;
    if (!roe) {
      m_blocks.clear();
      m_r = r;
      return;
    }
    m_r.clear();
    if (m_blocks.empty() || m_blocks.cells() != r.cells()) m_blocks.resize(r.cells(), Block::Zero());
    for (int d = 0; d < D; ++d)
      for_each_index_in_box<D>(m_blocks.shape(d), [&](const CellIndex& f) {
        CellIndex lo = f;
        lo[d] -= 1;
        const Conserved qm =
            0.5 * (Conserved(Eigen::Map<const Conserved>(u.cell(f))) + Conserved(Eigen::Map<const Conserved>(u.cell(lo))));
        Block& m = m_blocks(d, f);
        m = r(d, f) * Block::Identity();
        m += flux::roe_dissipation_matrix<G>(qm, geo.face(d, f), gas, delta);
      });
  }

  /// Dissipation block R_f of the face f of `axis` (as prepared).
  [[nodiscard]] Block dissipation(int axis, const CellIndex& f) const {
    if (m_prepared_roe) return m_blocks(axis, f);
    return m_r(axis, f) * Block::Identity();
  }

  /// Diagonal block D_i from the caller's diagonal d (N values per cell, e.g. V/dtau on every
  /// component plus a source Jacobian on the scalars) and the faces' dissipation blocks (the
  /// A(Q_i; n) parts cancel: the face vectors of a cell close).
  template <class Geometry>
  [[nodiscard]] Block diagonal(const Geometry& geo, const Real* d_cell, const CellIndex& c) const {
    Block m = Eigen::Map<const Vec>(d_cell).asDiagonal();
    Real lt = 0;
    for (int a = 0; a < D; ++a) {
      CellIndex hi = c;
      hi[a] += 1;
      lt += geo.face(a, hi).lt - geo.face(a, c).lt;  // sum of outward l_t (zero on a static grid)
      if (m_prepared_roe) {
        m += 0.5 * (m_blocks(a, c) + m_blocks(a, hi));
      } else {
        m.diagonal().array() += 0.5 * (m_r(a, c) + m_r(a, hi));
      }
    }
    m.diagonal().array() += 0.5 * lt;
    return m;
  }

  /// Neighbour block O_f of cell c across its face on `side` of `axis` (the Jacobian of the
  /// neighbour's state on the fly, the dissipation block as prepared).
  template <class Geometry>
  [[nodiscard]] Block off_diagonal(const BlockField<D>& u, const Geometry& geo, const G& gas, const CellIndex& c,
                                   int axis, bool high) const {
    const auto [f, nb] = face_and_neighbour(c, axis, high);
    const auto& face = geo.face(axis, f);
    const Real sgn = high ? 1.0 : -1.0;
    const flux::FaceGeometry<G::dim> out{sgn * face.normal, sgn * face.lt};
    Block o = flux::inviscid_jacobian<G>(Conserved(Eigen::Map<const Conserved>(u.cell(nb))), out, gas);
    if (m_prepared_roe)
      o -= m_blocks(axis, f);
    else
      o.diagonal().array() -= m_r(axis, f);
    return 0.5 * o;
  }

  /// One sweep over all lines along `line_axis`, forward (ascending transverse indices) or
  /// backward, with the dissipation blocks of the last prepare() (of this u). `d` holds the
  /// caller's diagonal (N per cell), `b` the right-hand side (N per cell); dq (with ghosts) is
  /// updated in place. u's ghosts must be filled (they enter the Jacobians of the neighbours
  /// beyond the block sides).
  /// `ghost_jacobian(c, axis, high)` returns, for a boundary cell c whose face on that side is a
  /// physical boundary, a pointer to dQ_ghost/dQ_c (the linearised boundary condition: the
  /// ghost's change follows the cell's, which folds O_f J into the cell's diagonal block), or
  /// nullptr where the ghost's dQ is to be read from dq (block interfaces: the halo).
  template <class Geometry, class GhostJacobian>
  void sweep(const BlockField<D>& u, const Geometry& geo, const G& gas, const BlockField<D>& d,
             const BlockField<D>& b, BlockField<D>& dq, int line_axis, bool forward, GhostJacobian&& ghost_jacobian) {
    const CellIndex n = u.cells();
    const auto& store_cells = m_prepared_roe ? m_blocks.cells() : m_r.cells();
    if (roe != m_prepared_roe || (m_prepared_roe ? m_blocks.empty() : m_r.empty()) || store_cells != n)
      throw std::logic_error("LineGaussSeidel::sweep: prepare() the face blocks for this state and LHS type first");
    const Index len = n[line_axis];
    lower_.resize(std::size_t(len));
    diag_.resize(std::size_t(len));
    upper_.resize(std::size_t(len));
    rhs_.resize(std::size_t(len));
    CellIndex across = n;
    across[line_axis] = 1;
    Index lines = 1;
    for (int a = 0; a < D; ++a) lines *= across[a];
    const bool reuse = cache && m_cached;
    const bool keep = cache && !m_cached;
    if (reuse && (m_cached_axis != line_axis || kept_cells() != std::size_t(lines * len)))
      throw std::logic_error("LineGaussSeidel::sweep: the kept line systems are of another line axis; prepare() again");
    m_cached_axis = line_axis;
    if (keep) {
      const auto cells = std::size_t(lines * len);
      with_kept([&](auto& k) {
        k.resize(cells, std::size_t(lines), std::size_t(2 * (D - 1)), m_keep_blocks);
      });
      release_other();
    }
    for (Index k = 0; k < lines; ++k) {
      // line k of the sweep (reversed when backward), its transverse index in row-major order
      const Index line = forward ? k : lines - 1 - k;
      Index rem = line;
      CellIndex c{};
      for (int a = D - 1; a >= 0; --a) {
        c[a] = rem % across[a];
        rem /= across[a];
      }
      const auto at = std::size_t(line * len);  // the line's first cell in the cache
      if (reuse) {
        with_kept([&](auto& k) { resweep(k, dq, b, c, line, at, len, line_axis, ghost_jacobian); });
        continue;
      }
      for (Index j = 0; j < len; ++j) {
        c[line_axis] = j;
        const auto js = std::size_t(j);
        Vec rhs = Eigen::Map<const Vec>(b.cell(c));
        diag_[js] = diagonal(geo, d.cell(c), c);
        // a neighbour beyond the block: a physical ghost folds into the diagonal, a halo cell's
        // latest dQ goes to the right-hand side
        auto outside = [&](int a, bool high, const Block& o) {
          if (const Block* jg = ghost_jacobian(c, a, high)) {
            diag_[js] += o * *jg;
          } else {
            CellIndex nb = c;
            nb[a] += high ? 1 : -1;
            rhs -= o * Eigen::Map<const Vec>(dq.cell(nb));
          }
        };
        transverse(dq, c, line_axis, rhs, outside, [&](int slot, int a, bool high) {
          const Block o = off_diagonal(u, geo, gas, c, a, high);
          if (keep) with_kept([&](auto& k) { k.trans[(at + js) * std::size_t(2 * (D - 1)) + std::size_t(slot)] = k.of(o); });
          return o;
        });
        lower_[js] = off_diagonal(u, geo, gas, c, line_axis, false);
        upper_[js] = off_diagonal(u, geo, gas, c, line_axis, true);
        if (j == 0) outside(line_axis, false, lower_[js]);
        if (j == len - 1) outside(line_axis, true, upper_[js]);
        rhs_[js] = rhs;
        if (keep && m_keep_blocks) {
          Block base = diag_[js];
          base.diagonal() -= Eigen::Map<const Vec>(d.cell(c));
          with_kept([&](auto& k) {
            k.lower[at + js] = k.of(lower_[js]);
            k.base[at + js] = k.of(base);
          });
        }
      }
      thomas_.solve(lower_, diag_, upper_, rhs_);
      if (keep)
        with_kept([&](auto& k) {
          k.lower0[std::size_t(line)] = k.of(lower_[0]);
          for (std::size_t j = 0; j < std::size_t(len); ++j) {
            k.upper[at + j] = k.of(upper_[j]);
            k.inv[at + j] = k.of(thomas_.inverse_of_row(j));
            k.lw[at + j] = k.of(thomas_.multiplier_of_row(j));
          }
        });
      for (Index j = 0; j < len; ++j) {
        c[line_axis] = j;
        Eigen::Map<Vec>(dq.cell(c)) = rhs_[std::size_t(j)];
      }
    }
    if (keep) m_cached = true;
  }

  /// Forms and factorises every line's system again for the caller's new diagonal d (N per cell)
  /// from the blocks kept by the first sweep after prepare() (keep_blocks): the Jacobians, the
  /// dissipation and the boundary folding stay those of the prepared state; the next sweeps
  /// substitute into the new factors. Throws std::logic_error when no blocks are kept.
  void refactor(const BlockField<D>& d, int line_axis) {
    const CellIndex n = d.cells();
    if (!(m_cached && m_keep_blocks) || m_cached_axis != line_axis)
      throw std::logic_error("LineGaussSeidel::refactor: no kept blocks of this line axis (keep_blocks, one sweep)");
    const Index len = n[line_axis];
    CellIndex across = n;
    across[line_axis] = 1;
    Index lines = 1;
    for (int a = 0; a < D; ++a) lines *= across[a];
    if (kept_cells() != std::size_t(lines * len))
      throw std::logic_error("LineGaussSeidel::refactor: the kept blocks are of another block");
    lower_.resize(std::size_t(len));
    diag_.resize(std::size_t(len));
    upper_.resize(std::size_t(len));
    for (Index line = 0; line < lines; ++line) {
      Index rem = line;
      CellIndex c{};
      for (int a = D - 1; a >= 0; --a) {
        c[a] = rem % across[a];
        rem /= across[a];
      }
      const auto at = std::size_t(line * len);
      with_kept([&](auto& k) {
        for (Index j = 0; j < len; ++j) {
          c[line_axis] = j;
          const auto js = std::size_t(j);
          diag_[js] = k.base[at + js].template cast<Real>();
          diag_[js].diagonal() += Eigen::Map<const Vec>(d.cell(c));
          lower_[js] = k.lower[at + js].template cast<Real>();
          upper_[js] = k.upper[at + js].template cast<Real>();
        }
        thomas_.factor(lower_, diag_, upper_);
        for (std::size_t j = 0; j < std::size_t(len); ++j) {
          k.inv[at + j] = k.of(thomas_.inverse_of_row(j));
          k.lw[at + j] = k.of(thomas_.multiplier_of_row(j));
        }
      });
    }
  }

 private:
  /// The neighbours of cell c across the faces of every axis but the line's, in a fixed order
  /// (slot 0, 1, ...): `block(slot, axis, high)` gives the neighbour's block O_f; an interior
  /// neighbour's latest dQ is taken off rhs, one beyond the block goes to outside(axis, high, O_f).
  template <class V, class Outside, class BlockOf>
  static void transverse(const BlockField<D>& dq, const CellIndex& c, int line_axis, V& rhs, Outside& outside,
                         BlockOf&& block) {
    const CellIndex n = dq.cells();
    int slot = 0;
    for (int a = 0; a < D; ++a) {
      if (a == line_axis) continue;
      for (bool high : {false, true}) {
        const auto& o = block(slot++, a, high);
        if ((high && c[a] == n[a] - 1) || (!high && c[a] == 0)) {
          outside(a, high, o);
        } else {
          CellIndex nb = c;
          nb[a] += high ? 1 : -1;
          rhs -= o * Eigen::Map<const Vec>(dq.cell(nb)).template cast<typename V::Scalar>();
        }
      }
    }
  }

  /// A line of a later sweep with the kept system k (double or float): the right-hand side from b
  /// and the latest dQ of the neighbours (the same products in the same order as the first sweep),
  /// then the substitution with the kept factors.
  template <class Kept, class GhostJacobian>
  void resweep(Kept& k, BlockField<D>& dq, const BlockField<D>& b, CellIndex c, Index line, std::size_t at, Index len,
               int line_axis, GhostJacobian& ghost_jacobian) {
    using S = typename Kept::Scalar;
    using VecS = Eigen::Matrix<S, N, 1>;
    using BlockS = Eigen::Matrix<S, N, N>;
    k.rhs.resize(std::size_t(len));
    for (Index j = 0; j < len; ++j) {
      c[line_axis] = j;
      const auto js = std::size_t(j);
      VecS rhs = Eigen::Map<const Vec>(b.cell(c)).template cast<S>();
      auto outside = [&](int a, bool high, const BlockS& o) {
        if (ghost_jacobian(c, a, high) == nullptr) {  // a physical ghost was folded into the diagonal
          CellIndex nb = c;
          nb[a] += high ? 1 : -1;
          rhs -= o * Eigen::Map<const Vec>(dq.cell(nb)).template cast<S>();
        }
      };
      transverse(dq, c, line_axis, rhs, outside, [&](int slot, int, bool) -> const BlockS& {
        return k.trans[(at + js) * std::size_t(2 * (D - 1)) + std::size_t(slot)];
      });
      if (j == 0) outside(line_axis, false, k.lower0[std::size_t(line)]);
      if (j == len - 1) outside(line_axis, true, k.upper[at + js]);
      k.rhs[js] = rhs;
    }
    const auto l = std::size_t(len);
    BlockTridiagonal<N>::template substitute_as<S>(std::span<const BlockS>(k.inv.data() + at, l),
                                                   std::span<const BlockS>(k.lw.data() + at, l),
                                                   std::span<const BlockS>(k.upper.data() + at, l),
                                                   std::span<VecS>(k.rhs.data(), l));
    for (Index j = 0; j < len; ++j) {
      c[line_axis] = j;
      Eigen::Map<Vec>(dq.cell(c)) = k.rhs[std::size_t(j)].template cast<Real>();
    }
  }

  /// The kept line systems (cache) in scalar S: per cell the transverse neighbour blocks, the
  /// upper block, the factors (inverse, multiplier); per line its first lower block (the halo
  /// coupling at the low end); with keep_blocks the raw lower blocks and the diagonal blocks less d.
  template <class S>
  struct Kept {
    using Scalar = S;
    using BlockS = Eigen::Matrix<S, N, N>;
    std::vector<BlockS> trans, upper, inv, lw, lower0, lower, base;
    std::vector<Eigen::Matrix<S, N, 1>> rhs;  // scratch of resweep()
    void resize(std::size_t cells, std::size_t lines, std::size_t slots, bool blocks) {
      trans.resize(cells * slots);
      upper.resize(cells);
      inv.resize(cells);
      lw.resize(cells);
      lower0.resize(lines);
      lower.resize(blocks ? cells : 0);
      base.resize(blocks ? cells : 0);
    }
    void release() { *this = Kept{}; }
    [[nodiscard]] static BlockS of(const Block& m) { return m.template cast<S>(); }
  };
  /// Calls f with the kept systems of the precision chosen at prepare().
  template <class F>
  void with_kept(F&& f) {
    if (m_single)
      f(m_kf);
    else
      f(m_kd);
  }
  void release_other() {
    if (m_single)
      m_kd.release();
    else
      m_kf.release();
  }
  [[nodiscard]] std::size_t kept_cells() const { return m_single ? m_kf.inv.size() : m_kd.inv.size(); }

  std::vector<Block> lower_, diag_, upper_;
  std::vector<Vec> rhs_;
  BlockTridiagonal<N> thomas_;
  bool m_prepared_roe = false;
  FaceValues<D, Block> m_blocks;  ///< R_f = r_f I + |A|_f (Roe-type)
  FaceScalars<D> m_r;             ///< r_f (Rusanov-type: R_f = r_f I)
  bool m_cached = false;
  int m_cached_axis = -1;
  bool m_keep_blocks = false, m_single = false;
  Kept<Real> m_kd;   ///< the kept line systems in double
  Kept<float> m_kf;  ///< ... in float (single)
};

}  // namespace hilde::solver
