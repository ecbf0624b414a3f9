// steady_airfoil solver configuration "muscl_roe": MUSCL with the van Leer limiter + Roe with
// Harten's entropy fix, SSP-RK3 in pseudo time with local steps. The only TU that instantiates
// this MultiBlockSolver (docs/contributing.md, "One configuration per TU").
#include "hilde/flux/roe.hpp"
#include "hilde/reconstruction/muscl.hpp"
#include "steady_airfoil/lib/run_airfoil_impl.hpp"

template class hilde::solver::MultiBlockSolver<2, hilde::reconstruction::Muscl<hilde::reconstruction::VanLeer>,
                                               hilde::flux::Roe>;

namespace hilde::examples::detail {
AirfoilSolution solve_muscl_roe(const AirfoilProblem& pb, const SteadyAirfoilConfig& cfg, const AirfoilHooks& hooks) {
  using Solver = solver::MultiBlockSolver<2, reconstruction::Muscl<reconstruction::VanLeer>, flux::Roe>;
  return solve_with<Solver>(pb, cfg, hooks, Solver::gas_type(cfg.gamma),
                            reconstruction::Muscl<reconstruction::VanLeer>{}, flux::Roe{});
}
}  // namespace hilde::examples::detail
