// Dual time stepping around an implicit pseudo-time iteration (paper section 4.3, eq. 40-41): one
// physical step is begun (the BDF levels, time/bdf_levels.hpp), inner pseudo iterations run until
// the step's criterion holds (DualTimeOptions) or the cap is reached, and the step is ended. The
// loop is written once here for every operator that offers the three calls: the flow solver's own
// dual_time_step and the fluid-structure coupler (coupling/fluid_structure.hpp), whose inner
// iterations also advance the structure, both run it.
#pragma once

#include <concepts>
#include <utility>

#include "hilde/core/types.hpp"
#include "hilde/time/implicit_options.hpp"

namespace hilde::time {

/// An operator stepped in physical time by dual time stepping: begin_physical_step(dto),
/// inner_iteration(io, m) -> the norms of the right-hand side before the update, and
/// end_physical_step(). solver::MultiBlockSolver models it.
template <class Op>
concept DualTimeOperator = requires(Op& op, const DualTimeOptions& dto, const ImplicitOptions& io, Index m) {
  op.begin_physical_step(dto);
  { op.inner_iteration(io, m) } -> std::same_as<ResidualNorms>;
  op.end_physical_step();
};

/// What the caller of an inner iteration adds to the step's criterion (see dual_time_step).
struct InnerVerdict {
  bool ready = true;     ///< the caller's own parts are converged (e.g. the structure's residual)
  bool settled = false;  ///< an alternative to the flow criterion holds (e.g. the loads settled)
};

/// Runs inner iterations m = 0, 1, ... of the physical step the caller has begun until, from
/// iteration dto.min_inner on, `after(m, norms)` says ready and the flow criterion
/// (dto.satisfied) or its `settled` holds, or dto.max_inner iterations ran (then the report says
/// not converged). `after` runs after every inner iteration and returns an InnerVerdict.
template <DualTimeOperator Op, class After>
DualTimeReport inner_iterations(Op& op, const DualTimeOptions& dto, const ImplicitOptions& io, After&& after) {
  DualTimeReport rep;
  for (Index m = 0; m < dto.max_inner; ++m) {
    const ResidualNorms r = op.inner_iteration(io, m);
    rep.add(r);
    const InnerVerdict v = after(m, r);
    if (m + 1 >= dto.min_inner && (dto.satisfied(rep.first_l2, r) || v.settled) && v.ready) {
      rep.converged = true;
      break;
    }
  }
  return rep;
}

/// One physical step of size dto.dt: begin_physical_step, the inner iterations until the criterion
/// of dto holds (or the cap), end_physical_step. Collective when the operator is.
template <DualTimeOperator Op>
DualTimeReport dual_time_step(Op& op, const DualTimeOptions& dto, const ImplicitOptions& io) {
  op.begin_physical_step(dto);
  io.validate();
  DualTimeReport rep = inner_iterations(op, dto, io, [](Index, const ResidualNorms&) { return InnerVerdict{}; });
  op.end_physical_step();
  return rep;
}

}  // namespace hilde::time
