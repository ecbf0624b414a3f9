// The implicit pseudo-time iteration's data on a BlockSet (docs/numerics.md, "Implicit time
// stepping"): per local block the right-hand side V R, the diagonal V (1/dtau + a0/dt), the update
// dQ (with ghosts, for the neighbours' latest values across interfaces), the face coefficients, the
// line Gauss-Seidel solver with its kept line systems, and the linearised physical boundary
// conditions; the operators that fill them (right-hand side and diagonal with the BDF term of
// eq. 41, boundary Jacobians) and the relaxation sweeps.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "hilde/core/types.hpp"
#include "hilde/solver/block_set.hpp"
#include "hilde/solver/curvilinear_boundary.hpp"
#include "hilde/time/implicit_options.hpp"
#include "hilde/solver/line_gauss_seidel.hpp"

namespace hilde::solver {

/// What an implicit iteration does with its left-hand side (ImplicitOptions::lhs_every).
enum class LhsUpdate {
  keep,      ///< the kept factors serve: only the right-hand side is new
  refactor,  ///< only the pseudo CFL changed: new diagonal, line systems factorised from kept blocks
  rebuild    ///< everything formed again from the current state
};

/// The system of one implicit iteration in one block (eq. 41): right-hand side b = V (R - BDF) with
/// BDF = (a0 Q - a1 Q^n + a2 Q^{n-1}) / dt when `idt` = 1/dt is not 0 (steady pseudo time: 0), and,
/// with `new_diagonal`, the diagonal d = V (1/dtau + a0 idt) less V times the source Jacobian on
/// component `source_slot` (when `source_jacobian` is given). qnm1 is read only when a2 != 0.
/// Returns the sum of squares and the largest magnitude of the density component of b / V.
template <int D, class Geometry>
std::pair<Real, Real> assemble_bdf_system(const Geometry& geo, int n_vars, const field::BlockField<D>& k,
                                          const field::BlockField<D>& q, const field::BlockField<D>* qn,
                                          const field::BlockField<D>* qnm1, const std::array<Real, 3>& bdf, Real idt,
                                          const field::BlockField<D>& dtau, bool new_diagonal,
                                          const field::BlockField<D>* source_jacobian, int source_slot,
                                          field::BlockField<D>& rhs, field::BlockField<D>& diag) {
  const bool unsteady = idt != 0;
  const Real a0 = bdf[0], a1 = bdf[1], a2 = bdf[2];
  Real s = 0, mx = 0;
  field::for_each_cell<D>(geo.cells(), [&](const std::array<Index, D>& i) {
    const Real v = geo.volume(i);
    const Real* kc = k.cell(i);
    const Real* qc = q.cell(i);
    Real* b = rhs.cell(i);
    Real* d = diag.cell(i);
    const Real dt = dtau.cell(i)[0];
    for (int c = 0; c < n_vars; ++c) {
      Real r = kc[c];
      if (unsteady) {
        const Real old = a2 != 0 ? qnm1->cell(i)[c] : 0.0;
        r -= (a0 * qc[c] - a1 * qn->cell(i)[c] + a2 * old) * idt;
      }
      b[c] = v * r;
      if (new_diagonal) d[c] = v * (1.0 / dt + a0 * idt);
    }
    if (source_jacobian != nullptr && new_diagonal) d[source_slot] -= v * source_jacobian->cell(i)[0];
    const Real rho_rhs = b[0] / v;
    s += rho_rhs * rho_rhs;
    mx = std::max(mx, std::abs(rho_rhs));
  });
  return {s, mx};
}

/// Workspace of the implicit iteration, one entry per local block.
template <int D, class Gas>
struct ImplicitWorkspace {
  static constexpr int n_vars = Gas::n_vars;
  using Field = field::BlockField<D>;
  using Block = Eigen::Matrix<Real, n_vars, n_vars>;
  std::vector<Field> rhs, diag, dq;
  std::vector<FaceScalars<D>> radii;
  std::vector<LineGaussSeidel<D, Gas>> lgs;
  std::vector<std::array<std::array<std::vector<Block>, 2>, D>> bc_jac;  ///< [block][axis][side][cell]

  /// What the next iteration, at pseudo CFL `cfl` with options io, does with the left-hand side
  /// (ImplicitOptions::lhs_every): rebuild when none is kept, the options differ from those it was
  /// built with, it has served io.lhs_every iterations, or the CFL changed without
  /// io.lhs_refactor; else refactor when the CFL changed (the ramp; cfl_ratio() is new over old),
  /// else keep. Counts the iteration.
  LhsUpdate begin_iteration(const time::ImplicitOptions& io, Real cfl) {
    if (m_lhs_valid && m_lhs_age < io.lhs_every && io.same_lhs(m_lhs_io) && (cfl == m_lhs_cfl || io.lhs_refactor)) {
      ++m_lhs_age;
      if (cfl == m_lhs_cfl) return LhsUpdate::keep;
      m_cfl_ratio = cfl / m_lhs_cfl;
      m_lhs_cfl = cfl;
      return LhsUpdate::refactor;
    }
    m_lhs_valid = true;
    m_lhs_cfl = cfl;
    m_lhs_age = 1;
    m_lhs_io = io;
    return LhsUpdate::rebuild;
  }
  /// After begin_iteration() returned refactor: the new pseudo CFL over the one before.
  [[nodiscard]] Real cfl_ratio() const { return m_cfl_ratio; }
  /// The kept left-hand side no longer serves (a new physical step, a restored state).
  void invalidate_lhs() { m_lhs_valid = false; }

