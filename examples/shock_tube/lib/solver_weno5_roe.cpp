// Shock-tube solver configuration "weno5_roe": WENO5 (eps = 1e-2, p = 2) + Roe with Harten's
// entropy fix, SSP-RK3.
// The only TU that instantiates this CartesianSolver (docs/contributing.md, "One configuration per TU").
#include "hilde/flux/roe.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "shock_tube/lib/simulate_impl.hpp"

namespace hilde::examples::shock_tube::detail {

Run simulate_weno5_roe(const Problem& problem, long n_cells, double cfl) {
  return simulate_with<reconstruction::Weno5, flux::Roe>(problem, n_cells, cfl);
}

}  // namespace hilde::examples::shock_tube::detail
