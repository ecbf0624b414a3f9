// A scheme bundle: the reconstruction, the inviscid flux and the physics (Euler, NavierStokes,
// Rans with its viscous scheme and turbulence model) of a flow solver in one type, with what a
// solver derives from them: the ghost layers (the widest of the stencils) and the gas's extra
// scalars (the turbulence model's). `FlowSolver<D, Scheme, C>` is the MultiBlockSolver such a
// bundle names, so a composition is written once and never repeats the scalar count or spells the
// explicit pseudo-time scheme (SSP-RK3) it does not choose:
//
//   using Rans2d = solver::FlowSolver<2, solver::Scheme<reconstruction::Weno5, flux::LowDiffusionECusp,
//                                                       solver::Rans<viscous::Central4>>>;
//
// A composition that cannot work (a flux that does not fit the gas with the model's scalars) stops
// here with a message instead of deep inside the solver.
#pragma once

#include <algorithm>

#include "hilde/flux/concepts.hpp"
#include "hilde/gas/ideal_gas.hpp"
#include "hilde/parallel/communicator.hpp"
#include "hilde/reconstruction/concepts.hpp"
#include "hilde/solver/multiblock_solver.hpp"
#include "hilde/solver/physics.hpp"
#include "hilde/time/ssp_rk3.hpp"

namespace hilde::solver {

/// The gas's extra scalars the physics needs: the turbulence model's variables for Rans, none for
/// Euler and laminar Navier-Stokes.
template <class P>
inline constexpr int physics_scalars = [] {
  if constexpr (P::turbulent)
    return P::model_type::n_scalars;
  else
    return 0;
}();

/// Reconstruction R, inviscid flux F and physics P of a flow solver (see the file comment).
template <reconstruction::Reconstruction R, class F, class P = Euler>
struct Scheme {
  using reconstruction_type = R;
  using flux_type = F;
  using physics_type = P;
  /// Ghost layers of the state: the widest of the reconstruction's and the physics' stencils.
  static constexpr int ghosts = std::max(reconstruction::ghost_layers<R>, physics_ghost_layers<P>);
  /// Extra scalars of the gas: the turbulence model's.
  static constexpr int scalars = physics_scalars<P>;
  /// The gas of a D-dimensional solver of this scheme.
  template <int D>
  using gas_type = gas::IdealGas<D, scalars>;
  static_assert(flux::InviscidFlux<F, gas::IdealGas<2, scalars>> && flux::InviscidFlux<F, gas::IdealGas<3, scalars>>,
                "solver::Scheme: the flux is not an inviscid flux of the gas with the model's scalars");
};

/// The multi-block solver of a scheme bundle in D dimensions over the communicator C.
template <int D, class Sch, parallel::Communicator C = parallel::SerialCommunicator>
using FlowSolver = MultiBlockSolver<D, typename Sch::reconstruction_type, typename Sch::flux_type, time::SspRk3,
                                    Sch::scalars, C, typename Sch::physics_type>;

}  // namespace hilde::solver
