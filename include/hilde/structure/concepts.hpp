// Concept of a structural model policy (Rigid, PrescribedMotion, PitchPlunge2Dof) and the plain
// values it exchanges with the flow: the aerodynamic loads it receives and the airfoil pose it
// returns. Scaling (docs/structure.md, docs/conventions.md): lengths by chord c,
// time by c/U_inf, angles in radians, loads as coefficients (c_l, and c_m about the elastic axis).
//
// The calling sequence is that of dual time stepping (paper section 4.3 and eq. 45), with the
// structure solved inside every pseudo iteration of the flow (fully coupled):
//
//   model.start(t0);
//   for each physical step:
//     model.begin_step(dt, bdf2);
//     do { loads = flow(model.pose()); r = model.pseudo_iteration(loads); ... } while (r >= tol || flow);
//     model.end_step();
//
// pose() is the current iterate of the new time level t^n + dt between begin_step and end_step,
// and the state at t^n between steps.
#pragma once

#include <concepts>
#include <type_traits>

#include "hilde/core/types.hpp"

namespace hilde::structure {

/// Aerodynamic loads on the airfoil, as coefficients on the chord and the free-stream dynamic pressure.
struct Loads {
  Real cl = 0;  ///< lift coefficient (positive up, +y)
  Real cm = 0;  ///< pitching-moment coefficient about the elastic axis, nose-up positive
};

/// Position and velocity of the airfoil (rigid pitch about the elastic axis plus plunge).
struct Pose {
  Real h = 0;          ///< plunge of the elastic axis / chord, positive up (+y)
  Real alpha = 0;      ///< absolute pitch angle (radians), nose-up positive
  Real h_dot = 0;      ///< dh/dt, t in units of c/U_inf
  Real alpha_dot = 0;  ///< dalpha/dt (radians per c/U_inf)
};

/// A structural model S, as the coupled dual-time loop calls it:
/// - start(t0): starts a physical-time history at the current state and time t0 (the first step
///   after it is BDF1 for models with dynamics);
/// - begin_step(dt, bdf2): opens the step t^n -> t^n + dt (bdf2 = false: BDF1 for this step);
/// - pseudo_iteration(loads): one pseudo-time update of the new time level with the loads of the
///   latest flow iterate; returns the max-norm of the structural residual before the update
///   (0 for models without dynamics), which the caller compares with its tolerance;
/// - end_step(): accepts the iterate as t^{n+1};
/// - pose(): the current pose (see the file comment for which time level);
/// - S::dynamic: whether S has equations of motion to iterate (false: pose() depends on time only);
///   a model that has them only for part of a run (ForcedThenFree) also offers
///   responds_to_loads(), asked after begin_step, for the open step.
template <class S>
concept StructuralModel = requires(S s, const S cs, Real x, bool b, const Loads& loads) {
  s.start(x);
  s.begin_step(x, b);
  { s.pseudo_iteration(loads) } -> std::convertible_to<Real>;
  s.end_step();
  { cs.pose() } -> std::same_as<Pose>;
  { S::dynamic } -> std::convertible_to<bool>;
  typename std::bool_constant<S::dynamic>;  // a compile-time constant
};

}  // namespace hilde::structure
