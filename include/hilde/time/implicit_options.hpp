// Options and reports of the implicit pseudo-time iteration and of dual time stepping (paper
// section 4.3, eq. 40-41): local pseudo steps from a CFL with a geometric ramp, line Gauss–Seidel
// sweeps, the physical BDF2 step and the inner-iteration stop criteria.
#pragma once

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "hilde/core/assert.hpp"
#include "hilde/core/types.hpp"

namespace hilde::time {

/// Implicit Euler in pseudo time with line Gauss–Seidel relaxation.
struct ImplicitOptions {
  Real cfl = 100;            ///< pseudo-time CFL after the ramp
  Real cfl_start = 1;        ///< CFL of the first pseudo iteration
  Index cfl_ramp = 100;      ///< iterations of the geometric ramp from cfl_start to cfl (0: none)
  int sweeps = 1;            ///< symmetric (forward + backward) Gauss–Seidel sweeps per iteration
  int line_axis = 1;         ///< lines of the block-tridiagonal solves (1: wall-normal on an O-grid)
  /// Per global block, the axis of its lines where blocks are oriented differently (a user's grid
  /// with rotated index directions: mesh::wall_normal_axes picks the axis off each block's wall);
  /// empty (the default): line_axis for every block.
  std::vector<int> block_line_axis;
  Real jacobian_scale = 1;   ///< factor on the spectral radius of the left-hand side (>= 1)
  /// Left-hand-side dissipation: the Roe-type |A| of each face (true, the default) or its spectral
  /// radius (false, the Rusanov-type split: 4-6x more inner iterations with a Roe or LDE right-hand
  /// side). docs/numerics.md, "Implicit time stepping".
  bool roe_lhs = true;
  Real entropy_fix = 0.1;    ///< roe_lhs: |lambda| >= entropy_fix * spectral radius
  /// Keep each line's block system from the forward half sweep for the backward one (and further
  /// sweeps) of the same iteration: the same result bit for bit, (2 D + 1) N^2 more doubles per
  /// cell (2D RANS: 1 kB); 1.16x faster per step of the 2D RANS LCO case (docs/performance.md).
  /// LineGaussSeidel::cache.
  bool cache_lines = false;
  /// Rebuild the left-hand side (local pseudo steps, face dissipation blocks, boundary Jacobians,
  /// the line factors) only every `lhs_every`-th iteration, and whenever the pseudo CFL changes
  /// (the ramp), a physical step begins or a step is restored; the iterations in between re-form
  /// only the right-hand side and substitute it into the kept line factors (cache_lines). The
  /// left-hand side only steers the iteration: a converged state is the same, the iterates are
  /// not. 1 (the default): rebuilt at every iteration, as before. docs/performance.md, "Frozen
  /// left-hand side".
  Index lhs_every = 1;
  /// With lhs_every > 1: when only the pseudo CFL changed (the ramp), form the line systems again
  /// from the kept blocks (new diagonal, no new Jacobians or dissipation blocks) instead of
  /// rebuilding. Cheaper ramp iterations; less robust in a violent transient (an impulsive start
  /// from the free stream stalled with it in a test), hence off by default.
  bool lhs_refactor = false;
  /// With cache_lines: keep the line systems in single precision and run the later sweeps in
  /// float (LineGaussSeidel::single): half the memory of the kept systems (2D RANS: 0.5 kB per
  /// cell less); the residual stays double, so the converged state is the same, not the iterates.
  bool lhs_single = false;

  void validate() const {
    require(std::isfinite(cfl) && cfl > 0, "ImplicitOptions: cfl must be > 0, got " + std::to_string(cfl));
    require(std::isfinite(cfl_start) && cfl_start > 0 && cfl_start <= cfl,
            "ImplicitOptions: cfl_start must be in (0, cfl], got " + std::to_string(cfl_start));
    require(cfl_ramp >= 0, "ImplicitOptions: cfl_ramp must be >= 0, got " + std::to_string(cfl_ramp));
    require(sweeps >= 1, "ImplicitOptions: sweeps must be >= 1, got " + std::to_string(sweeps));
    require(line_axis >= 0 && line_axis <= 2, "ImplicitOptions: line_axis must be 0, 1 or 2, got " +
                                                  std::to_string(line_axis));
    for (std::size_t b = 0; b < block_line_axis.size(); ++b)
      require(block_line_axis[b] >= 0 && block_line_axis[b] <= 2,
              "ImplicitOptions: block_line_axis[" + std::to_string(b) + "] must be 0, 1 or 2, got " +
                  std::to_string(block_line_axis[b]));
    require(std::isfinite(jacobian_scale) && jacobian_scale >= 1,
            "ImplicitOptions: jacobian_scale must be >= 1, got " + std::to_string(jacobian_scale));
    require(std::isfinite(entropy_fix) && entropy_fix > 0 && entropy_fix <= 1,
            "ImplicitOptions: entropy_fix must be in (0, 1], got " + std::to_string(entropy_fix));
    require(lhs_every >= 1, "ImplicitOptions: lhs_every must be >= 1, got " + std::to_string(lhs_every));
    require(!lhs_refactor || lhs_every > 1, "ImplicitOptions: lhs_refactor needs lhs_every > 1");
    require(!lhs_single || cache_lines, "ImplicitOptions: lhs_single keeps the line systems, which needs cache_lines = true");
    require(lhs_every == 1 || cache_lines,
            "ImplicitOptions: lhs_every = " + std::to_string(lhs_every) +
                " keeps the line factors between iterations, which needs cache_lines = true");
  }

