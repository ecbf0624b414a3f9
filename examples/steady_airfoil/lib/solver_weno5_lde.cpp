// steady_airfoil solver configuration "weno5_lde" (the default): WENO5 + low-diffusion E-CUSP,
// SSP-RK3 in pseudo time with local steps. The only TU that instantiates this MultiBlockSolver
// (docs/contributing.md, "One configuration per TU").
#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "steady_airfoil/lib/run_airfoil_impl.hpp"

template class hilde::solver::MultiBlockSolver<2, hilde::reconstruction::Weno5, hilde::flux::LowDiffusionECusp>;

namespace hilde::examples::detail {
AirfoilSolution solve_weno5_lde(const AirfoilProblem& pb, const SteadyAirfoilConfig& cfg, const AirfoilHooks& hooks) {
  using Solver = solver::MultiBlockSolver<2, reconstruction::Weno5, flux::LowDiffusionECusp>;
  return solve_with<Solver>(pb, cfg, hooks, Solver::gas_type(cfg.gamma), reconstruction::Weno5(cfg.weno_epsilon),
                            flux::LowDiffusionECusp{});
}
}  // namespace hilde::examples::detail
