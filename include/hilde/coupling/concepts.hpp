// What a fluid-structure coupler (coupling/fluid_structure.hpp) calls on the flow: a 2D or 3D flow
// solver with dual time stepping split into its steps (begin, inner iterations, end), integrated
// loads about a point, and a rigidly moving grid. solver::MultiBlockSolver models it in 2D and 3D;
// another flow code that offers these calls couples the same way.
#pragma once

#include <concepts>
#include <type_traits>
#include <utility>

#include "hilde/core/types.hpp"
#include "hilde/mesh/rigid_motion.hpp"
#include "hilde/time/dual_time.hpp"
#include "hilde/time/implicit_options.hpp"

namespace hilde::coupling {

/// The rigid-motion type of a flow's grid (mesh::RigidMotion<D>, D its dimension).
template <class F>
using flow_motion_t = std::remove_cvref_t<decltype(std::declval<const F&>().motion())>;

/// A flow the coupler can drive through one physical step (docs/architecture.md, "One physical step"):
/// - start_physical_time(t0), physical_time(): the physical-time history;
/// - begin_physical_step(dto), inner_iteration(io, m) -> ResidualNorms, end_physical_step(): a
///   time::DualTimeOperator (time/dual_time.hpp);
/// - forces(chord, x_ref, y_ref) -> coefficients with cl, cm (cm about (x_ref, y_ref); in 3D about the
///   z axis through it, over chord x span);
/// - set_motion(m), motion(): the grid's rigid motion (mesh::RigidMotion<2> or <3>; pitch and plunge
///   of the airfoil, in 3D in the x-y plane of a span along z).
template <class F>
concept CoupledFlow = requires(F f, const F cf, Real x, const flow_motion_t<F>& motion) {
  requires flow_motion_t<F>::dim == 2 || flow_motion_t<F>::dim == 3;
  f.start_physical_time(x);
  { cf.physical_time() } -> std::convertible_to<Real>;
  requires time::DualTimeOperator<F>;
  { cf.forces(x, x, x).cl } -> std::convertible_to<Real>;
  { cf.forces(x, x, x).cm } -> std::convertible_to<Real>;
  f.set_motion(motion);
  { cf.motion().pivot_position() };
};

}  // namespace hilde::coupling