  /// Whether two option sets build the same left-hand side at the same CFL.
  [[nodiscard]] bool same_lhs(const ImplicitOptions& o) const {
    return roe_lhs == o.roe_lhs && entropy_fix == o.entropy_fix && jacobian_scale == o.jacobian_scale &&
           line_axis == o.line_axis && block_line_axis == o.block_line_axis && cache_lines == o.cache_lines &&
           lhs_single == o.lhs_single;
  }

  /// The line axis of global block b (block_line_axis, else line_axis).
  [[nodiscard]] int line_axis_of(int b) const {
    if (block_line_axis.empty()) return line_axis;
    if (b < 0 || std::size_t(b) >= block_line_axis.size())  // (the message is built only when thrown)
      throw std::invalid_argument("ImplicitOptions: block_line_axis has " + std::to_string(block_line_axis.size()) +
                                  " entries, none for block " + std::to_string(b));
    return block_line_axis[std::size_t(b)];
  }

  /// CFL of pseudo iteration m (0-based): cfl_start (cfl/cfl_start)^(m/cfl_ramp), then cfl.
  [[nodiscard]] Real cfl_at(Index m) const {
    if (cfl_ramp == 0 || m >= cfl_ramp) return cfl;
    return cfl_start * std::pow(cfl / cfl_start, static_cast<Real>(m) / static_cast<Real>(cfl_ramp));
  }
};

/// Norms of the right-hand side of eq. 41 (density component, per unit volume) over all cells.
struct ResidualNorms {
  Real l2 = 0;   ///< root mean square over cells
  Real max = 0;  ///< largest magnitude
};

/// When the inner (pseudo-time) iterations of a physical step stop.
enum class InnerCriterion {
  l2_drop,   ///< the L2 norm fell by `l2_drop_orders` below the step's first iteration (the paper)
  max_norm,  ///< the max norm is below `max_norm`
  either     ///< whichever comes first
};

/// Dual time stepping: BDF2 in physical time (eq. 40), implicit Euler in pseudo time.
struct DualTimeOptions {
  Real dt = 0.01;           ///< physical step (units of c/U_inf)
  bool bdf2 = true;         ///< BDF2 after the first step (BDF1 always starts); false: BDF1 throughout
  Index max_inner = 50;     ///< cap of inner iterations per step (the report says when it is hit)
  Index min_inner = 1;      ///< at least this many inner iterations
  InnerCriterion criterion = InnerCriterion::l2_drop;
  Real l2_drop_orders = 4;  ///< for l2_drop / either
  Real max_norm = 1e-6;     ///< for max_norm / either
  /// Start a BDF2 step's inner iterations from 2 Q^n - Q^{n-1} (solver/level_extrapolation.hpp)
  /// instead of Q^n; a coupler (coupling/) extrapolates the structure alike. Same converged state.
  bool extrapolate = false;

  void validate() const {
    require(std::isfinite(dt) && dt > 0, "DualTimeOptions: dt must be > 0, got " + std::to_string(dt));
    require(max_inner >= 1, "DualTimeOptions: max_inner must be >= 1, got " + std::to_string(max_inner));
    require(min_inner >= 1 && min_inner <= max_inner,
            "DualTimeOptions: min_inner must be in [1, max_inner], got " + std::to_string(min_inner));
    require(std::isfinite(l2_drop_orders) && l2_drop_orders > 0,
            "DualTimeOptions: l2_drop_orders must be > 0, got " + std::to_string(l2_drop_orders));
    require(std::isfinite(max_norm) && max_norm > 0,
            "DualTimeOptions: max_norm must be > 0, got " + std::to_string(max_norm));
  }

  /// Whether norms `r` of an inner iteration meet the criterion, `first_l2` being the L2 norm of
  /// the step's first inner iteration.
  [[nodiscard]] bool satisfied(Real first_l2, const ResidualNorms& r) const {
    const bool drop = r.l2 <= first_l2 * std::pow(10.0, -l2_drop_orders);
    const bool small = r.max < max_norm;
    switch (criterion) {
      case InnerCriterion::l2_drop: return drop;
      case InnerCriterion::max_norm: return small;
      case InnerCriterion::either: return drop || small;
    }
    return drop;
  }
};

/// What one physical step did.
struct DualTimeReport {
  Index inner = 0;         ///< inner iterations run
  bool converged = false;  ///< false: the cap was hit before the criterion held
  Real first_l2 = 0, last_l2 = 0, last_max = 0;
  /// Records the norms of one more inner iteration.
  void add(const ResidualNorms& r) {
    if (inner == 0) first_l2 = r.l2;
    last_l2 = r.l2;
    last_max = r.max;
    ++inner;
  }
};

}  // namespace hilde::time
