// steady_airfoil solver configuration "weno5_roe": WENO5 + Roe with Harten's entropy fix, SSP-RK3
// in pseudo time with local steps. The only TU that instantiates this MultiBlockSolver
// (docs/contributing.md, "One configuration per TU").
#include "hilde/flux/roe.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "steady_airfoil/lib/run_airfoil_impl.hpp"

template class hilde::solver::MultiBlockSolver<2, hilde::reconstruction::Weno5, hilde::flux::Roe>;

namespace hilde::examples::detail {
AirfoilSolution solve_weno5_roe(const AirfoilProblem& pb, const SteadyAirfoilConfig& cfg, const AirfoilHooks& hooks) {
  using Solver = solver::MultiBlockSolver<2, reconstruction::Weno5, flux::Roe>;
  return solve_with<Solver>(pb, cfg, hooks, Solver::gas_type(cfg.gamma), reconstruction::Weno5(cfg.weno_epsilon),
                            flux::Roe{});
}
}  // namespace hilde::examples::detail
