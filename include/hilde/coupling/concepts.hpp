// What a fluid-structure coupler (coupling/fluid_structure.hpp) calls on the flow: a 2D flow solver
// with dual time stepping split into its steps (begin, inner iterations, end), integrated loads
// about a point, and a rigidly moving grid. solver::MultiBlockSolver models it; a 3D solver or
// another flow code that offers these calls couples the same way.
#pragma once

#include <concepts>

#include "hilde/core/types.hpp"
#include "hilde/mesh/rigid_motion.hpp"
#include "hilde/solver/implicit_options.hpp"

namespace hilde::coupling {

/// A flow the coupler can drive through one physical step (docs/architecture.md, "One physical step"):
/// - start_physical_time(t0), physical_time(): the physical-time history;
/// - begin_physical_step(dto), inner_iteration(io, m) -> ResidualNorms, end_physical_step();
/// - forces(chord, x_ref, y_ref) -> coefficients with cl, cm (cm about (x_ref, y_ref));
/// - set_motion(m), motion(): the grid's rigid motion (pitch and plunge of the airfoil).
template <class F>
concept CoupledFlow = requires(F f, const F cf, Real x, Index m, const solver::DualTimeOptions& dto,
                               const solver::ImplicitOptions& io, const mesh::RigidMotion<2>& motion) {
  f.start_physical_time(x);
  { cf.physical_time() } -> std::convertible_to<Real>;
  f.begin_physical_step(dto);
  { f.inner_iteration(io, m) } -> std::same_as<solver::ResidualNorms>;
  f.end_physical_step();
  { cf.forces(x, x, x).cl } -> std::convertible_to<Real>;
  { cf.forces(x, x, x).cm } -> std::convertible_to<Real>;
  f.set_motion(motion);
  { cf.motion().pivot_position() };
};

}  // namespace hilde::coupling