  /// Allocates the fields for the blocks of bs (once; nothing when they are there).
  template <class C>
  void ensure(const BlockSet<D, C>& bs, int ghosts) {
    const Index nl = bs.local_blocks();
    if (rhs.size() == std::size_t(nl)) return;
    rhs.clear();
    diag.clear();
    dq.clear();
    radii.clear();
    lgs.assign(std::size_t(nl), LineGaussSeidel<D, Gas>{});
    // sized here, serially: update_boundary_jacobians runs on the blocks' threads
    bc_jac.assign(std::size_t(nl), {});
    for (const auto& geo : bs.geometry()) {
      rhs.emplace_back(geo.cells(), 0, n_vars);
      diag.emplace_back(geo.cells(), 0, n_vars);
      dq.emplace_back(geo.cells(), ghosts, n_vars);
      radii.emplace_back(geo.cells());
    }
  }

  /// Row-major index of cell c among the cells of a side of axis a (c[a] ignored).
  static std::size_t side_index(const std::array<Index, D>& n, int a, const std::array<Index, D>& c) {
    Index o = 0;
    for (int t = 0; t < D; ++t)
      if (t != a) o = o * n[t] + c[t];
    return std::size_t(o);
  }

  /// Linearised boundary conditions of local block l (boundary_ghost_jacobian for every cell next
  /// to a physical side of state u); interface sides get none (their ghosts are the halo). Called
  /// for the local blocks side by side on threads: touches block l's entry only (ensure() first).
  template <int S, class C>
  void update_boundary_jacobians(const BlockSet<D, C>& bs, const std::vector<Field>& u, const BoundaryKernels<D, S>& kernels,
                                 const Gas& gas, Index l) {
    using CellIndex = std::array<Index, D>;
    const auto ls = std::size_t(l);
    assert(bc_jac.size() == u.size());  // ensure() sized it
    const auto& geo = bs.geometry(l);
    const auto n = geo.cells();
    const auto& sides = bs.sides(l);
    for (int a = 0; a < D; ++a)
      for (mesh::Side s : {mesh::Side::low, mesh::Side::high}) {
        auto& out = bc_jac[ls][std::size_t(a)][static_cast<std::size_t>(s)];
        const mesh::SideSpec& sp = sides(a, s);
        if (sp.is_interface()) {
          out.clear();
          continue;
        }
        CellIndex ext = n;
        ext[a] = 1;
        Index count = 1;
        for (int t = 0; t < D; ++t) count *= ext[t];
        out.resize(std::size_t(count));
        field::for_each_cell<D>(ext, [&](CellIndex c) {
          c[a] = s == mesh::Side::low ? 0 : n[a] - 1;
          // the far field's ghost switches its donor where the normal velocity changes sign (flow
          // along the boundary): its linearisation is left out there (dQ_ghost = 0, the far field
          // lagged), which keeps the iteration robust at large CFL
          out[side_index(n, a, c)] = sp.kind == mesh::SideKind::far_field
                                         ? Block::Zero()
                                         : boundary_ghost_jacobian<D, S>(u[ls], geo, sp.kind, a, s, c, kernels, gas);
        });
      }
  }

  /// `io.sweeps` forward and backward line Gauss-Seidel sweeps of every local block on the
  /// prepared systems, dQ exchanged across interfaces before each half sweep. Collective.
  template <class C>
  void relax(BlockSet<D, C>& bs, const std::vector<Field>& u, const Gas& gas, const time::ImplicitOptions& io) {
    using CellIndex = std::array<Index, D>;
    if (!io.block_line_axis.empty() && io.block_line_axis.size() != std::size_t(bs.blocks()))
      throw std::invalid_argument("ImplicitOptions: block_line_axis has " + std::to_string(io.block_line_axis.size()) +
                                  " entries for a grid of " + std::to_string(bs.blocks()) + " blocks");
    for (int sweep = 0; sweep < io.sweeps; ++sweep)
      for (bool forward : {true, false}) {
        bs.exchange(dq);  // the neighbours' latest dQ; physical ghosts stay zero
        bs.for_each_local_block([&](Index l) {
          const auto ls = std::size_t(l);
          const auto& jac = bc_jac[ls];
          const auto n = bs.geometry(l).cells();
          auto ghost_jacobian = [&](const CellIndex& c, int a, bool high) -> const Block* {
            const auto& side = jac[std::size_t(a)][high ? 1 : 0];
            return side.empty() ? nullptr : &side[side_index(n, a, c)];
          };
          lgs[ls].sweep(u[ls], bs.geometry(l), gas, diag[ls], rhs[ls], dq[ls], io.line_axis_of(bs.global_id(l)), forward,
                       ghost_jacobian);
        });
      }
  }

 private:
  bool m_lhs_valid = false;
  Real m_lhs_cfl = 0;
  Index m_lhs_age = 0;
  Real m_cfl_ratio = 1;
  time::ImplicitOptions m_lhs_io;
};

}  // namespace hilde::solver
