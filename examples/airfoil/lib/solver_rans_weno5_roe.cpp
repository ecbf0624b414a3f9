// The airfoil drivers' (steady_airfoil, lco2d) RANS configuration "weno5_roe" (flow.model = "sa"): WENO5 + Roe, Shen-Zha 4th-order
// viscous terms, Spalart-Allmaras, no-slip wall. The only TU that instantiates this MultiBlockSolver
// (docs/contributing.md, "One configuration per TU").
#include "hilde/flux/roe.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "steady_airfoil/lib/run_airfoil_impl.hpp"

template class hilde::solver::MultiBlockSolver<2, hilde::reconstruction::Weno5, hilde::flux::Roe, hilde::time::SspRk3, 1,
                                               hilde::parallel::SerialCommunicator, hilde::examples::detail::AirfoilRans>;

namespace hilde::examples::detail {
AirfoilSolution solve_rans_weno5_roe(const AirfoilProblem& pb, const SteadyAirfoilConfig& cfg, const AirfoilHooks& hooks) {
  return solve_with<RansSolverRoe>(pb, cfg, hooks, gas::IdealGas<2, 1>(cfg.gamma), reconstruction::Weno5(cfg.weno_epsilon),
                                 flux::Roe{}, airfoil_rans(cfg));
}
}  // namespace hilde::examples::detail
