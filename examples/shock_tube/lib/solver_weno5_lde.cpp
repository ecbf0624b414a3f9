// Shock-tube solver configuration "weno5_lde": WENO5 (eps = 1e-2, p = 2) + low-diffusion E-CUSP,
// SSP-RK3.
// The only TU that instantiates this CartesianSolver (docs/contributing.md, "One configuration per TU").
#include "hilde/flux/low_diffusion_ecusp.hpp"
#include "hilde/reconstruction/weno5.hpp"
#include "shock_tube/lib/simulate_impl.hpp"

namespace hilde::examples::shock_tube::detail {

Run simulate_weno5_lde(const Problem& problem, long n_cells, double cfl) {
  return simulate_with<reconstruction::Weno5, flux::LowDiffusionECusp>(problem, n_cells, cfl);
}

}  // namespace hilde::examples::shock_tube::detail
