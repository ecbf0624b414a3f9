// The airfoil drivers' (steady_airfoil, lco2d) laminar configuration "weno5_roe" (flow.model = "laminar"): WENO5 + Roe, Shen-Zha
// 4th-order viscous terms, Sutherland, no-slip adiabatic wall. The only TU that instantiates this
// MultiBlockSolver (docs/contributing.md, "One configuration per TU").
#include "hilde/flux/roe.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "steady_airfoil/lib/run_airfoil_impl.hpp"

template class hilde::solver::MultiBlockSolver<2, hilde::reconstruction::Weno5, hilde::flux::Roe, hilde::time::SspRk3, 0,
                                               hilde::parallel::SerialCommunicator, hilde::examples::detail::AirfoilLaminar>;

namespace hilde::examples::detail {
AirfoilSolution solve_laminar_weno5_roe(const AirfoilProblem& pb, const SteadyAirfoilConfig& cfg, const AirfoilHooks& hooks) {
  return solve_with<LaminarSolverRoe>(pb, cfg, hooks, gas::IdealGas<2>(cfg.gamma), reconstruction::Weno5(cfg.weno_epsilon),
                                     flux::Roe{}, airfoil_laminar(cfg));
}
}  // namespace hilde::examples::detail
